# SPDX-License-Identifier: GPL-3.0-or-later
# bad input: output directory does not exist
"$GAITDYN" simulate --duration 0.1 -o nodir/traj.csv
