"""Presets and switches: every preset survives a short surge run; switched-off terms are not
compiled in; the interpolation of virtual particles."""
import dataclasses

import numpy as np
import pytest

import taichi_slosh as ts
from taichi_slosh.settings import PRESETS, SCHEME_SWITCHES, Features
from taichi_slosh.solver.walls import REPULSIVE
from taichi_slosh.theory import wave_elevation
from helpers import hydrostatic_case, surge_case


@pytest.mark.parametrize("preset, cfl", [("consistent", 0.5), ("delta", 0.4)])
def test_each_preset_steps_at_its_own_cfl(preset, cfl):
    # dt = cfl h / (c + |v|max) at the start, where the fill is at rest; the default was measured
    # at 0.5, the others at 0.4 (settings.PRESET_CFL); numerics.cfl overrides both
    case = surge_case(preset=preset, t_end=0.1)
    sim = ts.Simulation(case)
    assert sim.dt == pytest.approx(cfl * case.h_factor * case.numerics.dx / sim.sound_speed, rel=1e-9)
    case.numerics.cfl = 0.3
    assert case.cfl == 0.3


@pytest.mark.parametrize("preset", sorted(PRESETS))
def test_every_preset_survives_a_short_surge(preset):
    case = surge_case(preset=preset, t_end=0.8)
    sim = ts.Simulation(case)
    sim.run()
    t, eta = sim.probe("gauge")
    assert np.all(np.isfinite(eta))
    ref = wave_elevation(case, 0.05, t)
    assert np.max(np.abs(eta - ref)) < 0.5 * np.ptp(ref) + case.numerics.dx
    x = sim.positions()
    assert x[:, 0].min() > 0 and x[:, 0].max() < case.tank.length
    rho = sim.densities()
    assert np.abs(rho / 1000.0 - 1).max() < 0.05          # weakly compressible: within 5%
    compiled = sim.stats()["compiled_terms"]
    assert ("kgc" in compiled) == case.features.kgc
    assert ("turbulence" in compiled) == case.features.turbulence
    assert ("density_diffusion" in compiled) == (case.features.density_diffusion > 0)
    assert ("ghost_layers" in compiled) == (case.features.boundary == "coupled")
    assert "motion" in compiled and "rotation" not in compiled


@pytest.mark.parametrize("preset", sorted(PRESETS))
def test_every_preset_sets_every_switch_that_tells_the_schemes_apart(preset):
    # the dataclass defaults are the default preset's: a switch a preset leaves out follows
    # every change to the default (the paper's presets took the default's hyperviscosity)
    assert set(SCHEME_SWITCHES) <= {f.name for f in dataclasses.fields(Features)}
    missing = set(SCHEME_SWITCHES) - set(PRESETS[preset])
    assert not missing, missing


def test_still_tank_compiles_no_motion():
    sim = ts.Simulation(hydrostatic_case(t_end=0.01))
    assert "motion" not in sim.stats()["compiled_terms"]


@pytest.mark.parametrize("interpolation", ["mls", "shepard"])
def test_mls_walls_reproduce_a_linear_density(interpolation):
    # without the hydrostatic term, the virtual density is interpolated from the fluid's,
    # which starts linear in y: MLS extrapolates it to the wall rows exactly, Shepard does not
    case = hydrostatic_case(t_end=0.01, interpolation=interpolation, wall_hydrostatic=False)
    sim = ts.Simulation(case)
    s = sim.solver
    x, kind = sim.wall_positions()
    rho = s.walls.rho.to_numpy()
    h = s.h
    bottom = (x[:, 1] < 0) & (x[:, 0] > 2 * h) & (x[:, 0] < case.tank.length - 2 * h)
    expected = 1000.0 * (1 + 9.81 * (0.3 - x[bottom, 1]) / sim.sound_speed**2)
    err = np.abs(rho[bottom] / expected - 1).max()
    assert np.count_nonzero(bottom & (kind == REPULSIVE)) > 10
    if interpolation == "mls":
        assert err < 1e-9
    else:
        assert err > 1e-5


def test_mls_walls_hold_a_surging_tank():
    # MLS velocities mirrored into the wall threw a particle through the left wall at 0.11 s
    # of this run (the surface corner's one-sided support); now the fit gives the pressure only
    case = surge_case(dx=0.04, t_end=0.4)
    case.features.interpolation = "mls"
    sim = ts.Simulation(case)
    sim.run()
    x = sim.positions()
    assert sim.t >= 0.4 - 1e-9
    assert (x[:, 0] > 0).all() and (x[:, 0] < case.tank.length).all() and (x[:, 1] > 0).all()
    t, p = sim.probe("wall")
    assert np.all(np.isfinite(p)) and p.max() < 2 * 1000.0 * 9.81 * 0.3
