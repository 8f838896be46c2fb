"""Live reading, checkpoints and resume: a run read while it writes, killed after a
checkpoint and resumed, gives the probe histories of one uninterrupted run bit for bit."""
import signal
import subprocess
import sys
import time

import h5py
import numpy as np
import pytest

from taichi_slosh.cli import main
from taichi_slosh.output.results import open_results

from helpers import surge_case

CASE = """
name = "tank"
description = "a small surged tank"
[tank]
length = 0.4
height = 0.3
[[fluid_block]]
height = 0.1
[motion.surge]          # a measured record: 1 cm at 0.6 s, sampled at 100 Hz
file = "surge.csv"
[[probe]]
name = "gauge"
kind = "wave_gauge"
x = 0.05
[[probe]]
name = "wall"
kind = "pressure"
x = 0.0
y = 0.02
[numerics]
dx = 0.01
t_end = 0.3             # long enough that a fast machine is still running when it is killed
probe_interval = 0.005
snapshot_interval = 0.03
"""


def cli(*args):
    return [sys.executable, "-m", "taichi_slosh", *args]


def probes(path):
    with open_results(path) as f:
        return {name: (g["t"][()], g["value"][()]) for name, g in f["probes"].items()}


def test_a_killed_run_is_read_live_and_resumed_bit_for_bit(tmp_path, capsys):
    case = tmp_path / "tank.toml"
    case.write_text(CASE)
    t = np.arange(0.0, 0.6, 0.01)
    record = np.column_stack([t, 0.01 * np.sin(2 * np.pi * t / 0.6)])
    np.savetxt(tmp_path / "surge.csv", record, delimiter=",", header="t,surge", comments="", fmt="%.12g")
    # one uninterrupted run
    ref = tmp_path / "ref"
    r = subprocess.run(cli(str(case), "--out", str(ref), "--quiet"), capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    expected = probes(ref / "results.h5")

    # the same run, read while it writes, killed after its first checkpoint
    out = tmp_path / "run"
    proc = subprocess.Popen(cli(str(case), "--out", str(out), "--quiet", "--checkpoint-interval", "0.03"),
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    seen = []
    try:
        deadline = time.time() + 300
        while time.time() < deadline and proc.poll() is None:
            if (out / "checkpoint.h5").exists() and (out / "results.h5").exists():
                with open_results(out / "results.h5") as f:     # SWMR: no "unable to lock file"
                    seen.append(len(f["probes/gauge/t"]))
                if len(seen) >= 2 and seen[-1] > seen[0]:
                    break
            time.sleep(0.05)
        proc.send_signal(signal.SIGKILL)
    finally:
        proc.wait(timeout=60)
    assert proc.returncode == -signal.SIGKILL, proc.stderr.read()   # killed mid-run, not finished
    assert seen[-1] > seen[0] > 0
    with pytest.raises(OSError):
        h5py.File(out / "results.h5", "r")      # a plain reader cannot open a killed SWMR file...
    killed = probes(out / "results.h5")         # ...open_results can
    assert 0 < len(killed["gauge"][0]) < len(expected["gauge"][0])

    r = subprocess.run(cli("resume", str(out), "--quiet"), capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    resumed = probes(out / "results.h5")
    for name, (t, v) in expected.items():
        assert np.array_equal(resumed[name][0], t)     # no sample twice, none missing
        assert np.array_equal(resumed[name][1], v)     # and the same numbers to the last bit
    with h5py.File(ref / "results.h5", "r") as a, h5py.File(out / "results.h5", "r") as b:
        assert b.attrs["status"] == "finished"
        for key in ("t", "position", "velocity", "pressure", "density"):
            assert np.array_equal(a["snapshots"][key][()], b["snapshots"][key][()])
        snapshots = len(a["snapshots/t"])
    assert snapshots == 11   # 0, 0.03, ..., 0.3
    vtk = pytest.importorskip("vtk")
    reader = vtk.vtkHDFReader()
    reader.SetFileName(str(out / "particles.vtkhdf"))
    reader.UpdateInformation()
    assert reader.GetNumberOfSteps() == snapshots       # the steps after the checkpoint written once

    # refused before Taichi starts: a resume to stop before its checkpoint, a folder without
    # one, and a measured motion changed since
    assert main(["resume", str(out), "--t-end", "0.001"]) == 2
    assert main(["resume", str(tmp_path / "nothing")]) == 2
    record[5, 1] += 1e-4
    np.savetxt(tmp_path / "surge.csv", record, delimiter=",", header="t,surge", comments="", fmt="%.12g")
    capsys.readouterr()
    assert main(["resume", str(out), "--t-end", "0.2"]) == 2
    assert "motion.surge.file" in capsys.readouterr().err


@pytest.mark.parametrize("skin", [0.0, 0.2])
def test_state_holds_every_field_that_carries_over(tmp_path, skin):
    """The paper's scheme (KGC, eddy viscosity, Shepard every 30 steps) in a moving tank:
    a run restored from the state at an arbitrary step continues bit for bit; with a skin,
    mid-way through a kept pair list, which the state then holds."""
    import taichi_slosh as ts
    case = surge_case(dx=0.05, t_end=0.06, preset="improved")
    case.features.density_correction_interval = 7
    case.numerics.neighbour_skin = skin
    whole = ts.Simulation(case)
    whole._record()                  # the t = 0 sample, as advance_to takes it
    while whole.steps < 23:          # between Shepard passes, mid probe interval
        whole.step()
        whole._record()
    numbers, arrays = whole.state()
    series = {name: (list(t), list(v)) for name, (t, v) in whole.series.items()}
    assert {"fluid.x", "fluid.v", "fluid.rho", "fluid.acc", "fluid.pid", "fluid.nu_t", "fluid.L"} <= set(arrays)
    # what every step sets before reading it stays out, so a checkpoint of an older revision loads
    assert not {"fluid.inverse_rho", "fluid.p", "walls.inverse_rho", "pairs.gradient_factor"} & set(arrays)
    kept = {"pairs.neighbour", "pairs.count", "list_state"}
    assert kept <= set(arrays) if skin else not kept & set(arrays)
    if skin:
        assert arrays["list_state"][0] == 1.0   # step 24 keeps the list of an earlier step
    whole.run()                      # reading the state changed nothing: this is the uninterrupted run
    second = ts.Simulation(case)
    second.restore(numbers, arrays, series)
    second.run()
    for name in whole.series:
        assert np.array_equal(np.array(second.series[name]), np.array(whole.series[name]))
    assert second.steps == whole.steps and second.t == whole.t
    assert np.array_equal(second.positions(), whole.positions())
