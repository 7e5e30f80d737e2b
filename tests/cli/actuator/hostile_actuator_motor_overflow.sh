# SPDX-License-Identifier: GPL-3.0-or-later
# hostile input for gaitdyn actuator: 1e999 as a value (beyond the double range): a message naming the
# file (line:column for syntax errors, the key otherwise), exit 1, no output left behind
. "$(dirname "$0")/../lib/hostile.inc"
printf '{"name": "m", "continuous_torque_Nm": 0.30, "peak_torque_Nm": 1.20,\n "no_load_speed_rpm": 6000, "gear_ratio": 70, "efficiency": 0.80}\n' > valid.json
h_json overflow gear_ratio valid.json in.json
"$GAITDYN" actuator synth:1.2 --motor in.json -o out.json
rc=$?
h_none out.json
exit $rc
