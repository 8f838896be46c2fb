"""The step's pair list against the cell walk it replaces."""

import numpy as np

import taichi_slosh as ts
import taichi_slosh.solver.pairs as pairs
from helpers import surge_case


def rates_after_a_clump(monkeypatch, capacity_factor):
    """Rates of a short surge in which 90 particles were pushed into one spot, more
    neighbours than the list holds at the default capacity for some of them."""
    monkeypatch.setattr(pairs, "LIST_CAPACITY_FACTOR", capacity_factor)
    case = surge_case(dx=0.04, t_end=0.1, preset="consistent")
    sim = ts.Simulation(case)
    sim.run()
    x = sim.solver.fluid.x.to_numpy()
    centre = np.array([0.8, 0.3])
    nearest = np.argsort(np.linalg.norm(x - centre, axis=1))[:90]
    rng = np.random.default_rng(3)
    x[nearest] = centre + rng.uniform(-0.5, 0.5, (90, 2)) * sim.solver.h
    sim.solver.fluid.x.from_numpy(x)
    sim.refresh()
    order = np.argsort(sim.solver.fluid.pid.to_numpy())
    count = sim.solver.pairs.count.to_numpy()[order]
    return (sim.solver.fluid.drho.to_numpy()[order], sim.solver.fluid.acc.to_numpy()[order], count,
            sim.solver.pairs.capacity)


def test_the_list_and_its_overflow_give_the_walks_sums(monkeypatch):
    drho, acc, count, capacity = rates_after_a_clump(monkeypatch, 3.0)
    assert count.max() > capacity            # the clump overflows the list: those particles walk
    assert (count <= capacity).mean() > 0.5  # the rest read it
    walked_drho, walked_acc, _, small = rates_after_a_clump(monkeypatch, 0.01)
    assert small == 1                        # every particle overflows: all walk
    assert np.abs(drho - walked_drho).max() <= 1e-9 * np.abs(walked_drho).max()
    assert np.abs(acc - walked_acc).max() <= 1e-9 * np.abs(walked_acc).max()
