#!/usr/bin/env bash
# `campelo batch` end to end: a manifest of two meshes (a GLB made here, the built-in scene) ×
# a view and a 4-frame turntable × two styles (a preset, a style file) = 20 jobs; run whole, then
# as 4 disjoint shards in parallel and merged (each job in the merged index once, every image
# valid); --resume re-renders only what a changed style touches; bad manifests and flags fail
# before any job runs (exit 2, nothing written).
# Usage: batch_test.sh CAMPELO
set -euo pipefail
campelo=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }

python3 - tetra.glb <<'PY'  # a tetrahedron, 8-bit indices, under a node with a rotation
import json, struct, sys
doc = {"asset": {"version": "2.0"}, "buffers": [{"byteLength": 60}],
       "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                       {"buffer": 0, "byteOffset": 48, "byteLength": 12}],
       "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
                     {"bufferView": 1, "componentType": 5121, "count": 12, "type": "SCALAR"}],
       "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
       "nodes": [{"mesh": 0, "rotation": [0, 0.3826834, 0, 0.9238795]}], "scenes": [{"nodes": [0]}]}
text = json.dumps(doc).encode()
text += b" " * (-len(text) % 4)
binary = struct.pack("<12f", 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1) + bytes([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3])
open(sys.argv[1], "wb").write(b"glTF" + struct.pack("<II", 2, 28 + len(text) + len(binary)) +
    struct.pack("<I", len(text)) + b"JSON" + text + struct.pack("<I", len(binary)) + b"BIN\0" + binary)
PY
"$campelo" info tetra.glb | grep -q "triangles           4" || fail "the GLB does not load as 4 triangles"
echo '{"preset": "campelo", "wash": {"depth": 0.5}}' > light_wash.json
cat > manifest.json <<'JSON'
{
  "output": "out/{mesh}/{style}/{view}_{frame}.png",
  "size": [96, 80],
  "meshes": [{"name": "tetra", "path": "tetra.glb"}, {"name": "scene"}],
  "styles": ["paper", {"name": "wash", "file": "light_wash.json"}],
  "views": [{"name": "front", "azimuth": 20, "elevation": 15},
            {"name": "turn", "turntable": {"frames": 4, "elevation": 10}, "video": "mp4", "fps": 4}]
}
JSON
check_index() {  # every job once, each output a valid 96×80 image with the SHA-256 recorded
  python3 - "$1" <<'PY'
import hashlib, json, subprocess, sys
index = json.load(open(sys.argv[1]))
jobs = sorted(j["job"] for j in index["jobs"])
assert jobs == list(range(20)), f"jobs listed: {jobs}"
for j in index["jobs"]:
    data = open(j["output"], "rb").read()
    assert hashlib.sha256(data).hexdigest() == j["output_sha256"], j["output"]
    info = subprocess.run(["oiiotool", "--info", j["output"]], capture_output=True, text=True).stdout
    assert "96 x   80" in info, (j["output"], info)
print(f"index: {len(jobs)} jobs, each once, images valid")
PY
}
"$campelo" batch manifest.json > whole.log
check_index index.json
grep -q "2 mesh(es) loaded" whole.log || fail "each mesh should be loaded once: $(tail -2 whole.log)"
# The turntables as videos (Debian's ffmpeg): one per mesh × style, 4 frames each.
for video in out/tetra/paper/turn_turntable.mp4 out/scene/wash/turn_turntable.mp4; do
  frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames \
    -of csv=p=0 "$video") || fail "$video: not a video"
  [[ $frames == 4 ]] || fail "$video has $frames frames, not 4"
done
[[ $(find out -name '*.mp4' | wc -l) == 4 ]] || fail "expected 4 videos: $(find out -name '*.mp4')"
mkdir whole && cp -r out whole/ && rm -rf out index.json

for i in 1 2 3 4; do "$campelo" batch manifest.json --shard "$i/4" -q > "shard$i.log" & done
wait
for i in 1 2 3 4; do [[ -f index.shard-$i-of-4.json ]] || fail "shard $i wrote no index"; done
"$campelo" batch manifest.json --shard 1/4 --merge > /dev/null
check_index index.json
# Shards render exactly what the whole run did.
diff -r -x '*.mp4' whole/out out > /dev/null || fail "sharded images differ from the whole run's"
[[ $(find out -name '*.mp4' | wc -l) == 4 ]] || fail "the merge made no videos"

# --jobs: the same, over 3 worker processes in one command.
rm -rf out index*.json
"$campelo" batch manifest.json --jobs 3 > jobs.log
check_index index.json
diff -r -x '*.mp4' whole/out out > /dev/null || fail "--jobs images differ from the whole run's"
[[ -z $(ls index.*part* 2> /dev/null) ]] || fail "--jobs left its workers' indexes: $(ls index.*)"

# --resume: nothing to do; then a changed style file re-renders its 10 jobs only.
"$campelo" batch manifest.json --resume | grep -q "0 rendered, 20 unchanged" || fail "resume redid work"
echo '{"preset": "campelo", "wash": {"depth": 0.3}}' > light_wash.json
"$campelo" batch manifest.json --resume | grep -q "10 rendered, 10 unchanged" || fail "resume after a style change"
rm out/scene/paper/front_000.png
"$campelo" batch manifest.json --resume | grep -q "1 rendered, 19 unchanged" || fail "resume after a lost output"

