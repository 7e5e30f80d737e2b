# SPDX-License-Identifier: GPL-3.0-or-later
# -o - writes the trajectory to stdout
"$GAITDYN" simulate --duration 0.01 --rate 100 -o -
