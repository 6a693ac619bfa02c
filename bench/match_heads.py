#!/usr/bin/env python3
"""Closed-loop style matches on every head of ../shared/data/drawings/heads.json.

For each head and mesh: `campelo calibrate match` from the campelo preset (the profile distance
and the share of statistics inside the drawing's tolerance, before and after), `campelo
calibrate fit` on the whole sheet, then the start, fitted and matched styles rendered at the
match's size and scored against the head crop with `campelo evaluate` (the "both" score).
Prints a Markdown table; --json writes everything. Usage:
  bench/match_heads.py CAMPELO SHARED [--meshes igea,nefertiti] [--budget 300] [--size 256]
                       [--heads name,...] [--json OUT] [--check]
--check: exit 1 unless every match lowers the distance by >= 40% and scores above the start and
the fitted style, and every head brings >= 80% of the statistics inside tolerance with at least
one of the meshes (the issue's "with Igea or Nefertiti as the mesh").
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

MESHES = {"igea": ("models/igea.ply", "+y"), "nefertiti": ("models/nefertiti.obj", "+z"),
          "bunny": ("models/stanford-bunny.obj", "+y")}
# heads.json's patch on the Parmigianino sheet is not blank paper (bench/media_profile.py).
PAPER_OVERRIDE = {"parmigianino": [740, 30, 100, 100]}


def run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def head_region(h):
    paper = h["paper"]
    for prefix, patch in PAPER_OVERRIDE.items():
        if h["name"].startswith(prefix):
            paper = patch
    x, y, w, hh = h["rect"]
    polygon = [[x + fx * w, y + fy * hh] for fx, fy in h["polygon"]]
    return paper, polygon


def score(campelo, tmp, name, image, mask, scan, h, paper, polygon):
    pairs = {"pairs": [{"name": name, "characteristic": "both",
                        "render": {"image": image, "mask": mask, "erode": 1, "paper": "outside"},
                        "drawing": {"image": scan, "rect": h["rect"], "polygon": polygon,
                                    "paper": paper}}]}
    path = os.path.join(tmp, name + "_pairs.json")
    with open(path, "w") as f:
        json.dump(pairs, f)
    return json.loads(run([campelo, "evaluate", path, "--json"]))["pairs"][0]["overall_score"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("campelo")
    ap.add_argument("shared")
    ap.add_argument("--meshes", default="igea,nefertiti")
    ap.add_argument("--heads", default="")
    ap.add_argument("--budget", type=int, default=300)
    ap.add_argument("--size", type=int, default=0, help="render height; 0: the crop's own")
    ap.add_argument("--json", default="")
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args()
    if not os.path.isdir(os.path.join(a.shared, "models")):
        print(f"{a.shared}: no shared data; skipped", file=sys.stderr)
        return 77
    campelo = os.path.abspath(a.campelo)
    with open(os.path.join(a.shared, "data/drawings/heads.json")) as f:
        heads = json.load(f)["heads"]
    if a.heads:
        heads = [h for h in heads if h["name"] in a.heads.split(",")]
    rows, failures = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for h in heads:
            scan = os.path.join(a.shared, h["scan"])
            paper, polygon = head_region(h)
            fitted = os.path.join(tmp, h["name"] + "_fit.json")
            run([campelo, "calibrate", "fit", scan, "-o", fitted])
            for mesh_name in a.meshes.split(","):
                mesh, up = MESHES[mesh_name]
                mesh = os.path.join(a.shared, mesh)
                tag = f"{h['name']}_{mesh_name}"
                matched = os.path.join(tmp, tag + "_matched.json")
                t0 = time.monotonic()
                summary = json.loads(run([
                    campelo, "calibrate", "match", scan, mesh, "--rect",
                    ",".join(map(str, h["rect"])), "--polygon",
                    ",".join(f"{x:.2f},{y:.2f}" for x, y in polygon), "--paper",
                    ",".join(map(str, paper)), "--model-up", up, "--budget", str(a.budget),
                    "--size", str(a.size), "-o", matched, "--json"]))
                width, height = summary["render_size"]
                seconds = time.monotonic() - t0
                scores = {}
                for label, style in (("start", None), ("fit", fitted), ("matched", matched)):
                    image = os.path.join(tmp, f"{tag}_{label}.png")
                    passes = os.path.join(tmp, f"{tag}_{label}")
                    cmd = [campelo, "render", mesh, "-o", image, "--size", f"{width}x{height}",
                           "--model-up", up, "--passes", passes]
                    if style:
                        cmd += ["--style", style]
                    run(cmd)
                    scores[label] = score(campelo, tmp, f"{tag}_{label}", image,
                                          os.path.join(passes, "mask.png"), scan, h, paper,
                                          polygon)
                d = summary["distance"]
                inside = summary["inside_tolerance"]
                preset = summary["preset"]
                row = {"head": h["name"], "mesh": mesh_name, "seconds": seconds,
                       "renders": summary["evaluations"], "termination": summary["termination"],
                       "size": f"{width}x{height}",
                       "distance_start": preset["distance"], "distance_closed_form": d["start"],
                       "distance_matched": d["matched"],
                       "reduction": preset["reduction_to_matched"],
                       "inside_start": preset["inside_tolerance"],
                       "inside_matched": inside["matched"], "score_start": scores["start"],
                       "score_fit": scores["fit"], "score_matched": scores["matched"]}
                rows.append(row)
                if a.check:
                    if row["reduction"] < 0.40:
                        failures.append(f"{tag}: distance {row['reduction']:.0%} lower (< 40%)")
                    if not scores["matched"] > max(scores["start"], scores["fit"]):
                        failures.append(f"{tag}: matched {scores['matched']:.2f} not above "
                                        f"start {scores['start']:.2f} and fit {scores['fit']:.2f}")
    if a.check:
        for h in heads:
            best = max((r["inside_matched"] for r in rows if r["head"] == h["name"]), default=0)
            if best < 0.80:
                failures.append(f"{h['name']}: at best {best:.0%} inside (< 80%) with any mesh")
    print("| head | mesh | render | distance preset → matched | lower by | inside tolerance | "
          "score preset / fit / matched | renders | seconds |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['head']} | {r['mesh']} | {r['size']} | {r['distance_start']:.3f} → "
              f"{r['distance_matched']:.3f} | {r['reduction']:.0%} | {r['inside_start']:.0%} → "
              f"{r['inside_matched']:.0%} | {r['score_start']:.2f} / {r['score_fit']:.2f} / "
              f"{r['score_matched']:.2f} | {r['renders']} | {r['seconds']:.1f} |")
    for line in failures:
        print(line, file=sys.stderr)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
