"""Signal tools of theory.py that the benches read wall pressures with."""
import math

import numpy as np

import taichi_slosh as ts
from helpers import hydrostatic_case

from taichi_slosh.theory import acoustic_frequency, split_bands


def test_split_bands_separates_a_load_from_its_acoustic_ringing():
    # 8 s at 100 Hz: a 0.318 Hz load (the 2 rad/s pitch), its 1.6 Hz transient and a 17 Hz
    # ringing (the 4-degree case's c / 4 H), each a whole number of cycles over the window
    t = np.arange(800) * 0.01
    load = 327.0 * np.sin(2 * math.pi * 0.375 * t) + 20.0 * np.cos(2 * math.pi * 1.625 * t)
    ringing = 30.0 * np.sin(2 * math.pi * 17.25 * t + 0.4)
    low, high = split_bands(t, 2894.0 + load + ringing, 8.6)
    assert np.abs(low - 2894.0 - load).max() < 1e-9
    assert np.abs(high - ringing).max() < 1e-9


def _released_column(**settings):
    """The still tank started at rho0 everywhere instead of hydrostatically: gravity compresses
    the column, and its bottom pressure rings about rho g H."""
    case = hydrostatic_case("consistent", dx=0.015, t_end=0.3, **settings)
    case.numerics.probe_interval = 0.001
    sim = ts.Simulation(case)
    sim.solver.fluid.rho.fill(case.fluid.density)
    sim.run()
    t, p = sim.probe("bottom")
    return sim, t, p - 1000.0 * 9.81 * 0.3


def test_a_released_column_rings_at_the_acoustic_frequency_and_a_bulk_viscosity_damps_it():
    # c / (4 H) is 20.2 Hz here; the SPH column acts about 0.75 dx deeper (19.4 Hz at
    # dx = 0.015, 18.8 Hz at 0.03). zeta = 1.5 h c takes the ringing down by more than 3x in
    # 0.15 s (the default's own damping: about 1.3 /s)
    sim, t, ringing = _released_column(bulk_viscosity=0.0)
    upward = np.where((ringing[:-1] < 0) & (ringing[1:] >= 0))[0]
    assert len(upward) >= 5
    assert abs(1.0 / np.diff(t[upward]).mean() / acoustic_frequency(0.3, sim.sound_speed) - 1) < 0.06
    _, _, damped = _released_column(bulk_viscosity=1.5)
    late = t >= 0.15
    assert damped[late].std() < 0.3 * ringing[late].std()
