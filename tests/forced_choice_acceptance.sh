#!/usr/bin/env bash
# Acceptance of the scorer with renders among the candidates (bench/forced_choice.sh: Igea,
# Nefertiti and the bunny in the campelo, phong, toon and lines presets), leave-one-sheet-out on
# the shared crops: the expected order held for ≥ 0.85 of cross-category pairs, drawings above
# their controls (≥ 0.95) and above phong/toon/lines (≥ 0.9), and the campelo render above the
# phong, toon and lines renders for every target. Since the drawing hand (2026-12-22) the judge
# takes the campelo renders for drawings of the tradition (likeness ~0.9), so a drawing on top of
# every target and the margin over the naive baseline on pairs that include drawing-over-campelo
# measure the renderer, not the judge: they are printed, and held on drawings and controls alone
# by ForcedChoiceShared (tests/evaluate/drawing_judge_test.cpp).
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
    ("campelo above phong/toon/lines for every target",
     j["campelo_above_manners"] == j["targets"]),
]
print(f"top-1 a drawing for {j['top1_drawing']} of {j['targets']} targets; pairwise "
      f"{j['pairwise']:.2f} against the naive baseline's {n['pairwise']:.2f}")
failed = [name for name, ok in checks if not ok]
for name, ok in checks:
    print(("ok   " if ok else "FAIL ") + name)
print(f"{len(checks) - len(failed)} passed, {len(failed)} failed")
sys.exit(1 if failed else 0)
PY
