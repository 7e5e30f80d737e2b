# SPDX-License-Identifier: GPL-3.0-or-later
# the paper preset shows eq. 3.6's constants: m2 a2² = 0.0804, h = 0.2553, I2 = 0.032, g2 = 4.57168
"$GAITDYN" model --preset paper
