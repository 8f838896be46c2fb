"""Fast stress cases (the full envelope is tools/stress.py): resonant surge for every preset,
a steep pitch, a large time-step factor and a long free oscillation must survive; the long
run must conserve volume, and without KGC a free wave must conserve energy."""
import math

import pytest

import taichi_slosh as ts
from taichi_slosh.settings import PRESETS, apply_overrides
from taichi_slosh.stability import survives
from taichi_slosh.theory import natural_frequency
from helpers import free_oscillation_case, surge_case

T1_SURGE = 2 * math.pi / natural_frequency(1.73, 0.6)


@pytest.mark.parametrize("preset", sorted(PRESETS))
def test_resonant_surge_survives_two_periods(preset):
    case = surge_case(dx=0.06, t_end=2 * T1_SURGE, preset=preset)
    case.motion.surge.period = T1_SURGE
    res = survives(case)
    assert res.survived, res.reason
    assert abs(res.volume_drift) < 0.01


def test_the_kinetic_energy_bound_is_the_fill_dropped_through_the_tilted_tank():
    from taichi_slosh.stability import energy_bound
    case = ts.load_case("pitch")
    L, H, g = case.tank.length, case.tank.height, case.fluid.gravity
    case.motion.pitch.amplitude = math.radians(30)
    assert energy_bound(case, 2.0) == pytest.approx(2.0 * g * (H * math.cos(math.pi / 6) + L / 2), rel=1e-12)
    case.motion.pitch.amplitude = -math.radians(30)   # the other way first: the same tilt
    assert energy_bound(case, 2.0) == pytest.approx(2.0 * g * (H * math.cos(math.pi / 6) + L / 2), rel=1e-12)
    case.motion.pitch = None
    assert energy_bound(case, 2.0) == pytest.approx(2.0 * g * H, rel=1e-12)   # at rest: m g H


def test_pitch_at_15_degrees_survives_the_first_impact():
    case = apply_overrides(ts.load_case("pitch"), settings={"numerics.dx": 0.005, "numerics.t_end": 0.8})
    case.motion.pitch.amplitude = math.radians(15)
    res = survives(case)
    assert res.survived, res.reason


@pytest.mark.parametrize("preset, dx, t_end", [("improved", 0.06, 1.5), ("consistent", 0.04, 0.5)])
def test_time_step_factor_one_survives(preset, dx, t_end):
    # consistent's bulk viscosity holds the step to 0.75 h^2 / zeta: without that limit its
    # surge at dx = 0.04 and CFL 0.9 threw a particle out of the tank at 0.19 s (at 1.0, here: 0.16 s)
    case = apply_overrides(surge_case(dx=dx, t_end=t_end, preset=preset),
                           settings={"numerics.cfl": 1.0, "numerics.force_factor": 1.0})
    res = survives(case)
    assert res.survived, res.reason


def free_run(periods):
    """Free first-mode sloshing of the 0.3 m tank at 8 particles across, for `periods`."""
    h = 0.12
    return free_oscillation_case(dx=h / 8, amplitude=0.006,
                                 t_end=periods * 2 * math.pi / natural_frequency(0.3, h))


def test_long_free_oscillation_keeps_volume():
    res = survives(free_run(5), check_every=0.5)
    assert res.survived, res.reason
    assert abs(res.volume_drift) < 0.005
    assert abs(res.mean_density_drift) < 0.005


def test_without_kgc_a_free_wave_conserves_energy():
    # the symmetric pressure term conserves energy: over 10 periods at 8 particles across
    # the drift is 4e-5 m g H. With KGC in the pressure term (L_i grad W is not
    # antisymmetric) `improved` loses 1.7e-2 m g H over the same run (docs/benchmarks.md).
    res = survives(apply_overrides(free_run(10), preset="improved", settings={"kgc": False}), check_every=1.0)
    assert res.survived, res.reason
    assert abs(res.energy_drift) < 2e-3
