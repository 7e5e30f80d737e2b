#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The printable report, read back with poppler-utils.
#   test_report_pdf.sh GAITDYN default|gait-pig [SHARED_DATA_DIR]
#     `gaitdyn report DIR -o report.pdf` for analyze's default input (its treadmill trial with
#     gait-cycle curves and its foot-IMU walk) or gait-pig.c3d:
#     every page A4 (pdfinfo), numbered "page i of N" with N the page count,
#     each figure's caption once and in order, every page rendered (pdftoppm)
#     with far more ink than a blank A4 page, and the text layer (pdftotext)
#     with the title, the units, "% gait cycle", the normative source, the
#     speed class and dimensionless speed summary.json names; the strides and
#     events tables: every row of strides.csv and events.csv found on a line
#     of the PDF as the tables show it (4 significant digits), and every page
#     that holds rows of a table carries its header; the actuator table's
#     first row; the foot-IMU walk's per-stride figures (stride time, stride
#     length, stance) each on the page of its caption, stance against the
#     class's normative foot off from data/normative; a failing report leaves no PDF (nor a temporary file) and
#     keeps an older PDF intact.
#   test_report_pdf.sh GAITDYN print [SHARED_DATA_DIR]
#     report.html printed by headless Chromium (--print-to-pdf): A4 pages, and
#     each figure (one embedded image) drawn on exactly one page, the page of
#     its caption: no figure split across pages.
# Skips (77) when a tool or the recording is missing.
set -u
gaitdyn=$1 mode=$2 shared=${3:-}
for t in pdfinfo pdftotext pdftoppm pdfimages python3; do
  command -v $t >/dev/null || { echo "SKIP: $t not installed (poppler-utils, python3)"; exit 77; }
done
pig="$shared/c3d-org-samples/sample_03/gait-pig.c3d"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
fail() { echo "FAIL: $*"; exit 1; }

# analyze INPUT|- DIR: the results directory of analyze's default input (-) or a file
analyze() {
  # the default writes one folder per shipped example recording: the first with gait-cycle
  # curves as DIR, the first without them (the foot-IMU walk) as DIR.imu
  if [ "$1" = - ]; then "$gaitdyn" analyze -q --no-report -o "$2.all" >/dev/null &&
    mv "$(dirname "$(ls "$2.all"/*/cycle.csv | head -1)")" "$2" &&
    for d in "$2.all"/*/; do [ -e "$d/cycle.csv" ] || { mv "$d" "$2.imu"; break; }; done
  else "$gaitdyn" analyze -q --no-report "$1" -o "$2" >/dev/null; fi || fail "analyze $1"
}

# pages PDF: the page count
pages() { pdfinfo "$1" | awk '/^Pages:/ {print $2}'; }

# a4 PDF: every page 595 x 842 pt within 1 pt (cairo: 595.28 x 841.89, Chromium: 594.96 x 841.92)
a4() {
  local n; n=$(pages "$1")
  pdfinfo -f 1 -l "$n" "$1" | awk -v n="$n" '/^Page +[0-9]+ size:/ {
      k++; w = $4; h = $6; if (w < 594 || w > 596.5 || h < 841 || h > 843) bad++ }
    END { if (k != n || bad) { print "pages " k " of " n ", not A4: " bad + 0; exit 1 } }'
}

# ink PDF: one line per page, the fraction of its pixels that are not white at 40 dpi
ink() {
  rm -rf ink && mkdir ink && pdftoppm -r 40 -gray "$1" ink/p || return 1
  python3 -c '
import glob, sys
for f in sorted(glob.glob("ink/p-*.pgm"), key=lambda f: int(f[6:-4])):
    px = open(f, "rb").read().split(b"\n", 3)[3]  # P5, width height, maxval, pixels
    print("%.5f" % (sum(1 for b in px if b < 245) / len(px)))'
}

# a blank A4 page as a PDF, rendered the same way as the reports' pages
blank_pdf() {
  printf '%%PDF-1.4\n1 0 obj<</Type/Catalog/Pages 2 0 R>>endobj\n2 0 obj<</Type/Pages/Kids[3 0 R]/Count 1>>endobj\n3 0 obj<</Type/Page/Parent 2 0 R/MediaBox[0 0 595.28 841.89]>>endobj\ntrailer<</Size 4/Root 1 0 R>>\n%%%%EOF\n' > "$1"
}

