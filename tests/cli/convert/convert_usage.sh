# SPDX-License-Identifier: GPL-3.0-or-later
# convert without an output file, or with an unknown option: usage error (exit 2)
"$GAITDYN" convert in.csv && exit 1
[ $? = 2 ] || exit 1
"$GAITDYN" convert in.csv -o out.csv --bogus
