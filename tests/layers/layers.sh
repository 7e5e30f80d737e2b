#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The layers' floor plan, checked (src/CMakeLists.txt describes it):
#   core < io < gyro < trial < app
#   layers.sh includes SRCDIR        no file of a layer includes a header of a
#                                    layer above it (public gaitdyn/<layer>/ or
#                                    private <layer>/ headers)
#   layers.sh symbols OBJLIST        no layer's objects use a gd_/gdi_ symbol
#                                    that only a layer above defines (OBJLIST:
#                                    lines "layer obj.o obj.o ...", written by
#                                    tests/CMakeLists.txt from the targets)
#   layers.sh core LIBCORE LINKS     libgaitdyn-core needs nothing but libm and
#                                    a short list of libc string/format
#                                    functions (no heap, no FILE I/O, no
#                                    syscalls), and its target links only libm
# Each prints what it found and exits 1 on a violation.
set -u
layers=(core io gyro trial app)
declare -A rank_of=([core]=0 [io]=1 [gyro]=2 [trial]=3 [app]=4)

check_includes() {
  local src=$1 bad=0 n=0 f layer r inc il ir
  for layer in "${layers[@]}"; do
    r=${rank_of[$layer]}
    for f in "$src"/src/"$layer"/*.[ch] "$src"/src/"$layer"/*/*.[ch] "$src"/include/gaitdyn/"$layer"/*.h; do
      [ -f "$f" ] || continue
      while IFS= read -r inc; do
        n=$((n + 1))
        il=${inc#gaitdyn/}; il=${il%%/*}
        ir=${rank_of[$il]:--1}
        [ "$ir" -lt 0 ] && continue
        if [ "$ir" -gt "$r" ]; then
          echo "layer violation: ${f#$src/} ($layer) includes \"$inc\" ($il is above $layer)"
          bad=1
        fi
      done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]\([^">]*\)[">].*/\1/p' "$f")
    done
  done
  echo "includes: $n checked in src/ and include/gaitdyn/, layers ${layers[*]}$([ $bad = 0 ] && echo ": all downwards")"
  return $bad
}

objects_of() { awk -v l="$2" '$1 == l { for (i = 2; i <= NF; i++) print $i }' "$1"; }

check_symbols() {
  local list=$1 bad=0 layer r l2 s
  declare -A owner
  for layer in "${layers[@]}"; do
    for s in $(objects_of "$list" "$layer" | xargs -r nm --defined-only --format=posix 2>/dev/null |
               awk '$2 ~ /^[TDBRC]$/ && $1 ~ /^gdi?_/ {print $1}' | sort -u); do
      owner[$s]=$layer
    done
  done
  [ ${#owner[@]} -gt 0 ] || { echo "no objects listed in $list"; return 1; }
  for layer in "${layers[@]}"; do
    r=${rank_of[$layer]}
    for s in $(objects_of "$list" "$layer" | xargs -r nm -u --format=posix 2>/dev/null |
               awk '$1 ~ /^gdi?_/ {print $1}' | sort -u); do
      l2=${owner[$s]:-}
      [ -z "$l2" ] && continue
      if [ "${rank_of[$l2]}" -gt "$r" ]; then
        echo "layer violation: $layer uses $s, defined in $l2"
        bad=1
      fi
    done
  done
  [ $bad = 0 ] && echo "symbols: ${#owner[@]} gd_/gdi_ definitions, each layer uses only its own and lower ones"
  return $bad
}

# what the core may take from the C library besides libm: string and
# formatting functions that touch no stream, no heap and no system call
# (and, in a sanitizer build, the sanitizers' own instrumentation hooks)
core_allowed='^(acos|asin|atan|atan2|cos|cosh|exp|expm1|fabs|floor|ceil|fmod|hypot|log|log1p|lround|pow|sin|sincos|sinh|sqrt|tan|tanh|round|trunc|copysign|fmax|fmin|nan)f?$|^_ZGV[a-zA-Z]+N[0-9]+v+_[a-z]+f?$|^(memset|memcpy|memmove|memcmp|strcmp|strncmp|strlen|strstr|strchr|snprintf|vsnprintf)$|^(_GLOBAL_OFFSET_TABLE_|__stack_chk_fail|__cpu_indicator_init|__cpu_model)$|^__(asan|ubsan|lsan|sanitizer|sancov)_'

check_core() {
  local lib=$1 links=$2 bad=0 s
  local und def
  und=$(nm -u --format=posix "$lib" | awk 'NF >= 2 {print $1}' | sort -u)
  def=$(nm --defined-only --format=posix "$lib" | awk 'NF >= 2 && $2 ~ /^[TDBRCWV]$/ {print $1}' | sort -u)
  for s in $(comm -23 <(echo "$und") <(echo "$def")); do
    if ! [[ $s =~ $core_allowed ]]; then
      echo "core violation: $(basename "$lib") needs '$s' (not libm, not an allowed libc string function)"
      bad=1
    fi
  done
  for s in ${links//;/ }; do
    case "$s" in m|-lm|*/libm.so|*/libm.a) ;; *) echo "core violation: gaitdyn_core links '$s'"; bad=1 ;; esac
  done
  [ $bad = 0 ] && echo "core: $(basename "$lib") uses $(comm -23 <(echo "$und") <(echo "$def") | wc -l) outside symbols, all libm or allowed libc; links: ${links:-nothing}"
  return $bad
}

case "${1:-}" in
  includes) check_includes "$2" ;;
  symbols) check_symbols "$2" ;;
  core) check_core "$2" "${3:-}" ;;
  *) echo "usage: layers.sh includes SRCDIR | symbols OBJLIST | core LIBCORE LINKS" >&2; exit 2 ;;
esac
