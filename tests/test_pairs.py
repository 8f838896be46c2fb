"""The step's pair list against the cell walk it replaces."""

import numpy as np
import taichi as ti

import taichi_slosh as ts
import taichi_slosh.solver.pairs as pairs
from taichi_slosh.solver.walls import NO_TIP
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


@ti.kernel
def _seen_from(walls: ti.template(), px: float, py: float, out: ti.types.ndarray()):
    for b in range(walls.n):
        out[b] = 1 if walls.faces(b, ti.Vector([px, py])) else 0


def test_a_baffle_side_is_seen_only_through_the_face_below_its_top():
    """A point beside a thin plate sees the rows behind the plate's face on its side where the
    line of sight crosses the face below the top, and none where it passes over the top."""
    case = ts.load_case("baffle_d30")
    case = ts.apply_overrides(case, preset="consistent", settings=dict(dx=0.04, t_end=0.01, snapshot_interval=0.0))
    sim = ts.Simulation(case)
    w, dx = sim.solver.walls, case.numerics.dx
    plate, top = case.baffles[0].x, case.baffles[0].height
    x, tip = w.x.to_numpy(), w.tip.to_numpy()
    left_rows = (tip < NO_TIP) & (x[:, 0] > plate)      # behind the left face
    out = np.zeros(w.n, dtype=np.int32)
    for py, hidden in ((top - 2 * dx, 0), (top + 0.5 * dx, 1)):
        px = plate - 0.5 * dx
        _seen_from(w, px, py, out)
        near = left_rows & (np.hypot(x[:, 0] - px, x[:, 1] - py) < 2 * sim.solver.h)
        xb = x[near]
        crossing = xb[:, 1] + (plate - xb[:, 0]) / (px - xb[:, 0]) * (py - xb[:, 1])
        assert near.sum() >= 3 and (crossing > top).sum() >= hidden
        assert np.array_equal(out[near] == 1, crossing <= top)
    # above the top, the row under it is hidden, though the point is on the face's side
    under = left_rows & (np.abs(x[:, 0] - (plate + 0.5 * dx)) < 1e-9) & (np.abs(x[:, 1] - (top - 0.5 * dx)) < 0.6 * dx)
    assert under.sum() == 1 and out[under][0] == 0
    _seen_from(w, plate - 0.5 * dx, top - 2 * dx, out)
    assert out[under][0] == 1


@ti.kernel
def _visit(loop: ti.template(), n: ti.i32, visits: ti.template()):
    loop.each(n, _count_visit, visits)


@ti.func
def _count_visit(i, visits: ti.template()):
    ti.atomic_add(visits[i], 1)


def test_the_balanced_loop_visits_every_particle_once():
    from taichi_slosh.solver.loops import BLOCK, BalancedLoop
    visits = ti.field(ti.i32, 4000)
    for threads in (2, 3):
        loop = BalancedLoop(cpu=True, threads=threads)
        for n in (0, 1, BLOCK - 1, BLOCK, BLOCK + 1, 511, 513, 1000, 3001):
            visits.fill(0)
            _visit(loop, n, visits)
            counts = visits.to_numpy()
            assert (counts[:n] == 1).all(), (threads, n)
            assert (counts[n:] == 0).all(), (threads, n)


def test_the_step_gives_the_same_bits_with_a_plain_loop(monkeypatch):
    import taichi_slosh.solver.step as step
    from taichi_slosh.solver.loops import BalancedLoop

    def state(balanced):
        # two workers even on one core: they then run one after the other
        monkeypatch.setattr(step, "BalancedLoop", lambda cpu, threads: BalancedLoop(balanced, 2))
        sim = ts.Simulation(surge_case(dx=0.04, t_end=0.1, preset="consistent"))
        assert sim.solver.pair_loop.workers == (2 if balanced else 0)
        sim.run()
        return sim.solver.fluid.x.to_numpy(), sim.solver.fluid.v.to_numpy()

    (x, v), (x_plain, v_plain) = state(True), state(False)
    assert np.array_equal(x, x_plain) and np.array_equal(v, v_plain)
