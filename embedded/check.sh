#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# ctest embedded_m4: cross-builds the core for a Cortex-M4F and links
# examples/embedded_ctrl.c into a bare-metal image (embedded/CMakeLists.txt),
# then
#   - prints its text/data/bss bytes (arm-none-eabi-size) and who takes them;
#   - fails if the image holds the heap, printf or FILE I/O, and lists what
#     the core asks of the C library (it may ask libm and string functions);
#   - prints the worst-case stack of gd_ctrl_step: its frame and its callees'
#     from the .su and .ci files, and the whole path into libm (stack.awk);
#   - runs the image in QEMU (mps2-an386, semihosting) and compares its output
#     with the host's single-precision build of the same example.
# usage: check.sh BUILD_DIR [HOST_EMBEDDED_CTRL_FLOAT]
# Exit 77 (skipped) without arm-none-eabi-gcc; without qemu-system-arm the
# run is skipped with a message and the build checks still count.
set -u
here=$(cd "${0%/*}" && pwd)
build=${1:?usage: check.sh BUILD_DIR [HOST_EMBEDDED_CTRL_FLOAT]}
host_exe=${2:-}
fail() { echo "embedded_m4: FAIL: $*" >&2; exit 1; }

if ! command -v arm-none-eabi-gcc >/dev/null; then
  echo "embedded_m4: arm-none-eabi-gcc not found (Debian gcc-arm-none-eabi, libnewlib-arm-none-eabi): skipped"
  exit 77
fi

# 1. build (configure once; make is incremental)
cmake -S "$here" -B "$build" -DCMAKE_TOOLCHAIN_FILE="$here/arm-none-eabi.cmake" >"$build.log" 2>&1 &&
  cmake --build "$build" -j2 >>"$build.log" 2>&1 || { cat "$build.log"; fail "cross build"; }
elf=$build/embedded_ctrl.elf
map=$build/embedded_ctrl.map
core=$build/libgaitdyn-core-m4.a
echo "== image: $elf ($(arm-none-eabi-gcc -dumpversion), newlib-nano, -Os)"

# 2. sizes: the image, then by origin from the map's input sections
arm-none-eabi-size "$elf"
awk '
  /^Linker script and memory map/ { on = 1; next }
  on && (/^ \.(isr_vector|text|rodata|ARM\.ex|data|bss)/ || /^ COMMON/) {
    name = $1
    if (NF < 4) { getline; addr = $1; size = $2; file = $3 } else { addr = $2; size = $3; file = $4 }
    if (addr !~ /^0x/ || size !~ /^0x/) next
    n = 0; size = substr(size, 3)
    for (i = 1; i <= length(size); i++) n = 16 * n + index("0123456789abcdef", substr(size, i, 1)) - 1
    if (n == 0 || file == "") next
    who = "example + board"
    if (file ~ /libgaitdyn-core-m4\.a/) who = "core (src/core)"
    else if (file ~ /libm\.a/) who = "newlib libm"
    else if (file ~ /libc_nano\.a/) who = "newlib-nano libc"
    else if (file ~ /libgcc\.a/) who = "libgcc"
    kind = name ~ /^\.(bss|COMMON)/ ? "bss" : name ~ /^\.data/ ? "data" : "text"
    sum[who, kind] += n; whos[who] = 1
  }
  END {
    for (w in whos) printf "  %-18s %7d %6d %6d\n", w, sum[w, "text"], sum[w, "data"], sum[w, "bss"]
  }' "$map" | sort | { printf "  %-18s %7s %6s %6s\n" "by origin (map)" text data bss; cat; }

# 3. no heap, no printf, no FILE I/O in the image
banned='malloc|free|calloc|realloc|_malloc_r|_free_r|_calloc_r|_realloc_r|_sbrk|_sbrk_r|printf|_printf_r|vprintf|fprintf|vfprintf|_vfprintf_r|_svfprintf_r|_printf_i|puts|fputs|putchar|fwrite|_fwrite_r|fopen|fclose|fflush|__sfp|__sinit|__smakebuf_r|_write|_read|_open|_close|_lseek|_fstat|_isatty'
found=$(arm-none-eabi-nm "$elf" | awk '{print $NF}' | grep -Ex "$banned" | tr '\n' ' ')
[ -z "$found" ] || fail "the image links $found"
echo "== no heap, printf or FILE I/O in the image (nm: none of malloc, free, _sbrk, printf, fwrite, fopen, _write, ...)"
# what the core's objects need from outside the core (all of src/core,
# not only what this image keeps)
arm-none-eabi-nm --defined-only "$core" | awk 'NF == 3 {print $3}' | sort -u >"$build/core.defined"
arm-none-eabi-nm -u "$core" | awk 'NF == 2 {print $2}' | sort -u | comm -23 - "$build/core.defined" >"$build/core.needs"
echo "   the core (all of src/core) needs from outside: $(tr '\n' ' ' <"$build/core.needs")"
bad=$(grep -Ex "$banned" "$build/core.needs" | tr '\n' ' ')
[ -z "$bad" ] || echo "   note: the core references $bad (offline paths; not linked into this image)"

