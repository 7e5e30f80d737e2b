# SPDX-License-Identifier: GPL-3.0-or-later
# --help, and usage errors exit 2
"$GAITDYN" swing --help || exit 1
"$GAITDYN" swing --valve; rc=$?
[ $rc = 2 ] || exit 1
"$GAITDYN" swing --bogus; exit $?
