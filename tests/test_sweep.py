"""Sweeps: the grid, its validation before anything starts, and a two-point sweep on a
local Dask cluster that resumes by running only the point it lost."""
import csv
import json
import math
import os
import subprocess
import sys

import h5py
import pytest

pytest.importorskip("dask.distributed")

from taichi_slosh import load_case  # noqa: E402
from taichi_slosh.cli import main  # noqa: E402
from taichi_slosh.settings import CaseError, apply_overrides, validate  # noqa: E402
from taichi_slosh.sweep import POINT_FILE, grid, parse_axis, point_done, point_name  # noqa: E402

TINY_SURGE = """
name = "tiny_surge"
description = "a small surged tank for the sweep tests"
[tank]
length = 0.4
height = 0.3
[[fluid_block]]
height = 0.1
[motion.surge]
amplitude = 0.005
period = 0.5
[[probe]]
name = "gauge"
kind = "wave_gauge"
x = 0.02
[[probe]]
name = "wall"
kind = "pressure"
x = 0.0
y = 0.05
[numerics]
dx = 0.016
t_end = 0.05
snapshot_interval = 0.0
"""


@pytest.fixture
def tiny_case(tmp_path):
    path = tmp_path / "tiny_surge.toml"
    path.write_text(TINY_SURGE)
    return str(path)


def test_ranges_and_lists_make_the_grid_product():
    key, values = parse_axis("motion.surge.period=1.1:2.0:10")
    assert key == "motion.surge.period" and len(values) == 10
    assert values[1] == 1.2 and values[-1] == 2.0        # rounded: names and --set read cleanly
    axes = [parse_axis("motion.surge.period=1.4,1.6"), parse_axis("features.kgc=on,off")]
    points = grid(axes)
    assert points == [{"motion.surge.period": 1.4, "features.kgc": True},
                      {"motion.surge.period": 1.4, "features.kgc": False},
                      {"motion.surge.period": 1.6, "features.kgc": True},
                      {"motion.surge.period": 1.6, "features.kgc": False}]
    assert point_name(3, points[3]) == "point_003_period=1.6_kgc=off"


def test_motion_and_tank_settings_can_be_overridden():
    case = load_case("surge")
    changed = apply_overrides(case, settings={"motion.surge.period": 1.7, "tank.length": 1.8})
    assert changed.motion.surge.period == 1.7 and changed.tank.length == 1.8
    assert case.motion.surge.period == 1.5 and case.tank.length == 1.73      # the original is kept
    assert apply_overrides(case, settings={"motion.surge.omega": 2 * math.pi}).motion.surge.period == pytest.approx(1.0)
    assert apply_overrides(case, settings={"motion.surge.phase_deg": 0}).motion.surge.phase == 0.0
    pitch = apply_overrides(load_case("pitch"), settings={"motion.pitch.amplitude_deg": 3})
    assert pitch.motion.pitch.amplitude == pytest.approx(math.radians(3))
    for key, value, field in [("motion.surge.period", -1, "motion.surge.period"),
                              ("motion.surge.speed", 1, "motion.surge.speed"),
                              ("motion.pitch.period", 1, "motion.pitch"),
                              ("tank.width", 1, "tank.width")]:
        with pytest.raises(CaseError, match=field.replace(".", r"\.")):
            validate(apply_overrides(case, settings={key: value}))