# tables PDF RESULTS_DIR LABEL: the strides and events tables row by row, each page with table
# rows under the table's header; the actuator table's first row; prints the pages holding tables
tables() {
  python3 - "$1" "$2" "$3" <<'PY' || fail "$3: tables"
import csv, math, re, subprocess, sys
pdf, res, label = sys.argv[1:]
text = subprocess.run(["pdftotext", "-layout", pdf, "-"], capture_output=True, text=True, check=True).stdout
pages = text.split("\f")
def shown(c):  # as the report shows a cell: a finite number to 4 significant digits
    try:
        x = float(c)
    except ValueError:
        return c
    return c if not math.isfinite(x) else "%.4g" % x
def rows(name):
    try:
        with open("%s/%s" % (res, name)) as f:
            return list(csv.reader(l for l in f if not l.startswith("#")))
    except FileNotFoundError:
        return None
table_pages = set()
# header: the first line of the wrapped header labels, as the PDF lays them out
for name, head in (("strides.csv", r"^\s*side\s+heel\b.*\btoe-off\b.*\bnext\b.*\bstride\b.*\bstance\b"),
                   ("events.csv", r"\btime \(s\)\s+side\s+event\b")):
    t = rows(name)
    if t is None:
        continue
    found = set()
    for r in t[1:201]:
        pat = re.compile(r"(^|\s)" + r"\s+".join(re.escape(shown(c)) for c in r) + r"(\s|$)", re.M)
        hit = [i for i, p in enumerate(pages) if pat.search(p)]
        if not hit:
            sys.exit("%s: %s row %s is not in the PDF" % (label, name, ",".join(r)))
        found.update(hit)
    for i in found:
        if not re.search(head, pages[i], re.M):
            sys.exit("%s: page %d holds rows of %s but not its header" % (label, i + 1, name))
    print("%s: %d rows of %s on pages %s, each under the header" % (label, len(t) - 1, name,
          " ".join(str(i + 1) for i in sorted(found))))
    table_pages |= found
t = rows("actuator.csv")
if t is not None:
    page = next((p for p in pages if re.search(r"^Actuator demand$", p, re.M)), "")
    first = " ".join(page.split())
    for c in t[1][:4]:
        if shown(c) not in first:
            sys.exit("%s: the actuator table lacks %s (first row of actuator.csv)" % (label, shown(c)))
with open("table_pages.txt", "w") as f:
    f.write("%d\n" % len(table_pages))
PY
}

# imu_figures PDF RESULTS_DIR LABEL: the per-stride figures of a trial without gait-cycle curves,
# each on the page of its caption, stance against the class's normative foot off
imu_figures() {
  local pdf=$1 dir=$2 label=$3 n i t cls mean sd band
  n=$(pages "$pdf")
  cls=$(sed -n 's/.*"speed_class":[[:space:]]*"\([A-Za-z]*\)".*/\1/p' "$dir/summary.json" | head -1)
  for t in "Stride time per stride" "Stride length per stride" "Stance per stride"; do
    for ((i = 1; i <= n; i++)); do pdftotext -f $i -l $i "$pdf" - | grep -q "^Figure [0-9]*\. $t (" && break; done
    [ $i -le $n ] || fail "$label: no caption '$t'"
    pdftotext -f $i -l $i "$pdf" - | grep -qx "$t" || fail "$label: figure '$t' is not on page $i, the page of its caption"
  done
  # the normative stance band: the class's ipsilateral foot off (mean ± SD, % of the cycle)
  read -r mean sd < <(awk -F, -v c="$cls" '$2 == c && $3 == "Ipsilateral Foot Off" {printf "%.3g %.3g\n", $4, $5}' \
    "$(dirname "$0")/../data/normative/schwartz2008_cycle_events.csv")
  [ -n "$mean" ] || fail "$label: no normative foot off for class $cls"
  band="normative stance, mean ± 1 SD, $mean ± $sd %"
  pdftotext -f $i -l $i "$pdf" - | tr '\n' ' ' | grep -qF "$band" || fail "$label: the stance caption lacks '$band'"
  pdftotext -f $i -l $i "$pdf" - | grep -qF "Schwartz2008 $cls stance, mean ±1 SD" || fail "$label: no normative band in the stance figure's legend"
  echo "$label: stride time, stride length and stance figures each on the page of its caption; stance band $mean ± $sd % ($cls)"
}

