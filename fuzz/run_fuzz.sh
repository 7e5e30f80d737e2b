#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# run_fuzz.sh BIN_DIR SHARED_DATA_DIR REGRESSION_DIR TARGET...
# Runs each libFuzzer target for FUZZ_SECONDS (default 60) seconds with the
# corpus kept in BIN_DIR/fuzz-work/<target>-corpus. Seeds are made at run time
# from the shared data (whole files and their first lines) and the committed
# regression inputs; nothing is copied into the source tree. Crashes land in
# BIN_DIR/fuzz-work/<target>-crash-*; minimise one and add it to
# REGRESSION_DIR/<target>/ once fixed. Exit 1 if any target found a crash.
set -u
bin=$1 data=$2 regr=$3; shift 3
secs=${FUZZ_SECONDS:-60}
jobs=${FUZZ_JOBS:-1}
work=$bin/fuzz-work
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
status=0
seeds_for() {
  case $1 in
    fuzz_csv) find "$data" -name '*.csv' -o -name '*.txt' ;;
    fuzz_opensim) find "$data" -name '*.mot' -o -name '*.sto' ;;
    fuzz_trc) find "$data" -name '*.trc' ;;
    fuzz_c3d | fuzz_c3d_grf) find "$data" -name '*.c3d' ;;
    *) ;;
  esac
}
# gyroscope recordings (the fuzz_gyro_* targets take an options byte first, 0:
# defaults): the gaitmap foot IMUs' rates (deg/s, 204.8 Hz) as shank sensors,
# 450 rows (2.2 s) as a CSV, a Vec3 .sto (rad/s) and a scalar .sto
gyro_seeds() { # TARGET DIR
  local t=$1 out=$2 f
  for f in $(find "$data" -name 'imu_sample*.csv'); do
    i=$((i + 1))
    if [ "$t" = fuzz_gyro_csv ]; then
      { printf '\x00'; awk -F, 'NR == 1 { print "time_s,left_shank_gyr_x_dps,right_shank_gyr_x_dps,left_shank_gyr_y_dps," \
            "right_shank_gyr_y_dps,left_shank_gyr_z_dps,right_shank_gyr_z_dps" }
          NR > 2 && NR <= 452 { printf "%.6f,%s,%s,%s,%s,%s,%s\n", $1 / 204.8, $8, $9, $10, $11, $12, $13 }' "$f"
      } > "$out/gaitmap$i.csv"
    else
      { printf '\x00'; awk -F, 'BEGIN { d = 3.14159265358979 / 180 }
          NR == 1 { printf "DataRate=204.800000\nDataType=Vec3\nversion=3\nOpenSimVersion=4.5\nendheader\n"
                    printf "time\ttibia_l_imu\ttibia_r_imu\n" }
          NR > 2 && NR <= 452 { printf "%.6f\t%.9g,%.9g,%.9g\t%.9g,%.9g,%.9g\n", $1 / 204.8,
                                $8 * d, $10 * d, $12 * d, $9 * d, $11 * d, $13 * d }' "$f"
      } > "$out/gaitmap$i-vec3.sto"
      { printf '\x00'; awk -F, 'NR == 1 { printf "gaitmap\nversion=1\nnRows=450\nnColumns=3\ninDegrees=no\nendheader\n"
                    printf "time\tleft_shank_gyr_z_dps\tright_shank_gyr_z_dps\n" }
          NR > 2 && NR <= 452 { printf "%.6f\t%s\t%s\n", $1 / 204.8, $12, $13 }' "$f"
      } > "$out/gaitmap$i-scalar.sto"
    fi
  done
}
for t in "$@"; do
  seeds=$work/$t-seeds corpus=$work/$t-corpus
  rm -rf "$seeds"; mkdir -p "$seeds" "$corpus"
  i=0
  for f in $(seeds_for "$t"); do
    i=$((i + 1))
    if [ "$t" = fuzz_c3d ] || [ "$t" = fuzz_c3d_grf ]; then
      cp "$f" "$seeds/seed$i"
    else
      # whole file (the CSV target takes an options byte first) and its first 30 lines
      pre=""; [ "$t" = fuzz_csv ] && pre="\x00"
      { printf "$pre"; cat "$f"; } > "$seeds/seed$i"
      { printf "$pre"; head -n 30 "$f"; } > "$seeds/head$i"
    fi
  done
  if [ "$t" = fuzz_model_json ]; then
    cat > "$seeds/explicit.json" <<'JSON'
{"name": "subject A", "gravity_m_s2": 9.81, "knee_min_deg": -10, "knee_max_deg": 140,
 "thigh": {"mass_kg": 8.0, "length_m": 0.42, "com_from_proximal_m": 0.18, "inertia_about_com_kgm2": 0.14},
 "shank": {"mass_kg": 3.5, "length_m": 0.43, "com_from_proximal_m": 0.25, "inertia_about_com_kgm2": 0.06},
 "damper": {"law": "viscous", "s_m": 0.05, "b_m": 0.2, "beta_deg": 40, "viscous_N_s_m": 300, "min_opening": 0.05}}
