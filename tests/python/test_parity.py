"""The CLI and the module accept and refuse the same inputs at every limit, and name the same field:
the CLI as its option (--steps, --times[2], --size), the module as its keyword (steps, times[2],
size). Both run core's one check; this runs the real quatviz binary and the module side by side."""
import os
import re
import subprocess
import sys
import time

import pytest

import quatviz as qv

BEZIER = [[0, 0, 0], [1, 2, 0], [3, 2, 0], [4, 0, 0]]
BEZIER_TEXT = ";".join(",".join(str(c) for c in p) for p in BEZIER)
STEPS = qv.LIMITS["steps"]
TABLE = qv.LIMITS["arc_length_table"]
FRAMES = qv.LIMITS["incremental_frames"]


def by_module(call):
    """None when the call is accepted, else the field its InvalidInput names."""
    try:
        call()
    except qv.InvalidInput as e:
        assert str(e).startswith(f"{e.field}: ") if e.field else True, str(e)
        return e.field
    return None


def by_cli(cli, *args):
    """None when the command succeeds, else the option its one line of stderr names."""
    r = cli(*args)
    if r.returncode == 0:
        return None
    assert r.returncode == 2, r.stderr
    assert r.stderr.count("\n") == 1, r.stderr
    # "--steps: must be ..." from core's check, "--t 'nan' is not finite" from reading the option.
    m = re.match(r"quatviz \w+: (--[\w\[\].]+)[: ]", r.stderr)
    assert m, r.stderr
    return m.group(1)


def assert_same(cli_field, module_field, refused):
    """Both accepted, or both refused about the same field (the CLI's spelt with "--")."""
    if not refused:
        assert cli_field is None and module_field is None, (cli_field, module_field)
    else:
        assert cli_field is not None and module_field is not None, (cli_field, module_field)
        assert cli_field == "--" + module_field or (cli_field, module_field) in SPELLINGS, (cli_field, module_field)


# Where the CLI's option is not the keyword's name.
SPELLINGS = {("--from", "q0"), ("--to", "q1"), ("--delta", "degrees_per_frame"), ("--t", "time"), ("--bezier", "points")}


@pytest.mark.parametrize("steps", [0, 1, STEPS, STEPS + 1])
def test_steps(cli, tmp_path, steps):
    out = str(tmp_path / "samples.csv")
    keys = ["quat:1,0,0,0", "axis-angle:0,0,1,90"]
    assert_same(by_cli(cli, "sample", "--method", "nlerp", "--from", keys[0], "--to", keys[1], "--steps", str(steps), "--output", out),
                by_module(lambda: qv.sample("nlerp", keys[0], keys[1], steps)), not 1 <= steps <= STEPS)
    assert_same(by_cli(cli, "sample", "--method", "slerp", "--keys", ";".join(keys), "--steps", str(steps), "--output", out),
                by_module(lambda: qv.sample_keys("slerp", keys, steps)), not 1 <= steps <= STEPS)
    assert_same(by_cli(cli, "reparam", "--bezier", BEZIER_TEXT, "--steps", str(steps), "--output", out),
                by_module(lambda: qv.reparameterize(BEZIER, steps)), not 1 <= steps <= STEPS)


@pytest.mark.parametrize("count", [1, 2, 50])
def test_key_counts(cli, count):
    keys = ["axis-angle:0,0,1,%d" % (10 * i) for i in range(count)]
    assert_same(by_cli(cli, "sample", "--method", "squad", "--keys", ";".join(keys), "--steps", "4"),
                by_module(lambda: qv.sample_keys("squad", keys, 4)), count < 2)


def test_the_most_keys(cli, tmp_path):
    # More keys than a command line holds: the CLI reads them from a scene, the module takes them whole.
    for count in (qv.LIMITS["keys"], qv.LIMITS["keys"] + 1):
        keys = ["axis-angle:0,0,1,%d" % (i % 90) for i in range(count)]
        path = tmp_path / "keys.json"
        path.write_text('{"keys": [%s], "methods": ["slerp"], "steps": 4}' % ",".join(
            '{"rotation": "%s", "time": %d}' % (k, i) for i, k in enumerate(keys)))
        cli_refused = cli("metrics", "--scene", str(path)).returncode == 2
        module_field = by_module(lambda: qv.sample_keys("slerp", keys, 4, times=list(range(count))))
        assert cli_refused == (module_field is not None) == (count > qv.LIMITS["keys"])
        assert module_field in (None, "keys")


