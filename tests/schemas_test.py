#!/usr/bin/env python3
"""The JSON Schemas in docs/schemas/ against the files they describe (README "Input formats").

Every example in docs/examples/ and every JSON input shipped in docs/ validates against its
schema and is accepted by campelo; documents that break a rule are refused by both the schema
and campelo (exit 2); style.schema.json is what `campelo style schema` prints, so the schema
cannot drift from the style key table.
Usage: schemas_test.py CAMPELO SOURCE_DIR. Exit 77 (skipped) without python3-jsonschema.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import warnings

warnings.simplefilter("ignore", DeprecationWarning)  # RefResolver: newer jsonschema prefers referencing

try:
    import jsonschema
except ImportError:
    print("python3-jsonschema not installed")
    sys.exit(77)

campelo, source = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
schemas_dir = os.path.join(source, "docs", "schemas")
examples = os.path.join(source, "docs", "examples")
failed = passed = 0


def check(name, ok, detail=""):
    global failed, passed
    if ok:
        passed += 1
    else:
        failed += 1
        print(f"FAIL: {name} {detail}")


store = {}
for name in os.listdir(schemas_dir):
    with open(os.path.join(schemas_dir, name)) as f:
        schema = json.load(f)
    jsonschema.Draft202012Validator.check_schema(schema)
    store[schema["$id"]] = schema
    store[name] = schema


def validator(kind):
    schema = store[f"{kind}.schema.json"]
    resolver = jsonschema.RefResolver(schema["$id"], schema, store=store)
    return jsonschema.Draft202012Validator(schema, resolver=resolver)


def valid(kind, document):
    errors = list(validator(kind).iter_errors(document))
    return not errors, "; ".join(e.message for e in errors[:3])


def load(path):
    with open(path) as f:
        return json.load(f)


def run(*args, cwd=None):
    return subprocess.run([campelo, *args], cwd=cwd, capture_output=True, text=True, timeout=120)


# 1. The generated style schema is the one shipped.
printed = json.loads(run("style", "schema").stdout)
check("style.schema.json is what `campelo style schema` prints", printed == store["style.schema.json"])

# 2. Examples and shipped inputs validate.
shipped = {
    "guides": [f"{examples}/guides.json"],
    "regions": [f"{examples}/regions.json"],
    "pairs": [f"{examples}/pairs.json", f"{source}/docs/evaluation/igea_vs_veronese.json"],
    "study": [f"{examples}/study.json"],
    "batch": [f"{examples}/batch.json"],
    "style": [f"{examples}/style.json", f"{source}/docs/calibration/veronese_style.json",
              f"{source}/docs/match/parmigianino_nefertiti_style.json"],
}
for kind, paths in shipped.items():
    for path in paths:
        ok, why = valid(kind, load(path))
        check(f"{os.path.relpath(path, source)} is a valid {kind} file", ok, why)
for preset in ["campelo", "paper", "phong", "toon", "lines"]:
    ok, why = valid("style", json.loads(run("style", "defaults", "--preset", preset).stdout))
    check(f"style defaults --preset {preset} validates", ok, why)

# 3. campelo accepts every example.
tmp = tempfile.mkdtemp()
try:
    r = run("render", "--size", "256", "--passes", f"{tmp}/passes", "-o", f"{tmp}/render.png", "-q")
    check("render for the examples", r.returncode == 0, r.stderr)
    shutil.copy(f"{tmp}/passes/mask.png", f"{tmp}/mask.png")
    shutil.copy(f"{tmp}/render.png", f"{tmp}/drawing.png")
    shutil.copy(f"{examples}/pairs.json", f"{tmp}/pairs.json")
    accepted = [
        ("calibrate", "light", f"{examples}/guides.json"),
        ("calibrate", "light", f"{examples}/guides.csv"),
        ("calibrate", "light", f"{source}/docs/calibration/veronese_guides.svg"),
        ("calibrate", "tones", f"{tmp}/render.png", "--regions", f"{examples}/regions.json"),
        ("evaluate", f"{tmp}/pairs.json"),
        ("render", "--size", "32", "--style", f"{examples}/style.json", "-o", f"{tmp}/s.png", "-q"),
    ]
    for args in accepted:
        r = run(*args)
        check(f"campelo accepts: {' '.join(os.path.basename(a) for a in args)}", r.returncode == 0,
              r.stderr)
    csv = run("calibrate", "light", "--json", f"{examples}/guides.csv")
    js = run("calibrate", "light", "--json", f"{examples}/guides.json")
    check("CSV and JSON guides give the same light",
          json.loads(csv.stdout)["direction"] == json.loads(js.stdout)["direction"])

    # 4. Documents that break a rule: the schema and campelo both refuse them.
    bad = [
        ("guides", {"guides": [{"shadow": [1, 2], "objekt": [3, 4]}, {"shadow": [5, 6], "object": [7, 9]}]},
         ("calibrate", "light", "{file}")),
        ("guides", {"guides": [{"shadow": [1, 2], "object": [3, 4]}]}, ("calibrate", "light", "{file}")),
        ("guides", {"guides": [{"shadow": [1, 2], "object": [3, "4"]}, {"shadow": [5, 6], "object": [7, 9]}]},
         ("calibrate", "light", "{file}")),
        ("regions", {"regions": [{"label": "light", "rect": [1, 1, 5, 5]}]},
         ("calibrate", "tones", f"{tmp}/render.png", "--regions", "{file}")),
        ("regions", {"regions": [{"label": "paper", "rect": [1, 1, 0, 5]}]},
         ("calibrate", "tones", f"{tmp}/render.png", "--regions", "{file}")),
        ("regions", {"regions": [{"label": "paper", "rect": [1, 1, 5, 5], "polygon": [[0, 0], [1, 0], [0, 1]]}]},
         ("calibrate", "tones", f"{tmp}/render.png", "--regions", "{file}")),
        ("pairs", {"pairs": [{"render": {"image": "render.png", "paper": "outside"},
                              "drawing": {"image": "drawing.png"}}]}, ("evaluate", "{file}")),
        ("pairs", {"pairs": [{"render": {"image": "render.png"}, "drawing": {"image": "drawing.png"},
                              "characteristic": "colour"}]}, ("evaluate", "{file}")),
        ("style", {"lines": {"width_px": 100}}, ("render", "--size", "16", "--style", "{file}", "-o", f"{tmp}/never.png")),
        ("style", {"lines": {"widht_px": 1}}, ("render", "--size", "16", "--style", "{file}", "-o", f"{tmp}/never.png")),
        ("style", {"shading": {"model": "watercolour"}}, ("render", "--size", "16", "--style", "{file}", "-o", f"{tmp}/never.png")),
        ("style", {"preset": "sepia"}, ("render", "--size", "16", "--style", "{file}", "-o", f"{tmp}/never.png")),
    ]
    for i, (kind, document, command) in enumerate(bad):
        path = f"{tmp}/bad{i}.json"
        with open(path, "w") as f:
            json.dump(document, f)
        ok, _ = valid(kind, document)
        check(f"schema refuses bad {kind} #{i}: {json.dumps(document)[:70]}", not ok)
        r = run(*[a.replace("{file}", path) for a in command], cwd=tmp)
        check(f"campelo refuses bad {kind} #{i} with exit 2", r.returncode == 2, r.stderr)
    check("no output from a refused style", not os.path.exists(f"{tmp}/never.png"))

    # 5. Study files: a worked example of every key is accepted by both; broken ones by neither.
    r = run("render", "--size", "128", "-o", f"{tmp}/scan.png", "-q")
    question = {"question": 1, "characteristic": "lines", "expected": "M", "text": "Alike?",
                "render": {"azimuth": 20, "elevation": 10, "style": "campelo", "crop": [8, 8, 64, 64]},
                "drawing": {"scan": "scan.png", "crop": [10, 10, 64, 64]}}
    choice = {"question": 3, "kind": "choice", "scope": "face", "prompt": "Which is drawn?",
              "a": {"condition": "drawing", "image": "scan.png", "crop": [10, 10, 64, 64]},
              "b": {"condition": "procedural", "azimuth": 30, "style": "campelo", "crop": [8, 8, 64, 64]}}
    fields = [{"name": "age", "label": "Your age", "type": "number", "min": 16, "max": 110, "required": True},
              {"name": "training", "label": "Training", "type": "choice", "options": ["none", "some"]},
              {"name": "note", "label": "Anything else?", "type": "text", "max_length": 80}]
    full = {"size": 96, "questions": [{**question, "kind": "rating"}, choice],
            "controls": [{"question": 2, "repeats": 1}],
            "scale": {"lo": 1, "hi": 7, "low_label": "not alike", "high_label": "the same"},
            "intro": "A study.", "instructions": "Look.", "consent": "I agree.", "thanks": "Thanks.",
            "demographics": fields}
    studies = [(full, True), ({**full, "scale": {"lo": 1, "hi": 7, "labels": []}}, False),
               ({**full, "controls": [{"question": 2, "original": 1}]}, False),
               ({**full, "questions": [{**question, "expected": "high"}]}, False),
               ({**full, "consent": 5}, False),
               ({**full, "questions": [{**choice, "a": {"image": "scan.png"}}]}, False),
               ({**full, "questions": [{**choice, "characteristic": "lines"}]}, False),
               ({**full, "questions": [{k: v for k, v in choice.items() if k != "b"}]}, False),
               ({**full, "demographics": [{"name": "votes", "label": "x"}]}, False),
               ({**full, "demographics": [{"name": "a", "label": "x", "type": "choice"}]}, False),
               ({**full, "demographics": [{"name": "a", "label": "x", "min": 3}]}, False),
               ({**full, "demographics": [{"name": "a", "label": "x", "type": "number", "max_length": 3}]}, False)]
    for i, (document, good) in enumerate(studies):
        path = f"{tmp}/study{i}.json"
        with open(path, "w") as f:
            json.dump(document, f)
        ok, why = valid("study", document)
        check(f"schema {'accepts' if good else 'refuses'} study #{i}", ok == good, why)
        r = run("study", "build", path, "-o", f"{tmp}/study{i}")
        check(f"campelo {'accepts' if good else 'refuses with exit 2'} study #{i}",
              r.returncode == (0 if good else 2), r.stderr)

    # 6. Batch manifests: the worked example renders its 2 styles × (1 + 4 frames) jobs; broken
    # ones are refused by the schema and by campelo, which writes nothing for them.
    shutil.copy(f"{examples}/batch.json", f"{tmp}/batch.json")
    r = run("batch", f"{tmp}/batch.json", "-q")
    check("campelo runs docs/examples/batch.json", r.returncode == 0, r.stderr)
    index = load(f"{tmp}/batch_out/index.json") if r.returncode == 0 else {"jobs": []}
    check("the example's 10 jobs are in its index", len(index.get("jobs", [])) == 10, str(index)[:200])
    manifest = load(f"{examples}/batch.json")
    manifests = [
        {**manifest, "output": "out/{mesh}.gif"},
        {**manifest, "sizes": 64},
        {**manifest, "meshes": []},
        {**manifest, "styles": [{"preset": "campelo", "file": "style.json"}]},
        {**manifest, "views": [{"name": "a/b"}]},
        {**manifest, "views": [{"name": "spin", "azimuth": 10, "turntable": {"frames": 3}}]},
        {**manifest, "views": [{"name": "still", "video": "mp4"}]},
        {**manifest, "views": [{"name": "x", "light": "sun"}]},
        {**manifest, "meshes": [{"name": "scene", "weld": 0.5}]},
    ]
    for i, document in enumerate(manifests):
        path = f"{tmp}/bad_batch{i}.json"
        with open(path, "w") as f:
            json.dump({**document, "output": document["output"].replace("batch_out", f"bad_out{i}"),
                       "index": f"bad_out{i}/index.json"}, f)
        ok, _ = valid("batch", load(path))
        check(f"schema refuses bad batch #{i}: {json.dumps(document)[:90]}", not ok)
        r = run("batch", path, "-q")
        check(f"campelo refuses bad batch #{i} with exit 2", r.returncode == 2, r.stderr)
        check(f"nothing written for bad batch #{i}", not os.path.exists(f"{tmp}/bad_out{i}"))
finally:
    shutil.rmtree(tmp)

print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