JSON
    cat > "$seeds/anthro.json" <<'JSON'
{"anthropometry": {"body_mass_kg": 70, "height_m": 1.75, "sex": "f", "table": "deleva"},
 "prosthesis": {"shank": {"mass_kg": 1.5, "length_m": 0.43, "com_from_proximal_m": 0.2, "inertia_about_com_kgm2": 0.02},
                "foot": {"mass_kg": 0.8, "com_below_ankle_m": 0.05, "inertia_about_com_kgm2": 0.004}},
 "damper": {"law": "orifice", "s_m": 0.05, "b_m": 0.2, "beta_deg": 40, "piston_area_m2": 5e-4,
            "orifice_area_m2": 2e-6, "discharge_coefficient": 0.7, "density_kg_m3": 870}}
JSON
  fi
  if [ "$t" = fuzz_ctrl_json ]; then
    cat > "$seeds/geyer.json" <<'JSON'
{"type": "geyer", "sample_rate_hz": 500, "alpha0_deg": 80, "k_flex_Nms_per_rad": 20, "c_v_deg_s_per_m": 4, "pd": {"torque_max_Nm": 60}}
JSON
    cat > "$seeds/impedance.json" <<'JSON'
{"type": "impedance", "impedance": {"base": "B", "states": [{}, {},
 {"knee": {"k_Nm_per_rad": 30, "theta_e_deg": 55, "cubic_below": true},
  "exit": {"any": false, "conditions": [{"signal": "knee_angle_deg", "op": ">", "value": 50},
  {"signal": "knee_rate_deg_s", "op": "<", "value": 3}]}}, {}]}}
JSON
  fi
  if [ "$t" = fuzz_motor_json ]; then
    cat > "$seeds/motor.json" <<'JSON'
{"name": "EC45 + 1:80", "continuous_torque_Nm": 0.3, "peak_torque_Nm": 1.2, "stall_torque_Nm": 2,
 "no_load_speed_rpm": 6000, "gear_ratio": 80, "efficiency": 0.85}
JSON
  fi
  case $t in
    fuzz_gyro_analyze) GD_FUZZ_WRITE_SEEDS="$seeds" "$bin/$t" ;; # the synthetic walker (synth.h) at three speeds
    fuzz_gyro_*) gyro_seeds "$t" "$seeds" ;;
  esac
  [ -d "$regr/$t" ] && cp "$regr/$t"/* "$seeds/" 2>/dev/null
  dict=""; [ -f "$here/$t.dict" ] && dict="-dict=$here/$t.dict"
  # C3D: whole sample files are 0.1-1.5 MB (5 exec/s); inputs are cut to FUZZ_C3D_MAX_LEN
  # (default 128 KiB: header and parameter section in full, data truncated) for speed
  maxlen=65536; case $t in fuzz_c3d | fuzz_c3d_grf) maxlen=${FUZZ_C3D_MAX_LEN:-131072} ;; esac
  echo "== $t: $secs s, $(ls "$seeds" | wc -l) seeds"
  par=""; [ "$jobs" -gt 1 ] && par="-fork=$jobs"
  "$bin/$t" -max_total_time="$secs" -max_len=$maxlen -timeout=10 -rss_limit_mb=2048 $par \
    -artifact_prefix="$work/$t-" -print_final_stats=1 $dict "$corpus" "$seeds" > "$work/$t.log" 2>&1
  rc=$?
  grep -E "^(#[0-9]+.*DONE|stat::number_of_executed_units|stat::peak_rss_mb)|SUMMARY|ERROR|cov:" "$work/$t.log" | tail -4
  if [ $rc != 0 ] || ls "$work/$t"-crash-* "$work/$t"-leak-* "$work/$t"-timeout-* >/dev/null 2>&1; then
    echo "!! $t: findings in $work (exit $rc)"; status=1
  fi
done
exit $status