# Bad manifests and flags: exit 2 before any job, naming the problem, nothing written.
expect_error() {  # NEEDLE MANIFEST_TEXT [FLAGS...]
  local needle=$1 text=$2
  shift 2
  rm -rf bad && mkdir bad && cp tetra.glb bad/ && printf '%s' "$text" > bad/m.json
  local rc=0
  "$campelo" batch bad/m.json "$@" > bad.out 2>&1 || rc=$?
  [[ $rc == 2 ]] || fail "expected exit 2, got $rc for: $text $* ($(cat bad.out))"
  grep -q -- "$needle" bad.out || fail "message lacks '$needle': $(cat bad.out)"
  [[ -z $(ls bad | grep -v -e m.json -e tetra.glb) ]] || fail "wrote $(ls bad) for: $text"
}
ok='"output": "o_{mesh}_{style}.png", "meshes": ["tetra.glb"]'
expect_error "unknown key 'colour'" "{$ok, \"colour\": 1}"
expect_error "does not exist" '{"output": "o.png", "meshes": ["missing.ply"]}'
expect_error "1 ≤ I ≤ N" "{$ok}" --shard 5/4
expect_error "1 ≤ I ≤ N" "{$ok}" --shard 0/4
expect_error "for both jobs 0 and 1" '{"output": "o.png", "meshes": ["tetra.glb"], "styles": ["paper", "toon"]}'
expect_error "unknown preset" "{$ok, \"styles\": [\"nope\"]}"
expect_error "unknown field {colour}" '{"output": "o_{colour}.png", "meshes": ["tetra.glb"]}'
expect_error "frames" "{$ok, \"views\": [{\"name\": \"t\", \"turntable\": {\"frames\": 0}}]}"
expect_error "is a turntable's" "{$ok, \"views\": [{\"name\": \"t\", \"video\": \"mp4\"}]}"
expect_error "elevation" "{$ok, \"views\": [{\"name\": \"t\", \"elevation\": \"high\"}]}"
expect_error "must name an image" '{"output": "o.txt", "meshes": ["tetra.glb"]}'
expect_error "is missing" '{"output": "o.png"}'
expect_error "index is missing" "{$ok}" --shard 1/3 --merge
expect_error "--jobs must be" "{$ok}" --jobs 0
expect_error "render limit" "{$ok, \"size\": 16384}"
# --merge checks what the shards' indexes say: an output deleted or changed since, or an entry
# pointing elsewhere (/etc/passwd was copied into the index), is refused; and a second manifest
# in the folder does not take the first one's index.json.
rm -rf mg && mkdir mg && cp tetra.glb mg/ && printf '{"output": "o_{style}.png", "size": 32, "meshes": ["tetra.glb"], "styles": ["paper", "toon"]}' >mg/m.json
"$campelo" batch mg/m.json --shard 1/2 -q >/dev/null && "$campelo" batch mg/m.json --shard 2/2 -q >/dev/null || fail "shards of mg"
cp mg/o_paper.png mg/keep.png
printf 'x' >>mg/o_paper.png
rc=0; "$campelo" batch mg/m.json --shard 1/2 --merge >mg.out 2>&1 || rc=$?
[[ $rc == 2 ]] && grep -q "changed since its shard wrote it" mg.out || fail "a changed output merged: rc $rc $(cat mg.out)"
rm mg/o_paper.png
rc=0; "$campelo" batch mg/m.json --shard 1/2 --merge >mg.out 2>&1 || rc=$?
[[ $rc == 2 ]] && grep -q "output is missing" mg.out || fail "a deleted output merged: rc $rc $(cat mg.out)"
cp mg/keep.png mg/o_paper.png
python3 - mg/index.shard-1-of-2.json <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); d["jobs"][0]["output"] = "/etc/passwd"; json.dump(d, open(sys.argv[1], "w"))
PY
rc=0; "$campelo" batch mg/m.json --shard 1/2 --merge >mg.out 2>&1 || rc=$?
[[ $rc == 2 ]] && grep -q "not the manifest's" mg.out || fail "an entry at /etc/passwd merged: rc $rc $(cat mg.out)"
[[ ! -e mg/index.json ]] || fail "a refused merge wrote index.json"
"$campelo" batch mg/m.json --shard 1/2 -q >/dev/null && "$campelo" batch mg/m.json --shard 1/2 --merge -q >/dev/null || fail "a good merge"
python3 -c "import json,sys; assert json.load(open('mg/index.json'))['campelo_version']" || fail "no campelo_version in index.json"
cp mg/m.json mg/other.json
rc=0; "$campelo" batch mg/other.json -q >mg.out 2>&1 || rc=$?
[[ $rc == 2 ]] && grep -q "is the index of manifest 'm.json'" mg.out || fail "a second manifest took index.json: rc $rc $(cat mg.out)"
# An index of another campelo version: --resume renders again.
python3 - mg/index.json <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
for j in d["jobs"]: j["inputs"]["campelo_version"] = "0.0.1"
json.dump(d, open(sys.argv[1], "w"))
PY
"$campelo" batch mg/m.json --resume >mg.out 2>&1 || fail "resume after a version change: $(cat mg.out)"
grep -q "2 rendered, 0 unchanged" mg.out || fail "renders of another version were kept: $(cat mg.out)"
# One run per index at a time, and workers end with their batch: a second run of a running
# manifest is refused (the two collided: exit 3, "key 'summary' not found"), and killing the
# parent of --jobs 2 with SIGKILL leaves no worker rendering on.
rm -rf lk && mkdir lk && cp tetra.glb lk/ && printf '{"output": "o_{view}_{frame}.png", "size": 640, "meshes": ["tetra.glb"], "views": [{"name": "t", "turntable": {"frames": 40}}]}' >lk/m.json
"$campelo" batch lk/m.json --jobs 2 -q >/dev/null 2>&1 &
parent=$!
for _ in $(seq 100); do pgrep -f -- "--parent $parent" >/dev/null && break; sleep 0.05; done
pgrep -f -- "--parent $parent" >/dev/null || fail "no worker of --jobs 2 started"
rc=0; "$campelo" batch lk/m.json -q >lk.out 2>&1 || rc=$?
[[ $rc == 1 ]] && grep -q "another campelo batch is running on this index" lk.out || fail "a second run on a running index: rc $rc $(cat lk.out)"
kill -9 "$parent"; wait "$parent" 2>/dev/null || true
for _ in $(seq 100); do pgrep -f -- "--parent $parent" >/dev/null || break; sleep 0.05; done
pgrep -f -- "--parent $parent" >/dev/null && fail "workers outlived their killed batch"
sleep 0.2
[[ -z $(ls -a lk | grep '\.tmp') ]] || fail "killed workers left temporaries: $(ls -a lk)"
# Outputs and the index stay under the manifest's folder unless --allow-outside says otherwise.
expect_error "outside the manifest's folder" '{"output": "../escaped_{mesh}.png", "meshes": ["tetra.glb"]}'
expect_error "outside the manifest's folder" '{"output": "/tmp/escaped_{mesh}.png", "meshes": ["tetra.glb"]}'
expect_error "outside the manifest's folder" "{$ok, \"index\": \"../../escaped_index.json\"}"
[[ ! -e escaped_tetra.png && ! -e /tmp/escaped_tetra.png ]] || fail "an output escaped the manifest's folder"
rm -rf out_ok && mkdir out_ok && cp tetra.glb out_ok/ && printf '{"output": "../outside_{mesh}.png", "size": 32, "meshes": ["tetra.glb"]}' >out_ok/m.json
"$campelo" batch out_ok/m.json --allow-outside -q >/dev/null || fail "--allow-outside refused"
[[ -s outside_tetra.png ]] || fail "--allow-outside wrote nothing outside"
# A style drawn by example (a render stands in for the drawing's scan): a 3-frame turntable, each
# frame an image, the exemplar's crop in the style's hash; a crop leaving the scan fails first.
"$campelo" render --size 200x150 -o scan.png --quiet
cat >ex.json <<'JSON'
{"output": "ex/{view}_{frame}.png", "index": "ex/index.json", "size": 96, "meshes": [{"name": "scene"}],
 "styles": [{"name": "by_example", "preset": "campelo",
             "exemplar": {"scan": "scan.png", "rect": [0, 0, 200, 150],
                          "polygon": [[40, 15], [160, 15], [160, 135], [40, 135]]}}],
 "views": [{"name": "turn", "turntable": {"frames": 3, "elevation": 10}}]}
