# SPDX-License-Identifier: GPL-3.0-or-later
# corrupted header parameter pointer and processor byte; garbage; empty
[ -d "$DATA/c3d-org-samples" ] || exit 77
src="$DATA/c3d-org-samples/sample_01/Eb015pi.c3d"
cp "$src" p0.c3d; chmod u+w p0.c3d; printf '\000' | dd of=p0.c3d bs=1 seek=0 conv=notrunc 2>/dev/null
$GAITDYN info p0.c3d && exit 3
cp "$src" p9.c3d; chmod u+w p9.c3d; printf '\377' | dd of=p9.c3d bs=1 seek=0 conv=notrunc 2>/dev/null
$GAITDYN info p9.c3d && exit 3
cp "$src" proc.c3d; chmod u+w proc.c3d; printf 'c' | dd of=proc.c3d bs=1 seek=515 conv=notrunc 2>/dev/null
$GAITDYN info proc.c3d && exit 3
head -c 2000 /dev/urandom > noise.c3d; printf 'X' | dd of=noise.c3d bs=1 seek=515 conv=notrunc 2>/dev/null
$GAITDYN info noise.c3d && exit 3
: > empty.c3d
$GAITDYN info empty.c3d && exit 3
$GAITDYN info missing.c3d
