# SPDX-License-Identifier: GPL-3.0-or-later
# tables that are not tables: binary data named .csv, a ragged CSV, a .mot without endheader, unknown extension
head -c 3000 /dev/urandom > bin.csv
$GAITDYN info bin.csv && exit 3
printf 'time_s,a\n0,1\n0.1\n' > ragged.csv
$GAITDYN info ragged.csv && exit 3
printf 'name\nversion=1\ntime\tx\n0\t1\n' > noend.mot
$GAITDYN info noend.mot && exit 3
echo hello > what.xyz
$GAITDYN info what.xyz
