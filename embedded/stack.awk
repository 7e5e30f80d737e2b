# SPDX-License-Identifier: MIT
# Worst-case stack of a function and its callees, from the disassembly of a
# linked Thumb-2 image: arm-none-eabi-objdump -d --no-show-raw-insn image |
#   awk -v root=gd_ctrl_step -f stack.awk
# A function's frame is what its pushes (push/stmdb sp!, 4 bytes a register),
# vpushes (4 per s, 8 per d register) and `sub sp` take, summed over the
# whole function (an upper bound if it pushes on several paths); its callees
# are its bl/blx targets and its branches to other functions (tail calls,
# counted as nested: again an upper bound). This covers the C library's
# functions too, which have no .su files. Prints the frame of each function
# on the deepest path and the total; "?" marks an indirect call (blx rN),
# which this cannot follow, and recursion, which has no bound.
# -v skip="f g" leaves the functions f and g out (calls to them uncounted).

function nregs(list,    n, i, k, a, b, item) {
  gsub(/[{}]/, "", list)
  k = split(list, item, /, */)
  n = 0
  for (i = 1; i <= k; i++) {
    if (item[i] ~ /-/) {         # a range: d8-d10, s16-s21
      split(item[i], a, "-")
      b = a[2]; sub(/^[a-z]+/, "", b)
      sub(/^[a-z]+/, "", a[1])
      n += b - a[1] + 1
    } else if (item[i] != "") n++
  }
  return n
}

# deepest stack below and including f (bytes); the path in best_path[f]
function depth(f,    i, c, d, best, via) {
  if (f in done) return total[f]
  if (f in active) { unbounded = unbounded " " f; return 0 }
  active[f] = 1
  best = 0; via = ""
  for (i = 1; i <= ncallee[f]; i++) {
    c = callee[f, i]
    if (c in skipped) continue
    d = depth(c)
    if (d > best || via == "") { best = d; via = c }
  }
  delete active[f]
  done[f] = 1
  total[f] = frame[f] + best
  next_on_path[f] = via
  return total[f]
}

/^[0-9a-f]+ <[^>]+>:$/ {
  fn = $2; gsub(/[<>:]/, "", fn)
  frame[fn] = 0; ncallee[fn] = 0
  next
}
fn != "" && /^ +[0-9a-f]+:\t/ {
  split($0, col, "\t")
  op = col[2]; args = col[3]
  if (op ~ /^push/ || (op ~ /^stmdb/ && args ~ /^sp!/)) {
    sub(/^sp!, */, "", args)
    frame[fn] += 4 * nregs(args)
  } else if (op ~ /^vpush/) {
    frame[fn] += (args ~ /d[0-9]/ ? 8 : 4) * nregs(args)
  } else if (op ~ /^sub/ && args ~ /^sp, (sp, )?#/) {
    sub(/.*#/, "", args)
    frame[fn] += args + 0
  } else if (op ~ /^(bl|blx|b|b\.w|b\.n)$/ || op ~ /^b(eq|ne|cs|cc|hs|lo|mi|pl|vs|vc|hi|ls|ge|lt|gt|le)(\.w|\.n)?$/) {
    if (op ~ /^blx/ && args ~ /^r[0-9]/) { indirect[fn] = 1; next }
    if (match(args, /<[^>+]+>/)) {
      c = substr(args, RSTART + 1, RLENGTH - 2)
      if (c != fn && !((fn, c) in seen)) {
        seen[fn, c] = 1
        callee[fn, ++ncallee[fn]] = c
      }
    }
  }
}
END {
  ns = split(skip, sk, / +/)
  for (i = 1; i <= ns; i++) skipped[sk[i]] = 1
  if (!(root in frame)) { print "stack.awk: no function " root > "/dev/stderr"; exit 1 }
  t = depth(root)
  for (f = root; f != ""; f = next_on_path[f])
    printf "  %-28s %5d bytes%s\n", f, frame[f], (f in indirect) ? "  ? indirect call" : ""
  printf "  %-28s %5d bytes worst case\n", "total", t
  if (unbounded != "") printf "  ? recursion through:%s\n", unbounded
}
