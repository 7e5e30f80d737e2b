# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: a model file with an unknown key names the file and the key
printf '{"thigh": {"mass_kg": 8, "length_m": 0.42, "com_from_proximal_m": 0.18, "inertia_kgm2": 0.1}}' > bad.json
"$GAITDYN" model --model bad.json -o out.json; rc=$?
ls -a | grep -q '^out\.json' && { echo "output left behind"; exit 99; }
exit $rc
