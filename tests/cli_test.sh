#!/usr/bin/env bash
# End-to-end checks of the campelo executable: outputs, exit codes, messages naming the file
# and the problem, and no partial output on failure. Usage: cli_test.sh CAMPELO SHARED_DIR
set -u
campelo=$1
shared=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0
check() {  # check NAME CONDITION...
  local name=$1
  shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
expect_error() {  # expect_error NAME NEEDLE OUTPUT_THAT_MUST_NOT_EXIST -- ARGS...
  local name=$1 needle=$2 out=$3
  shift 4
  timeout 20 "$campelo" "$@" >"$tmp/stdout" 2>"$tmp/stderr"  # no input may hang
  local rc=$?
  check "$name: exit 2 (bad input), got $rc" test $rc -eq 2
  check "$name: message" grep -qF -- "$needle" "$tmp/stderr"
  check "$name: no output" test ! -e "$out"
  [ $rc -eq 2 ] && grep -qF -- "$needle" "$tmp/stderr" || cat "$tmp/stderr"
  ls -a "$(dirname "$out")" | grep -q '\.tmp' && { echo "FAIL: $name: temporary file left"; failed=$((failed + 1)); }
}

# The default job renders the built-in scene.
"$campelo" render --size 200x150 -o "$tmp/default.png" --passes "$tmp/passes" --svg "$tmp/lines.svg" >"$tmp/log"
check "render default exits 0" test $? -eq 0
check "render default writes the image" test -s "$tmp/default.png"
for pass in lines_geometry.png lines_normal_depth.png lines.png shading.png shadow.png mask.png depth.exr normal.exr wash.png heightening.png paper.png; do
  check "pass $pass" test -s "$tmp/passes/$pass"
done
check "svg has strokes of each kind" grep -q 'class="border"' "$tmp/lines.svg"
check "svg has silhouettes" grep -q '<g id="silhouette"' "$tmp/lines.svg"
check "svg has creases" grep -q 'class="crease"' "$tmp/lines.svg"
check "svg pen strokes carry widths" grep -q 'class="silhouette".*data-widths=' "$tmp/lines.svg"
check "svg has the heightening group" grep -q '<g id="heightening"' "$tmp/lines.svg"
check "svg heightening strokes carry their widths" grep -q 'class="heightening".*data-widths=' "$tmp/lines.svg"
check "render reports the heightening strokes" grep -q 'heightening strokes' "$tmp/log"
"$campelo" render --size 96x96 --preset section3 -o "$tmp/paper.png" --passes "$tmp/paper_passes" --svg "$tmp/paper.svg" >/dev/null
check "the paper preset lays no media" test ! -e "$tmp/paper_passes/wash.png"
check "the paper preset's svg has no heightening" bash -c "! grep -q heightening '$tmp/paper.svg'"
check "the paper preset's svg keeps the uniform polylines" grep -q '<polyline class="silhouette"' "$tmp/paper.svg"
for preset in phong toon lines; do
  "$campelo" render --size 96x96 --preset $preset -o "$tmp/$preset.jpg" >/dev/null
  check "preset $preset" test -s "$tmp/$preset.jpg"
done

# Style defaults are a complete style that render accepts.
"$campelo" style defaults >"$tmp/style.json"
check "style defaults" grep -q '"ambient_brightness"' "$tmp/style.json"
"$campelo" style keys >"$tmp/keys.md"
check "style keys lists the sheet" grep -q 'paper.mottle' "$tmp/keys.md"
"$campelo" render --size 64x64 --seed 7 -o "$tmp/seed7.png" >/dev/null
"$campelo" render --size 64x64 --seed 8 -o "$tmp/seed8.png" >/dev/null
check "another seed, another sheet" bash -c "! cmp -s '$tmp/seed7.png' '$tmp/seed8.png'"
expect_error "unknown flag" "campelo: error:" "$tmp/never.png" -- render --bogus -o "$tmp/never.png"
expect_error "no subcommand" "A subcommand is required" "$tmp/never.png" --
expect_error "render over the pixel limit" "more than the render limit of 36.0 Mpx" "$tmp/never.png" -- render --size 16384x16384 --tile 0 -o "$tmp/never.png"
expect_error "tiles held over the pixel limit" "in tiles holds" "$tmp/never.png" -- --max-render-mpx 1 render --size 4096x4096 -o "$tmp/never.png"
expect_error "a tile too small" "tile must be" "$tmp/never.png" -- render --tile 8 -o "$tmp/never.png"
expect_error "a tile of text" "--tile" "$tmp/never.png" -- render --tile big -o "$tmp/never.png"
expect_error "passes of a tiled sheet" "--passes needs the whole sheet" "$tmp/never.png" -- render --size 4096 --passes "$tmp/never_passes" -o "$tmp/never.png"
expect_error "svg of a tiled sheet" "--svg needs the whole sheet" "$tmp/never.png" -- render --size 256 --tile 128 --svg "$tmp/never.svg" -o "$tmp/never.png"
# A sheet in tiles, streamed to the file: the whole image, the tiles reported.
"$campelo" render --size 320x256 --tile 128 -o "$tmp/tiled.png" >"$tmp/tiled.log"
check "tiled render exits 0" test $? -eq 0
check "tiled render reports its tiles" grep -q "in 3 x 2 tiles of 128 px" "$tmp/tiled.log"
check "tiled render writes the whole sheet" bash -c "oiiotool --info '$tmp/tiled.png' | grep -Eq '320 x +256,'"
expect_error "render limit flag out of range" "max-render-mpx" "$tmp/never.png" -- --max-render-mpx 1e9 render -o "$tmp/never.png"
"$campelo" --version | grep -q "^campelo [0-9]"
check "--version" test $? -eq 0
# The style profile's inputs.
: >"$tmp/empty.png"
expect_error "profile: empty image" "$tmp/empty.png" "$tmp/never.png" -- evaluate profile "$tmp/empty.png"
expect_error "profile: a folder" "is a directory" "$tmp/never.png" -- evaluate profile "$tmp"
expect_error "profile: huge rect" "leaves the" "$tmp/never.png" -- evaluate profile "$tmp/seed7.png" --rect 0,0,1e30,1e30
expect_error "profile: NaN rect" "--rect" "$tmp/never.png" -- evaluate profile "$tmp/seed7.png" --rect nan,0,5,5
expect_error "profile: flat polygon" "no area" "$tmp/never.png" -- evaluate profile "$tmp/seed7.png" --polygon 1,1,2,2,3,3
expect_error "profile: paper luma out of range" "--paper" "$tmp/never.png" -- evaluate profile "$tmp/seed7.png" --paper 2
expect_error "profile: scale too small" "--height" "$tmp/never.png" -- evaluate profile "$tmp/seed7.png" --height 5
cp "$tmp/seed7.png" "$tmp/p.png"
echo '{"pairs": [{"render": {"image": "p.png", "paper": "blank"}, "drawing": {"image": "p.png"}}]}' >"$tmp/pp.json"
expect_error "pairs: paper of the wrong type" "must be a rect, a luma or" "$tmp/ppout" -- evaluate "$tmp/pp.json" --out "$tmp/ppout"
echo '{"pairs": [{"render": {"image": "p.png", "paper": "outside"}, "drawing": {"image": "p.png"}}]}' >"$tmp/po.json"
expect_error "pairs: paper outside without a mask" "needs a" "$tmp/poout" -- evaluate "$tmp/po.json" --out "$tmp/poout"
echo '{"pairs": [{"render": {"image": "p.png", "mask": "nomask.png"}, "drawing": {"image": "p.png"}}]}' >"$tmp/pm.json"
expect_error "pairs: a mask that is not there" "names no such file" "$tmp/pmout" -- evaluate "$tmp/pm.json" --out "$tmp/pmout"
expect_error "profile: paper outside without a mask" "needs --mask" "$tmp/never.png" -- evaluate profile "$tmp/seed7.png" --paper outside
"$campelo" render --size 128x128 -o "$tmp/fig.png" --passes "$tmp/fig" >/dev/null
"$campelo" evaluate profile "$tmp/fig.png" --mask "$tmp/fig/mask.png" --erode 2 --paper outside --json >"$tmp/fig.json"
check "profile of a render by its mask" grep -q '"outside the figure"' "$tmp/fig.json"
expect_error "profile: a mask of another size" "mask is" "$tmp/never.png" -- evaluate profile "$tmp/seed7.png" --mask "$tmp/fig/mask.png"
expect_error "profile: a mask that is a folder" "$tmp/fig" "$tmp/never.png" -- evaluate profile "$tmp/fig.png" --mask "$tmp/fig"
expect_error "profile: an empty mask file" "$tmp/empty.png" "$tmp/never.png" -- evaluate profile "$tmp/fig.png" --mask "$tmp/empty.png"
expect_error "profile: a mask that is not there" "nomask.png" "$tmp/never.png" -- evaluate profile "$tmp/fig.png" --mask "$tmp/nomask.png"
expect_error "profile: erosion out of range" "--erode" "$tmp/never.png" -- evaluate profile "$tmp/fig.png" --mask "$tmp/fig/mask.png" --erode 1e30
cp "$tmp/fig/mask.png" "$tmp/fmask.png"; cp "$tmp/fig.png" "$tmp/f.png"
echo '{"pairs": [{"render": {"image": "f.png", "mask": "fmask.png", "erode": "two"}, "drawing": {"image": "f.png"}}]}' >"$tmp/pe.json"
expect_error "pairs: erode of the wrong type" "erode" "$tmp/peout" -- evaluate "$tmp/pe.json" --out "$tmp/peout"
echo '{"pairs": [{"render": {"image": "f.png", "mask": "fmask.png", "erode": 1e30}, "drawing": {"image": "f.png"}}]}' >"$tmp/pe2.json"
expect_error "pairs: erode out of range" "erode" "$tmp/pe2out" -- evaluate "$tmp/pe2.json" --out "$tmp/pe2out"
echo '{"pairs": [{"render": {"image": "f.png", "mask": 3}, "drawing": {"image": "f.png"}}]}' >"$tmp/pe3.json"
expect_error "pairs: mask of the wrong type" "mask" "$tmp/pe3out" -- evaluate "$tmp/pe3.json" --out "$tmp/pe3out"
echo '{"pairs": [{"render": {"image": "f.png", "mask": "fmask.png", "erode": 2, "paper": "outside"}, "drawing": {"image": "f.png"}}]}' >"$tmp/pok.json"
"$campelo" evaluate "$tmp/pok.json" --out "$tmp/pokout" >/dev/null
check "pairs: a render scored by its mask, paper outside" test -s "$tmp/pokout/results.json"
expect_error "bench: unknown preset" "preset" "$tmp/never.png" -- bench --preset sepia --frames 1 --size 32x32
expect_error "bench: a style that is not there" "nostyle.json" "$tmp/never.png" -- bench --style "$tmp/nostyle.json" --frames 1 --size 32x32
echo '{"heightening": {"spacing_px": "wide"}}' >"$tmp/badmedia.json"
expect_error "render: a media key of the wrong type" "heightening.spacing_px" "$tmp/never.png" -- render --style "$tmp/badmedia.json" -o "$tmp/never.png"
echo '{"pen": {"max_length_px": 1e30}}' >"$tmp/badpen.json"
expect_error "render: a pen key out of range" "pen.max_length_px" "$tmp/never.png" -- render --style "$tmp/badpen.json" -o "$tmp/never.png"
expect_error "seed out of range" "--seed" "$tmp/never.png" -- render --seed -3 -o "$tmp/never.png"
"$campelo" render --size 64x64 --style "$tmp/style.json" -o "$tmp/styled.tif" >/dev/null
check "render --style" test -s "$tmp/styled.tif"

# Bad input.
printf 'v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n' >"$tmp/nan.obj"
printf 'v 0 0 0\nv 1 0 0\n' >"$tmp/empty.obj"
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty float x\nproperty float y\nproperty float z\nend_header\nabc' >"$tmp/short.ply"
printf '{"lines": {"widht_px": 2}}' >"$tmp/typo.json"
printf '{"shading": {"ambient_brightness": 3}}' >"$tmp/range.json"
expect_error "missing mesh" "$tmp/none.ply: no such file" "$tmp/o1.png" -- render "$tmp/none.ply" -o "$tmp/o1.png"
expect_error "NaN vertex" "$tmp/nan.obj: line 2" "$tmp/o2.png" -- render "$tmp/nan.obj" -o "$tmp/o2.png"
expect_error "empty mesh" "no triangles" "$tmp/o3.png" -- render "$tmp/empty.obj" -o "$tmp/o3.png"
expect_error "truncated ply" "unexpected end of file at byte" "$tmp/o4.png" -- render "$tmp/short.ply" -o "$tmp/o4.png"
expect_error "unknown style key" "unknown style key 'lines.widht_px'" "$tmp/o5.png" -- render --style "$tmp/typo.json" -o "$tmp/o5.png"
expect_error "style out of range" "'shading.ambient_brightness'" "$tmp/o6.png" -- render --style "$tmp/range.json" -o "$tmp/o6.png"
expect_error "bad size" "--size" "$tmp/o7.png" -- render --size 10by10 -o "$tmp/o7.png"
expect_error "bad format" "unsupported image format" "$tmp/o8.bmp" -- render -o "$tmp/o8.bmp"
expect_error "missing folder" "output folder does not exist" "$tmp/no/dir/o9.png" -- render -o "$tmp/no/dir/o9.png"
expect_error "info missing" "$tmp/none.stl: no such file" "$tmp/none.stl" -- info "$tmp/none.stl"

# --light-follows-view turns the light with --azimuth: at 0 the same picture, at 180 another.
"$campelo" render --size 64 --azimuth 0 --light-follows-view -o "$tmp/follow0.png" >/dev/null
"$campelo" render --size 64 --azimuth 0 -o "$tmp/fixed0.png" >/dev/null
check "light follows the view: the front is unchanged" cmp -s "$tmp/follow0.png" "$tmp/fixed0.png"
"$campelo" render --size 64 --azimuth 180 --light-follows-view -o "$tmp/follow180.png" >/dev/null
"$campelo" render --size 64 --azimuth 180 -o "$tmp/fixed180.png" >/dev/null
check "light follows the view: the back is lit otherwise" bash -c "! cmp -s '$tmp/follow180.png' '$tmp/fixed180.png'"

# Drawing by example: the default render stands in for a drawing's scan. A good crop draws the
# sheet and writes both sides' guides and the field; a bad one names its flag and writes nothing.
ex_poly=0.2,0.1,0.8,0.1,0.8,0.9,0.2,0.9
"$campelo" render --size 160x128 -o "$tmp/by_example.png" --exemplar "$tmp/default.png" --rect 0,0,200,150 --polygon-frac $ex_poly --passes "$tmp/ex_passes" --json >"$tmp/ex.json"
check "by example exits 0" test $? -eq 0
check "by example writes the drawing" test -s "$tmp/by_example.png"
check "by example reports its copies" grep -q '"largest_copy_share"' "$tmp/ex.json"
for pass in exemplar_wash exemplar_white exemplar_line target_wash target_white target_tone field procedural; do
  check "by example pass $pass" test -s "$tmp/ex_passes/exemplar/$pass.png"
done
expect_error "exemplar: a crop under 64 px" "at least 64" "$tmp/never.png" -- render --size 64 -o "$tmp/never.png" --exemplar "$tmp/default.png" --rect 0,0,40,40 --paper 100,0,40,40
expect_error "exemplar: a crop leaving the scan" "leaves the 200x150 scan" "$tmp/never.png" -- render --size 64 -o "$tmp/never.png" --exemplar "$tmp/default.png" --rect 0,0,300,64
expect_error "exemplar: a polygon outside the crop" "--polygon" "$tmp/never.png" -- render --size 64 -o "$tmp/never.png" --exemplar "$tmp/default.png" --rect 0,0,200,150 --polygon 10,10,300,10,100,100
expect_error "exemplar: blank paper" "blank paper" "$tmp/never.png" -- render --size 64 -o "$tmp/never.png" --exemplar "$tmp/default.png" --rect 0,0,64,64 --paper 130,0,64,64
expect_error "exemplar: no blank paper" "--paper" "$tmp/never.png" -- render --size 64 -o "$tmp/never.png" --exemplar "$tmp/default.png" --rect 0,0,200,150
expect_error "exemplar: a missing scan" "$tmp/none.png" "$tmp/never.png" -- render --size 64 -o "$tmp/never.png" --exemplar "$tmp/none.png"
expect_error "exemplar: crop flags alone" "give --exemplar" "$tmp/never.png" -- render --size 64 -o "$tmp/never.png" --rect 0,0,64,64
expect_error "exemplar: a tiled sheet" "--exemplar needs the whole sheet" "$tmp/never.png" -- render --size 64 --tile 32 -o "$tmp/never.png" --exemplar "$tmp/default.png"

if [ -f "$shared/models/igea.ply" ]; then
  "$campelo" info "$shared/models/igea.ply" --json >"$tmp/igea.json"
  check "igea vertices" grep -q '"vertices": 134345' "$tmp/igea.json"
  check "igea triangles" grep -q '"triangles": 268686' "$tmp/igea.json"
  "$campelo" info "$shared/models/nefertiti.obj" --json >"$tmp/nef.json"
  check "nefertiti triangles" grep -q '"triangles": 99938' "$tmp/nef.json"
  "$campelo" info "$shared/models/stanford-bunny.obj" --json >"$tmp/bunny.json"
  check "bunny triangles" grep -q '"triangles": 69451' "$tmp/bunny.json"
fi

# Survey: a vote of 11 fails naming row and column, and writes nothing.
printf 'subject,q1,q2\nA,5,11\n' >"$tmp/votes_bad.csv"
printf 'question,expected\n1,H\n2,M\n' >"$tmp/questions.csv"
expect_error "survey vote of 11" "column 'q2': vote 11 is outside 0..10" "$tmp/survey_bad" -- survey report "$tmp/votes_bad.csv" --questions "$tmp/questions.csv" --out "$tmp/survey_bad"
# Survey layouts: a form export (Timestamp, question texts as headers), long format, a 1..7
# scale, no questions file; a control pair the survey lacks is left out, not given p 0.
printf 'question,expected,text\n1,H,Are the lines alike?\n2,M,Is the light alike?\n' >"$tmp/questions_text.csv"
printf 'Timestamp,subject,Is the light alike?,Are the lines alike?\n2026-12-01,ana,3,6\n2026-12-02,rui,4,7\n' >"$tmp/votes_form.csv"
"$campelo" survey report "$tmp/votes_form.csv" --scale 0..10 --questions "$tmp/questions_text.csv" --bootstrap 100 --format json >"$tmp/form.json" 2>"$tmp/form_err.txt"
check "survey reads a form export" grep -q '"mean": 6.5' "$tmp/form.json"
check "survey warns about the ignored Timestamp" grep -q "ignored column 'Timestamp'" "$tmp/form_err.txt"
check "survey leaves out a control pair it does not have" grep -q 'Q5 vs Q11 left out: Q5 is not in this survey' "$tmp/form.json"
printf 'subject,question,vote\nana,1,6\nana,2,3\nrui,1,7\nrui,2,4\n' >"$tmp/votes_long.csv"
"$campelo" survey report "$tmp/votes_long.csv" --scale 0..10 --questions "$tmp/questions_text.csv" --bootstrap 100 --control 1,2 --format csv >"$tmp/long.csv"
check "survey reads long format" grep -q "^1,2,6.5000" "$tmp/long.csv"
printf 'subject,q1,q2\nana,7,1\nrui,6,2\n' >"$tmp/votes_7.csv"
"$campelo" survey report "$tmp/votes_7.csv" --scale 1..7 --control none --bootstrap 100 --format md >"$tmp/seven.md"
check "survey on a 1..7 scale without a questions file" grep -q 'Votes 1..7' "$tmp/seven.md"
expect_error "survey without --scale on 1..7 votes" "the votes lie in 1..7 and no scale was given: give --scale 1..7" "$tmp/survey_unsaid" -- survey report "$tmp/votes_7.csv" --control none --report "$tmp/survey_unsaid"
# Forced choice: shares, Wilson intervals, the binomial test and the Bradley–Terry ranking.
printf 'question,condition_a,condition_b\n1,by example,procedural\n2,procedural,drawing\n' >"$tmp/choice_q.csv"
printf 'subject,question,choice\nana,1,a\nrui,1,A\nze,1,procedural\nana,2,drawing\nrui,2,b\nze,2,a\n' >"$tmp/choice_v.csv"
"$campelo" survey choice "$tmp/choice_v.csv" --questions "$tmp/choice_q.csv" --format json >"$tmp/choice.json"
check "survey choice: 2 of 3 chose by example, Wilson 0.208-0.939" python3 -c "
import json; r = json.load(open('$tmp/choice.json')); q = r['questions'][0]
assert (q['n'], q['chose_a']) == (3, 2) and abs(q['wilson95'][0] - 0.2077) < 1e-3 and abs(q['wilson95'][1] - 0.9385) < 1e-3, q
assert r['bradley_terry']['ranking'][-1]['condition'] == 'procedural'"
printf 'subject,question,choice\nana,1,c\n' >"$tmp/choice_bad.csv"
expect_error "survey choice of neither" "'c' is neither a, b, 'by example' nor 'procedural'" "$tmp/choice_bad.md" -- survey choice "$tmp/choice_bad.csv" --questions "$tmp/choice_q.csv" -o "$tmp/choice_bad.md"
# European Excel: ';' between fields and a byte-order mark.
printf '\xEF\xBB\xBFsubject;q1;q2\r\nana;7;1\r\nrui;6;2\r\n' >"$tmp/votes_7_excel.csv"
"$campelo" survey report "$tmp/votes_7_excel.csv" --scale 1..7 --control none --bootstrap 100 --format md >"$tmp/seven_excel.md"
check "survey reads a ';' export with a byte-order mark as the comma one" cmp -s "$tmp/seven.md" "$tmp/seven_excel.md"
expect_error "survey vote outside --scale" "vote 11 is outside 1..7" "$tmp/survey_bad7" -- survey report "$tmp/votes_bad.csv" --scale 1..7 --report "$tmp/survey_bad7"
expect_error "survey --columns of an absent header" "no column has that header" "$tmp/survey_badcol" -- survey report "$tmp/votes_long.csv" --columns vote=score --report "$tmp/survey_badcol"
# Decimals are not question numbers, a mapped column must exist, a control pair is two
# questions, and a seed is a whole number that fits.
printf 'subject,q1,5.9\nana,7,1\nrui,6,2\n' >"$tmp/votes_decimal.csv"
"$campelo" survey report "$tmp/votes_decimal.csv" --scale 1..7 --control none --bootstrap 100 --format json >"$tmp/decimal.json" 2>"$tmp/decimal.err"
check "survey: a '5.9' header is no question (only q1 read)" python3 -c "
import json; r = json.load(open('$tmp/decimal.json')); assert [q['question'] for q in r['questions']] == [1], r['questions']"
check "survey: the '5.9' column is named as ignored" grep -qF "ignored column '5.9'" "$tmp/decimal.err"
printf 'subject,question,vote\nana,q5.2,6\n' >"$tmp/votes_long_decimal.csv"
expect_error "survey long question q5.2" "'q5.2' is not a question" "$tmp/survey_q52" -- survey report "$tmp/votes_long_decimal.csv" --scale 0..10 --report "$tmp/survey_q52"
expect_error "survey --columns q3=#999" "--columns q3=#999: the file has columns #1..#3" "$tmp/survey_c999" -- survey report "$tmp/votes_7.csv" --scale 1..7 --columns 'q3=#999' --report "$tmp/survey_c999"
expect_error "survey --columns q3=absent" "--columns q3=absent: no column has that header" "$tmp/survey_cabs" -- survey report "$tmp/votes_7.csv" --scale 1..7 --columns q3=absent --report "$tmp/survey_cabs"
expect_error "survey --control 2,2" "not Q2 twice" "$tmp/survey_c22" -- survey report "$tmp/votes_7.csv" --scale 1..7 --control 2,2 --report "$tmp/survey_c22"
for seed in -5 18446744073709551616 1e3; do
  expect_error "survey --seed $seed" "a seed is a whole number from 0 to 18446744073709551615, not '$seed'" "$tmp/survey_seed" -- survey report "$tmp/votes_7.csv" --scale 1..7 --seed "$seed" --report "$tmp/survey_seed"
done
expect_error "calibrate light-accuracy --seed -1" "a seed is a whole number" "$tmp/never_accuracy" -- calibrate light-accuracy --seed -1
if [ -f "$shared/data/survey/votes.csv" ]; then
  s="$shared/data/survey"
  "$campelo" survey report "$s/votes.csv" --questions "$s/questions.csv" --published "$s/published_tables.csv" \
    --published-subjects "$s/published_subject_means.csv" --bootstrap 500 --format json --out "$tmp/survey" >"$tmp/survey.json"
  check "survey json" grep -q '"published_class_reproduced": 28' "$tmp/survey.json"
  for f in questions.csv subjects.csv rules.csv report.md report.json questions.tex question_means.png question_means.svg votes_heatmap.png votes_heatmap.svg; do
    check "survey writes $f" test -s "$tmp/survey/$f"
  done
  "$campelo" survey report "$s/votes.csv" --questions "$s/questions.csv" --bootstrap 100 -o "$tmp/survey_o.json" >/dev/null
  check "survey -o x.json writes the JSON report" grep -q '"questions"' "$tmp/survey_o.json"
  "$campelo" survey report "$s/votes.csv" --questions "$s/questions.csv" --bootstrap 100 -o "$tmp/survey_o.tex" >/dev/null
  check "survey -o x.tex writes LaTeX" grep -q 'tabular' "$tmp/survey_o.tex"
fi

# Calibrate: bad guides fail clearly and write no report.
printf '{"guides": [{"shadow": [1, 2], "object": [1, 2]}, {"shadow": [5, 6], "object": [7, 9]}]}' >"$tmp/zero.json"
expect_error "zero-length guide" "guide 0 has zero length" "$tmp/cal_bad" -- calibrate light "$tmp/zero.json" --report "$tmp/cal_bad"
printf '{"guides": [{"shadow": [1, 2], "object": [3, 4]}]}' >"$tmp/one.json"
expect_error "one guide" "needs at least 2 guides" "$tmp/cal_one" -- calibrate light "$tmp/one.json" --report "$tmp/cal_one"
printf 'shadow_x,shadow_y,object_x,object_y\n10,100,20,40\n200,300,210,240\n400,500,411,440\n' >"$tmp/guides.csv"
"$campelo" calibrate light "$tmp/guides.csv" --json --report "$tmp/cal_csv" >"$tmp/light.json"
check "calibrate light json" grep -q '"azimuth_deg"' "$tmp/light.json"
check "calibrate light report" test -s "$tmp/cal_csv/guides.png"
check "calibrate light summary" test -s "$tmp/cal_csv/summary.md"
"$campelo" calibrate light-accuracy --trials 50 --json >"$tmp/acc.json"
check "light accuracy" grep -q '"ci95_coverage"' "$tmp/acc.json"
if [ -f "$shared/scans/02_veronese_allegory_victory_pen_bistre_white_on_grey_blue.png" ]; then
  scan="$shared/scans/02_veronese_allegory_victory_pen_bistre_white_on_grey_blue.png"
  "$campelo" calibrate fit "$scan" --guides "$(dirname "$0")/../docs/calibration/veronese_guides.svg" -o "$tmp/fitted.json" --report "$tmp/cal_fit" >/dev/null
  check "calibrate fit style" test -s "$tmp/fitted.json"
  for f in summary.md result.json line_histogram.png line_histogram.svg line_histogram.csv line_widths.csv guides.png guides.csv tones.csv preview.png; do
    check "calibrate fit writes $f" test -s "$tmp/cal_fit/$f"
  done
  "$campelo" render --size 96x96 --style "$tmp/fitted.json" -o "$tmp/fitted.png" >/dev/null
  check "render with the fitted style" test -s "$tmp/fitted.png"
fi

# calibrate match: a drawing (here a render) matched by rendering the built-in scene; bad input
# fails, names the problem and writes neither the style nor the report.
"$campelo" render --size 96x96 -o "$tmp/match_drawing.png" >/dev/null
match_mesh="$tmp/match_mesh.obj"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' >"$match_mesh"
"$campelo" calibrate match "$tmp/match_drawing.png" "$match_mesh" --rect 8,8,80,80 --budget 6 --height 64 -o "$tmp/matched.json" --report "$tmp/match_report" >"$tmp/match_log" 2>&1
check "calibrate match exits 0" test $? -eq 0
check "calibrate match writes the style" test -s "$tmp/matched.json"
check "calibrate match summary says how it ended" grep -q "^match: " "$tmp/match_log"
for f in contact_sheet.png convergence.png convergence.csv profile.csv style_diff.csv result.json summary.md; do
  check "calibrate match writes $f" test -s "$tmp/match_report/$f"
done
"$campelo" calibrate match "$tmp/match_drawing.png" "$match_mesh" --rect 8,8,80,80 --scan "$tmp/default.png" --rect 20,10,160,130 --budget 4 --size 48 --json -o "$tmp/matched2.json" >"$tmp/match2.json" 2>/dev/null
check "calibrate match of two sheets" grep -q '"termination"' "$tmp/match2.json"
"$campelo" render --size 64x64 --style "$tmp/matched.json" -o "$tmp/matched.png" >/dev/null
check "render with the matched style" test -s "$tmp/matched.png"
# Repeatable options take one value per use: options before, between or after the positionals.
"$campelo" calibrate match "$tmp/match_drawing.png" --rect 8,8,80,80 "$match_mesh" --budget 3 --height 64 -o "$tmp/matched3.json" >"$tmp/match3_log" 2>&1
check "calibrate match: --rect before the mesh" test -s "$tmp/matched3.json"
"$campelo" evaluate profile --rect 0,0,64,64 --paper 0,0,8,8 "$tmp/seed7.png" --json >"$tmp/profile_before.json"
check "evaluate profile: --rect before the image" grep -q '"figure_pixels"' "$tmp/profile_before.json"
"$campelo" calibrate match --rect 8,8,80,80 --budget 3 --height 64 "$tmp/match_drawing.png" "$match_mesh" -o "$tmp/matched4.json" >/dev/null 2>&1
check "calibrate match: options before both positionals" test -s "$tmp/matched4.json"
expect_error "match rect outside" "leaves the 96x96 image" "$tmp/never_match.json" -- calibrate match "$tmp/match_drawing.png" "$match_mesh" --rect 50,50,90,90 -o "$tmp/never_match.json"
expect_error "match empty polygon" "no area" "$tmp/never_match.json" -- calibrate match "$tmp/match_drawing.png" "$match_mesh" --polygon 1,1,2,2,3,3 -o "$tmp/never_match.json"
expect_error "match unknown key" "'wash.nonsense' is not a style key" "$tmp/never_match.json" -- calibrate match "$tmp/match_drawing.png" "$match_mesh" --keys wash.depth,wash.nonsense -o "$tmp/never_match.json"
expect_error "match budget 0" "budget must be at least 2" "$tmp/never_match.json" -- calibrate match "$tmp/match_drawing.png" "$match_mesh" --budget 0 -o "$tmp/never_match.json"
expect_error "match report on bad input" "budget must be at least 2" "$tmp/never_report" -- calibrate match "$tmp/match_drawing.png" "$match_mesh" --budget 1 -o "$tmp/never_match.json" --report "$tmp/never_report"
expect_error "match two rects for one scan" "--rect: given 2 times for 1 scans" "$tmp/never_match.json" -- calibrate match "$tmp/match_drawing.png" "$match_mesh" --rect 0,0,10,10 --rect 0,0,10,10 -o "$tmp/never_match.json"
expect_error "match bad method" "is not bobyqa, neldermead or subplex" "$tmp/never_match.json" -- calibrate match "$tmp/match_drawing.png" "$match_mesh" --method simplex -o "$tmp/never_match.json"

# One render against one drawing, no pairs file: the same scores as the pairs file that says it.
"$campelo" render --size 200x160 -o "$tmp/one_render.png" --passes "$tmp/one_passes" -q
"$campelo" render --size 240x200 --azimuth 30 -o "$tmp/one_drawing.png" -q
"$campelo" evaluate "$tmp/one_render.png" "$tmp/one_drawing.png" --rect 20,20,200,160 --render-mask "$tmp/one_passes/mask.png" --json >"$tmp/one.json"
check "evaluate RENDER DRAWING exits 0" test $? -eq 0
printf '{"pairs": [{"name": "p", "render": {"image": "one_render.png", "mask": "one_passes/mask.png", "paper": "outside"}, "drawing": {"image": "one_drawing.png", "rect": [20, 20, 200, 160]}}]}' >"$tmp/one_pairs.json"
"$campelo" evaluate "$tmp/one_pairs.json" --json >"$tmp/one_file.json"
check "evaluate RENDER DRAWING scores as its pairs file" python3 -c "
import json
a, b = json.load(open('$tmp/one.json')), json.load(open('$tmp/one_file.json'))
sa, sb = a['pairs'][0], b['pairs'][0]
assert all(abs(sa[k] - sb[k]) < 1e-9 for k in ('overall_score', 'lines_score', 'illumination_score', 'drawing_likeness')), (sa, sb)"
"$campelo" evaluate --rect 20,20,200,160 "$tmp/one_render.png" "$tmp/one_drawing.png" --render-mask "$tmp/one_passes/mask.png" --json >"$tmp/one_before.json"
check "evaluate RENDER DRAWING with --rect first" cmp -s "$tmp/one.json" "$tmp/one_before.json"
expect_error "evaluate --rect with a pairs file" "describe RENDER DRAWING" "$tmp/never_eval.md" -- evaluate "$tmp/one_pairs.json" --rect 1,1,5,5 -o "$tmp/never_eval.md"
expect_error "evaluate RENDER of a missing DRAWING" "no_such.png" "$tmp/never_eval.md" -- evaluate "$tmp/one_render.png" "$tmp/no_such.png" -o "$tmp/never_eval.md"
# Hostile inputs (hardening): each exits 2 naming the file and the problem, within the timeout.
hostile() {  # hostile NAME NEEDLE ARGS...: expect_error for a command with no output path
  local name=$1 needle=$2
  shift 2
  expect_error "$name" "$needle" "$tmp/never_hostile" -- "$@"
}
python3 - "$tmp" <<'PY'
import struct, sys, zlib
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
png = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', 20000, 20000, 8, 2, 0, 0, 0))
png += chunk(b'IDAT', zlib.compress(b'\x00' * 100)) + chunk(b'IEND', b'')
open(sys.argv[1] + '/bomb.png', 'wb').write(png)
PY
hostile "a 69-byte PNG claiming 20000x20000" "more than the limit of 150.0 Mpx (raise it with --max-image-mpx)" evaluate profile "$tmp/bomb.png"
# Header bombs inside the pixel limit, and a JPEG cut short: refused before any pixel is
# allocated (the 12000² PNG took 1.8 GB before "not enough image data"; the TIFF asked 9.2 GB;
# the cut JPEG was read with grey for its missing rows).
python3 - "$tmp" <<'PY'
import struct, sys, zlib
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
png = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', 12000, 12000, 8, 2, 0, 0, 0))
open(sys.argv[1] + '/bomb12k.png', 'wb').write(png + chunk(b'IDAT', zlib.compress(b'\x00' * 10)) + chunk(b'IEND', b''))
tags = [(256, 3, 12000), (257, 3, 12000), (258, 3, 8), (259, 3, 1), (262, 3, 1), (273, 4, 8),
        (277, 3, 16), (278, 3, 12000), (279, 4, 100), (284, 3, 1)]
ifd = struct.pack('<H', len(tags)) + b''.join(
    struct.pack('<HHI', t, k, 1) + (struct.pack('<HH', v, 0) if k == 3 else struct.pack('<I', v)) for t, k, v in tags)
open(sys.argv[1] + '/bomb16.tif', 'wb').write(b'II*\x00' + struct.pack('<I', 8) + ifd + struct.pack('<I', 0))
PY
hostile "a 68-byte PNG claiming 12000x12000" "the file holds 68 bytes, more than any compression packs into it" evaluate profile "$tmp/bomb12k.png"
hostile "a 134-byte TIFF claiming 12000² × 16 channels" "with 16 channels = 9.2 GB as floats, more than the limit of 2.4 GB" evaluate profile "$tmp/bomb16.tif"
"$campelo" render --size 160x120 -o "$tmp/whole.jpg" -q
size=$(stat -c %s "$tmp/whole.jpg")
head -c $((size / 3)) "$tmp/whole.jpg" >"$tmp/cut.jpg"
hostile "a JPEG cut to a third" "the JPEG stops before its end-of-image marker" evaluate profile "$tmp/cut.jpg"
head -c $((size - 2)) "$tmp/whole.jpg" >"$tmp/cut2.jpg"
hostile "a JPEG without its last two bytes" "the JPEG stops before its end-of-image marker" evaluate profile "$tmp/cut2.jpg"
{ cat "$tmp/whole.jpg"; printf 'trailing data a camera appended'; } >"$tmp/appended.jpg"
"$campelo" evaluate profile "$tmp/appended.jpg" --json >/dev/null 2>&1
check "a whole JPEG with data after its end marker is read" test $? -eq 0
# A glTF's external buffers come only from beside it (/etc/passwd was read and its size shown).
mkdir -p "$tmp/gltf_dir" && printf 'x%.0s' $(seq 64) >"$tmp/outside.bin"
for uri in ../../../../../../../../etc/passwd ../outside.bin; do
  printf '{"asset": {"version": "2.0"}, "buffers": [{"uri": "%s", "byteLength": 36}], "meshes": [], "nodes": [], "scenes": [{"nodes": []}]}' "$uri" >"$tmp/gltf_dir/escape.gltf"
  hostile "a glTF buffer at $uri" "lies outside the glTF file's folder" info "$tmp/gltf_dir/escape.gltf"
done
# Bad input or environment is never an internal error (exit 3): a file name that is not UTF-8
# in JSON output, a batch output crossing a file, a folder where a notebook goes; a read-only
# mount is the machine's (exit 1).
"$campelo" render --size 32 -o "$tmp/plain.png" -q
cp "$tmp/plain.png" "$tmp/$(printf 'name\xfe.png')"
hostile "profile --json of a non-UTF-8 file name" "is not UTF-8 cannot go into JSON output" evaluate profile "$tmp/$(printf 'name\xfe.png')" --json
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$tmp/$(printf 'tri\xff.obj')"
hostile "info --json of a non-UTF-8 file name" "is not UTF-8 cannot go into JSON output" info "$tmp/$(printf 'tri\xff.obj')" --json
mkdir -p "$tmp/cross" && touch "$tmp/cross/afile" && cp "$tmp/$(printf 'tri\xff.obj')" "$tmp/cross/"
printf '{"output": "afile/{mesh}.png", "size": 16, "meshes": [{"name": "s"}]}' >"$tmp/cross/m.json"
hostile "a batch output crossing a file" "afile: Not a directory" batch "$tmp/cross/m.json" -q
odd="$tmp/$(printf 'folder\xff')" && mkdir -p "$odd" && printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$odd/tri.obj"
printf '{"output": "o_{mesh}.png", "size": 16, "meshes": ["tri.obj"]}' >"$odd/u.json"
hostile "a batch in a non-UTF-8 folder" "is not UTF-8 (the index, JSON, cannot name it)" batch "$odd/u.json" -q
check "the non-UTF-8 batch rendered nothing" test ! -e "$odd/o_tri.png"
mkdir -p "$tmp/ro"
if [ "$(id -u)" = 0 ] && mount -t tmpfs -o ro,size=64k campelo-ro "$tmp/ro" 2>/dev/null; then
  timeout 20 "$campelo" render --size 32 --passes "$tmp/ro/passes" -o "$tmp/plain2.png" -q 2>"$tmp/ro_err"
  rc=$?
  check "--passes on a read-only mount: exit 1, got $rc" test $rc -eq 1
  check "--passes on a read-only mount: the reason" grep -q "Read-only file system" "$tmp/ro_err"
  umount "$tmp/ro"
fi
# Messages say what is wrong with the number (a PLY index 1.5 was "index 1 out of range", an STL
# 1e39 "not a number").
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar float vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n' >"$tmp/half.ply"
hostile "a PLY index of 1.5" "vertex index 1.5 is not a whole number" info "$tmp/half.ply"
printf 'solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1e39 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n' >"$tmp/big.stl"
hostile "an STL coordinate of 1e39" "'1e39' is beyond a float's range" info "$tmp/big.stl"
# Instancing bombs: a glTF whose node DAG instances one cube 10^5 times (under 1 kB; info took
# over 60 s, the weld quadratic in coincident copies) now loads in seconds; 10^9 instances are
# refused by the triangle limit before anything is built (it was bad_alloc, exit 3).
python3 - "$tmp" <<'PY'
import base64, json, struct, sys
cube = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
tris = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1), (2, 3, 7), (2, 7, 6), (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]
data = b"".join(struct.pack("<3f", *v) for v in cube) + b"".join(struct.pack("<3H", *t) for t in tris)
for levels in (5, 9):
    nodes = [{"mesh": 0}] + [{"children": [k] * 10} for k in range(levels)]
    doc = {"asset": {"version": "2.0"}, "scenes": [{"nodes": [levels]}], "nodes": nodes,
           "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
           "buffers": [{"byteLength": len(data), "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
           "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 96}, {"buffer": 0, "byteOffset": 96, "byteLength": 72}],
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 1]},
                         {"bufferView": 1, "componentType": 5123, "count": 36, "type": "SCALAR"}]}
    json.dump(doc, open(f"{sys.argv[1]}/dag{levels}.gltf", "w"))
