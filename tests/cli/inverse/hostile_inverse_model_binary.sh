# SPDX-License-Identifier: GPL-3.0-or-later
# hostile input for gaitdyn inverse: 4 kB of binary garbage as JSON: a message naming the
# file (line:column for syntax errors, the key otherwise), exit 1, no output left behind
. "$(dirname "$0")/../lib/hostile.inc"
printf '{"thigh": {"mass_kg": 7.5, "length_m": 0.43, "com_from_proximal_m": 0.19, "inertia_about_com_kgm2": 0.14},\n "shank": {"mass_kg": 4.6, "length_m": 0.43, "com_from_proximal_m": 0.26, "inertia_about_com_kgm2": 0.15}}\n' > valid.json
h_json binary mass_kg valid.json in.json
awk -v mode=thigh -f "$(dirname "$0")/inverse_gen.awk" > a.csv
"$GAITDYN" inverse --model in.json a.csv -o out.csv
rc=$?
h_none out.csv
exit $rc
