"""A baffle plate in the fill: the fluid beside it stands and sums as beside a wall."""
import numpy as np
import pytest

import taichi_slosh as ts
from taichi_slosh.solver.geometry import place_fluid
from helpers import baffle_case


@pytest.mark.parametrize("x, thickness", [(0.865, 0.0), (0.52, 0.0), (0.52, 0.08)])
def test_the_columns_beside_a_plate_stand_half_a_spacing_from_it(x, thickness):
    """As beside a tank wall, wherever the plate stands: one lattice over the whole tank put the
    columns 0.004 and 0.016 m from a plate at x = 0.52 (dx = 0.02)."""
    dx = 0.02
    case = baffle_case(dx=dx, x=x, thickness=thickness)
    columns = np.unique(np.round(place_fluid(case).position[:, 0], 12))
    for face, side in ((x - thickness / 2, -1), (x + thickness / 2, 1)):
        gap = (columns - face) * side
        assert gap[gap > 0].min() == pytest.approx(dx / 2, rel=0.02)
    if thickness > 0:   # and the fluid over a thick baffle stands on its top
        over = place_fluid(case).position
        over = over[np.abs(over[:, 0] - x) < thickness / 2]
        assert len(np.unique(np.round(over[:, 0], 12))) == 4
        assert over[:, 1].min() == pytest.approx(0.30 + dx / 2, rel=0.02)


@pytest.mark.parametrize("x, thickness", [(0.865, 0.0), (0.52, 0.0), (0.52, 0.08)])
def test_the_fluid_beside_and_above_a_plate_sums_the_lattice_mass(x, thickness):
    """sum_j m_j W_ij at rest, over fluid and walls, near a plate: the lattice's own, as in the
    bulk (0.5%). Before the fluid behind a thin plate was hidden, the fluid beside it counted
    both that fluid and its own face's rows (+23%), and the column under the tip added 12%
    above it; 15-22% in all here. A thick baffle's top corners stay 6% off: its top stands half
    a row into the lattice of the columns beside it, and the fluid over it stands on the top."""
    dx, top = 0.04, 0.30
    sim = ts.Simulation(baffle_case(dx=dx, x=x, thickness=thickness))
    error, full = sim.diagnostics.density_consistency()
    pos = sim.solver.fluid.x.to_numpy()
    near = (np.abs(pos[:, 0] - x) < thickness / 2 + 3 * dx) & (pos[:, 1] < top + 3 * dx)
    assert near.sum() > 40
    assert full[near].all()          # they read as inside the fluid, not at a surface
    corner = np.abs(pos[:, 1] - top) < dx if thickness > 0 else np.zeros(len(pos), bool)
    assert np.abs(error[near & ~corner]).max() < 0.005
    assert np.abs(error[near]).max() < 0.07


def test_a_still_tank_with_a_plate_stays_nearly_still():
    """Without motion, the fluid around a thin plate's tip settles into place: within 0.5 s no
    particle moves faster than 0.03 m/s (0.012 sqrt(g H)). The fluid seeing through the plate
    ran at 0.49 m/s there."""
    sim = ts.Simulation(baffle_case(dx=0.04, t_end=0.5))
    sim.run()
    speed = np.linalg.norm(sim.velocities(), axis=1)
    assert speed.max() < 0.03


def edge_consistency(edge_summation, t_end: float):
    """The consistency errors of the fluid within 4h of the plate's edge after a surge
    (edge_summation None: the default preset's)."""
    settings = {} if edge_summation is None else {"features.edge_summation": edge_summation}
    case = ts.apply_overrides(baffle_case(dx=0.04, t_end=t_end, moving=True), settings=settings)
    sim = ts.Simulation(case)
    sim.run()
    error, full = sim.diagnostics.density_consistency()
    x = sim.solver.fluid.x.to_numpy()
    near = full & (np.hypot(x[:, 0] - 0.865, x[:, 1] - 0.30) < 4 * sim.solver.h)
    return np.abs(error[near]), sim.stats()["compiled_terms"], sim


def test_the_density_at_a_plates_edge_follows_its_particles():
    """The flow past a plate's edge swaps pairs at once between the fluid behind the plate and
    the rows in its place. Drawn to its sum there, as the default does, the density keeps up
    with the particles: after 3 s of surge at dx = 0.04, 95% of the fluid within 4h of the edge
    is within 4% of its spacing's density (1.0% measured), against 8.6% without."""
    summed, terms, _ = edge_consistency(None, 3.0)
    plain, plain_terms, _ = edge_consistency(0.0, 3.0)
    assert "edge_summation" in terms and "edge_summation" not in plain_terms
    assert len(summed) > 50 and len(plain) > 50
    assert np.percentile(summed, 95) < 0.04
    assert np.percentile(plain, 95) > 0.05


def test_an_edge_summation_outside_its_range_is_refused_by_name():
    with pytest.raises(ts.CaseError, match=r"features\.edge_summation.*\[0(\.0)?, 1(\.0)?\]"):
        ts.validate(ts.apply_overrides(baffle_case(), settings={"features.edge_summation": 1.5}))
