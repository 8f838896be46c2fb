"""Measured motions from a CSV file and sums of harmonics: numpy only, no Taichi."""
import math

import numpy as np
import pytest

from taichi_slosh.cli import main
from taichi_slosh.kinematics import kinematics
from taichi_slosh.output.results import case_from_json, case_to_json
from taichi_slosh.settings import CaseError, case_from_dict, validate

BASE = dict(tank=dict(length=0.5, height=0.3), fluid_block=dict(height=0.1), numerics=dict(dx=0.01, t_end=2.0))
SURGE = dict(amplitude=0.02, period=1.5, phase_deg=30.0)     # m
PITCH = dict(amplitude_deg=4.0, period=1.1, phase_deg=-20.0)


def sampled(path, t, surge=None, pitch=None, header="t,surge,pitch"):
    """A CSV record of the harmonics above at times t (pitch in degrees)."""
    w_s, w_p = 2 * math.pi / SURGE["period"], 2 * math.pi / PITCH["period"]
    s = SURGE["amplitude"] * np.sin(w_s * t + math.radians(SURGE["phase_deg"])) if surge is None else surge
    p = PITCH["amplitude_deg"] * np.sin(w_p * t + math.radians(PITCH["phase_deg"])) if pitch is None else pitch
    np.savetxt(path, np.column_stack([t, s, p]), delimiter=",", header=header, comments="", fmt="%.10g")
    return str(path)


def case(motion, tmp_path, t_end=2.0):
    data = dict(BASE, motion=motion)
    data["numerics"] = dict(BASE["numerics"], t_end=t_end)
    return validate(case_from_dict(data, base_dir=str(tmp_path)))


def test_a_sampled_sine_gives_the_harmonic_velocity_and_acceleration(tmp_path):
    sampled(tmp_path / "ship.csv", np.arange(0.0, 2.0 + 1e-9, 0.02))       # 50 Hz
    measured = case(dict(surge=dict(file="ship.csv"), pitch=dict(file="ship.csv")), tmp_path)
    exact = case(dict(surge=SURGE, pitch=PITCH), tmp_path)
    t = np.linspace(0.0, 2.0, 401)      # the whole run, ends included
    m = np.array([[getattr(kinematics(measured, x), k) for k in ("surge", "surge_acceleration", "angle",
                   "angular_velocity", "angular_acceleration")] for x in t])
    e = np.array([[getattr(kinematics(exact, x), k) for k in ("surge", "surge_acceleration", "angle",
                   "angular_velocity", "angular_acceleration")] for x in t])
    w_s, w_p = 2 * math.pi / SURGE["period"], 2 * math.pi / PITCH["period"]
    a_s, a_p = SURGE["amplitude"], math.radians(PITCH["amplitude_deg"])
    scale = np.array([a_s, a_s * w_s**2, a_p, a_p * w_p, a_p * w_p**2])
    error = np.abs(m - e).max(axis=0) / scale
    inside = np.abs(m - e)[(t > 0.1) & (t < 1.9)].max(axis=0) / scale
    assert error[[0, 2]].max() < 1e-4           # displacement, angle
    assert error[3] < 1e-3                      # angular velocity
    assert error[[1, 4]].max() < 0.02           # accelerations: within 2% at the record's ends (t = 0)
    assert inside[[1, 4]].max() < 0.002         # and 0.2% inside it
    assert measured.motion.pitch.amplitude == pytest.approx(a_p, rel=1e-4)   # read in degrees


