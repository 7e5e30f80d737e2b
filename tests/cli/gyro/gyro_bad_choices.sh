# SPDX-License-Identifier: GPL-3.0-or-later
# --events-from takes shank or foot, --toe-offs auto, shank, knee or foot (gaitdyn gyro and
# analyze): a usage error, nothing written; given last without its value, analyze names the option
G=$(dirname "$0")/../lib/gyro_gen.awk
awk -v dur=15 -f "$G" > walk.csv
for o in "--events-from knee" "--events-from Shank" "--events-from" "--toe-offs thigh" "--toe-offs Knee" \
  "--toe-offs"; do
  set -- $o
  $GAITDYN gyro walk.csv -o strides.csv "$1" "${2-}"; echo "exit $?"
done
$GAITDYN analyze walk.csv -o res --events-from thigh; echo "exit $?"
$GAITDYN analyze walk.csv -o res --events-from; echo "exit $?"
$GAITDYN analyze walk.csv -o res --toe-offs valley; echo "exit $?"
$GAITDYN analyze walk.csv -o res --toe-offs; echo "exit $?"
[ -e strides.csv ] || [ -e res ] && { echo "output left behind"; exit 9; }
exit 0
