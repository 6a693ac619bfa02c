#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/) with clang, AddressSanitizer and UBSan, and runs each
# for a bounded time on a seed corpus made of real files (shared models, scans' formats, the
# repository's own examples) and small hand-made cases. Any crash, hang (> 20 s on one input),
# leak or memory blow-up (> 2 GB) fails, with the reproducer saved under build-fuzz/artifacts/.
# Each run is seeded (-seed=1) and bounded by a number of inputs as well as by time, so a faster
# machine retraces exactly the inputs a slower one tried and a CI run is reproducible.
# Usage: scripts/fuzz.sh [SECONDS_EACH (20)] [SHARED_DIR (../shared)]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
shared=${2:-../shared}
build=build-fuzz
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCAMPELO_FUZZ=ON \
  -DCMAKE_CXX_COMPILER=clang++ -DBUILD_TESTING=OFF >/dev/null
ninja -C "$build" >/dev/null  # the libraries and the harnesses only (CAMPELO_FUZZ)

corpus=$build/corpus
rm -rf "$corpus" && mkdir -p "$build/artifacts"
seed() {  # seed NAME FILE... : copies the first 64 kB of each file into NAME's corpus
  local name=$1
  shift
  mkdir -p "$corpus/$name"
  for f in "$@"; do [ -f "$f" ] && head -c 65536 "$f" >"$corpus/$name/$(basename "$f")"; done
  return 0
}
mkdir -p "$build/seeds"
s=$build/seeds
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >"$s/a.ply"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf -3 -2 -1\n' >"$s/a.obj"
# A stray far vertex no face uses (it aborted the ray tracer at 1e38).
printf 'v 1e38 0 0\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 2 3 4\n' >"$s/stray.obj"
printf 'solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n' >"$s/a.stl"
printf '{"preset": "paper", "wash": {"depth": 0.5}, "light": {"direction": [-1, 1, 1]}}' >"$s/style.json"
printf '{"guides": [{"shadow": [10, 10], "object": [40, 50]}, {"shadow": [100, 20], "object": [130, 60]}], "sizes": []}' >"$s/guides.json"
printf 'shadow_x,shadow_y,object_x,object_y\n0,0,10,10\n5,0,15,11\n' >"$s/guides.csv"
printf '{"pairs": [{"name": "a", "render": {"image": "r.png", "rect": [0, 0, 10, 10]}, "drawing": {"image": "d.png", "polygon": [[0, 0], [5, 0], [0, 5]], "paper": "outside"}}]}' >"$s/pairs.json"
printf '{"regions": [{"label": "paper", "rect": [0, 0, 10, 10]}, {"label": "darkest", "polygon": [[1, 1], [5, 1], [1, 5]]}]}' >"$s/regions.json"
printf 'subject,q1,q2\na,5,7\nb,,10\n' >"$s/votes.csv"
printf 'P6\n4 4\n255\n%s' "$(head -c 48 /dev/zero | tr '\0' 'a')" >"$s/a.ppm"
seed mesh_ply "$s/a.ply" "$shared/models/igea.ply"
seed mesh_obj "$s/a.obj" "$s/stray.obj" "$shared/models/nefertiti.obj"
seed mesh_stl "$s/a.stl"
python3 - "$s/a.glb" <<'PY'  # one triangle, 16-bit indices, a node with a translation
import json, struct, sys
doc = {"asset": {"version": "2.0"}, "buffers": [{"byteLength": 44}],
       "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                       {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
       "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                     {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
       "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
       "nodes": [{"mesh": 0, "translation": [1, 0, 0]}], "scenes": [{"nodes": [0]}]}
text = json.dumps(doc).encode()
text += b" " * (-len(text) % 4)
binary = struct.pack("<9f3H2x", 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 2)
out = (b"glTF" + struct.pack("<II", 2, 28 + len(text) + len(binary)) + struct.pack("<I", len(text)) +
       b"JSON" + text + struct.pack("<I", len(binary)) + b"BIN\0" + binary)
open(sys.argv[1], "wb").write(out)
PY
seed mesh_glb "$s/a.glb"
seed style_json "$s/style.json" docs/calibration/veronese_style.json
seed guides_json "$s/guides.json"
seed guides_csv "$s/guides.csv"
seed guides_svg docs/calibration/veronese_guides.svg
seed pairs_json "$s/pairs.json"
seed regions_json "$s/regions.json"
seed votes_csv "$s/votes.csv" "$shared/data/survey/votes.csv"
seed published_csv "$shared/data/survey/published_tables.csv"
# A question number that does not fit an int (a fuzzer find, kept as a regression seed).
seed published_csv fuzz/seeds/published_question_2e112.csv
seed published_subjects_csv "$shared/data/survey/published_subject_means.csv" "$s/votes.csv"
seed image_png docs/gallery/survey_question_means.png tests/golden/paper_256.png
seed image_ppm "$s/a.ppm"
seed style_json docs/examples/style.json
seed guides_json docs/examples/guides.json
seed guides_csv docs/examples/guides.csv
seed regions_json docs/examples/regions.json
seed pairs_json docs/examples/pairs.json
printf 'subject,question,vote\nana,1,4\nana,q2,8\n' >"$s/long.csv"
printf 'Timestamp,subject,Q1. lines,Question 2\nt,ana,4,8\n' >"$s/form.csv"
seed votes_csv "$s/long.csv" "$s/form.csv"
printf '{"thresholds": {"low": 4.5, "high": 6}, "scale": [0, 10], "counts": {"x": 1}, "questions": [], "subjects": [], "reliability": {}}' >"$s/report.json"
seed survey_report_json "$s/report.json"
printf 'orbit 10 -5\nzoom 1.25\nlight 135 40\nset shading.ambient_brightness 0.5\nset pen.enabled 0\nsize 64x48\nsave out.json\nscreenshot out.png\nreset\nquit\n' >"$s/script.txt"
seed tune_script "$s/script.txt"
# Report folders' JSON as `campelo evaluate --out` and `campelo calibrate fit --report` wrote them.
seed evaluation_report_json fuzz/seeds/evaluation_results.json
seed calibration_report_json fuzz/seeds/calibration_result.json

export LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
failed=0
for bin in "$build"/fuzz/fuzz_*; do
  name=$(basename "$bin" | sed 's/^fuzz_//')
  mkdir -p "$corpus/$name"
  runs=20000
  case $name in image_*) runs=250 ;; mesh_ply | *_report_json) runs=5000 ;; esac  # OpenImageIO opens are slow
  if "$bin" "$corpus/$name" -seed=1 -runs=$runs -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 \
      -max_len=65536 -artifact_prefix="$build/artifacts/$name-" -print_final_stats=0 \
      >"$build/$name.log" 2>&1; then
    echo "fuzz $name: $(grep -aoE 'Done [0-9]+ runs' "$build/$name.log" | grep -oE '[0-9]+') inputs, $(grep -ao 'cov: [0-9]*' "$build/$name.log" | tail -1), no crash"
  else
    failed=1
    echo "FUZZ FAILURE: $name (reproducer under $build/artifacts/, log $build/$name.log)"
    grep -E "ERROR|SUMMARY|not an InputError|Test unit written" "$build/$name.log" | head -8
  fi
done
exit $failed