def test_smoothing_keeps_noise_out_of_the_acceleration(tmp_path):
    t = np.arange(0.0, 2.0 + 1e-9, 0.01)
    rng = np.random.default_rng(3)
    w = 2 * math.pi / SURGE["period"]
    clean = SURGE["amplitude"] * np.sin(w * t + math.radians(SURGE["phase_deg"]))
    sampled(tmp_path / "noisy.csv", t, surge=clean + 1e-4 * rng.standard_normal(len(t)))   # 0.1 mm noise
    exact = case(dict(surge=SURGE), tmp_path)
    tt = np.linspace(0.0, 2.0, 401)
    truth = np.array([kinematics(exact, x).surge_acceleration for x in tt])
    peak = SURGE["amplitude"] * w**2

    def worst(smoothing_period):
        c = case(dict(surge=dict(file="noisy.csv", smoothing_period=smoothing_period)), tmp_path)
        return np.abs(np.array([kinematics(c, x).surge_acceleration for x in tt]) - truth).max() / peak

    assert worst(0.0) > 1.0          # interpolating 0.1 mm noise: accelerations off by more than their size
    assert worst(0.3) < 0.15         # a fifth of the period smoothed out: within 15%


def test_a_sum_of_harmonics_adds_them(tmp_path):
    second = dict(amplitude=0.005, period=0.5, phase_deg=90.0)
    both = case(dict(surge=[SURGE, second]), tmp_path)
    one, two = case(dict(surge=SURGE), tmp_path), case(dict(surge=second), tmp_path)
    for t in (0.0, 0.3, 1.7):
        k, k1, k2 = kinematics(both, t), kinematics(one, t), kinematics(two, t)
        assert k.surge == pytest.approx(k1.surge + k2.surge, abs=1e-15)
        assert k.surge_acceleration == pytest.approx(k1.surge_acceleration + k2.surge_acceleration, abs=1e-12)
    # amplitude and period bound the sum's peaks, for the sound speed of Eq. (9)
    m = both.motion.surge
    w = 2 * math.pi / m.period
    assert m.amplitude == pytest.approx(0.025)
    assert m.amplitude * w >= 0.02 * 2 * math.pi / 1.5 + 0.005 * 2 * math.pi / 0.5 - 1e-12
    assert m.amplitude * w**2 >= 0.02 * (2 * math.pi / 1.5) ** 2 + 0.005 * (2 * math.pi / 0.5) ** 2 - 1e-12


def test_motions_survive_the_results_record_exactly(tmp_path):
    sampled(tmp_path / "ship.csv", np.arange(0.0, 2.0 + 1e-9, 0.02))
    for motion in (dict(surge=dict(file="ship.csv", smoothing_period=0.1), pitch=dict(file="ship.csv")),
                   dict(pitch=[PITCH, dict(amplitude_deg=1.0, period=0.7)], surge=SURGE)):
        c = case(motion, tmp_path)
        assert case_from_json(case_to_json(c)).motion == c.motion      # exact: a resume steps the same


CASE = """
[tank]
length = 0.5
height = 0.3
[[fluid_block]]
height = 0.1
[motion.surge]
file = "ship.csv"
{extra}
[numerics]
dx = 0.01
t_end = 2.0
"""


@pytest.mark.parametrize("edit, field", [
    (lambda t, s: (t[::-1].copy(), s), "motion.surge.file"),                  # time runs backwards
    (lambda t, s: (t, np.where(t > 1.0, np.nan, s)), "motion.surge.file"),    # a gap in the data
    (lambda t, s: (t * 0.5, s), "motion.surge.file"),                         # ends at 1 s, t_end 2 s
    (None, "motion.surge.file"),                                              # no such file
    ("column = \"heave\"", "motion.surge.column"),                            # no such column
    ("smoothing_period = -1.0", "motion.surge.smoothing_period"),
])
def test_bad_motion_files_are_refused_with_exit_2(tmp_path, capsys, edit, field):
    t = np.arange(0.0, 2.0 + 1e-9, 0.05)
    extra = edit if isinstance(edit, str) else ""
    if edit is not None:
        tt, s = (t, np.sin(t)) if isinstance(edit, str) else edit(t, np.sin(t))
        sampled(tmp_path / "ship.csv", tt, surge=s)
    path = tmp_path / "case.toml"
    path.write_text(CASE.format(extra=extra))
    assert main([str(path), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert field in err and err.count("\n") == 1, err
    assert not (tmp_path / "o").exists()
