# SPDX-License-Identifier: GPL-3.0-or-later
# Bad gyroscope recordings in the main job: the reader's message (file, line,
# column), exit 1, and no results directory left behind.
G=$(dirname "$0")/../lib/gyro_gen.awk
printf 'time_s,right_shank_gyr_x_rpm,right_shank_gyr_y_dps\n0,1,1\n0.01,2,2\n0.02,3,3\n' > unit.csv
"$GAITDYN" analyze -q unit.csv -o r1; c="$c $?"
awk -v dur=10 -f "$G" | awk -F, -v OFS=, 'NR>=300 && NR<350{$6="nan"}1' > gap.csv
"$GAITDYN" analyze -q gap.csv -o r2; c="$c $?"
printf 'right_shank_gyr_x_dps\n0\n1\n2\n' > notime.csv
"$GAITDYN" analyze -q notime.csv -o r3; c="$c $?"
awk -v dur=10 -v stand=20 -f "$G" > still.csv
"$GAITDYN" analyze -q still.csv -o r4; c="$c $?"
printf 'time_s,right_shank_gyr_x_dps,right_shank_gyr_x_rad_s\n0,1,1\n0.01,2,2\n' > twice.csv
"$GAITDYN" analyze -q twice.csv -o r5; c="$c $?"
echo "exit codes$c"
ls -d r1 r2 r3 r4 r5 2>/dev/null | wc -l