PY
start=$(date +%s)
timeout 60 "$campelo" info "$tmp/dag5.gltf" >"$tmp/dag5.txt" 2>&1
rc=$?
check "a glTF instancing a cube 10^5 times loads (rc $rc, $(( $(date +%s) - start )) s)" test $rc -eq 0 -a $(( $(date +%s) - start )) -lt 20
start=$(date +%s)
timeout 60 "$campelo" render "$tmp/dag5.gltf" --size 64 -o "$tmp/dag5.png" -q
rc=$?
check "the 10^5 coincident cubes render at 64² (rc $rc, $(( $(date +%s) - start )) s)" test $rc -eq 0 -a $(( $(date +%s) - start )) -lt 20
check "the 10^5 coincident cubes weld to one cube" grep -q "triangles *12$" "$tmp/dag5.txt"
hostile "a glTF instancing a cube 10^9 times" "12000.0 million triangles, more than the limit of 100.0 million" info "$tmp/dag9.gltf"
printf 'v 2 2 2\nv 2 2 2\nv 2 2 2\nf 1 2 3\n' >"$tmp/point.obj"
hostile "all vertices at one point" "the mesh has no extent" render "$tmp/point.obj" -o "$tmp/none.png"
printf 'v 0 0 0\nv 1e19 0 0\nv 0 1 0\nf 1 2 3\n' >"$tmp/huge.obj"
hostile "a coordinate of 1e19" "coordinates must lie within ±1e9" render "$tmp/huge.obj" -o "$tmp/none.png"
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n' >"$tmp/trail.ply"
hostile "PLY data after the declared elements" "data after the last declared element" info "$tmp/trail.ply"
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list float int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\ninf 0 1 2\n' >"$tmp/inf.ply"
hostile "PLY list length inf" "invalid list length inf" info "$tmp/inf.ply"
printf 'ply\nformat ascii 1.0\nelement junk 1099511627776\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >"$tmp/junk.ply"
timeout 20 "$campelo" info "$tmp/junk.ply" >"$tmp/junk.txt" 2>&1
check "a PLY element of 2^40 rows without properties reads at once" grep -q "triangles *1" "$tmp/junk.txt"
: >"$tmp/empty_script.txt"
hostile "tune with an empty script" "the script has no commands" tune --script "$tmp/empty_script.txt" --size 32
hostile "tune with a folder as script" "is a directory" tune --script "$tmp" --size 32
hostile "tune --size 100000" "--size" tune --size 100000
printf 'size 8192x8192\nscreenshot %s\nquit\n' "$tmp/never_tune.png" >"$tmp/big_tune.txt"
expect_error "a tune script's size past the render limit" "more than the render limit of 4.0 Mpx" "$tmp/never_tune.png" -- --max-render-mpx 4 tune --script "$tmp/big_tune.txt" --size 32
printf 'orbit 10 0\nsize axb\n' >"$tmp/bad_script.txt"
hostile "a bad tune script fails before the window" "tune command 'size axb'" tune --script "$tmp/bad_script.txt" --size 32
hostile "mesh subdivide into a folder" "is a folder; an output file was expected" mesh subdivide "$match_mesh" "$tmp"
hostile "light accuracy with no trials" "--trials must be 1..1000000" calibrate light-accuracy --trials 0
printf 'shadow_x,shadow_y,object_x,object_y\n0,0,10,10\n5,0,15,11\n10,10,20,30\n' >"$tmp/ok_guides.csv"
hostile "light noise 1e-308" "--noise" calibrate light "$tmp/ok_guides.csv" --noise 1e-308
printf '{"guides": [{"shadow": [0, 0], "object": [1e308, 1e308]}, {"shadow": [-1e308, 0], "object": [1e308, 0]}]}' >"$tmp/big_guides.json"
hostile "guides of 1e308" "big_guides.json" calibrate light "$tmp/big_guides.json"
hostile "a bootstrap of 2e9" "--bootstrap" survey report "$tmp/none.csv" --questions "$tmp/none.csv" --bootstrap 2000000000
for weld in nan 0.5 1e30; do
  expect_error "render --weld $weld" "--weld: the tolerance" "$tmp/never_weld.png" -- render "$shared/models/stanford-bunny.obj" --weld "$weld" -o "$tmp/never_weld.png"
