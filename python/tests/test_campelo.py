"""The Python module against the C++ library and the command-line tool it wraps.

Run from the build tree: PYTHONPATH=build/python CAMPELO=build/campelo python3 -m pytest python/tests
(ctest does this as `python_module`). Tests that need ../shared skip without it.
"""
import json
import os
import subprocess
import threading
import time

import numpy as np
import pytest

import campelo

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.environ.get("CAMPELO_SHARED", os.path.join(HERE, "..", "..", "..", "shared"))
CLI = os.environ.get("CAMPELO", "campelo")


def shared(path):
    full = os.path.join(SHARED, path)
    if not os.path.exists(full):
        pytest.skip(f"{full}: no shared data")
    return full


def square_obj(tmp_path):
    path = tmp_path / "square.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n")
    return str(path)


def test_version_is_the_executables():
    out = subprocess.run([CLI, "--version"], check=True, capture_output=True, text=True).stdout
    assert out.split() == ["campelo", campelo.__version__]


def test_render_returns_every_pass_as_float_views():
    passes = campelo.render(None, "campelo", width=160, height=120)
    assert passes["final"].shape == (120, 160, 3)
    for name in ["lines", "shadow", "wash", "heightening", "mask", "depth", "lines_geometry"]:
        assert passes[name].shape == (120, 160), name
    assert passes["normal"].shape == (120, 160, 3)
    final = passes["final"]
    assert final.dtype == np.float32
    assert 0.0 <= final.min() and final.max() <= 1.0
    # Views of the render's own buffers, not copies.
    assert not final.flags["OWNDATA"] and final.base is not None
    mask = passes["mask"]
    assert 0.05 < mask.mean() < 0.95  # the built-in scene fills part of the frame
    # The sheet's texture: one factor per pixel, three channels only where foxing tints it.
    assert passes["paper"].shape == (120, 160)
    foxed = campelo.render(None, {"paper": {"foxing": 0.05}}, width=160, height=120)["paper"]
    assert foxed.shape == (120, 160, 3)
    assert (foxed[..., 2] < foxed[..., 0]).any()  # a spot: brown, blue absorbed


def test_arrays_outlive_the_dict_and_the_render():
    final = campelo.render(None, "section3", width=64, height=64)["final"]
    expected = final.copy()
    for _ in range(3):  # other renders reuse no buffer the view holds
        campelo.render(None, "toon", width=64, height=64)
    np.testing.assert_array_equal(final, expected)


def test_render_matches_the_command_line(tmp_path):
    out = tmp_path / "cli.png"
    subprocess.run([CLI, "render", "--size", "96x80", "--preset", "section3", "-o", str(out),
                    "--quiet"], check=True)
    cli = campelo.read_image(str(out))
    py = campelo.render(None, "section3", width=96, height=80)["final"]
    assert cli.shape == py.shape
    # The PNG is quantised to 8 bits.
    assert np.abs(cli - py).max() <= 1.0 / 255 + 1e-6


def test_drawing_by_example_matches_the_command_line(tmp_path):
    # A render stands in for a drawing's scan: the crop, its figure and the blank sheet beside it.
    scan = tmp_path / "scan.png"
    subprocess.run([CLI, "render", "--size", "200x150", "-o", str(scan), "--quiet"], check=True)
    polygon = [(40, 15), (160, 15), (160, 135), (40, 135)]
    exemplar = campelo.load_exemplar(str(scan), rect=(0, 0, 200, 150), polygon=polygon)
    assert exemplar.size == (200, 150)
    py = campelo.render(None, width=96, height=80, exemplar=exemplar)
    assert py["procedural"].shape == py["final"].shape == (80, 96, 3)
    assert np.abs(py["final"] - py["procedural"]).mean() > 0.01  # redrawn, not passed through
    out = tmp_path / "cli.png"
    subprocess.run([CLI, "render", "--size", "96x80", "-o", str(out), "--quiet", "--exemplar",
                    str(scan), "--rect", "0,0,200,150",
                    "--polygon", ",".join(f"{x},{y}" for x, y in polygon)], check=True)
    assert np.abs(campelo.read_image(str(out)) - py["final"]).max() <= 1.0 / 255 + 1e-6
    with pytest.raises(campelo.InputError, match="at least 64"):
        campelo.load_exemplar(str(scan), rect=(0, 0, 40, 40))
    assert campelo.render(None, width=32, height=32)["procedural"] is None


