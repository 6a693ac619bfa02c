#!/usr/bin/env python3
"""Drawing by example, judged and timed (render/exemplar/by_example.h).

For each exemplar head of ../shared/data/drawings/heads.json (default: the Veronese,
Parmigianino, Nicolò dell'Abate and Botticelli heads) and each target mesh (Igea, Nefertiti):
renders the procedural default and the drawing by example at SIZE², then

- scores both against the exemplar crop (`campelo evaluate`, overall score) beside the scorer's
  same-sheet median: the other crops of the exemplar's sheet scored against it as if renders;
- runs the deception rate (`campelo evaluate deception`) with a classifier trained on every
  sheet *but the exemplar's*, so that the by-example render is not judged by a classifier that
  learned the very patches it is made of;
- reports the largest rigidly copied chunk (share of the figure) and the busiest patch;
- times the by-example frame (median of --runs) and its synthesis.

Writes a Markdown table to stdout (and to --result FILE), and with --gallery DIR one row per
mesh: exemplar crop | procedural | by example, for each head.
Usage: bench/by_example.py [CAMPELO] [SHARED] [--size N] [--runs N] [--heads a,b] [--gallery DIR]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

MESHES = {"igea": ("models/igea.ply", []), "nefertiti": ("models/nefertiti.obj", ["--model-up", "+z"])}
DEFAULT_HEADS = "veronese-victory-head,parmigianino-woman-head,abate-old-woman-head,botticelli-abundance-head"


def run(cmd, **kw):
    return subprocess.run(cmd, check=True, capture_output=True, text=True, **kw).stdout


def crop_flags(shared, head):
    x, y, w, h = head["rect"]
    poly = ",".join(f"{x + px * w:.1f},{y + py * h:.1f}" for px, py in head["polygon"])
    flags = ["--exemplar", os.path.join(shared, head["scan"]), "--rect", ",".join(map(str, head["rect"])),
             "--polygon", poly]
    if "paper" in head:
        flags += ["--paper", ",".join(map(str, head["paper"]))]
    return flags


def drawing_side(shared, head):
    x, y, w, h = head["rect"]
    side = {"image": os.path.join(shared, head["scan"]), "rect": head["rect"],
            "polygon": [[x + px * w, y + py * h] for px, py in head["polygon"]]}
    if "paper" in head:
        side["paper"] = head["paper"]
    return side


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("campelo", nargs="?", default="build/campelo")
    ap.add_argument("shared", nargs="?", default="../shared")
    ap.add_argument("--size", type=int, default=1024)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--heads", default=DEFAULT_HEADS)
    ap.add_argument("--gallery")
    ap.add_argument("--result")
    ap.add_argument("--style", help="a style JSON for both renders")
    a = ap.parse_args()
    shared = os.path.abspath(a.shared)
    crops = json.load(open(os.path.join(shared, "data/drawings/heads.json")))["heads"]
    by_name = {c["name"]: c for c in crops}
    heads = [by_name[n] for n in a.heads.split(",")]
    style = ["--style", a.style] if a.style else []
    work = tempfile.mkdtemp(prefix="by_example_")
    rows, pairs = [], []
    for model, (mesh, up) in MESHES.items():
        mesh = os.path.join(shared, mesh)
        proc = os.path.join(work, f"{model}_procedural.png")
        passes = os.path.join(work, f"{model}_passes")
        run([a.campelo, "render", mesh, *up, *style, "--size", str(a.size), "-o", proc, "--passes", passes])
        mask = os.path.join(passes, "mask.png")
        for head in heads:
            out = os.path.join(work, f"{model}_{head['name']}.png")
            times, info = [], None
            for _ in range(a.runs):
                info = json.loads(run([a.campelo, "render", mesh, *up, *style, "--size", str(a.size), "-o", out,
                                       "--json", *crop_flags(shared, head)]))
                times.append(info["by_example"]["total_ms"] + info["frame_ms"])
            rows.append({"model": model, "head": head, "out": out, "proc": proc, "mask": mask,
                         "frame_ms": statistics.median(times),
                         "synthesis_ms": info["by_example"]["synthesis_ms"],
                         "copy": info["by_example"]["largest_copy_share"],
                         "busiest": info["by_example"]["max_usage_ratio"]})
            render = lambda image: {"image": image, "mask": mask, "erode": 2, "paper": "outside"}
            pairs.append({"name": f"{model} by example vs {head['name']}", "characteristic": "both",
                          "render": render(out), "drawing": drawing_side(shared, head)})
            pairs.append({"name": f"{model} procedural vs {head['name']}", "characteristic": "both",
                          "render": render(proc), "drawing": drawing_side(shared, head)})
    for head in heads:
        for other in crops:
            if other["scan"] == head["scan"] and other["name"] != head["name"]:
                pairs.append({"name": f"{other['name']} vs {head['name']}", "characteristic": "both",
                              "render": drawing_side(shared, other), "drawing": drawing_side(shared, head)})
    pairs_path = os.path.join(work, "pairs.json")
    json.dump({"pairs": pairs}, open(pairs_path, "w"))
    scores = {p["name"]: p["overall_score"] for p in json.loads(run([a.campelo, "evaluate", pairs_path, "--json"]))["pairs"]}

    deception = {}
    for head in heads:
        others = [dict(c, scan=os.path.join(shared, c["scan"])) for c in crops if c["scan"] != head["scan"]]
        drawings = os.path.join(work, f"drawings_without_{head['name']}.json")
        json.dump({"heads": others}, open(drawings, "w"))
        cmd = [a.campelo, "evaluate", "deception", "--drawings", drawings, "--json"]
        mine = [r for r in rows if r["head"] is head]
        for r in mine:
            cmd += ["--render", r["out"], "--mask", r["mask"], "--render", r["proc"], "--mask", r["mask"]]
        for entry in json.loads(run(cmd))["renders"]:
            deception[(head["name"], entry["render"])] = entry

    lines = ["| target | exemplar | by example | procedural | same-sheet median | deception by example | "
             "deception procedural | largest copy | busiest patch | frame s (median) | synthesis s |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        h = r["head"]["name"]
        same = [scores[f"{o['name']} vs {h}"] for o in crops if o["scan"] == r["head"]["scan"] and o["name"] != h]
        median = f"{statistics.median(same):.2f} ({len(same)})" if same else "n/a (one crop)"
        d_ex, d_pr = deception[(h, r["out"])], deception[(h, r["proc"])]
        m = r["model"]
        lines.append(
            f"| {m} | {h} | {scores[f'{m} by example vs {h}']:.2f} | {scores[f'{m} procedural vs {h}']:.2f} | "
            f"{median} | {d_ex['rate']:.2f} ({d_ex['taken']}/{d_ex['patches']}) | "
            f"{d_pr['rate']:.2f} ({d_pr['taken']}/{d_pr['patches']}) | {100 * r['copy']:.1f}% | "
            f"{r['busiest']:.1f}x | {r['frame_ms'] / 1000:.2f} | {r['synthesis_ms'] / 1000:.2f} |")
    table = "\n".join(lines)
    print(table)
    if a.result:
        open(a.result, "w").write(table + "\n")
    if a.gallery:
        os.makedirs(a.gallery, exist_ok=True)
        for model in MESHES:
            tiles = []
            for r in [r for r in rows if r["model"] == model]:
                x, y, w, h = r["head"]["rect"]
                crop = os.path.join(work, f"crop_{r['head']['name']}.png")
                run(["oiiotool", os.path.join(shared, r["head"]["scan"]), "--ch", "R,G,B", "--cut", f"{w}x{h}+{x}+{y}",
                     "--fit:pad=1", "320x320", "-o", crop])
                for src in (r["proc"], r["out"]):
                    tile = src.replace(".png", "_tile.png")
                    run(["oiiotool", src, "--ch", "R,G,B", "--cut", f"{a.size * 3 // 4}x{a.size * 3 // 4}+{a.size // 8}+{a.size // 16}",
                         "--resize", "320x320", "-o", tile])
                tiles += [crop, r["proc"].replace(".png", "_tile.png"), r["out"].replace(".png", "_tile.png")]
            run(["oiiotool", *tiles, "--mosaic", f"3x{len(tiles) // 3}", "--ch", "R,G,B", "-o",
                 os.path.join(a.gallery, f"by_example_{model}.jpg")])


if __name__ == "__main__":
    sys.exit(main())
