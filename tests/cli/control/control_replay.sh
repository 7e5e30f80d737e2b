# SPDX-License-Identifier: GPL-3.0-or-later
# the controller run open loop over a simulated swing's sensors gives the swing's own commands
printf '{"type": "paper", "k_flex_Nms_per_rad": 20}\n' > paper.json
"$GAITDYN" swing --preset winter75 --controller paper.json --knee-rate0 1.5 -o swing.csv > /dev/null || exit 1
"$GAITDYN" control --preset winter75 --controller paper.json swing.csv -o cmd.csv || exit 1
# every interval's command (the final row holds the last one) matches to 1e-6 N·m
paste -d, <(grep -v '^#' swing.csv | cut -d, -f9,12) <(grep -v '^#' cmd.csv | cut -d, -f2,5) |
  awk -F, 'NR > 1 { n++; row[n] = $0; d = $1 - $3; if (d < 0) d = -d; dd[n] = d; st[n] = ($2 != $4) }
           END { for (i = 1; i < n; i++) { if (dd[i] > m) m = dd[i]; s += st[i] }
                 printf "rows %d, max |dtau| %.3g N·m, state mismatches %d\n", n - 1, m, s
                 exit !(m < 1e-6 && s == 0 && n > 100) }'
