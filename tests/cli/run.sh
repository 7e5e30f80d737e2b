#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Golden CLI test runner: run.sh TEST.sh GAITDYN_BINARY SHARED_DATA_DIR
# The tests live in one folder per command, tests/cli/<command>/<name>.sh
# (hostile_<command>_* inputs with their command); helpers sourced or run by
# the tests of one folder sit beside them, those of several folders in lib/
# (hostile.inc, gyro_gen.awk). ctest names each test cli_<name>.
# Runs TEST.sh with $GAITDYN, $DATA and a fresh $TMP; compares the exit code
# with TEST.sh.exit (default 0) and requires every line of TEST.sh.stdout.glob
# (and .stderr.glob) to match some line of stdout (stderr) as a shell glob.
# A test may exit 77 to be skipped (e.g. it needs the shared data).
set -u
test=$1
export GAITDYN=$2
export DATA=$3
export TMP=$(mktemp -d)
export SRCDIR=$(cd "$(dirname "$0")/../.." && pwd)
trap 'rm -rf "$TMP"' EXIT
cd "$TMP"
bash "$test" >"$TMP/.stdout" 2>"$TMP/.stderr"
rc=$?
[ $rc = 77 ] && { echo "SKIP"; cat "$TMP/.stdout"; exit 77; }
want=0
[ -f "$test.exit" ] && want=$(cat "$test.exit")
fail=0
if [ "$rc" != "$want" ]; then echo "exit code $rc, expected $want"; fail=1; fi
for stream in stdout stderr; do
  [ -f "$test.$stream.glob" ] || continue
  while IFS= read -r pat; do
    [ -z "$pat" ] && continue
    found=0
    while IFS= read -r line; do
      # shellcheck disable=SC2053
      [[ $line == $pat ]] && { found=1; break; }
    done <"$TMP/.$stream"
    [ $found = 1 ] || { echo "$stream has no line matching: $pat"; fail=1; }
  done <"$test.$stream.glob"
done
if [ $fail != 0 ]; then
  echo "--- stdout"; cat "$TMP/.stdout"; echo "--- stderr"; cat "$TMP/.stderr"
fi
exit $fail