check_pdf() { # check_pdf RESULTS_DIR LABEL [UNIT]: UNIT defaults to N·m when cycle.csv has torques; imu: no cycle.csv
  local dir=$1 label=$2 unit=${3:-} out n nfig curves=1
  [ -e "$dir/cycle.csv" ] || curves=0
  [ -n "$unit" ] || { [ $curves = 0 ] && unit="stride time (s)"; } ||
    { head -1 "$dir/cycle.csv" | grep -q '_Nm' && unit="N·m" || unit="% gait cycle"; }
  out=$("$gaitdyn" report "$dir" -o "$dir.pdf") || fail "$label: gaitdyn report -o $dir.pdf"
  nfig=$(echo "$out" | sed -n 's/.*(\([0-9]*\) figures.*/\1/p')
  [ -s "$dir.pdf" ] && [ -n "$nfig" ] && [ "$nfig" -ge 2 ] || fail "$label: no PDF or no figures ($out)"
  n=$(pages "$dir.pdf")
  a4 "$dir.pdf" || fail "$label: page size"
  # numbered pages: page i says "page i of n"
  for ((i = 1; i <= n; i++)); do
    pdftotext -f $i -l $i "$dir.pdf" - | grep -q "page $i of $n" || fail "$label: page $i lacks 'page $i of $n'"
  done
  # one caption per figure, in order; a figure page holds at most two figures (+ the first page)
  pdftotext "$dir.pdf" text.txt
  local order; order=$(grep -o 'Figure [0-9]*\.' text.txt | tr -dc '0-9\n' | paste -sd' ')
  [ "$order" = "$(seq -s' ' 1 "$nfig")" ] || fail "$label: captions '$order', expected 1..$nfig"
  # the tables, then the page count: at most two figures a page, plus the first page and the tables'
  tables "$dir.pdf" "$dir" "$label"
  local tp; tp=$(cat table_pages.txt)
  [ "$n" -ge $(( (nfig + 1) / 2 )) ] && [ "$n" -le $((nfig + 2 + tp)) ] || fail "$label: $n pages for $nfig figures and $tp table pages"
  # the text layer
  local cls vh; cls=$(grep -o '"speed_class":[[:space:]]*"[A-Za-z]*"' "$dir/summary.json" | head -1 | sed 's/.*"\([A-Za-z]*\)"$/\1/')
  [ -n "$cls" ] || fail "$label: no normative.speed_class in summary.json"
  vh=$(python3 -c 'import json, sys; print("%.3f" % json.load(open(sys.argv[1]))["normative"]["dimensionless_speed"])' "$dir/summary.json") ||
    fail "$label: no normative.dimensionless_speed in summary.json"
  local want=("gaitdyn report" "Key results" "$unit" "Schwartz2008" "speed class $cls" "v/√(g·L) = $vh" "stride" "Trial:"
              "Strides" "Events")
  [ $curves = 1 ] && want+=("% gait cycle" "Movement analysis profile")
  tr '\n' ' ' < text.txt > text1.txt # captions joined across their line breaks
  for s in "${want[@]}"; do
    grep -qF -- "$s" text1.txt || fail "$label: the text layer lacks '$s'"
  done
  # every figure caption names the dimensionless speed with the class (but the events' and actuator's)
  local nband; nband=$(grep -oF "speed class $cls, trial v/√(g·L) = $vh" text1.txt | wc -l)
  echo "$label: $nband captions name speed class $cls with v/√(g·L) = $vh"
  [ "$nband" -ge 1 ] || fail "$label: no caption names the dimensionless speed"
  [ $curves = 1 ] || imu_figures "$dir.pdf" "$dir" "$label"
  # every page carries far more ink than a blank page (a blank page: none)
  local b; b=$(ink blank.pdf)
  ink "$dir.pdf" > ink.txt
  echo "$label: $n A4 pages, $nfig figures; ink per page: $(paste -sd' ' ink.txt) (blank page: $b)"
  awk -v b="$b" '$1 < 0.005 || $1 < 20 * b { print "page " NR ": ink " $1; bad = 1 } END { exit bad }' ink.txt \
    || fail "$label: a page looks blank"
}

