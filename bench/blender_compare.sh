#!/usr/bin/env bash
# Optional: times Blender Freestyle (Debian package `blender`) on a mesh and campelo on the same
# mesh and size, and prints both with their ratio. Skips (exit 0, a note) when Blender is absent.
# Usage: bench/blender_compare.sh MESH [--subdivide N] [SIZE]
set -euo pipefail
cd "$(dirname "$0")/.."
mesh=$1
sub=0
[[ "${2:-}" == --subdivide ]] && { sub=$3; shift 2; }
size=${2:-1024}
if ! command -v blender >/dev/null; then
  echo "blender is not installed (apt-get install blender); nothing to compare"
  exit 0
fi
input=$mesh
if [[ $sub -gt 0 ]]; then
  input=$(mktemp --suffix=.ply)
  build/campelo mesh subdivide "$mesh" "$input" >/dev/null
  for ((i = 1; i < sub; i++)); do build/campelo mesh subdivide "$input" "$input" >/dev/null; done
fi
blender_json=$(blender -b --factory-startup --python bench/blender_freestyle.py -- "$input" "$size" 2>/dev/null |
  sed -n 's/^CAMPELO_BLENDER //p')
campelo_json=$(build/campelo bench "$mesh" --subdivide "$sub" --size "${size}x${size}" --frames 7 --json)
python3 - "$blender_json" "$campelo_json" <<'PY'
import json, sys
b, c = json.loads(sys.argv[1]), json.loads(sys.argv[2])
print(f"triangles {c['triangles']:,} at {b['size']}²")
print(f"Blender Workbench + Freestyle: {b['render_freestyle_ms_median']:.0f} ms (Freestyle alone {b['freestyle_ms_median']:.0f} ms)")
print(f"campelo full style, shadow map rebuilt: {c['frame_full_ms_median']:.1f} ms")
print(f"ratio (Blender Freestyle alone / campelo full frame): {b['freestyle_ms_median'] / c['frame_full_ms_median']:.0f}x")
PY
