"""The command line: files written, bad input rejected before compilation, unstable runs."""
import os
import subprocess
import sys

import h5py
import numpy as np
import pytest

from taichi_slosh.cli import main

CASE_TOML = """
name = "mine"
description = "a user case"
[tank]
length = {length}
height = 0.3
[[fluid_block]]
height = {fill}
[[probe]]
name = "gauge"
kind = "wave_gauge"
x = {probe_x}
[numerics]
dx = {dx}
t_end = 0.05
"""


def write_case(tmp_path, length=0.4, fill=0.1, probe_x=0.05, dx=0.01):
    path = tmp_path / "mine.toml"
    path.write_text(CASE_TOML.format(length=length, fill=fill, probe_x=probe_x, dx=dx))
    return str(path)


def run_cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "taichi_slosh", *args], capture_output=True, text=True,
                          cwd=cwd, timeout=600)


def test_cli_writes_results_and_plot(tmp_path):
    out = tmp_path / "run"
    r = run_cli("free_oscillation", "--dx", "0.025", "--t-end", "0.2", "--out", str(out), "--quiet")
    assert r.returncode == 0, r.stderr
    assert (out / "probes.png").stat().st_size > 1000
    with h5py.File(out / "results.h5", "r") as f:
        t = f["probes/gauge/t"][:]
        v = f["probes/gauge/value"][:]
        assert len(t) == len(v) >= 20 and t[-1] == pytest.approx(0.2, abs=0.011)
        assert np.all(np.abs(v) < 0.01)                 # m, a 5 mm wave
        assert f.attrs["status"] == "finished"
        assert "numerics" in f.attrs["case"] and f.attrs["version"]
        snaps = f["snapshots"]
        assert len(snaps["t"]) >= 1 and snaps["position"].shape[0] == len(snaps["t"])
        p = snaps["pressure"][-1]
        assert p.max() == pytest.approx(1000 * 9.81 * 0.2, rel=0.15)   # Pa, bottom of 0.2 m
        assert f["walls/position"].shape[1] == 2


def test_list_names_every_case(capsys):
    assert main(["list"]) == 0
    out = capsys.readouterr().out
    for name in ("pitch", "surge", "baffle_d30", "pitch_pressure_4deg", "hydrostatic"):
        assert name in out


