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


PITCH_TANK = dict(length=0.92, depth=0.465, amplitude=math.radians(4.0), period=math.pi, centre_height=0.31 - 0.465)


def test_a_pitch_from_rest_starts_level_and_at_rest_in_the_tank():
    from taichi_slosh.theory import pitch_elevation
    for phase in (math.pi, 0.7):
        for x in (0.05, 0.3, 0.87):
            eta = pitch_elevation(**PITCH_TANK, phase=phase, x=x, t=np.array([0.0, 1e-7, 2e-7]), from_rest=True)
            assert abs(eta[0]) < 1e-12
            assert abs((eta[1] - eta[0]) / 1e-7) < 1e-6    # d eta / dt, m/s
    # the steady response alone starts moving
    steady = pitch_elevation(**PITCH_TANK, phase=math.pi, x=0.87, t=np.array([0.0, 1e-7]))
    assert abs((steady[1] - steady[0]) / 1e-7) > 0.03   # 0.059 m/s


def test_a_pitch_about_a_far_centre_from_rest_is_the_surge_from_rest():
    """Turning by A / Z about a point Z below moves the tank by S = -theta Z: as Z grows the
    pitch's oscillator (K_n = 1 + w_n^2 Q_n / g, from the steady gain) and its start from rest
    must give VALIDATION.md's transient surge formula, derived independently."""
    from taichi_slosh.theory import pitch_elevation, surge_elevation
    t = np.linspace(0.0, 5.0, 51)
    for phase in (0.0, 1.0):
        surge = surge_elevation(1.73, 0.6, -0.005, 1.3, phase, 0.05, t)
        pitch = pitch_elevation(1.73, 0.6, 0.005 / 1e5, 1.3, phase, -1e5, 0.05, t, from_rest=True)
        assert np.abs(pitch - surge).max() < 1e-3 * np.abs(surge).max()
        steady = pitch_elevation(1.73, 0.6, 0.005 / 1e5, 1.3, phase, -1e5, 0.05, t)
        assert np.abs(steady - surge).max() > 0.1 * np.abs(surge).max()   # the free modes matter


def test_the_start_pressure_at_the_surface_is_rho_g_times_the_free_elevation():
    from taichi_slosh.theory import pitch_elevation, pitch_start_pressure
    t = np.linspace(0.0, 6.0, 61)
    for x in (0.92, 0.6):
        free = (pitch_elevation(**PITCH_TANK, phase=math.pi, x=x, t=t, from_rest=True)
                - pitch_elevation(**PITCH_TANK, phase=math.pi, x=x, t=t))
        p = pitch_start_pressure(**PITCH_TANK, phase=math.pi, x=x, y=0.465, t=t)
        np.testing.assert_allclose(p, 1000.0 * 9.81 * free, atol=1e-9)
        # deeper, the first mode's share falls as cosh(k y) / cosh(k h)
        deep = pitch_start_pressure(**PITCH_TANK, phase=math.pi, x=x, y=0.06, t=t)
        assert 0.3 < np.abs(deep).max() / np.abs(p).max() < 0.5


def test_the_second_order_surge_part_vanishes_where_the_surface_stays_a_plane():
    """A tank accelerated slowly keeps a plane surface, eta = -S'' x_c / g, at any amplitude,
    so its second-order part must vanish; off resonance at 0.7 omega_1 (the bench's surge_offres)
    it is 4% of the linear peak at the gauge by the wall and it grows as the amplitude squared."""
    from taichi_slosh.theory import natural_frequency, surge_elevation, surge_elevation_second_order
    L, h = 1.73, 0.6
    slow = 2 * math.pi / (0.05 * natural_frequency(L, h))   # 22 s: the quasi-static tilt
    t = np.arange(0.0, 5.0, 0.01)
    # 3 m of travel, but under 0.1 m/s^2 over 5 s: the frame sees the acceleration alone
    tilt = surge_elevation(L, h, 3.0, slow, 0.0, 0.05, t)
    second = surge_elevation_second_order(L, h, 3.0, slow, 0.0, 0.05, t)
    # a 7 mm tilt at the wall, with no second-order part: a wave that high off resonance has
    # 0.7% of its height (below), 40 times the 1.6e-4 here
    assert np.abs(tilt).max() > 0.005
    assert np.abs(second).max() < 1e-3 * np.abs(tilt).max()
    T = 2 * math.pi / (0.7 * natural_frequency(L, h))
    t = np.arange(0.0, 2 * T, 0.01)
    peak = np.abs(surge_elevation(L, h, 0.02, T, math.pi / 2, 0.05, t)).max()
    second = surge_elevation_second_order(L, h, 0.02, T, math.pi / 2, 0.05, t)
    assert 0.03 < np.sqrt(np.mean(second**2)) / peak < 0.06
    half = surge_elevation_second_order(L, h, 0.01, T, math.pi / 2, 0.05, t)
    assert np.abs(4 * half - second).max() < 1e-9 * np.abs(second).max() + 1e-15
