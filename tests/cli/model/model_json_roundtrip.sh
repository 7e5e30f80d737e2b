# SPDX-License-Identifier: GPL-3.0-or-later
# a model written with -o reads back (--model) to the same printed parameters
set -e
"$GAITDYN" model --mass 68 --height 1.72 --anthro deleva --sex f -o leg.json > a.txt
"$GAITDYN" model --model leg.json > b.txt
grep -q '"source":[[:space:]]*"deleva1996"' leg.json
grep -v '^written' a.txt > a2.txt
diff a2.txt b.txt
ls -a | grep -q '\.tmp' && { echo "temporary file left"; exit 1; }
head -4 b.txt
