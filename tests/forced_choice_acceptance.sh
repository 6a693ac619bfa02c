#!/usr/bin/env bash
# Acceptance of the scorer with renders among the candidates (bench/forced_choice.sh: Igea,
# Nefertiti and the bunny in the campelo, phong, toon and lines presets), leave-one-sheet-out on
# the shared crops: the expected order held for ≥ 0.85 of cross-category pairs, drawings above
# their controls (≥ 0.95) and above phong/toon/lines (≥ 0.9), a drawing on top for every target,
# and ≥ 0.15 above the naive baseline measured in the same run.
# Usage: forced_choice_acceptance.sh CAMPELO SHARED_DIR
set -euo pipefail
campelo=$(realpath "$1")
shared=$(realpath "$2")
[[ -f "$shared/data/drawings/heads.json" ]] || { echo "skip: no shared crops"; exit 77; }
json=$(mktemp)
trap 'rm -f "$json"' EXIT
FORCED_CHOICE_NO_RESULT=1 FORCED_CHOICE_JSON=$json "$(dirname "$0")/../bench/forced_choice.sh" "$campelo" "$shared"
python3 - "$json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
j, n = d["judge"], d["naive"]
checks = [
    ("pairwise >= 0.85", j["pairwise"] >= 0.85),
    ("drawing > control >= 0.95", j["drawing_over_control"] >= 0.95),
    ("drawing > phong/toon/lines >= 0.9", j["drawing_over_manner"] >= 0.9),
    ("top-1 a drawing for every target", j["top1_drawing"] == j["targets"]),
    ("0.15 above the naive baseline", j["pairwise"] >= n["pairwise"] + 0.15),
]
failed = [name for name, ok in checks if not ok]
for name, ok in checks:
    print(("ok   " if ok else "FAIL ") + name)
print(f"{len(checks) - len(failed)} passed, {len(failed)} failed")
sys.exit(1 if failed else 0)
PY
