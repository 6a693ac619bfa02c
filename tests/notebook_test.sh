#!/usr/bin/env bash
# notebooks_export/: a survey report, a calibration of the Veronese scan and an evaluation each
# export to a notebook that validates against the nbformat schema, shows its figures without
# being executed, and re-executes headless with Debian's jupyter-nbconvert, writing its figures.
# Usage: notebook_test.sh CAMPELO SHARED_DIR. Exit 77 (skipped) without Debian's Jupyter stack.
set -u
campelo=$(realpath "$1")
source_dir=$(realpath "$(dirname "$0")/..")
shared=$(realpath "$2")
py=/usr/bin/python3
$py -c "import nbformat, nbconvert, ipykernel, pandas, matplotlib" 2>/dev/null || { echo "Jupyter stack not installed"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0 failed=0
check() { if "${@:2}"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $1"; fi; }
cd "$tmp"
"$campelo" render --size 160x160 -o render.png >/dev/null
printf '{"pairs": [{"name": "self", "render": {"image": "render.png"}, "drawing": {"image": "render.png", "rect": [10, 10, 120, 120]}}]}' >pairs.json
"$campelo" evaluate pairs.json --out ev >/dev/null
kinds="ev match"
"$campelo" calibrate match render.png --rect 10,10,140,140 --budget 8 --size 64 -o matched.json --report match >/dev/null 2>&1
if [ -f "$shared/data/survey/votes.csv" ]; then
  s="$shared/data/survey"
  "$campelo" survey report "$s/votes.csv" --questions "$s/questions.csv" --published "$s/published_tables.csv" --bootstrap 500 --out survey >/dev/null
  "$campelo" calibrate fit "$shared/scans/02_veronese_allegory_victory_pen_bistre_white_on_grey_blue.png" \
    --guides "$source_dir/docs/calibration/veronese_guides.svg" -o style.json --report cal >/dev/null
  kinds="ev match survey cal"
fi
# A study's own votes (1..7, no published tables): the prose says so and prints numbers to the
# precision they carry.
printf 'subject,q1,q2\nana,7,1\nrui,6,2\n' >seven.csv
"$campelo" survey report seven.csv --scale 1..7 --control none --bootstrap 200 --out seven >/dev/null
kinds="$kinds seven"
mkdir nb
for k in $kinds; do
  "$campelo" export notebook "$k" -o "nb/$k.ipynb" >/dev/null
  check "$k: notebook written" test -s "nb/$k.ipynb"
  check "$k: valid nbformat" $py -c "import nbformat; nbformat.validate(nbformat.read('nb/$k.ipynb', as_version=4))"
  check "$k: figures readable unexecuted" $py -c "
import nbformat; nb = nbformat.read('nb/$k.ipynb', as_version=4)
assert any('image/png' in o.get('data', {}) for c in nb.cells if c.cell_type == 'code' for o in c.outputs)"
  # The build tree's Python module on the kernel's path (the survey notebook recomputes with it).
  (cd nb && PYTHONPATH="$(dirname "$campelo")/python" $py -m nbconvert --to notebook --execute "$k.ipynb" --output "$k.executed.ipynb" >/dev/null 2>"$k.log")
  check "$k: re-executes cleanly" test -s "nb/$k.executed.ipynb"
done
$py -c "
import nbformat, sys; nb = nbformat.read(sys.argv[1], as_version=4)
print('\n'.join(c.source for c in nb.cells if c.cell_type == 'markdown'))" nb/seven.ipynb >seven_prose.md
check "a study's notebook has its prose" grep -q "What was found" seven_prose.md
$py -c "
import nbformat, sys; nb = nbformat.read(sys.argv[1], as_version=4)
print(next(c.source for c in nb.cells if c.cell_type == 'markdown'))" nb/match.ipynb >match_title.md
check "the match notebook is titled for the match, not the fit" grep -q "^# Closed-loop style match" match_title.md
# The report's inputs were named relative to this folder; the notebook runs from nb/.
check "the study's notebook recomputes from where it lies" grep -q "recomputed with campelo" nb/seven.executed.ipynb
check "a study's notebook does not call its votes the paper's" test -z "$(grep "paper's Table 3" seven_prose.md)"
check "a study's notebook names its scale" grep -q "scale 1\.\.7" seven_prose.md
check "the notebook prints numbers to the precision they carry" test -z "$(grep -E '[0-9]\.[0-9]{6,}' seven_prose.md)"
check "evaluation figure redrawn in its own folder" test -s nb/ev_figures/scores.png
check "no figures beside the notebooks" test -z "$(ls nb/*.png 2>/dev/null)"
check "match convergence redrawn" test -s nb/match_figures/match_convergence.png
if [[ $kinds == *survey* ]]; then
  check "survey figures redrawn" test -s nb/survey_figures/question_means.png
  check "survey heatmap redrawn" test -s nb/survey_figures/votes_heatmap.png
  if [[ -d "$(dirname "$campelo")/python/campelo" ]]; then
    check "survey recomputed with the Python module" grep -q "question means all agree with questions.csv" nb/survey.executed.ipynb
  fi
  check "calibration figures redrawn" test -s nb/cal_figures/line_histogram.png
  check "calibration guides redrawn" test -s nb/cal_figures/guides.png
fi
# Unknown and incomplete folders are errors that write nothing.
mkdir empty
"$campelo" export notebook empty -o nb/empty.ipynb 2>err.txt
check "unknown folder fails" test $? -ne 0
check "unknown folder message" grep -q "not a campelo report folder" err.txt
check "no notebook for an unknown folder" test ! -e nb/empty.ipynb
rm ev/contact_sheet.png
"$campelo" export notebook ev -o nb/broken.ipynb 2>err.txt
check "incomplete folder fails" grep -q "has no contact_sheet.png" err.txt
echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