@pytest.mark.parametrize("kwargs, field", [
    (dict(fill=0.35), "fluid_block[0].height"),     # fill above the tank
    (dict(length=-1.0), "tank.length"),              # negative size
    (dict(probe_x=0.5), "probe[0].x"),               # probe outside the tank
    (dict(dx=0.05), "numerics.dx"),                  # fewer than 6 particles across the fill
    (dict(dx=1e-6), "numerics.dx"),                  # would not fit in memory
])
def test_bad_case_file_is_rejected_with_the_field(tmp_path, capsys, kwargs, field):
    assert main([write_case(tmp_path, **kwargs), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert field in err and err.count("\n") == 1


def test_exactly_six_particles_across_is_accepted(tmp_path):
    # 0.21 / 0.035 = 5.9999...: the check counts rows as the placement does, not the ratio
    from taichi_slosh.registry import load_case
    from taichi_slosh.settings import CaseError, validate
    assert 0.21 / 0.035 < 6
    case = load_case(write_case(tmp_path, fill=0.21, dx=0.035))
    validate(case)
    case.numerics.dx = 0.21 / 5.4
    with pytest.raises(CaseError, match=r"gives 5 particles across .* dx <= 0.03818"):
        validate(case)


def test_unknown_case_and_option(capsys):
    assert main(["no_such_case"]) == 2
    assert "unknown case" in capsys.readouterr().err
    with pytest.raises(SystemExit) as e:
        main(["pitch", "--no-such-option"])
    assert e.value.code == 2
    assert main(["pitch", "--set", "kgc=maybe"]) == 2
    assert "features.kgc" in capsys.readouterr().err


def test_bad_input_needs_no_taichi(tmp_path):
    # validation happens before Taichi is even imported
    code = ("import sys; from taichi_slosh.cli import main; rc = main([sys.argv[1]]); "
            "assert 'taichi' not in sys.modules; sys.exit(rc)")
    r = subprocess.run([sys.executable, "-c", code, write_case(tmp_path, fill=0.5)], capture_output=True, text=True)
    assert r.returncode == 2 and "fluid_block[0].height" in r.stderr


def test_unstable_run_stops_with_code_3_and_readable_results(tmp_path):
    out = tmp_path / "bad"
    # a time step ten times the acoustic limit: the state blows up within a few steps
    r = run_cli(write_case(tmp_path), "--set", "numerics.cfl=1.0", "--set", "numerics.sound_speed=0.3",
                "--set", "numerics.force_factor=1.0", "--t-end", "1.0", "--out", str(out), "--quiet")
    assert r.returncode == 3, r.stdout + r.stderr
    assert "t =" in r.stderr and "step" in r.stderr
    with h5py.File(out / "results.h5", "r") as f:
        assert f.attrs["status"].startswith("unstable")
        assert len(f["probes/gauge/t"]) >= 1


def test_frame_size_outside_the_recorder_range_is_refused(tmp_path, capsys):
    from taichi_slosh.output.frames import FRAME_PIXELS
    small = f"{FRAME_PIXELS[0] - 1}x{FRAME_PIXELS[0] - 1}"
    with pytest.raises(SystemExit) as e:
        main(["pitch", "--frames", "--frame-size", small, "--out", str(tmp_path / "o")])
    assert e.value.code == 2 and "--frame-size" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


def test_preset_keeps_the_case_files_own_switches(tmp_path):
    from taichi_slosh.cli import build_case, run_parser
    path = tmp_path / "tuned.toml"
    path.write_text(CASE_TOML.format(length=0.4, fill=0.1, probe_x=0.05, dx=0.01)
                    + "[features]\npreset = \"improved\"\nartificial_viscosity = 0.05\n")
    case = build_case(run_parser().parse_args([str(path), "--preset", "delta"]))
    assert case.features.preset == "delta"
    assert case.features.artificial_viscosity == 0.05          # the file's, not delta's 0.01
    assert case.features.density_diffusion == 0.1               # delta's own
    assert case.features.label == "delta, artificial_viscosity=0.05"
    case = build_case(run_parser().parse_args([str(path), "--set", "kgc=off"]))
    assert case.features.label == "improved, kgc=False, artificial_viscosity=0.05"


def test_two_corrections_of_the_pressure_term_are_refused(capsys):
    # the default's reverse KGC and the paper's KGC correct the same term
    assert main(["pitch", "--set", "kgc=on"]) == 2
    err = capsys.readouterr().err
    assert "features.reverse_kgc" in err and "kgc=off" in err
    assert main(["pitch", "--set", "continuity_walls=sideways"]) == 2
    assert "features.continuity_walls" in capsys.readouterr().err
    # the smoothing is of the reverse KGC's L: without it, a refusal, not a silent no-op
    assert main(["pitch", "--preset", "delta", "--set", "smoothed_correction=on"]) == 2
    assert "features.smoothed_correction" in capsys.readouterr().err


def test_a_pair_list_skin_outside_its_range_is_refused(capsys):
    assert main(["pitch", "--set", "numerics.neighbour_skin=1.5"]) == 2
    assert "numerics.neighbour_skin: must lie in [0.0, 1.0], got 1.5" in capsys.readouterr().err
    assert main(["pitch", "--set", "neighbour_skin=-0.1"]) == 2
    assert "numerics.neighbour_skin: must lie in [0.0, 1.0], got -0.1" in capsys.readouterr().err


def test_the_summary_names_every_file_the_run_wrote(tmp_path):
    for extra, paraview in (((), True), (("--no-paraview",), False)):
        out = tmp_path / ("with" if paraview else "without")
        r = run_cli("free_oscillation", "--dx", "0.025", "--t-end", "0.05", "--out", str(out), *extra)
        assert r.returncode == 0, r.stderr
        wrote = [line for line in r.stdout.splitlines() if line.strip().startswith("wrote ")][-1]
        named = {os.path.basename(p.strip()) for p in wrote.strip()[len("wrote "):].split(",")}
        assert named == {"results.h5", "probes.png"} | ({"particles.vtkhdf"} if paraview else set())
        assert all((out / name).is_file() for name in named)
        assert (out / "particles.vtkhdf").is_file() == paraview
