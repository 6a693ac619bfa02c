#!/usr/bin/env bash
# Every output the README's example commands write (-o, --report, --passes, --svg, --strokes),
# when run from the repository root as written, is ignored by git: trying the README leaves the
# working tree clean. Usage: readme_outputs_test.sh SOURCE_DIR. Exit 77 (skipped) outside git.
set -u
cd "$1" || exit 1
git rev-parse --is-inside-work-tree >/dev/null 2>&1 || { echo "not a git checkout"; exit 77; }
passed=0 failed=0
# Only the README's shell examples (```sh blocks), not its command synopsis.
outputs=$(awk '/^```sh/{on=1; next} /^```/{on=0} on' README.md |
  grep -oE -- '(-o|--report|--passes|--svg|--strokes) [^ ]+' |
  awk '{print ($1 == "--report" || $1 == "--passes") ? $2 "/any.png" : $2}' | sort -u)
for out in $outputs; do
  case $out in /* | ../* | *'$'* | *[A-Z][A-Z]*) continue ;; esac  # absolute, outside, placeholders
  if git check-ignore -q "$out"; then passed=$((passed + 1)); else
    failed=$((failed + 1))
    echo "FAIL: the README writes $out, which git does not ignore"
  fi
done
echo "$passed passed, $failed failed"
[ $passed -gt 0 ] && [ $failed -eq 0 ]
