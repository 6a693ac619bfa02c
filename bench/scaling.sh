#!/usr/bin/env bash
# The README's scaling table: campelo bench over triangles × pixels, as a Markdown table.
# Usage: bench/scaling.sh [SHARED_DIR] [FRAMES]   (run after scripts/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
shared=${1:-../shared}
frames=${2:-7}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# mesh:rounds of subdivision:sizes. The 17M mesh (Igea subdivided three times) at 1024² only.
meshes=("$shared/models/stanford-bunny.obj:0:512 1024 2048" "$shared/models/igea.ply:0:512 1024 2048"
  "$shared/models/igea.ply:1:512 1024 2048" "$shared/models/igea.ply:2:512 1024 2048"
  "$shared/models/igea.ply:3:1024")
# peak: the process's resident high-water mark from the mesh in memory on (an in-memory
# subdivision's copies excluded), libraries included; B/tri: what the mesh, BVH and derived data
# hold before the first frame, per triangle; frames: the frames' peak above that.
echo "| triangles | pixels | frame (map reused) | frame (map rebuilt) | visibility only | ratio | load + BVH | peak | frames | B/tri |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for entry in "${meshes[@]}"; do
  IFS=: read -r mesh sub sizes <<<"$entry"
  for size in $sizes; do
    build/campelo bench "$mesh" --subdivide "$sub" --size ${size}x${size} --frames "$frames" --json >"$tmp/r.json"
    python3 - "$tmp/r.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(f"| {r['triangles']:,} | {r['width']}² | {r['frame_ms_median']:.1f} ms | {r['frame_full_ms_median']:.1f} ms | "
      f"{r['visibility_only_ms_median']:.1f} ms | {r['style_over_visibility']:.2f} | "
      f"{r['load_ms'] + r['bvh_ms']:.0f} ms | {r['peak_render_mb']:.0f} MB | "
      f"{r['frame_buffers_mb']:.0f} MB | {r['bytes_per_triangle']:.0f} |")
PY
  done
done
