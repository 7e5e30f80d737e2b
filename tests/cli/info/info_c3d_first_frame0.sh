# SPDX-License-Identifier: GPL-3.0-or-later
# time convention (docs/c3d.md): gait-pig with its first frame renumbered 0;
# info's start time and convert's time column agree (frame 0 at 0 s, frame k
# at k / rate); the file as it is starts at (first frame - 1) / rate = 0 too
[ -d "$DATA/c3d-org-samples" ] || exit 77
cp "$DATA/c3d-org-samples/sample_03/gait-pig.c3d" f0.c3d
chmod u+w f0.c3d
# header words 4-5 (little-endian, DEC): first frame 0, last frame 141
printf '\000\000\215\000' | dd of=f0.c3d bs=1 seek=6 conv=notrunc 2>/dev/null
$GAITDYN info f0.c3d | grep '^points'
$GAITDYN convert f0.c3d -o f0.csv 2>/dev/null || exit 1
grep -m 2 '^[0-9]' f0.csv | cut -d, -f1,2
