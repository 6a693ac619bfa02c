#!/usr/bin/env bash
# The README's scaling table: campelo bench over triangles × pixels, as a Markdown table.
# Usage: bench/scaling.sh [SHARED_DIR] [FRAMES]   (run after scripts/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
shared=${1:-../shared}
frames=${2:-7}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
meshes=("$shared/models/stanford-bunny.obj:0" "$shared/models/igea.ply:0" "$shared/models/igea.ply:1" "$shared/models/igea.ply:2")
echo "| triangles | pixels | frame (map reused) | frame (map rebuilt) | visibility only | ratio | load + BVH | peak RSS |"
echo "|---|---|---|---|---|---|---|---|"
for entry in "${meshes[@]}"; do
  mesh=${entry%:*}
  sub=${entry##*:}
  for size in 512 1024 2048; do
    build/campelo bench "$mesh" --subdivide "$sub" --size ${size}x${size} --frames "$frames" --json >"$tmp/r.json"
    python3 - "$tmp/r.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(f"| {r['triangles']:,} | {r['width']}² | {r['frame_ms_median']:.1f} ms | {r['frame_full_ms_median']:.1f} ms | "
      f"{r['visibility_only_ms_median']:.1f} ms | {r['style_over_visibility']:.2f} | "
      f"{r['load_ms'] + r['bvh_ms']:.0f} ms | {r['peak_rss_mb']:.0f} MB |")
PY
  done
done
