# SPDX-License-Identifier: GPL-3.0-or-later
# Warning and sanitizer flags shared by every gaitdyn target.
set(GD_WARNING_FLAGS -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes)
if(GD_WERROR)
  list(APPEND GD_WARNING_FLAGS -Werror)
endif()

set(GD_SANITIZE_FLAGS "")
if(GD_SANITIZE)
  set(GD_SANITIZE_FLAGS -fsanitize=${GD_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
endif()

# gd_target_flags(target): apply the project's warnings and sanitizers.
function(gd_target_flags target)
  target_compile_options(${target} PRIVATE ${GD_WARNING_FLAGS} ${GD_SANITIZE_FLAGS})
  if(GD_SANITIZE)
    target_link_options(${target} PRIVATE ${GD_SANITIZE_FLAGS})
  endif()
endfunction()