done
hostile "survey --scale reversed" "--scale must be LO..HI" survey report "$tmp/votes_7.csv" --scale 7..1
hostile "survey --scale not a range" "is not LO..HI" survey report "$tmp/votes_7.csv" --scale abc
hostile "survey --columns without =" "is not ROLE=HEADER" survey report "$tmp/votes_7.csv" --columns subject

# Output paths are checked before the work: nothing is written when one is wrong.
mkdir -p "$tmp/adir.png"
: >"$tmp/afile"
expect_error "render -o a folder with passes" "is a folder; an output file was expected" "$tmp/never_passes" -- render --size 32x32 --passes "$tmp/never_passes" -o "$tmp/adir.png"
expect_error "render --passes a file" "is a file; an output folder was expected" "$tmp/never.png" -- render --size 32x32 --passes "$tmp/afile" -o "$tmp/never.png"
# Without guides the fit says it kept the light, and which keys it did not measure.
"$campelo" calibrate fit "$tmp/default.png" -o "$tmp/fit_noguides.json" --report "$tmp/fit_noguides" >"$tmp/fit_noguides.txt"
check "calibrate fit without guides says the light was kept" grep -q "light not fitted: no guides; kept light.direction" "$tmp/fit_noguides.txt"
check "calibrate fit's summary lists the keys kept at the preset" grep -q "Kept at the campelo preset: .*hatching" "$tmp/fit_noguides/summary.md"
expect_error "fit with --report a file" "is a file; an output folder was expected" "$tmp/never_fit.json" -- calibrate fit "$tmp/default.png" -o "$tmp/never_fit.json" --report "$tmp/afile"
expect_error "evaluate --out inside a file" "afile is a file, not a folder" "$tmp/never_ev" -- evaluate "$tmp/pairs_bad.json" --out "$tmp/afile/x"

