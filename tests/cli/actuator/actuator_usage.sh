# SPDX-License-Identifier: GPL-3.0-or-later
# usage errors exit 2
"$GAITDYN" actuator synth:1.2 && exit 1
"$GAITDYN" actuator synth:fast -o d.json && exit 1
"$GAITDYN" actuator synth:1.2 --window sometimes -o d.json && exit 1
"$GAITDYN" actuator --help | head -n 1
"$GAITDYN" actuator synth:1.2 --joint ankle -o d.json
