#!/usr/bin/env python3
"""The drawing-media statistics of renders beside those of the drawings' heads.

Renders each mesh with a preset at the given sizes, profiles the figure (the mask pass eroded
2 px; paper = the sheet outside the figure) with `campelo evaluate profile`, and profiles the
heads of ../shared/data/drawings/heads.json (figure polygon, blank-paper patch) with the same
code. Prints a Markdown table; --json writes everything. Usage:
  bench/media_profile.py CAMPELO SHARED [--sizes 512,1024] [--preset campelo] [--json OUT]
                         [--lines] [--only STAT,...] [--meshes igea,...] [--check]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

# The statistics of the drawing-media issue, with the drawings' range it gives.
STATS = [
    ("fullest_bin_share", 0.09, 0.18),
    ("tone_p5", -0.28, -0.11),
    ("tone_p99", 0.18, 0.46),
    ("dark_fraction", 0.07, 0.36),
    ("white_tail", 0.07, 0.17),
    ("bright_in_strokes", 0.74, 1.00),
    ("highlight_hf_share", 0.22, 0.60),
    ("wash_warmth", 0.016, 0.084),
    ("paper_grain_sd", 0.0095, 0.049),
    ("paper_mottle_sd", 0.006, 0.08),
]
# The pen-stroke issue's line statistics (at a 450 px head height) and the drawings' span.
LINE_STATS = [
    ("dark_endpoints_per_100px", 5.0, 11.0),
    ("dark_stroke_length_p90", 0.0, 250.0),
    ("dark_taper", 0.0, 0.8),
    ("line_core_tone", -0.15, 0.0),
]
MESHES = [("igea", "models/igea.ply", "+y"), ("nefertiti", "models/nefertiti.obj", "+z"),
          ("bunny", "models/stanford-bunny.obj", "+y")]


HEIGHT = ["--height", "256"]


def profile(campelo, args):
    out = subprocess.run([campelo, "evaluate", "profile", *args, *HEIGHT, "--json"], check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)["stats"]


def heads(campelo, shared):
    with open(os.path.join(shared, "data/drawings/heads.json")) as f:
        data = json.load(f)
    rows = {}
    for h in data["heads"]:
        poly = ",".join(f"{x},{y}" for x, y in h["polygon"])
        paper = h["paper"]
        if h["name"].startswith("parmigianino"):
            paper = [740, 30, 100, 100]  # heads.json's patch on this sheet is not blank
        rows[h["name"]] = profile(campelo, [
            os.path.join(shared, h["scan"]), "--rect", ",".join(map(str, h["rect"])),
            "--polygon-frac", poly, "--paper", ",".join(map(str, paper))])
    return rows


def renders(campelo, shared, sizes, preset, extra):
    rows = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name, path, up in MESHES:
            for size in sizes:
                image = os.path.join(tmp, f"{name}{size}.png")
                passes = os.path.join(tmp, f"{name}{size}")
                subprocess.run([campelo, "render", os.path.join(shared, path), "-o", image,
                                "--size", f"{size}x{size}", "--model-up", up, "--preset",
                                preset, "--passes", passes, *extra], check=True,
                               capture_output=True)
                rows[f"{name} {size}²"] = profile(campelo, [
                    image, "--mask", os.path.join(passes, "mask.png"), "--erode", "2",
                    "--paper", "outside"])
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("campelo")
    ap.add_argument("shared")
    ap.add_argument("--sizes", default="512,1024")
    ap.add_argument("--preset", default="campelo")
    ap.add_argument("--style", default="")
    ap.add_argument("--json", default="")
    ap.add_argument("--check", action="store_true", help="exit 1 when a render leaves a range")
    ap.add_argument("--lines", action="store_true",
                    help="the pen strokes' line statistics at a 450 px head height instead")
    ap.add_argument("--meshes", default="igea,nefertiti,bunny")
    ap.add_argument("--only", default="", help="comma-separated statistics: these alone")
    a = ap.parse_args()
    global HEIGHT, STATS, MESHES
    MESHES = [m for m in MESHES if m[0] in a.meshes.split(",")]
    if a.lines:
        HEIGHT = ["--height", "450"]
        STATS = LINE_STATS
    if a.only:
        wanted = a.only.split(",")
        unknown = sorted(set(wanted) - {name for name, _, _ in STATS})
        if unknown:
            ap.error(f"--only: no statistic {', '.join(unknown)} here")
        STATS = [row for row in STATS if row[0] in wanted]
    if not os.path.isdir(os.path.join(a.shared, "models")):
        print(f"{a.shared}: no shared data; skipped", file=sys.stderr)
        return 77
    extra = ["--style", a.style] if a.style else []
    drawing_rows = heads(a.campelo, a.shared)
    render_rows = renders(a.campelo, a.shared, [int(s) for s in a.sizes.split(",")], a.preset,
                          extra)
    names = list(drawing_rows) + list(render_rows)
    print("| statistic | drawings' range | " + " | ".join(names) + " |")
    print("|---|---|" + "---|" * len(names))
    outside = []
    for stat, lo, hi in STATS:
        cells = []
        for n in names:
            v = (drawing_rows.get(n) or render_rows.get(n)).get(stat)
            ok = v is not None and lo <= v <= hi
            if n in render_rows and not ok:
                outside.append(f"{n}: {stat} = {v} outside [{lo}, {hi}]")
            cells.append("none" if v is None else (f"{v:.3f}" if ok else f"**{v:.3f}**"))
        print(f"| {stat} | {lo}…{hi} | " + " | ".join(cells) + " |")
    for line in outside:
        print(line, file=sys.stderr)
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"drawings": drawing_rows, "renders": render_rows, "ranges": STATS}, f,
                      indent=1)
    return 1 if (a.check and outside) else 0


if __name__ == "__main__":
    sys.exit(main())
