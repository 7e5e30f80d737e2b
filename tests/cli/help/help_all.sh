# SPDX-License-Identifier: GPL-3.0-or-later
# Every command listed by `gaitdyn --help` answers --help with a usage line
# and exit 0; the man page names every command.
cmds=$("$GAITDYN" --help | awk '/^commands:/ {on = 1; next} on && /^  [a-z]/ {print $1} on && /^$/ {on = 0}')
[ -n "$cmds" ] || { echo "no commands listed"; exit 1; }
n=0
for c in $cmds; do
  out=$("$GAITDYN" "$c" --help) || { echo "$c --help failed"; exit 1; }
  echo "$out" | grep -qi 'usage' || { echo "$c --help has no usage line"; exit 1; }
  grep -q "^\.B $c" "$SRCDIR/docs/man/gaitdyn.1" || { echo "man page lacks $c"; exit 1; }
  n=$((n + 1))
done
echo "commands with --help: $n"
