#!/usr/bin/env bash
# A JSON type error (a string where a number belongs, an object where an array does) in every
# kind of JSON input the executable reads must exit 2 with a message naming the file and the
# dotted key, and write nothing. Usage: bad_json_test.sh CAMPELO
set -u
campelo=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0
expect() {  # expect NAME NEEDLE OUTPUT_THAT_MUST_NOT_EXIST -- ARGS...
  local name=$1 needle=$2 out=$3
  shift 4
  "$campelo" "$@" >"$tmp/stdout" 2>"$tmp/stderr"
  local rc=$?
  if [ $rc -eq 2 ] && grep -qF -- "$needle" "$tmp/stderr" && [ ! -e "$out" ]; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAIL: $name: exit $rc, wanted 2 and \"$needle\"; stderr:"
    cat "$tmp/stderr"
  fi
}
# A tiny scan for the commands that need one.
"$campelo" render --size 64x64 -o "$tmp/scan.png" >/dev/null || { echo "render failed"; exit 1; }

echo '{"lines": {"width_px": "wide"}}' >"$tmp/style.json"
# The benchmark's crops and renders files: wrong types, missing keys, points outside the crop.
echo '{"heads": [{"name": "a", "scan": "s.png", "rect": "wide"}]}' >"$tmp/crops.json"
expect "crops: string for a rect" "crops.json: key 'heads[0].rect'" "$tmp/never.md" -- \
  evaluate benchmark --drawings "$tmp/crops.json" -o "$tmp/never.md"
echo '{"heads": [{"name": "a", "scan": "s.png", "rect": [0, 0, 10, 10], "polygon": [[0, 0], [5, 0], [0, 1e30]]}]}' >"$tmp/crops.json"
expect "crops: polygon outside the crop" "crops.json: key 'heads[0].polygon' points are fractions" "$tmp/never.md" -- \
  evaluate benchmark --drawings "$tmp/crops.json" -o "$tmp/never.md"
echo '{"heads": []}' >"$tmp/crops.json"
expect "crops: none" "lists no crop" "$tmp/never.md" -- evaluate benchmark --drawings "$tmp/crops.json" -o "$tmp/never.md"
echo '{"heads": [{"name": "a", "scan": "missing.png", "rect": [0, 0, 10, 10]}]}' >"$tmp/crops.json"
expect "crops: missing scan" "missing.png" "$tmp/never.md" -- evaluate benchmark --drawings "$tmp/crops.json" -o "$tmp/never.md"
expect "crops: a folder" "is a directory" "$tmp/never.md" -- evaluate benchmark --drawings "$tmp" -o "$tmp/never.md"
echo '{"renders": [{"name": "r", "image": "r.png", "manner": "phong"}]}' >"$tmp/renders.json"
echo '{"heads": [{"name": "a", "scan": "s.png", "rect": [0, 0, 10, 10]}]}' >"$tmp/crops.json"
expect "renders: no mask" "renders.json: key 'renders[0].mask' is missing" "$tmp/never.md" -- \
  evaluate benchmark --drawings "$tmp/crops.json" --renders "$tmp/renders.json" -o "$tmp/never.md"
: >"$tmp/empty.json"
expect "deception: empty crops file" "empty.json" "$tmp/never.md" -- evaluate deception --drawings "$tmp/empty.json"

# A NaN limit is no limit: refused.
expect "--max-render-mpx nan" "--max-render-mpx: must be a finite number" "$tmp/never.png" -- \
  --max-render-mpx nan render --size 32x32 -o "$tmp/never.png"
expect "--max-image-mpx nan" "--max-image-mpx: must be a finite number" "$tmp/never.png" -- \
  --max-image-mpx nan render --size 32x32 -o "$tmp/never.png"
# JSON nested 100,000 deep (it segfaulted every reader): refused before it is built.
python3 -c "print('[' * 100000 + ']' * 100000)" >"$tmp/deep.json"
expect "style: nested 100,000 deep" "deep.json: JSON nested deeper than 256 levels at line 1, column 257" \
  "$tmp/never.png" -- render --style "$tmp/deep.json" -o "$tmp/never.png"
python3 -c "print('{\"pairs\": ' + '{\"a\": ' * 50000 + '1' + '}' * 50000 + '}')" >"$tmp/deep_pairs.json"
expect "pairs: nested 50,000 deep" "deep_pairs.json: JSON nested deeper than 256 levels" \
  "$tmp/never_dir" -- evaluate "$tmp/deep_pairs.json" --report "$tmp/never_dir"
expect "style: string for a number" "style.json: style key 'lines.width_px' must be a number" \
  "$tmp/out.png" -- render --size 32x32 --style "$tmp/style.json" -o "$tmp/out.png"
echo '{"shadows": {"enabled": 1}}' >"$tmp/style.json"
expect "style: number for a bool" "style key 'shadows.enabled' must be true or false" \
  "$tmp/out.png" -- render --size 32x32 --style "$tmp/style.json" -o "$tmp/out.png"
echo '{"lines": {"width_px": 2,}}' >"$tmp/style.json"
expect "style: syntax error" "style.json: not valid JSON at line 1, column" \
  "$tmp/out.png" -- render --size 32x32 --style "$tmp/style.json" -o "$tmp/out.png"
echo '[1, 2]' >"$tmp/style.json"
expect "style: not an object" "style.json: must be a JSON object" \
  "$tmp/out.png" -- render --size 32x32 --style "$tmp/style.json" -o "$tmp/out.png"

echo '{"guides": [{"shadow": ["a", 2], "object": [3, 4]}, {"shadow": [0, 0], "object": [1, 1]}]}' >"$tmp/guides.json"
expect "guides: string coordinate" "guides.json: key 'guides[0].shadow' must be [x, y]" \
  "$tmp/report" -- calibrate light "$tmp/guides.json" --report "$tmp/report"
