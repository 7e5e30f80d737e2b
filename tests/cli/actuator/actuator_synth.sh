# SPDX-License-Identifier: GPL-3.0-or-later
# knee demand of the paper preset at three walking speeds (synthetic walker,
# swing window), checked against a motor + gearbox: passes at 0.8 m/s, fails
# on speed at 1.6 m/s
cat > motor.json <<'J'
{"name": "illustrative 1:70", "continuous_torque_Nm": 0.30, "peak_torque_Nm": 1.20,
 "no_load_speed_rpm": 6000, "gear_ratio": 70, "efficiency": 0.80}
J
"$GAITDYN" actuator --preset paper synth:0.8 synth:1.2 synth:1.6 --motor motor.json -o demand.json || exit 1
[ "$(grep -c '"label":' demand.json)" = 3 ] || { echo "expected 3 trials"; exit 1; }
grep -q '"gear_ratio":	70' demand.json || { echo "motor missing from the JSON"; exit 1; }
grep -c '"torque_mean_Nm"' demand.json
