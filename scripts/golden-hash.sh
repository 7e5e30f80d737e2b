#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Hash what every golden CLI test produces: golden-hash.sh GAITDYN [DATA] > list
# For each tests/cli/**/NAME.sh: the exit code, stdout, stderr and every file
# it leaves in its working folder, one "sha256  test:what" line each (the
# temporary folder's path replaced by TMP). Two lists from two builds show
# whether a change left the command line's outputs byte-identical:
#   diff <(scripts/golden-hash.sh old/gaitdyn) <(scripts/golden-hash.sh new/gaitdyn)
set -u
bin=$(realpath "$1")
src=$(cd "$(dirname "$0")/.." && pwd)
data=${2:-$src/../shared/data}
export GAITDYN=$bin DATA=$data SRCDIR=$src
find "$src/tests/cli" -name '*.sh' ! -name run.sh ! -name common.sh | sort | while read -r t; do
  name=$(basename "$t" .sh)
  TMP=$(mktemp -d); export TMP
  (cd "$TMP" && bash "$t" >"$TMP/.stdout" 2>"$TMP/.stderr"; echo "$?" >"$TMP/.exit")
  (cd "$TMP" && find . -type f | LC_ALL=C sort | while read -r f; do
    printf '%s  %s:%s\n' "$(sed "s#$TMP#TMP#g" "$f" | sha256sum | cut -c1-16)" "$name" "${f#./}"
  done)
  rm -rf "$TMP"
done