echo '{"guides": [], "image": {"width": "wide", "height": 4}}' >"$tmp/guides.json"
expect "guides: string image width" "key 'image.width' must be an integer" \
  "$tmp/report" -- calibrate light "$tmp/guides.json" --report "$tmp/report"
echo '{"guides": {"shadow": [1, 2]}}' >"$tmp/guides.json"
expect "guides: object for an array" "key 'guides' must be an array" \
  "$tmp/report" -- calibrate light "$tmp/guides.json" --report "$tmp/report"

echo '{"regions": [{"label": "paper", "rect": [0, 0, "10", 10]}]}' >"$tmp/regions.json"
expect "regions: string in rect" "regions.json: key 'regions[0].rect' must be an array of 4 numbers" \
  "$tmp/report" -- calibrate tones "$tmp/scan.png" --regions "$tmp/regions.json" --report "$tmp/report"
echo '{"regions": [{"label": 3, "rect": [0, 0, 10, 10]}]}' >"$tmp/regions.json"
expect "regions: number label" "key 'regions[0].label' must be one of" \
  "$tmp/report" -- calibrate tones "$tmp/scan.png" --regions "$tmp/regions.json" --report "$tmp/report"

echo '{"pairs": [{"name": 5, "render": {"image": "scan.png"}, "drawing": {"image": "scan.png"}}]}' >"$tmp/pairs.json"
expect "pairs: number name" "pairs.json: key 'pairs[0].name' must be a string" \
  "$tmp/ev" -- evaluate "$tmp/pairs.json" --out "$tmp/ev"
echo '{"pairs": [{"render": {"image": "scan.png", "polygon": [[0, 0], [10, "x"], [0, 10]]}, "drawing": {"image": "scan.png"}}]}' >"$tmp/pairs.json"
expect "pairs: string in polygon" "key 'pairs[0].render.polygon[1]' must be [x, y]" \
  "$tmp/ev" -- evaluate "$tmp/pairs.json" --out "$tmp/ev"

# Report folders: a real evaluation folder, then its JSON files broken one at a time.
echo '{"pairs": [{"render": {"image": "scan.png"}, "drawing": {"image": "scan.png"}}]}' >"$tmp/pairs.json"
"$campelo" evaluate "$tmp/pairs.json" --out "$tmp/evdir" >/dev/null || { echo "evaluate failed"; exit 1; }
cp "$tmp/evdir/provenance.json" "$tmp/provenance.good"
echo '{"campelo_version": "0.1", "command_line": "x", "inputs": [{"path": 7, "sha256": "ab"}]}' >"$tmp/evdir/provenance.json"
expect "provenance: number path" "provenance.json: key 'inputs[0].path' must be a string" \
  "$tmp/nb.ipynb" -- export notebook "$tmp/evdir" -o "$tmp/nb.ipynb"
echo '{"campelo_version": "0.1", "command_line": "x"}' >"$tmp/evdir/provenance.json"
expect "provenance: no inputs" "provenance.json: key 'inputs' is missing" \
  "$tmp/nb.ipynb" -- export notebook "$tmp/evdir" -o "$tmp/nb.ipynb"
cp "$tmp/provenance.good" "$tmp/evdir/provenance.json"
echo '{"pairs": "none"}' >"$tmp/evdir/results.json"
expect "evaluation report: string for an array" "results.json: key 'pairs' must be an array" \
  "$tmp/nb.ipynb" -- export notebook "$tmp/evdir" -o "$tmp/nb.ipynb"

# A calibration folder with a broken result.json.
"$campelo" calibrate lines "$tmp/scan.png" --report "$tmp/caldir" >/dev/null || { echo "calibrate failed"; exit 1; }
echo '{"lines": {"brightness_low": "dark"}}' >"$tmp/caldir/result.json"
expect "calibration report: string for a number" "result.json: key 'lines.brightness_low' must be a number" \
  "$tmp/nb.ipynb" -- export notebook "$tmp/caldir" -o "$tmp/nb.ipynb"

# A questionnaire folder with a broken report.json.
printf 'subject,q1,q2\nA,5,7\nB,6,8\nC,4,9\n' >"$tmp/votes.csv"
printf 'question,characteristic,scope,render,drawing,expected\n1,lines,part,a,b,H\n2,lines,part,c,d,M\n' >"$tmp/questions.csv"
"$campelo" survey report "$tmp/votes.csv" --scale 0..10 --questions "$tmp/questions.csv" --control 1,2 --out "$tmp/svdir" >/dev/null ||
  { echo "survey failed"; exit 1; }
sed -i 's/"low": [0-9.]*/"low": "four"/' "$tmp/svdir/report.json"
expect "survey report: string for a number" "report.json: key 'thresholds.low' must be a number" \
  "$tmp/nb.ipynb" -- export notebook "$tmp/svdir" -o "$tmp/nb.ipynb"

# The tune script's numbers go through the same checked conversions.
if command -v xvfb-run >/dev/null; then
  printf 'size abcx10\n' >"$tmp/script.txt"
  QT_QPA_PLATFORM=offscreen expect "tune script: bad size" "'abcx10' is not WIDTHxHEIGHT" \
    "$tmp/never" -- tune --size 64 --script "$tmp/script.txt"
  printf 'set shadows.pcf_radius 4294967298\n' >"$tmp/script.txt"
  QT_QPA_PLATFORM=offscreen expect "tune script: huge integer" "'shadows.pcf_radius' is 4294967298, outside [0, 32]" \
    "$tmp/never" -- tune --size 64 --script "$tmp/script.txt"
fi

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
