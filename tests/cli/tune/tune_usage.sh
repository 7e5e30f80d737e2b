# SPDX-License-Identifier: GPL-3.0-or-later
# usage errors: exit 2 with a message
"$GAITDYN" tune && exit 1
"$GAITDYN" tune x.csv --schedule 40; [ $? = 2 ] || exit 1
"$GAITDYN" tune x.csv --identify; [ $? = 2 ] || exit 1
"$GAITDYN" tune x.csv --to 1,2 --hs 1.5; [ $? = 2 ] || exit 1
"$GAITDYN" tune --help | head -1
exit 2