@pytest.mark.parametrize("times, refused", [("0;1;2", False), ("0;2;1", True), ("0;1;1", True), ("0;1", True), ("0;1;1e10", True)])
def test_times(cli, times, refused):
    keys = ["quat:1,0,0,0", "axis-angle:0,0,1,90", "axis-angle:0,1,0,90"]
    values = [float(t) for t in times.split(";")]
    cli_field = by_cli(cli, "sample", "--method", "squad", "--keys", ";".join(keys), "--times", times, "--steps", "4")
    module_field = by_module(lambda: qv.sample_keys("squad", keys, 4, times=values))
    assert_same(cli_field, module_field, refused)
    if times == "0;2;1":
        assert module_field == "times[2]"


@pytest.mark.parametrize("samples", [0, 1, 1000, TABLE + 1])
def test_arc_length_table_samples(cli, samples):
    assert_same(by_cli(cli, "arclength", "--bezier", BEZIER_TEXT, "--method", "table", "--samples", str(samples)),
                by_module(lambda: qv.arc_length(BEZIER, "table", samples=samples)), not 1 <= samples <= TABLE)


@pytest.mark.parametrize("tolerance", [0, 1e-12, 0.5, 1])
def test_arc_length_tolerance(cli, tolerance):
    assert_same(by_cli(cli, "arclength", "--bezier", BEZIER_TEXT, "--tolerance", str(tolerance)),
                by_module(lambda: qv.arc_length(BEZIER, tolerance=tolerance)), not 0 < tolerance < 1)


def test_bezier_points(cli):
    three = BEZIER[:3]
    assert_same(by_cli(cli, "arclength", "--bezier", ";".join(",".join(str(c) for c in p) for p in three)),
                by_module(lambda: qv.arc_length(three)), True)


@pytest.mark.parametrize("frames", [0, 1, 1000, FRAMES + 1])
def test_drift_frames(cli, frames):
    assert_same(by_cli(cli, "incremental", "--frames", str(frames)),
                by_module(lambda: qv.incremental(frames=frames)), not 1 <= frames <= FRAMES)


def test_drift_axis_and_angle(cli):
    assert_same(by_cli(cli, "incremental", "--axis", "0,0,0", "--frames", "10"), by_module(lambda: qv.incremental((0, 0, 0), frames=10)), True)


def _figures():
    if not qv._core._has_figures:
        pytest.skip("built without the views")


@pytest.mark.parametrize("size, scale, refused", [
    ((64, 64), 1, False), ((63, 64), 1, True), ((64, 16385), 1, True), ((1024, 64), 16, False),
    ((100, 100), 0, True), ((100, 100), 16.5, True), ((2000, 100), 10, True), ((200, 100), 0.25, True),
])
def test_render_size_and_scale(cli, tmp_path, size, scale, refused):
    _figures()
    out = str(tmp_path / "figure.svg")
    cli_field = by_cli(cli, "render", "-o", out, "--size", "%dx%d" % size, "--scale", str(scale))
    module_field = by_module(lambda: qv.render("default", out, size=size, scale=scale))
    assert_same(cli_field, module_field, refused)


def test_render_time(cli, tmp_path):
    _figures()
    out = str(tmp_path / "figure.svg")
    assert_same(by_cli(cli, "render", "-o", out, "--t", "nan"), by_module(lambda: qv.render("default", out, time=float("nan"))), True)


def test_a_device_is_refused_as_fast_as_the_cli_refuses_it(cli):
    """/dev/zero has no end: reading it whole would never finish. Both refuse it at once."""
    start = time.monotonic()
    assert cli("metrics", "--scene", "/dev/zero").returncode == 2
    cli_seconds = time.monotonic() - start
    start = time.monotonic()
    r = subprocess.run([sys.executable, "-c", "import quatviz\ntry:\n    quatviz.load_scene('/dev/zero')\nexcept quatviz.InvalidInput as e:\n    print(e)"],
                       capture_output=True, text=True, timeout=20, env=os.environ)
    module_seconds = time.monotonic() - start
    assert "not a regular file" in r.stdout, r.stdout + r.stderr
    # Both within a few seconds (the module's includes starting Python and importing numpy).
    assert cli_seconds < 5 and module_seconds < 10, (cli_seconds, module_seconds)
