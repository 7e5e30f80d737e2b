# SPDX-License-Identifier: GPL-3.0-or-later
# Shared by the hostile_<command>_<case>.sh golden tests (sourced, not a test):
# builds one hostile variant of a valid table and checks that a failing command
# left no output behind.
#
#   h_table CASE COLUMN VALID OUT   write the CASE variant of the valid CSV file
#                                   VALID into OUT, damaging column COLUMN (name)
#   h_none PATH...                  fail (exit 99) if any PATH or a temporary
#                                   file next to it exists
#
# CASE: empty, truncated (last row cut inside the row, no newline), binary
# (4 kB of fixed pseudo-random bytes), huge (1e308 in COLUMN at data row 150),
# overflow (1e999), nan, inf (at row 150), missing (COLUMN removed), duplicate
# (COLUMN twice), units (COLUMN's unit suffix replaced by _furlong), backwards
# (time at row 150 before row 149), repeated (row 150 has the time of row 149),
# single (header + one row). Data row k is file line k + 1.
# GD_HOSTILE_BIG_MB (default 32; 200 for the full-size run) sizes the enormous-file tests; the memcheck
# run lowers it.

h_table() {
  local case=$1 col=$2 valid=$3 out=$4
  case $case in
    empty) : >"$out" ;;
    binary) awk 'BEGIN { srand(7); for (i = 0; i < 4096; i++) printf "%c", 1 + int(rand() * 255) }' >"$out" ;;
    single) head -n 2 "$valid" >"$out" ;;
    truncated)
      head -n 200 "$valid" >"$out"
      # the next row cut after its first field: a short row without newline
      sed -n 201p "$valid" | cut -d, -f1 | tr -d '\n' >>"$out"
      printf ',' >>"$out" ;;
    *)
      awk -F, -v OFS=, -v c="$case" -v col="$col" '
        NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) k = i
                  if (!k) { print "hostile.inc: no column " col > "/dev/stderr"; exit 2 } }
        c == "missing"   { s = ""; for (i = 1; i <= NF; i++) if (i != k) s = s (s == "" ? "" : ",") $i; print s; next }
        c == "duplicate" { $(NF + 1) = $k; print; next }
        c == "units" && NR == 1 { sub(/_[A-Za-z0-9]+$/, "_furlong", $k); print; next }
        NR == 151 && c == "huge"     { $k = "1e308" }
        NR == 151 && c == "overflow" { $k = "1e999" }
        NR == 151 && c == "nan"      { $k = "nan" }
        NR == 151 && c == "inf"      { $k = "inf" }
        NR == 150 { prev2 = t1; t1 = $1 }
        NR == 149 { t0 = $1 }
        NR == 151 && c == "repeated"  { $1 = t1 }
        NR == 151 && c == "backwards" { $1 = t0 }
        { print }' "$valid" >"$out" ;;
  esac
}

#   h_json CASE KEY VALID OUT       the CASE variant of the valid JSON file VALID
#                                   (empty, truncated, binary, huge, overflow, nan,
#                                   string, units, duplicate) acting on the number of KEY
h_json() {
  local c=$1 key=$2 v=$3 o=$4
  case $c in
    empty) : >"$o" ;;
    truncated) head -c $(( $(wc -c <"$v") / 2 )) "$v" >"$o" ;;
    binary) h_table binary x "$v" "$o" ;;
    huge) sed "s/\"$key\":[[:space:]]*[-0-9.e]*/\"$key\": 1e308/" "$v" >"$o" ;;
    overflow) sed "s/\"$key\":[[:space:]]*[-0-9.e]*/\"$key\": 1e999/" "$v" >"$o" ;;
    nan) sed "s/\"$key\":[[:space:]]*[-0-9.e]*/\"$key\": NaN/" "$v" >"$o" ;;
    string) sed "s/\"$key\":[[:space:]]*[-0-9.e]*/\"$key\": \"12\"/" "$v" >"$o" ;;
    units) sed "s/\"$key\"/\"${key%_*}_furlong\"/" "$v" >"$o" ;;
    duplicate) sed "s/\"$key\":[[:space:]]*\([-0-9.e]*\)/\"$key\": \1, \"$key\": 1/" "$v" >"$o" ;;
  esac
}

h_none() {
  local p
  for p in "$@"; do
    if [ -e "$p" ]; then echo "output $p left behind"; exit 99; fi
    if ls -a "$(dirname "$p")" | grep -q "^$(basename "$p")\..*tmp\|^\.$(basename "$p")"; then
      echo "temporary file of $p left behind"; exit 99
    fi
  done
  return 0
}
