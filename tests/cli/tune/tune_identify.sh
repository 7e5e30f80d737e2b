# SPDX-License-Identifier: GPL-3.0-or-later
# identification: the orifice discharge coefficient of the default damper (0.61) from a passive
# swing at the known opening 0.4, started from a model whose damper says 0.45
cat >model.json <<'JSON'
{"anthropometry": {"body_mass_kg": 75, "height_m": 1.75},
 "knee_min_deg": -20,
 "damper": {"law": "orifice", "s_m": 0.035, "b_m": 0.16, "beta_deg": 40, "piston_area_m2": 3.1415926535897932e-4,
            "orifice_area_m2": 3.1415926535897932e-6, "discharge_coefficient": 0.45, "density_kg_m3": 870,
            "friction_N": 5, "min_opening": 0.02}}
JSON
"$GAITDYN" swing --type passive --valve 0.4 -o swing.csv >/dev/null 2>&1 || exit 1
"$GAITDYN" tune --model model.json --identify --valve 0.4 swing.csv -o fit.json || exit 1
cd=$(sed -n 's/^  "discharge_coefficient": \([0-9.]*\),$/\1/p' fit.json)
awk -v c="$cd" 'BEGIN { e = c / 0.61 - 1; printf "Cd %s (%+.3f %%)\n", c, 100 * e; exit !(e < 0.02 && e > -0.02) }'
