"""Scenes (the files the CLI and the window read) and figures from Python."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

import quatviz as qv


@pytest.mark.parametrize("name", qv.lessons())
def test_every_lesson_loads_and_samples_as_the_cli_does(name, cli):
    scene = qv.lesson(name)
    samples = scene.sample()
    assert list(samples) == scene.methods
    csv = cli("sample", "--scene", scene.source, "--format", "csv").stdout.splitlines()
    assert csv[0] == "method,t,w,x,y,z"
    first = csv[1].split(",")
    method = scene.methods[0]
    assert first[0] == method
    t, q = samples[method]
    assert float(first[1]) == t[0] and np.allclose([float(v) for v in first[2:6]], q[0], atol=0)


def test_a_scene_round_trips_through_save_byte_for_byte(tmp_path):
    scene = qv.lesson("lerp-vs-slerp")
    path = tmp_path / "copy.json"
    scene.save(path)
    with open(scene.source, encoding="utf-8") as f:
        assert path.read_text(encoding="utf-8") == f.read()
    assert qv.load_scene(path).to_dict() == scene.to_dict()


def test_a_scene_from_a_dict_is_checked_as_the_cli_checks_it(tmp_path, cli):
    bad = {"keys": [{"rotation": "quat:1,0,0,0"}, {"rotation": "axis-angle:0,0,1,90"}], "methods": ["slerp", "slerp"]}
    with pytest.raises(qv.InvalidInput) as python:
        qv.Scene.from_dict(bad, source=str(tmp_path / "bad.json"))
    (tmp_path / "bad.json").write_text(json.dumps(bad))
    shell = cli("sample", "--scene", str(tmp_path / "bad.json"))
    assert shell.returncode == 2 and shell.stderr.strip() == f"quatviz sample: {python.value}"


@pytest.mark.parametrize("text, message", [("{", "bad.json"), ('{"keys": 3}', "keys"), ('{"keys": [], "colour": 1}', "colour: unknown key")])
def test_malformed_scenes_raise_naming_the_bad_part(text, message):
    with pytest.raises(qv.InvalidInput, match=message):
        qv.parse_scene(text, "bad.json")


def test_a_missing_lesson_says_which_there_are():
    with pytest.raises(qv.InvalidInput, match="no lesson 'nope' .*lerp-vs-slerp"):
        qv.lesson("nope")


def test_saving_to_an_unwritable_place_raises_and_writes_nothing(tmp_path):
    with pytest.raises(qv.InvalidInput):
        qv.lesson("default").save(tmp_path / "missing" / "x.json")
    assert not (tmp_path / "missing").exists()


@pytest.mark.parametrize("extension, magic", [("svg", b"<?xml"), ("pdf", b"%PDF")])
def test_vector_figures_need_no_display(tmp_path, extension, magic):
    # A fresh interpreter without DISPLAY: SVG and PDF are drawn with cairo alone.
    out = tmp_path / f"fig.{extension}"
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    code = f"import quatviz; print(quatviz.render(quatviz.lesson('lerp-vs-slerp'), {str(out)!r}, view='circle', size=(1600, 1200)))"
    run = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert out.read_bytes().startswith(magic)


def test_png_without_a_display_says_what_to_do(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    code = f"import quatviz; quatviz.render('default', {str(tmp_path / 'x.png')!r})"
    run = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert run.returncode != 0 and "xvfb-run" in run.stderr
    assert not (tmp_path / "x.png").exists()


def test_a_png_figure_is_the_size_asked_for(tmp_path, display):
    path = qv.render(qv.lesson("default"), tmp_path / "s3.png", size=(640, 480))
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert int.from_bytes(data[16:20], "big") == 640 and int.from_bytes(data[20:24], "big") == 480


def test_a_figure_shows_inline_in_a_notebook(display):
    # In one format: SVG by default, PNG when asked (with a display).
    f = qv.figure(qv.lesson("lerp-vs-slerp"), view="circle", size=(640, 480))
    assert f._repr_svg_().lstrip().startswith("<?xml") and f._repr_png_() is None
    assert qv.figure(qv.lesson("lerp-vs-slerp"), view="circle", size=(640, 480), format="png")._repr_png_()[:4] == b"\x89PNG"


def test_an_unknown_view_is_refused_by_name():
    with pytest.raises(qv.InvalidInput, match="view"):
        qv.render("default", "/tmp/never.svg", view="top")
    assert not os.path.exists("/tmp/never.svg")


def test_an_animation_writes_its_frames(tmp_path, display):
    qv.animate(qv.lesson("lerp-vs-slerp"), tmp_path / "frames", view="circle", frames=3, size=(320, 240))
    assert sorted(os.listdir(tmp_path / "frames")) == ["frame-0000.png", "frame-0001.png", "frame-0002.png"]
