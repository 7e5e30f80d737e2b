# SPDX-License-Identifier: GPL-3.0-or-later
# a single sample converts (CSV -> .mot -> CSV to standard output)
printf '# model: paper\ntime_s,knee_flexion_deg\n0.5,12.25\n' > one.csv
"$GAITDYN" convert one.csv -o one.mot || exit 1
"$GAITDYN" convert one.mot -o - --to csv
