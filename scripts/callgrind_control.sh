#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Instructions per controller step, exact and repeatable (valgrind callgrind):
#   scripts/callgrind_control.sh [BENCH_BINARY] [STEPS]
# Runs bench_control in its "--steps N TYPE" mode under callgrind for each
# controller type, collects only inside gd_ctrl_step (inclusive of libm), and
# prints instructions per call against the 500-instruction goal. For the
# double build it then runs "--swing 10" (ten default closed-loop swings)
# collecting inside gd_swing_run and prints the instructions per swing, per
# controller sample and per 0.4 s of swing at 1 kHz (400 samples).
set -eu
bin=${1:-build/bench/bench_control}
steps=${2:-20000}
[ -x "$bin" ] || { echo "callgrind_control.sh: $bin not found (build bench_control)" >&2; exit 1; }
command -v valgrind >/dev/null || { echo "callgrind_control.sh: valgrind not installed" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '%-12s %14s %12s\n' controller instr/step "goal 500"
for type in passive paper geyer impedanceA impedanceB pd; do
  valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.$type" --toggle-collect=gd_ctrl_step \
    "$bin" --steps "$steps" "$type" >/dev/null 2>"$tmp/log.$type"
  ir=$(callgrind_annotate "$tmp/cg.$type" 2>/dev/null | awk '/PROGRAM TOTALS/ { gsub(",", "", $1); print $1; exit }')
  awk -v ir="$ir" -v n="$steps" -v t="$type" \
    'BEGIN { x = ir / n; printf "%-12s %14.1f %12s\n", t, x, x <= 500 ? "met" : "MISSED" }'
done
# closed-loop swing (double build only: bench_control --swing prints "steps ...")
n=$("$bin" --swing 1 2>/dev/null | awk 'NR == 1 && NF == 3 && $1 > 0 { print $1 }' || true)
if [ -n "$n" ]; then
  valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.swing" --toggle-collect=gd_swing_run \
    "$bin" --swing 10 >/dev/null 2>"$tmp/log.swing"
  ir=$(callgrind_annotate "$tmp/cg.swing" 2>/dev/null | awk '/PROGRAM TOTALS/ { gsub(",", "", $1); print $1; exit }')
  awk -v ir="$ir" -v n="$n" \
    'BEGIN { w = ir / 10; printf "closed-loop swing: %.0f instructions per swing of %d samples, %.0f per sample, %.0f per 0.4 s (400 samples)\n", w, n, w / n, 400 * w / n }'
fi