@pytest.mark.parametrize("vary, named", [
    ("motion.surge.perio=1:2:3", "motion.surge.perio"),          # unknown key
    ("motion.surge.period=1:2:0", "motion.surge.period"),        # no values
    ("motion.surge.period=1:2", "motion.surge.period"),          # not a range
    ("motion.surge.period=-1,0.5", "motion.surge.period"),       # out of range
    ("motion.pitch.period=1,2", "motion.pitch"),                 # the case has no pitch
    ("numerics.dx=0.05,0.01", "numerics.dx"),                    # too coarse for the fill
])
def test_bad_vary_is_refused_before_anything_starts(tmp_path, capsys, tiny_case, vary, named):
    out = tmp_path / "sweep"
    assert main(["sweep", tiny_case, "--vary", vary, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert named in err and err.count("\n") == 1
    assert not out.exists()


def test_a_varied_setting_cannot_also_be_fixed(tmp_path, capsys, tiny_case):
    assert main(["sweep", tiny_case, "--vary", "numerics.t_end=0.1,0.2", "--t-end", "0.1",
                 "--out", str(tmp_path / "s")]) == 2
    assert "numerics.t_end" in capsys.readouterr().err


def test_workers_and_scheduler_exclude_each_other(tmp_path, tiny_case):
    with pytest.raises(SystemExit) as stop:   # argparse: "not allowed with argument --workers"
        main(["sweep", tiny_case, "--vary", "motion.surge.period=0.4,0.6", "--workers", "2",
              "--scheduler", "tcp://127.0.0.1:8786", "--out", str(tmp_path / "s")])
    assert stop.value.code == 2


def _sweep(case, out):
    return subprocess.run([sys.executable, "-m", "taichi_slosh", "sweep", case, "--vary",
                           "motion.surge.period=0.4,0.6", "--workers", "2", "--out", str(out)],
                          capture_output=True, text=True, timeout=600)


def test_two_point_sweep_on_a_local_cluster_then_resume(tmp_path, tiny_case):
    out = tmp_path / "sweep"
    r = _sweep(tiny_case, out)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "2 points, 0 done, 2 to run" in r.stdout
    with open(out / "summary.csv") as f:
        rows = list(csv.DictReader(f))
    assert [row["motion.surge.period"] for row in rows] == ["0.4", "0.6"]
    for row in rows:
        assert row["status"] == "finished"
        for col in ("gauge_peak_m", "gauge_rms_m", "wall_peak_Pa", "wall_time_s"):
            assert math.isfinite(float(row[col])), col
        assert 0 < float(row["gauge_rms_m"]) <= float(row["gauge_peak_m"]) < 0.05
        assert float(row["wall_peak_Pa"]) == pytest.approx(1000 * 9.81 * 0.05, rel=0.2)  # 5 cm under the fill
    with h5py.File(out / "summary.h5", "r") as f:
        assert list(f["summary/motion.surge.period"][:]) == [0.4, 0.6]
        assert f["summary/gauge_peak_m"].shape == (2,)
    assert (out / "response.png").stat().st_size > 10000

    # lose one point: the same command runs that one only
    kept = out / "point_000_period=0.4" / "results.h5"
    kept_mtime = os.stat(kept).st_mtime_ns
    os.remove(out / "point_001_period=0.6" / "results.h5")
    r = _sweep(tiny_case, out)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "2 points, 1 done, 1 to run" in r.stdout and "point_001_period=0.6: finished" in r.stdout
    assert os.stat(kept).st_mtime_ns == kept_mtime
    with open(out / "summary.csv") as f:
        assert [row["status"] for row in csv.DictReader(f)] == ["finished", "finished"]


@pytest.mark.parametrize("status, options, done", [
    ("finished", ["--set", "motion.surge.period=0.4"], True),
    ("running", ["--set", "motion.surge.period=0.4"], False),      # killed mid-run
    ("interrupted", ["--set", "motion.surge.period=0.4"], False),
    ("finished", ["--t-end", "2.0", "--set", "motion.surge.period=0.4"], False),  # another command
])
def test_a_point_is_done_when_finished_by_the_same_command(tmp_path, status, options, done):
    with h5py.File(tmp_path / "results.h5", "w") as f:
        f.attrs["status"] = status
    (tmp_path / POINT_FILE).write_text(json.dumps({"case": "surge", "options": ["--set", "motion.surge.period=0.4"]}))
    assert point_done(str(tmp_path), "surge", options) is done