# Evaluate: a pairs file with a rect outside the image fails and writes nothing; a good one writes all.
"$campelo" render --size 128x128 -o "$tmp/ev_render.png" >/dev/null
printf '{"pairs": [{"name": "bad", "render": {"image": "ev_render.png", "rect": [100, 100, 60, 60]}, "drawing": {"image": "ev_render.png"}}]}' >"$tmp/pairs_bad.json"
expect_error "evaluate rect outside" "leaves the 128x128 image" "$tmp/ev_bad" -- evaluate "$tmp/pairs_bad.json" --out "$tmp/ev_bad"
printf '{"pairs": [{"name": "self", "characteristic": "lines", "render": {"image": "ev_render.png"}, "drawing": {"image": "ev_render.png", "polygon": [[0,0],[128,0],[128,128]]}}]}' >"$tmp/pairs.json"
"$campelo" evaluate "$tmp/pairs.json" --json --out "$tmp/ev" >"$tmp/ev.json"
check "evaluate json" grep -q '"lines_score"' "$tmp/ev.json"
for f in results.json scores.csv scores.md contact_sheet.png; do check "evaluate writes $f" test -s "$tmp/ev/$f"; done

# One flag convention everywhere: --report DIR (with --out as its alias), -o FILE the main
# output (never a folder), --size N meaning N×N, --preset checked in every subcommand.
"$campelo" evaluate "$tmp/pairs.json" --report "$tmp/ev_report" -o "$tmp/scores.json" >/dev/null
check "evaluate --report writes the folder" test -s "$tmp/ev_report/results.json"
check "evaluate -o x.json writes JSON scores" grep -q '"lines_score"' "$tmp/scores.json"
"$campelo" evaluate "$tmp/pairs.json" -o "$tmp/scores.md" >/dev/null
check "evaluate -o x.md writes Markdown" grep -q '^|' "$tmp/scores.md"
expect_error "evaluate -o a folder" "is a folder; -o names a file" "$tmp/never_ev2" -- evaluate "$tmp/pairs.json" -o "$tmp/adir.png" --report "$tmp/never_ev2"
expect_error "tune with an unknown preset" "--preset" "$tmp/never_tune.json" -- tune --preset nope --script /dev/null --save-style "$tmp/never_tune.json"
expect_error "bench with an unknown preset" "--preset" "$tmp/never_bench" -- bench --preset nope
# --view auto turns a slab seen flat-on to a three-quarter view; --view front keeps it.
printf 'v -1 -1 -0.03\nv 1 -1 -0.03\nv 1 1 -0.03\nv -1 1 -0.03\nv -1 -1 0.03\nv 1 -1 0.03\nv 1 1 0.03\nv -1 1 0.03\nf 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n' >"$tmp/slab.obj"
"$campelo" render "$tmp/slab.obj" --size 64 -o "$tmp/slab.png" >"$tmp/slab_log"
check "--view auto turns a flat-on slab" grep -q "view: azimuth 45" "$tmp/slab_log"
"$campelo" render "$tmp/slab.obj" --size 64 --view front -o "$tmp/slab_front.png" >"$tmp/slab_log2"
check "--view front keeps the front" test -z "$(grep 'view: azimuth' "$tmp/slab_log2")"
"$campelo" render --size 40 -o "$tmp/square.png" >/dev/null
check "render --size N is N×N" grep -q ' 40 x   40,' <(oiiotool --info "$tmp/square.png")
# --reference draws every stage in its plain form: the same file, byte for byte, in a tile too.
"$campelo" render --size 512 -q -o "$tmp/fast.png"
"$campelo" render --size 512 -q --reference -o "$tmp/reference.png"
check "render --reference equals the default render" cmp -s "$tmp/fast.png" "$tmp/reference.png"
"$campelo" render --size 600x400 --tile 256 -q -o "$tmp/fast_tiled.png"
"$campelo" render --size 600x400 --tile 256 -q --reference -o "$tmp/reference_tiled.png"
check "render --reference equals it in tiles" cmp -s "$tmp/fast_tiled.png" "$tmp/reference_tiled.png"
# The presets' old names still work.
"$campelo" render --size 48 -q --preset paper -o "$tmp/old_name.png"
"$campelo" render --size 48 -q --preset section3 -o "$tmp/new_name.png"
check "--preset paper is section3" cmp -s "$tmp/old_name.png" "$tmp/new_name.png"

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
