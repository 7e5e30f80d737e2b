#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Citations resolve inside the repository: every "docs/<page>.md" named in the
# sources, tests, benchmarks, docs and README exists, and every "docs/<page>.md
# §N" (also §N.M, §N-§M, "§N, §M") names a numbered heading of that page
# ("## N." / "### N.M"); inside docs/, a bare "<page>.md" is a page of docs/ or
# of the top of the tree. And nothing cites the design notes or background
# files kept outside the repository (DESIGN.md, methods.md other than
# docs/methods.md, peers-and-formats.md, seed-paper.md, ../shared/*.md).
# usage: docs_links.sh SOURCE_DIR     exit 0 = all resolve, 1 = a broken citation
set -u
top=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$top" || exit 2
scan=(src include cli tests bench examples fuzz scripts docs README.md)
files=$(find "${scan[@]}" -type f \( -name '*.[ch]' -o -name '*.md' -o -name '*.sh' -o -name '*.txt' \
  -o -name '*.awk' -o -name '*.1' -o -name '*.in' -o -name '*.glob' -o -name '*.cmake' \) 2>/dev/null | sort)
[ -n "$files" ] || { echo "docs_links: nothing to scan under $top"; exit 2; }
bad=0
fail() { echo "docs_links: $*"; bad=$((bad + 1)); }

# 1. the cited page exists
while IFS=: read -r f l page; do
  [ -f "$page" ] || fail "$f:$l: cites $page, which does not exist"
done < <(grep -sHnoE 'docs/[A-Za-z0-9_./-]+\.md' $files | grep -v '^tests/docs_links\.sh:')

# 2. the cited section exists: "docs/x.md §3", "§3.2", "§3-§4", "§1, §9"
# (one awk pass: the numbered headings of every page, then every citation)
while IFS= read -r msg; do fail "$msg"; done < <(
  { for p in $(find docs -name '*.md'); do
      grep -oE '^#+ [0-9]+(\.[0-9]+)*' "$p" | sed -E "s|^#+ |H $p |"
    done
    grep -sHnoE 'docs/[A-Za-z0-9_./-]+\.md[`)]?( §[0-9]+(\.[0-9]+)*((-|, | and )§[0-9]+(\.[0-9]+)*)*)' $files \
      | grep -v '^tests/docs_links\.sh:' | sed 's/^/C /'
    # inside docs/, "page.md §N" without the docs/ prefix means docs/page.md
    grep -sHnoE '(^|[^/A-Za-z0-9_.-])[A-Za-z0-9_-]+\.md[`)]?( §[0-9]+(\.[0-9]+)*((-|, | and )§[0-9]+(\.[0-9]+)*)*)' \
        $(find docs -name '*.md') | sed -E 's/^([^:]*:[0-9]+:)[^A-Za-z0-9_-]?/C \1docs\//'
  } | awk '
    $1 == "H" { sec[$2 " " $3] = 1; page[$2] = 1; next }
    { line = substr($0, 3); split(line, a, ":"); where = a[1] ":" a[2]
      cite = substr(line, length(a[1]) + length(a[2]) + 3)
      p = cite; sub(/\.md.*/, ".md", p)
      if (!(p in page)) next            # a missing page is reported by check 1
      rest = substr(cite, length(p) + 1)
      while (match(rest, /§[0-9]+(\.[0-9]+)*/)) {
        n = substr(rest, RSTART, RLENGTH); sub(/^§/, "", n)
        if (!((p " " n) in sec)) print where ": cites " p " §" n ", which has no heading numbered " n
        rest = substr(rest, RSTART + RLENGTH)
      }
    }')

# 3. inside docs/, a bare page name is a page of docs/ (or of the top of the tree)
while IFS=: read -r f l page; do
  [ "$page" = PROVENANCE.md ] && continue   # each shared data set's own description
  [ -f "docs/$page" ] || [ -f "$page" ] || [ -f "$(dirname "$f")/$page" ] ||
    fail "$f:$l: names $page, found neither in docs/ nor at the top"
done < <(grep -sHnoE '(^|[^A-Za-z0-9_./-])[A-Za-z0-9_-]+\.md' $(find docs -name '*.md') \
           | sed -E 's/:[^A-Za-z0-9_-]?([A-Za-z0-9_-]+\.md)$/:\1/')

# 4. nothing cites files kept outside the repository
while IFS= read -r hit; do
  fail "${hit}: cites a file outside the repository (write it into docs/ and cite that)"
done < <(grep -sHnE 'DESIGN(\.md)?( §|\b)|reference/methods\.md|peers-and-formats|seed-paper|STYLE\.md|\.\./shared/[A-Za-z0-9_./-]*\.md' $files \
           | grep -v '^tests/docs_links\.sh:'
         grep -sHnE '(^|[^/A-Za-z0-9_-])methods\.md' $files | grep -v '^docs/' | grep -v '^tests/docs_links\.sh:')

if [ "$bad" -gt 0 ]; then
  echo "docs_links: $bad broken citation(s)"
  exit 1
fi
echo "docs_links: every cited docs page and section exists, nothing cites files outside the repository ($(echo "$files" | wc -l) files)"
