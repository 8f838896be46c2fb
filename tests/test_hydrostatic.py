"""VALIDATION.md 1: still water; bottom pressure against rho g h, containment, pressure noise."""
import numpy as np
import pytest

import taichi_slosh as ts
from helpers import G, RHO, hydrostatic_case

H = 0.3


def settle(preset, **settings):
    case = hydrostatic_case(preset, **settings)
    sim = ts.Simulation(case)
    noise = []
    for t in np.arange(0.4, case.numerics.t_end + 1e-9, 0.1):
        sim.advance_to(t)
        x, p = sim.positions(), sim.pressures()
        noise.append(np.std(p - RHO * G * (H - x[:, 1])))
    t, p_bottom = sim.probe("bottom")
    return sim, float(np.mean(p_bottom[t >= 0.4])), float(np.mean(noise))


@pytest.fixture(scope="module")
def improved():
    return settle("improved")


@pytest.fixture(scope="module")
def traditional():
    return settle("traditional")


def test_bottom_pressure_within_3_percent(improved):
    sim, p_bottom, _ = improved
    assert p_bottom == pytest.approx(RHO * G * H, rel=0.03)


def test_no_particle_leaves_the_tank(improved):
    sim, _, _ = improved
    x = sim.positions()
    L, Ht = sim.case.tank.length, sim.case.tank.height
    assert x[:, 0].min() > 0 and x[:, 0].max() < L and x[:, 1].min() > 0 and x[:, 1].max() < Ht
    # and the water stays at its level: no particle above the still surface by more than dx
    assert x[:, 1].max() < H + sim.case.numerics.dx


def test_water_settles(improved):
    sim, _, _ = improved
    # velocities of a still tank stay a small fraction of the free-fall speed sqrt(2 g h)
    assert np.linalg.norm(sim.velocities(), axis=1).max() < 0.1 * np.sqrt(2 * G * H)


def test_improved_pressure_is_smoother_than_traditional(improved, traditional):
    _, _, noise_improved = improved
    _, _, noise_traditional = traditional
    print(f"pressure noise: improved {noise_improved:.1f} Pa, traditional {noise_traditional:.1f} Pa")
    assert noise_improved < noise_traditional


def test_volume_is_conserved(improved):
    sim, _, _ = improved
    volume = np.sum(sim.masses() / sim.densities())
    # fluid area L x h, up to the compression rho g h / c^2 of the column
    assert volume == pytest.approx(0.6 * H, rel=0.01)
