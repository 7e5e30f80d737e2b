# SPDX-License-Identifier: GPL-3.0-or-later
# The model's number options (cli/model_args.c through cli/args.c, shared by
# every command that takes a model): a finite number > 0 (>= 0 for the foot
# and prosthesis COM options), the whole argument, within the double range (a
# denormal is refused by errno); exit 2, the option's message, no output.
awk -v mode=thigh -f "$(dirname "$0")/inverse_gen.awk" > a.csv
bad() {
  "$GAITDYN" inverse "$@" a.csv -o out.csv 2> err.txt
  echo "exit $? $(cat err.txt)"
  ls -a | grep -q '^out\.csv' && { echo "output left behind for $*"; exit 99; }
}
bad --mass 1e-310 --height 1.7
bad --mass '' --height 1.7
bad --mass 70 --height 1.7m
bad --mass 70 --height 1.7 --foot-mass -1
bad --mass 70 --height inf
"$GAITDYN" inverse --mass ' 70' --height 1.7 a.csv -o ok.csv 2> /dev/null && echo "mass ' 70' accepted"
