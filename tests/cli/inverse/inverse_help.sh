# SPDX-License-Identifier: GPL-3.0-or-later
# --help names the inputs with their units, the model options and an example
"$GAITDYN" inverse --help