def test_one_renderer_serves_four_threads_one_frame_at_a_time():
    renderer = campelo.Renderer(campelo.default_scene())
    expected = renderer.render("section3", width=96, height=80)["final"].copy()
    results, errors = [], []

    def draw():
        try:
            for _ in range(3):
                results.append(renderer.render("section3", width=96, height=80)["final"].copy())
        except Exception as error:  # noqa: BLE001 - reported below
            errors.append(error)

    threads = [threading.Thread(target=draw) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    assert len(results) == 12
    for r in results:
        np.testing.assert_array_equal(r, expected)


def test_mesh_views_are_read_only():
    mesh = campelo.default_scene()
    for view in (mesh.positions, mesh.triangles):
        assert not view.flags["WRITEABLE"]
        with pytest.raises(ValueError):
            view[0, 0] = 10**6


def test_styles_round_trip_and_name_bad_keys():
    style = campelo.Style.defaults("campelo")
    d = style.to_dict()
    assert campelo.Style.from_dict(d).to_dict() == d
    assert campelo.Style.from_json(style.to_json()).to_dict() == d
    d["wash"]["depth"] = 0.25
    changed = campelo.Style.from_dict(d)
    assert changed.to_dict()["wash"]["depth"] == 0.25
    with pytest.raises(campelo.InputError, match="pen.ink"):
        campelo.Style.from_dict({"pen": {"ink": "heavy"}})
    with pytest.raises(campelo.InputError, match="wash.no_such_key"):
        campelo.Style.from_dict({"wash": {"no_such_key": 1}})
    with pytest.raises(ValueError):  # InputError is a ValueError
        campelo.Style.defaults("no-such-preset")
    # Not-a-numbers and numbers past a double: InputError in campelo's words, not the JSON
    # library's.
    for bad in (float("nan"), float("inf"), 1e400):
        with pytest.raises(campelo.InputError, match="finite numbers"):
            campelo.Style.from_dict({"wash": {"depth": bad}})


def test_presets_and_style_dicts_change_the_picture():
    a = campelo.render(None, "campelo", width=96, height=96)["final"]
    b = campelo.render(None, "section3", width=96, height=96)["final"]
    c = campelo.render(None, {"paper": {"color": [0.9, 0.8, 0.6],
                                        "background": [0.9, 0.8, 0.6]}}, width=96, height=96)["final"]
    assert np.abs(a - b).mean() > 0.01
    assert c[0, 0, 0] > c[0, 0, 2]  # the warm sheet the dict asked for


def test_load_mesh_counts_views_and_errors(tmp_path):
    mesh = campelo.load_mesh(square_obj(tmp_path))
    assert (mesh.vertex_count, mesh.triangle_count) == (4, 2)
    assert mesh.positions.shape == (4, 3) and mesh.positions.dtype == np.float32
    assert mesh.triangles.shape == (2, 3) and mesh.triangles.max() == 3
    assert mesh.bounds == ((0.0, 0.0, 0.0), (1.0, 1.0, 0.0))
    passes = campelo.render(mesh, "section3", width=64, height=64)
    assert passes["mask"].max() == 1.0
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n")
    with pytest.raises(campelo.InputError, match="bad.obj"):
        campelo.load_mesh(str(bad))
    with pytest.raises(campelo.InputError, match="no such file"):
        campelo.load_mesh(str(tmp_path / "missing.ply"))


def test_bad_views_are_input_errors():
    with pytest.raises(campelo.InputError):
        campelo.render(None, "section3", width=2, height=64)
    with pytest.raises(campelo.InputError, match="model_up"):
        campelo.render(None, "section3", width=64, height=64, model_up="sideways")
    # pybind11 said "Unable to cast Python instance…" for these.
    with pytest.raises(campelo.InputError, match="azimuth: a number of degrees, not 'x'"):
        campelo.render(None, "section3", width=64, height=64, azimuth="x")
    with pytest.raises(campelo.InputError, match="elevation: a finite number"):
        campelo.render(None, "section3", width=64, height=64, elevation=float("nan"))


def test_the_gil_is_released_while_rendering():
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    thread = threading.Thread(target=count)
    thread.start()
    time.sleep(0.01)
    start = time.perf_counter()
    campelo.render(None, "campelo", width=384, height=384)
    end = time.perf_counter()
    done.set()
    thread.join()
    # Python ran during the render: a held GIL would leave no tick strictly inside it.
    inside = [t for t in ticks if start < t < end]
    assert len(inside) >= 3, (len(inside), end - start)


def test_profile_sees_a_drawing_and_not_blank_paper():
    scan = campelo.read_image(shared(
        "scans/02_veronese_allegory_victory_pen_bistre_white_on_grey_blue.png"))
    head = campelo.profile(scan, rect=(410, 378, 100, 125), paper=(20, 20, 60, 60))
    assert head["stats"]["dark_stroke_density"] > 0.02
    blank = np.full((128, 128, 3), 0.6, np.float32)
    flat = campelo.profile(blank, paper=0.6)
    assert not flat["stats"]["dark_stroke_density"] > 0.001  # NaN or 0: nothing drawn
    with pytest.raises(campelo.InputError):
        campelo.profile(scan, rect=(5000, 0, 10, 10))
    with pytest.raises(campelo.InputError, match="image"):
        campelo.profile(np.zeros((4, 4, 3), np.float32))


def test_profile_reads_every_image_dtype_on_one_scale():
    """uint8 over 255, uint16 over 65535, floats as given: one picture in each gives one
    profile (a uint16 render gave paper 0.9975 against 0.6175 as float). Floats outside [0, 1]
    or not finite are refused, not clamped."""
    final = campelo.render(None, "campelo", width=160, height=160)["final"]
    rgb = np.ascontiguousarray(final[:, :, :3])
    reference = campelo.profile(rgb)
    for array in ((rgb * 255).round().astype(np.uint8), (rgb * 65535).round().astype(np.uint16)):
        p = campelo.profile(array)
        assert abs(p["paper"]["luma"] - reference["paper"]["luma"]) < 0.01, (array.dtype, p["paper"])
        for key in ("dark_fraction", "dark_stroke_density"):
            # uint8's quantisation moves a few pixels across the statistics' thresholds.
            assert abs(p["stats"][key] - reference["stats"][key]) < 0.03, (array.dtype, key)
    with pytest.raises(campelo.InputError, match=r"lies in \[0, 1\].*divide by 255"):
        campelo.profile(rgb * 255)
    with pytest.raises(campelo.InputError, match="NaN or infinite"):
        campelo.profile(np.full((64, 64, 3), np.nan, np.float32))
    with pytest.raises(campelo.InputError, match="uint8, uint16 or float"):
        campelo.profile(np.zeros((64, 64, 3), np.int32))


def test_evaluate_scores_like_the_command_line(tmp_path):
    passes = campelo.render(None, "campelo", width=128, height=128)
    result = campelo.evaluate(passes["final"], passes["final"])
    for key in ["lines_score", "illumination_score", "overall_score"]:
        assert 0.0 <= result[key] <= 10.0
    # An image against itself: the whole score its drawing likeness allows.
    assert abs(result["overall_score"] - 10.0 * result["drawing_likeness"]) < 1e-6
    noise = np.random.default_rng(1).random((128, 128, 3)).astype(np.float32)
    assert campelo.evaluate(passes["final"], noise)["overall_score"] < result["overall_score"]


def test_survey_report_is_the_command_lines(tmp_path):
    votes = shared("data/survey/votes.csv")
    questions = shared("data/survey/questions.csv")
    report = campelo.survey.report(votes, questions, bootstrap=500)
    subprocess.run([CLI, "survey", "report", votes, "--questions", questions,
                    "--bootstrap", "500", "--report", str(tmp_path / "r")], check=True,
                   capture_output=True)
    with open(tmp_path / "r" / "report.json") as f:
        cli = json.load(f)
    assert [q["mean"] for q in report["questions"]] == [q["mean"] for q in cli["questions"]]
    assert report["reliability"] == cli["reliability"]
    with pytest.raises(campelo.InputError, match="nope.csv"):
        campelo.survey.report(str(tmp_path / "nope.csv"))


def test_survey_report_takes_the_scale_control_and_thresholds(tmp_path):
    votes = tmp_path / "likert7.csv"
    votes.write_text("subject,q1,q2,q3\nana,7,4,1\nrui,6,4,2\nze,7,5,1\n")
    with pytest.raises(campelo.InputError, match=r"the votes lie in 1\.\.7 .*--scale 1\.\.7"):
        campelo.survey.report(votes, bootstrap=200, control=None)
    report = campelo.survey.report(votes, bootstrap=200, scale=(1, 7), control=None)
    assert report["scale"] == [1, 7]
    assert report["thresholds"] == {"low": pytest.approx(3.7), "high": pytest.approx(4.6)}
    assert [q["class"] for q in report["questions"]] == ["H", "M", "L"]
    cli = subprocess.run([CLI, "survey", "report", str(votes), "--scale", "1..7", "--control",
                          "none", "--bootstrap", "200", "--format", "json"], check=True,
                         capture_output=True, text=True)
    assert [q["class"] for q in json.loads(cli.stdout)["questions"]] == ["H", "M", "L"]
    strict = campelo.survey.report(votes, bootstrap=200, scale=(1, 7), control=None,
                                   thresholds=(2, 6.8))
    assert [q["class"] for q in strict["questions"]] == ["M", "M", "L"]


def test_survey_frames_with_pandas():
    pandas = pytest.importorskip("pandas")
    report = campelo.survey.report(shared("data/survey/votes.csv"),
                                   shared("data/survey/questions.csv"), bootstrap=200)
    frame = campelo.survey.questions_frame(report)
    assert isinstance(frame, pandas.DataFrame)
    assert len(frame) == len(report["questions"])
    assert frame["mean"].between(0, 10).all()


def test_a_renderer_serves_many_views_with_arrays_of_their_own():
    scene = campelo.default_scene()
    renderer = campelo.Renderer(scene)
    front = renderer.render("section3", width=72, height=72, azimuth=0, elevation=25)["final"]
    side = renderer.render("section3", width=72, height=72, azimuth=90, elevation=25)["final"]
    assert front.flags["OWNDATA"] or front.base is not None
    assert np.abs(front - side).mean() > 0.005  # the second render did not overwrite the first
    once = campelo.render(scene, "section3", width=72, height=72, azimuth=0, elevation=25)["final"]
    np.testing.assert_array_equal(front, once)
    with pytest.raises(campelo.InputError, match="view"):
        renderer.render("section3", width=72, height=72, view="sideways")
