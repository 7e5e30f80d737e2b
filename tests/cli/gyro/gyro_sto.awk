# SPDX-License-Identifier: GPL-3.0-or-later
# A gyroscope CSV of gyro_gen.awk (time_s, {side}_{seg}_gyr_{x,y,z}_{dps|rad_s})
# rewritten as an OpenSim .sto, for the gyro_sto* golden tests.
# Default: the OpenSense IMU angular-velocity layout (STOFileAdapter_<Vec3>):
# DataRate=, DataType=Vec3, version=3, OpenSimVersion=, endheader, tab-separated
# "time" + one label per IMU (femur_r_imu, tibia_r_imu, ...), each cell
# "x,y,z" in rad/s. Variables (awk -v): pelvis=1 adds a pelvis_imu column
# (ignored by the reader); rate (Hz, 100) is written as DataRate; dtype
# replaces the DataType value; scalar=1 writes a version 1 Storage file with the
# CSV's own scalar columns (time renamed from time_s).
BEGIN { FS = ","; if (rate == "") rate = 100; if (dtype == "") dtype = "Vec3" }
NR == 1 {
  for (i = 2; i <= NF; i++) {
    split($i, p, "_")           # side seg gyr axis unit...
    unit[i] = ($i ~ /_dps$/) ? atan2(0, -1) / 180 : 1
    if (p[4] == "x") {
      nimu++
      col[nimu] = i
      seg = (p[2] == "thigh") ? "femur" : "tibia"
      label[nimu] = seg "_" substr(p[1], 1, 1) "_imu"
    }
  }
  if (scalar) {
    printf "gyro\nversion=1\ninDegrees=no\nendheader\ntime"
    for (i = 2; i <= NF; i++) printf "\t%s", $i
    printf "\n"
    next
  }
  printf "DataRate=%.6f\nDataType=%s\nversion=3\nOpenSimVersion=4.5\nendheader\ntime", rate, dtype
  if (pelvis) printf "\tpelvis_imu"
  for (k = 1; k <= nimu; k++) printf "\t%s", label[k]
  printf "\n"
  next
}
{
  if (scalar) {
    printf "%s", $1
    for (i = 2; i <= NF; i++) printf "\t%s", $i
    printf "\n"
    next
  }
  printf "%s", $1
  if (pelvis) printf "\t0.01,-0.02,0.003"
  for (k = 1; k <= nimu; k++) {
    c = col[k]
    printf "\t%.17g,%.17g,%.17g", $c * unit[c], $(c + 1) * unit[c + 1], $(c + 2) * unit[c + 2]
  }
  printf "\n"
}