JSON
"$campelo" batch ex.json -q || fail "the by-example batch failed"
for k in 000 001 002; do [[ -s ex/turn_$k.png ]] || fail "no by-example frame $k"; done
cmp -s ex/turn_000.png ex/turn_001.png && fail "the turntable by example did not turn"
# "light": "view" turns the light with a turntable's camera: the front frame is the world-lit
# one, byte for byte; the back frame is lit (it differs), and the index says so.
for light in world view; do
  printf '{"output": "l_%s/{frame}.png", "index": "l_%s.json", "size": 64, "meshes": ["tetra.glb"], "views": [{"name": "t", "turntable": {"frames": 2}, "light": "%s"}]}' $light $light $light >l_$light.manifest.json
  "$campelo" batch l_$light.manifest.json -q >/dev/null || fail "the $light-lit turntable failed"
done
cmp -s l_world/000.png l_view/000.png || fail "the front frame changed with the light following the view"
cmp -s l_world/001.png l_view/001.png && fail "the back frame is lit the same whether the light follows the view or not"
grep -q '"light": "view"' l_view.json || fail "the index does not say the light followed the view"
expect_error "leaves the 200x150 scan" '{"output": "o.png", "meshes": ["tetra.glb"], "styles": [{"preset": "campelo", "exemplar": {"scan": "../scan.png", "rect": [0, 0, 400, 150]}}]}'
echo "batch test: passed"