# 4. stack of gd_ctrl_step
su=$(find "$build/CMakeFiles/gaitdyn_core_m4.dir" -name '*.su' -exec cat {} +)
step_su=$(printf '%s\n' "$su" | awk -F'\t' '$1 ~ /:gd_ctrl_step$/ {print $2, $3}')
[ -n "$step_su" ] || fail "no .su entry for gd_ctrl_step"
echo "== stack of gd_ctrl_step"
echo "   .su: gd_ctrl_step frame $step_su bytes; callees (.ci):"
ci=$(find "$build/CMakeFiles/gaitdyn_core_m4.dir" -name controller.c.ci)
awk -v su="$su" '
  BEGIN { n = split(su, l, "\n"); for (i = 1; i <= n; i++) { split(l[i], f, "\t"); k = f[1]; sub(/.*:/, "", k); fr[k] = f[2] } }
  /^edge:/ && $0 ~ /sourcename: "gd_ctrl_step"/ {
    t = $0; sub(/.*targetname: "/, "", t); sub(/".*/, "", t); sub(/.*:/, "", t)
    if (!(t in seen)) { seen[t] = 1; printf "     %-20s %s\n", t, (t in fr) ? fr[t] " bytes" : "(not in the core)" }
  }' "$ci"
echo "   deepest path in the linked image, with newlib (stack.awk on the disassembly):"
arm-none-eabi-objdump -d --no-show-raw-insn "$elf" >"$build/embedded_ctrl.dis"
awk -v root=gd_ctrl_step -f "$here/stack.awk" "$build/embedded_ctrl.dis" || fail "stack analysis"
# newlib's sinf/cosf take __kernel_rem_pio2f (Payne-Hanek reduction) only
# for |x| > 2^7·π/2 ≈ 201 rad, which no joint angle reaches
echo "   without newlib's reduction of huge angles (|x| > 201 rad, __kernel_rem_pio2f):"
awk -v root=gd_ctrl_step -v skip=__kernel_rem_pio2f -f "$here/stack.awk" "$build/embedded_ctrl.dis" | tail -1
# the disassembly frames are at least the compiler's for every core function
# in the image (more where it pushes a variadic function's register
# arguments, which .su leaves out)
cmp=$(printf '%s\n' "$su" | awk -F'\t' '{k = $1; sub(/.*:/, "", k); print k, $2}' |
  while read -r f b; do
    d=$(awk -v root="$f" -f "$here/stack.awk" "$build/embedded_ctrl.dis" 2>/dev/null | awk -v f="$f" '$1 == f {print $2; exit}')
    [ -z "$d" ] || [ "$d" = "$b" ] || echo "$f $b $d"
  done)
low=$(printf '%s\n' "$cmp" | awk 'NF == 3 && $3 < $2 {printf "%s (.su %d, disassembly %d) ", $1, $2, $3}')
[ -z "$low" ] || fail "stack.awk finds smaller frames than the compiler: $low"
printf '%s\n' "$cmp" | awk 'NF == 3 {printf "   (disassembly frame > .su: %s %d > %d bytes, its pushed variadic arguments)\n", $1, $3, $2}'

# 5. run in QEMU, compare with the host build
if ! command -v qemu-system-arm >/dev/null || ! qemu-system-arm -M help | grep -q '^mps2-an386'; then
  echo "embedded_m4: qemu-system-arm with mps2-an386 not found: emulator run skipped"
  exit 0
fi
out=$build/qemu.out
rm -f "$out"
timeout 120 qemu-system-arm -M mps2-an386 -nographic -monitor none -serial none \
  -chardev file,id=semi,path="$out" -semihosting-config enable=on,target=native,chardev=semi \
  -kernel "$elf" || fail "the image exited with status $? in QEMU"
echo "== QEMU mps2-an386 ($(qemu-system-arm --version | head -1 | awk '{print $4}')):"
sed 's/^/   /' "$out"
if [ -z "$host_exe" ] || [ ! -x "$host_exe" ]; then
  echo "embedded_m4: no host build of embedded_ctrl_float given: comparison skipped"
  exit 0
fi
"$host_exe" >"$build/host.out" || fail "host run"
# same states at the same times; each printed torque within 0.01 N·m (the
# printed resolution) and the mean of all 501 commands within 1e-4 N·m
awk '
  function num(s) { return s + 0 }
  FNR == NR { if ($1 == "t") { ht[++nh] = $2; hs[nh] = $5; hq[nh] = $8 } else if ($1 == "mean") hm = $(NF - 1); next }
  $1 == "t" { n++; if (ht[n] != $2 || hs[n] != $5) { print "   line " n ": host " ht[n] " " hs[n] ", M4 " $2 " " $5; bad++ }
              d = num($8) - num(hq[n]); if (d < 0) d = -d; if (d > dq) dq = d; if (d > 0.0100001) bad++ }
  $1 == "mean" { m = $(NF - 1); dm = num(m) - num(hm); if (dm < 0) dm = -dm }
  END {
    if (n != nh || n == 0 || m == "" || hm == "") { print "   output lines differ in number"; exit 1 }
    printf "== M4 vs host (x86-64 float): %d lines, same states; max printed torque difference %.2f N·m (tolerance 0.01); mean %s vs %s N·m, difference %.5f (tolerance 0.0001)\n", n, dq, m, hm, dm
    exit (bad || dm > 0.0001) ? 1 : 0
  }' "$build/host.out" "$out" || fail "the M4 output differs from the host build"
echo "embedded_m4: OK"
