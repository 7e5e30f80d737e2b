# SPDX-License-Identifier: GPL-3.0-or-later
# Shared by the gyro_sto_bad_*.sh golden tests (sourced, not a test): a valid
# two-leg OpenSense IMU angular-velocity .sto (gyro_gen.awk -> gyro_sto.awk;
# header lines 1-5, labels on line 6: time femur_r_imu tibia_r_imu femur_l_imu
# tibia_l_imu, data row k on line 6 + k) and one damaged copy of it.
#
#   s_valid OUT             write the valid file (10 s at 100 Hz)
#   s_cell OUT LINE COL V   the valid file with the cell at LINE, file column COL set to V
#   s_run OUT...            run gaitdyn gyro on the file, check no output is left
#                           behind (exit 99), exit with gaitdyn's code
D=$(dirname "${BASH_SOURCE[0]}")
s_valid() { awk -v dur=10 -f "$D/../lib/gyro_gen.awk" | awk -f "$D/gyro_sto.awk" > "$1"; }
s_cell() {
  s_valid valid.sto
  awk -F'\t' -v OFS='\t' -v l="$2" -v c="$3" -v v="$4" 'NR == l { $c = v } 1' valid.sto > "$1"
}
s_run() {
  "$GAITDYN" gyro "$1" -o strides.csv --events events.csv --json summary.json
  local rc=$?
  for f in strides.csv events.csv summary.json; do [ -e "$f" ] && { echo "output $f left behind"; exit 99; }; done
  ls -a | grep -q "\.tmp\|^\.strides\|^\.events\|^\.summary" && { echo "temporary file left behind"; exit 99; }
  exit $rc
}
