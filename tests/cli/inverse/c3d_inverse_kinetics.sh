# SPDX-License-Identifier: GPL-3.0-or-later
# A C3D file with force plates: inverse takes the three-segment model over the
# whole cycle by itself. gait-pig.c3d: both plates struck cleanly, one per
# foot (right: plate 2, 1.04-1.61 s). The right stance against the file's own
# Plug-in Gait moments (PiG: internal, hip and knee extension +; its
# RAnkleMoment peaks at 1.12 N·m/kg plantarflexion at 1.48 s, RHipMoment at
# 1.10 N·m/kg extension at 1.06 s, RKneeMoment at 0.24 N·m/kg extension at
# 1.14 s; tests/test_kinetics.c correlates the whole curves).
F="$DATA/c3d-org-samples/sample_03/gait-pig.c3d"
[ -f "$F" ] || exit 77
$GAITDYN inverse --mass 70 "$F" -o kin.csv || exit 1
grep '^# grf:' kin.csv
grep -v '^#' kin.csv | awk -F, '
  NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { t = $(c["time_s"]); a = $(c["ankle_plantarflexion_moment_Nm_per_kg"]); k = $(c["knee_flexion_moment_Nm_per_kg"])
    h = $(c["hip_flexion_moment_Nm_per_kg"])
    if ($(c["contact"]) == 1) { if (!t0) t0 = t; t1 = t; n++
      if (a > am) { am = a; at = t }; if (k < km) { km = k; kt = t }; if (h < hm) { hm = h; ht = t } } }
  END { printf "contact %.2f-%.2f s (%d frames); peak plantarflexion %.2f N·m/kg at %.2f s, knee extension %.2f at %.2f s, hip extension %.2f at %.2f s\n", t0, t1, n, am, at, -km, kt, -hm, ht
        exit !(t0 >= 1.01 && t0 <= 1.07 && t1 >= 1.57 && t1 <= 1.62 && am > 0.9 && am < 1.3 && at >= 1.44 && at <= 1.52 &&
               -km > 0.15 && -km < 0.5 && kt >= 1.08 && kt <= 1.2 && -hm > 0.5 && -hm < 1.3 && ht >= 1.03 && ht <= 1.1) }'
