#!/usr/bin/env bash
# The scorer's forced-choice benchmark (evaluate/forced_choice.h): renders Igea, Nefertiti and
# the Stanford bunny in the campelo, phong, toon and lines presets, enters them as candidates
# beside every drawing crop of ../shared/data/drawings/heads.json and its controls, and runs
# `campelo evaluate benchmark` (leave-one-sheet-out). Writes bench/results/forced_choice_DATE.md
# (the table and the machine) and, with --readme, replaces the README's table between the
# markers <!-- forced-choice:begin --> and <!-- forced-choice:end -->.
# Usage: bench/forced_choice.sh [CAMPELO] [SHARED] [--readme]
# FORCED_CHOICE_JSON=F also writes every score and reason to F; FORCED_CHOICE_NO_RESULT=1 only
# prints the table (the acceptance test, tests/forced_choice_acceptance.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
campelo=${1:-build/campelo}
shared=${2:-../shared}
readme=${3:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
entries=()
for model in igea nefertiti stanford-bunny; do
  case $model in
    igea) mesh=$shared/models/igea.ply up=() ;;
    nefertiti) mesh=$shared/models/nefertiti.obj up=(--model-up +z) ;;
    stanford-bunny) mesh=$shared/models/stanford-bunny.obj up=() ;;
  esac
  for preset in campelo phong toon lines; do
    out=$work/${model}_$preset
    "$campelo" render "$mesh" "${up[@]}" --preset "$preset" --size 384x384 -o "$out.png" \
      --passes "$out.passes" >/dev/null
    entries+=("{\"name\": \"$model $preset\", \"image\": \"$out.png\", \"mask\": \"$out.passes/mask.png\", \"manner\": \"$preset\"}")
  done
done
(IFS=,; echo "{\"renders\": [${entries[*]}]}") >"$work/renders.json"
"$campelo" evaluate benchmark --drawings "$shared/data/drawings/heads.json" \
  --renders "$work/renders.json" -o "$work/table.md"
[[ -n "${FORCED_CHOICE_JSON:-}" ]] && "$campelo" evaluate benchmark --drawings "$shared/data/drawings/heads.json" --renders "$work/renders.json" --format json -o "$FORCED_CHOICE_JSON"
if [[ -n "${FORCED_CHOICE_NO_RESULT:-}" ]]; then cat "$work/table.md"; exit 0; fi
mkdir -p bench/results
result=bench/results/forced_choice_$(date +%Y-%m-%d).md
{
  echo "# Forced-choice benchmark, $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo
  echo "Machine: $(nproc) cores, $(uname -sr); campelo $("$campelo" --version | cut -d' ' -f2), commit $(git rev-parse --short HEAD 2>/dev/null || echo '?')."
  echo "Renders: Igea, Nefertiti and the bunny at 384², presets campelo, phong, toon, lines."
  echo
  cat "$work/table.md"
} >"$result"
echo "wrote $result"
cat "$work/table.md"
if [[ "$readme" == --readme ]]; then
  python3 - "$work/table.md" <<'PY'
import re, sys
table = open(sys.argv[1]).read().strip()
text = open("README.md").read()
new = re.sub(r"<!-- forced-choice:begin -->.*<!-- forced-choice:end -->",
             "<!-- forced-choice:begin -->\n" + table + "\n<!-- forced-choice:end -->", text, flags=re.S)
open("README.md", "w").write(new)
PY
  echo "README's table replaced"
fi