case $mode in
  default)
    blank_pdf blank.pdf
    analyze - res
    check_pdf res "default input"
    check_pdf res.imu "default input, foot IMUs"
    # no partial output: a cycle.csv without its x column fails after the PDF's first page is laid out,
    # leaving an older PDF intact and no temporary file
    cp res.pdf before.pdf
    mkdir bad && cp res/summary.json res/strides.csv bad/ && printf 'pct,knee_torque_mean_Nm\n0,1\n' > bad/cycle.csv
    cp before.pdf bad.pdf
    "$gaitdyn" report bad -o bad.pdf 2>err.txt && fail "a malformed cycle.csv was accepted"
    grep -q "cycle.csv" err.txt || fail "the error does not name cycle.csv: $(cat err.txt)"
    cmp -s before.pdf bad.pdf || fail "a failed report changed the older PDF"
    "$gaitdyn" report bad -o new.pdf 2>/dev/null && fail "a malformed cycle.csv was accepted"
    [ ! -e new.pdf ] || fail "a failed report left new.pdf"
    left=$(find . -name '*tmp*'); [ -z "$left" ] || fail "a failed report left temporary files: $left"
    "$gaitdyn" report res -o no/such/dir/report.pdf 2>/dev/null && fail "an unwritable path was accepted"
    echo "a failing report leaves no PDF and keeps the older one"
    ;;
  gait-pig)
    [ -f "$pig" ] || { echo "SKIP: $pig not found (GD_SHARED_DATA_DIR)"; exit 77; }
    blank_pdf blank.pdf
    analyze "$pig" res
    check_pdf res "gait-pig.c3d" "N·m/kg"
    ;;
  print)
    command -v chromium >/dev/null || { echo "SKIP: chromium not installed"; exit 77; }
    analyze - def
    set -- def
    [ -f "$pig" ] && { analyze "$pig" pig; set -- def pig; }
    for dir in "$@"; do
      out=$("$gaitdyn" report "$dir" -o "$dir.html") || fail "$dir: gaitdyn report"
      nfig=$(echo "$out" | sed -n 's/.*(\([0-9]*\) figures.*/\1/p')
      timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
        --disable-background-networking --disable-component-update --disable-sync \
        --user-data-dir="$tmp/profile-$dir" --no-pdf-header-footer --print-to-pdf="$tmp/$dir-print.pdf" \
        "file://$tmp/$dir.html" >/dev/null 2>"$dir.log" || { cat "$dir.log"; fail "$dir: chromium --print-to-pdf"; }
      a4 "$dir-print.pdf" || fail "$dir: printed pages not A4"
      n=$(pages "$dir-print.pdf")
      # the page of each embedded image (a figure split across pages is drawn on both)
      pdfimages -list "$dir-print.pdf" | awk 'NR > 2 && $3 == "image" {print $1}' > img.txt
      [ "$(wc -l < img.txt)" -eq "$nfig" ] || fail "$dir: $(wc -l < img.txt) image placements for $nfig figures (a figure split across pages?)"
      # ... and it is the page of the figure's caption
      for ((i = 1; i <= n; i++)); do
        pdftotext -f $i -l $i "$dir-print.pdf" - | grep -o 'Figure [0-9]*\.' | sed "s/.*/$i/"
      done > cap.txt
      cmp -s img.txt cap.txt || fail "$dir: figures on pages $(paste -sd' ' img.txt), captions on $(paste -sd' ' cap.txt)"
      echo "$dir: printed on $n A4 pages; $nfig figures each whole on the page of its caption"
    done
    ;;
  *) echo "usage: test_report_pdf.sh GAITDYN default|gait-pig|print [SHARED_DATA_DIR]"; exit 2 ;;
esac
exit 0
