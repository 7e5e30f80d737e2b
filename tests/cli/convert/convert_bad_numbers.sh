# SPDX-License-Identifier: GPL-3.0-or-later
# The number options of gaitdyn convert (cli/args.c): the whole argument is
# the number, within the range of its type (a denormal or a 21-digit count is
# refused by errno), finite and inside the option's bounds. Each refusal is
# exit 2 with the option's own message and leaves no output; the bounds
# themselves are accepted.
printf 'a,b\n1,2\n3,4\n5,6\n' > in.csv
bad() {
  "$GAITDYN" convert in.csv -o out.csv "$@" 2> err.txt
  echo "exit $? $(cat err.txt)"
  [ -e out.csv ] && { echo "output left behind for $*"; exit 99; }
}
bad --rate 1e-310
bad --rate 0
bad --rate 1.5e9
bad --rate 100Hz
bad --rate nan
bad --rate ''
bad --header-rows 123456789012345678901
bad --header-rows 0
bad --precision 18
bad --precision 3.5
"$GAITDYN" convert in.csv -o max.csv --rate 1e9 --precision 17 --header-rows 1 || exit 1
awk -F, 'NR == 3 { print "rate 1e9: second sample at " $1 * 1e9 " ns" }' max.csv
