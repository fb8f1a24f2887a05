"""The module and the CLI accept and refuse the same step counts, key counts, key times and files:
both read the limits from core's one table."""
import json
import os

import pytest

import quatviz as qv


def test_the_limits_are_cores():
    assert qv.LIMITS["steps"] == 1_000_000
    assert qv.LIMITS["keys"] == 100_000
    assert qv.LIMITS["key_time"] == 1e9
    assert qv.LIMITS["scene_bytes"] == 64 << 20


@pytest.mark.parametrize("steps", [0, 1, 999_999, 1_000_000, 1_000_001, 2_000_000, 10**12])
def test_steps_accepted_and_refused_alike(cli, tmp_path, steps):
    accepted_by_cli = cli("sample", "--method", "nlerp", "--from", "quat:1,0,0,0", "--to", "axis-angle:0,0,1,90",
                          "--steps", str(steps), "--output", str(tmp_path / "samples.csv")).returncode == 0
    try:
        qv.sample("nlerp", "quat:1,0,0,0", "axis-angle:0,0,1,90", steps)
        accepted_by_module = True
    except qv.InvalidInput as e:
        assert "steps" in str(e)
        accepted_by_module = False
    assert accepted_by_module == accepted_by_cli == (1 <= steps <= qv.LIMITS["steps"])
    with pytest.raises(qv.InvalidInput) if not accepted_by_cli else _nothing():
        qv.sample_keys("slerp", ["quat:1,0,0,0", "axis-angle:0,0,1,90"], steps)


class _nothing:
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False


@pytest.mark.parametrize("count", [qv.LIMITS["keys"], qv.LIMITS["keys"] + 1])
def test_key_counts_accepted_and_refused_alike(cli, tmp_path, count):
    keys = [{"rotation": "axis-angle:0,0,1,%d" % (i % 90), "time": i} for i in range(count)]
    path = tmp_path / "keys.json"
    path.write_text(json.dumps({"keys": keys, "methods": ["slerp"], "steps": 10}))
    by_cli = cli("metrics", "--scene", str(path)).returncode
    try:
        qv.load_scene(path)
        by_module = 0
    except qv.InvalidInput as e:
        assert "at most 100000 keys" in str(e)
        by_module = 2
    assert by_cli == by_module == (0 if count <= qv.LIMITS["keys"] else 2)


@pytest.mark.parametrize("when", [1e9, 1e9 * (1 + 1e-15), 1e308])
def test_key_times_accepted_and_refused_alike(cli, tmp_path, when):
    path = tmp_path / "times.json"
    path.write_text(json.dumps({"keys": [{"rotation": "quat:1,0,0,0", "time": 0},
                                         {"rotation": "axis-angle:0,0,1,90", "time": when}]}))
    by_cli = cli("metrics", "--scene", str(path)).returncode
    try:
        qv.load_scene(path)
        by_module = 0
    except qv.InvalidInput as e:
        assert "keys[1].time" in str(e) or "key 1 time" in str(e)
        by_module = 2
    assert by_cli == by_module == (0 if when <= 1e9 else 2)


@pytest.mark.parametrize("path", ["/dev/zero", "/dev/null"])
def test_devices_are_refused_alike_without_being_read(cli, path):
    with pytest.raises(qv.InvalidInput, match="not a regular file"):
        qv.load_scene(path)
    assert cli("metrics", "--scene", path).returncode == 2


def test_a_fifo_without_a_writer_is_refused_not_waited_on(cli, tmp_path):
    fifo = tmp_path / "scene.json"
    os.mkfifo(fifo)
    with pytest.raises(qv.InvalidInput):
        qv.load_scene(fifo)
    assert cli("metrics", "--scene", str(fifo)).returncode == 2
