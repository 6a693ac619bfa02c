#!/usr/bin/env bash
# Every number the README quotes comes from a command or a dated result: the evaluate example's
# table is what the command prints today, the gallery's triangle counts are what `campelo info`
# counts, the forced-choice table is the newest bench/results/forced_choice_*.md, and every
# figure of the performance table lies in the bench/results files the README names for it, and
# the C++ example is the one ctest compiles.
# Usage: readme_numbers_test.sh CAMPELO SOURCE_DIR SHARED_DIR
set -u
campelo=$1 source=$2 shared=$3
cd "$source" || exit 1
passed=0 failed=0
check() {  # check NAME CONDITION...
  local name=$1; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
between() {  # between MARKER FILE: the lines between <!-- MARKER:begin --> and :end
  awk -v b="<!-- $1:begin -->" -v e="<!-- $1:end -->" '$0 == e {on = 0} on {print} $0 == b {on = 1}' "$2"
}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The evaluate example, as the README runs it (its images are checked in under docs/evaluation).
"$campelo" evaluate docs/evaluation/igea_vs_veronese.json 2>/dev/null | grep '^|' >"$tmp/printed"
between evaluate-example README.md >"$tmp/quoted"
check "the README's evaluate table is what the command prints" diff "$tmp/quoted" "$tmp/printed"
test -s "$tmp/quoted" || { failed=$((failed + 1)); echo "FAIL: no evaluate table in the README"; }

# The library example is tests/api_example.cpp (less its two-line header), which ctest builds.
between api-example README.md | sed '1d;$d' >"$tmp/api_readme"
tail -n +3 tests/api_example.cpp >"$tmp/api_test"
check "the README's C++ example is tests/api_example.cpp" diff "$tmp/api_readme" "$tmp/api_test"

# The forced-choice table, from its newest dated run.
newest=$(ls bench/results/forced_choice_*.md | sort | tail -1)
between forced-choice README.md | grep '^|' >"$tmp/fc_readme"
grep '^|' "$newest" >"$tmp/fc_results"
check "the README's forced-choice table is $newest's" diff "$tmp/fc_readme" "$tmp/fc_results"

# The performance table: each figure (the columns after the goal) in a results file it cites.
between performance README.md | grep '^| [a-z]' | grep -v '^| measure' >"$tmp/perf"
cited=$(grep -o 'bench/results/[A-Za-z0-9_.-]*\.md' README.md | sort -u)
while IFS='|' read -r _ measure goal one two _; do
  for cell in "$one" "$two"; do
    value=$(echo "$cell" | sed 's/^ *//; s/ *$//')
    [ "$value" = "—" ] && continue
    # shellcheck disable=SC2086
    check "performance '$measure': $value is in a cited result" grep -qF -- "$value" $cited
  done
done <"$tmp/perf"
test -s "$tmp/perf" || { failed=$((failed + 1)); echo "FAIL: no performance table"; }

# The gallery's triangle counts.
if [ -d "$shared/models" ]; then
  while read -r model count; do
    n=$("$campelo" info "$shared/models/$model" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["triangles"])')
    check "$model has the README's $count triangles" test "$(printf "%'d" "$n" 2>/dev/null || echo "$n")" = "$count" -o "$n" = "${count//,/}"
    check "the README quotes $model's $count" grep -q "$count triangles" README.md
  done <<'LIST'
igea.ply 268,686
nefertiti.obj 99,938
LIST
fi

# The README stays a guide: at most 400 lines, with its table of contents.
check "the README is at most 400 lines" test "$(wc -l <README.md)" -le 400
check "the README has a table of contents" grep -q '^## Contents' README.md

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
