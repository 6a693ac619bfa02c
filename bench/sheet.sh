#!/usr/bin/env bash
# A print-size sheet rendered in tiles (render/frame/tiled_render.h): `campelo render` at SIZE² under
# /usr/bin/time, RUNS times; prints the medians of the wall time and the peak resident memory,
# and keeps the last sheet. Usage: bench/sheet.sh MESH [SIZE] [RUNS] [OUT.png]
# (the README's figure: the 1.07M-triangle Igea, `campelo mesh subdivide --rounds 1`, at 8192²).
set -euo pipefail
cd "$(dirname "$0")/.."
mesh=$1
size=${2:-8192}
runs=${3:-3}
out=${4:-$(mktemp -d)/sheet.png}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for i in $(seq "$runs"); do
  /usr/bin/time -v build/campelo render "$mesh" --size "$size" -o "$out" >"$tmp/log$i" 2>"$tmp/time$i"
done
python3 - "$tmp" "$runs" "$size" "$out" <<'PY'
import re, statistics, sys
tmp, runs, size, out = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
walls, peaks, frames = [], [], []
for i in range(1, runs + 1):
    t = open(f"{tmp}/time{i}").read()
    m, s = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (?:(\d+):)?(\d+):([\d.]+)", t).groups()[1:]
    walls.append(int(m) * 60 + float(s))
    peaks.append(int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", t).group(1)) * 1024)
    log = open(f"{tmp}/log{i}").read()
    frames.append(float(re.search(r"frame ([\d.]+) ms", log).group(1)) / 1000)
    tiles = re.search(r"in (\d+) x (\d+) tiles of (\d+) px, each with a (\d+) px margin", log)
print(f"{size}² in {tiles.group(1)}×{tiles.group(2)} tiles of {tiles.group(3)} px "
      f"(margin {tiles.group(4)} px), {runs} runs: wall {statistics.median(walls):.1f} s "
      f"(runs {', '.join(f'{w:.1f}' for w in walls)}), rendering {statistics.median(frames):.1f} s, "
      f"peak {statistics.median(peaks) / 1e9:.3f} GB ({statistics.median(peaks) / 2**20:,.0f} MiB; "
      f"runs {', '.join(f'{p / 1e9:.3f}' for p in peaks)} GB); wrote {out}")
PY
