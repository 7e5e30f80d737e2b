#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Run every golden CLI test with the gaitdyn binary under valgrind memcheck:
# any invalid access, use of uninitialised memory or leak fails the test.
# Leaks inside fontconfig/pango/cairo (PLplot's cairo driver) are suppressed by
# scripts/valgrind.supp (third-party allocation sites only).
#   scripts/memcheck.sh [BUILD_DIR] [PATTERN...]   (default build-memcheck, all tests)
# each PATTERN is a bash glob matched against the test name (e.g. 'hostile_*',
# 'inverse_*'; a plain word matches as a substring); a test runs if any
# matches. MEMCHECK_TIMEOUT (s, default 900) bounds each test.
set -u
cd "$(dirname "$0")/.."
build=${1:-build-memcheck}
shift $(( $# > 0 ? 1 : 0 ))
# patterns: a plain word matches as a substring, as before; no pattern = all
patterns=()
for p in "$@"; do [[ $p == *[*?[]* ]] && patterns+=("$p") || patterns+=("*$p*"); done
command -v valgrind >/dev/null || { echo "memcheck: valgrind not installed (apt-get install valgrind)"; exit 1; }
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Debug -DGD_BUILD_BENCH=OFF >/dev/null || exit 1
cmake --build "$build" -j"$(nproc)" --target gaitdyn >/dev/null || exit 1
wrap=$(mktemp)
trap 'rm -f "$wrap"' EXIT
cat >"$wrap" <<WRAP
#!/usr/bin/env bash
exec valgrind -q --error-exitcode=99 --leak-check=full --show-leak-kinds=definite,indirect \
  --errors-for-leak-kinds=definite,indirect --suppressions="$PWD/scripts/valgrind.supp" \
  "$PWD/$build/cli/gaitdyn" "\$@"
WRAP
chmod +x "$wrap"
# the enormous-file hostile tests shrink under valgrind (tests/cli/lib/hostile.inc)
export GD_HOSTILE_BIG_MB=${GD_HOSTILE_BIG_MB:-2}
pass=0 fail=0 skip=0
# tests/cli/<command>/<name>.sh; lib/ holds helpers only
for t in tests/cli/*/*.sh; do
  case $t in tests/cli/lib/*) continue ;; esac
  name=$(basename "$t" .sh)
  if [ ${#patterns[@]} -gt 0 ]; then
    hit=0
    # shellcheck disable=SC2053
    for p in "${patterns[@]}"; do [[ $name == $p ]] && { hit=1; break; }; done
    [ $hit = 1 ] || continue
  fi
  t0=$(date +%s)
  out=$(timeout "${MEMCHECK_TIMEOUT:-900}" bash tests/cli/run.sh "$PWD/$t" "$wrap" "$PWD/../shared/data" 2>&1)
  rc=$?
  echo "memcheck: $name rc=$rc $(( $(date +%s) - t0 )) s"
  if [ $rc = 0 ]; then pass=$((pass + 1));
  elif [ $rc = 77 ]; then skip=$((skip + 1));
  else fail=$((fail + 1)); echo "FAIL $t"; echo "$out" | tail -20; fi
done
echo "memcheck: $pass passed, $fail failed, $skip skipped"
[ $fail = 0 ]
