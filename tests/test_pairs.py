"""The step's pair list against the cell walk it replaces."""

import numpy as np
import pytest
import taichi as ti

import taichi_slosh as ts
import taichi_slosh.solver.pairs as pairs
from taichi_slosh.solver.walls import UNBOUNDED
from helpers import baffle_case, surge_case


def rates_after_a_clump(monkeypatch, capacity_factor, skin=0.0):
    """Rates of a short surge in which 90 particles were pushed into one spot, more
    neighbours than the list holds at the default capacity for some of them."""
    monkeypatch.setattr(pairs, "LIST_CAPACITY_FACTOR", {kind: capacity_factor for kind in pairs.LIST_CAPACITY_FACTOR})
    case = ts.apply_overrides(surge_case(dx=0.04, t_end=0.1, preset="consistent"),
                              settings={"numerics.neighbour_skin": skin})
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
    x, extent = w.x.to_numpy(), w.extent.to_numpy()
    left_rows = (extent[:, 1] < UNBOUNDED[1]) & (x[:, 0] > plate)      # behind the left face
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
    first = left_rows & (np.abs(x[:, 0] - (plate + 0.5 * dx)) < 1e-9) & (x[:, 1] < top)
    under = first & (x[:, 1] == x[first, 1].max())
    assert under.sum() == 1 and out[under][0] == 0
    _seen_from(w, plate - 0.5 * dx, top - 2 * dx, out)
    assert out[under][0] == 1


@ti.kernel
def _plate_between(walls: ti.template(), a: ti.types.ndarray(), b: ti.types.ndarray(), out: ti.types.ndarray()):
    for k in range(a.shape[0]):
        out[k] = 1 if walls.plate_between(ti.Vector([a[k, 0], a[k, 1]]), ti.Vector([b[k, 0], b[k, 1]])) else 0


@pytest.mark.parametrize("thickness", [0.0, 0.08])
def test_a_fluid_pair_through_a_plate_below_its_top_is_hidden(thickness):
    """walls.plate_between against the segment's own geometry, both ways round (bit for bit:
    the antisymmetric momentum takes each pair once), for random pairs around the top."""
    x, top = 0.52, 0.30
    sim = ts.Simulation(baffle_case(dx=0.04, x=x, thickness=thickness))
    rng = np.random.default_rng(5)
    a = np.column_stack([x + rng.uniform(-0.1, 0.1, 4000), top + rng.uniform(-0.1, 0.1, 4000)])
    b = a + rng.uniform(-0.1, 0.1, a.shape)
    ab, ba = np.zeros(len(a), np.int32), np.zeros(len(a), np.int32)
    _plate_between(sim.solver.walls, a, b, ab)
    _plate_between(sim.solver.walls, b, a, ba)
    assert np.array_equal(ab, ba)
    left, right = x - thickness / 2, x + thickness / 2
    lo, hi = np.where((a[:, 0] < b[:, 0])[:, None], a, b), np.where((a[:, 0] < b[:, 0])[:, None], b, a)
    spans = (lo[:, 0] < right) & (hi[:, 0] > left)
    slope = (hi[:, 1] - lo[:, 1]) / np.maximum(hi[:, 0] - lo[:, 0], 1e-300)
    lowest = np.minimum(lo[:, 1] + slope * (np.maximum(lo[:, 0], left) - lo[:, 0]),
                        lo[:, 1] + slope * (np.minimum(hi[:, 0], right) - lo[:, 0]))
    expected = spans & (lowest < top)
    assert 0.05 < expected.mean() < 0.8
    assert np.array_equal(ab == 1, expected)


def baffle_rates_after_a_surge(monkeypatch, capacity_factor, skin):
    monkeypatch.setattr(pairs, "LIST_CAPACITY_FACTOR", {kind: capacity_factor for kind in pairs.LIST_CAPACITY_FACTOR})
    case = ts.apply_overrides(baffle_case(dx=0.04, t_end=0.3, moving=True), settings={"numerics.neighbour_skin": skin})
    sim = ts.Simulation(case)
    sim.run()
    sim.refresh()
    order = np.argsort(sim.solver.fluid.pid.to_numpy())
    return sim.solver.fluid.drho.to_numpy()[order], sim.solver.fluid.acc.to_numpy()[order], sim


def test_every_pair_path_hides_the_fluid_behind_a_plate(monkeypatch):
    """A list made each step (the plate tested when listing), a kept list (tested in each
    pass, the vectorised first pass included) and cell walks (every particle overflowing its
    list) give the same rates beside a plate, and none pairs a particle with the fluid behind it."""
    drho, acc, sim = baffle_rates_after_a_surge(monkeypatch, 2.0, 0.0)
    x = sim.positions()
    beside = (np.abs(x[:, 0] - 0.865) < 0.04) & (x[:, 1] < 0.30)
    assert beside.sum() >= 10
    for capacity_factor, skin in ((2.0, 0.3), (0.01, 0.0)):
        other_drho, other_acc, _ = baffle_rates_after_a_surge(monkeypatch, capacity_factor, skin)
        assert np.abs(drho - other_drho).max() <= 1e-9 * np.abs(drho).max()
        assert np.abs(acc - other_acc).max() <= 1e-9 * np.abs(acc).max()
    error, _ = sim.diagnostics.density_consistency()   # in slot order
    slots = sim.solver.fluid.x.to_numpy()
    beside = (np.abs(slots[:, 0] - 0.865) < 0.04) & (slots[:, 1] < 0.30)
    assert np.abs(error[beside]).max() < 0.02   # the fluid seeing through the plate summed 23% more


@ti.data_oriented
class _Visits:
    """Three phases over n items; each phase reads what the one before wrote, at other items.
    Between them, one body in two phases with different params (compiled in once)."""

    def __init__(self, n, loop_of):
        from taichi_slosh.solver.loops import LIGHT_BLOCK, Phase
        self.n = n
        self.first, self.second, self.third, self.shared = (ti.field(ti.i32, max(n, 1)) for _ in range(4))
        self.phases = (Phase(self._first, n), Phase(self._shared, n, param=1), Phase(self._shared, n, param=10),
                       Phase(self._second, n, LIGHT_BLOCK), Phase(self._third, 1, serial=True))
        self.loop = loop_of(len(self.phases))

    @ti.func
    def _shared(self, i, arg, param):
        # param 1 sets 1; param 10 then makes 10 * 1 + 10 = 20 (1 if they ran the other way round)
        self.shared[i] = 10 * (self.shared[i] % 10) * (param // 10) + param

    @ti.func
    def _first(self, i, arg):
        ti.atomic_add(self.first[i], 1)

    @ti.func
    def _second(self, i, arg):
        self.second[i] = self.first[self.n - 1 - i] + arg   # another worker's item of the phase before

    @ti.func
    def _third(self, _, arg):
        total = 0
        for i in range(self.n):
            total += self.second[i]
        self.third[0] = total

    @ti.kernel
    def run(self, arg: ti.i32):
        self.loop.run(self.phases, arg)


def test_the_phased_loop_runs_every_item_once_and_the_phases_in_order():
    from taichi_slosh.solver.loops import BLOCK, LIGHT_BLOCK, PhasedLoop, shared_code
    for threads in (2, 3):
        for n in (0, 1, BLOCK + 1, LIGHT_BLOCK * 11 + 1):
            visits = _Visits(n, lambda phases: PhasedLoop(cpu=True, threads=threads, phases=phases))
            assert visits.loop.workers == threads
            distinct, which, params = shared_code(visits.phases)
            assert len(distinct) == 4 and which == (0, 1, 1, 2, 3) and params == (0, 1, 10, 0, 0)
            for run in range(3):   # the counters start again at every launch
                visits.run(1)
                assert (visits.first.to_numpy()[:n] == run + 1).all(), (threads, n)
                assert (visits.shared.to_numpy()[:n] == 20).all(), (threads, n)
                assert (visits.second.to_numpy()[:n] == run + 2).all(), (threads, n)
                assert visits.third[0] == n * (run + 2), (threads, n)


@ti.data_oriented
class _Rounds(_Visits):
    """_Visits's phases as the rounds of one launch (PhasedLoop.run_steps): each round's arg
    is its number, and a last, serial phase ends the launch after `stop_after` rounds."""

    def __init__(self, n, loop_of):
        from taichi_slosh.solver.loops import Phase
        self.round, self.stop_after = ti.field(ti.i32, ()), ti.field(ti.i32, ())
        super().__init__(n, lambda phases: None)
        self.phases = self.phases + (Phase(self._decide, 1, serial=True),)
        self.loop = loop_of(len(self.phases))

    @ti.func
    def _decide(self, _, arg):
        self.round[None] += 1

    @ti.func
    def args(self):
        return self.round[None]

    @ti.func
    def stopped(self):
        return self.round[None] >= self.stop_after[None]

    @ti.kernel
    def run_rounds(self, steps: ti.i32, stop_after: ti.i32):
        self.round[None] = 0
        self.stop_after[None] = stop_after
        self.loop.run_steps(self.phases, self, steps)


def test_the_phased_loop_runs_rounds_until_told_to_stop():
    from taichi_slosh.runtime import init_taichi
    from taichi_slosh.solver.loops import PhasedLoop
    init_taichi("f64", "cpu")   # what every Simulation does; nothing else here does it
    for threads in (2, 3):
        for n in (1, 300, 3000):
            visits = _Rounds(n, lambda phases: PhasedLoop(cpu=True, threads=threads, phases=phases, rounds=5))
            launches = 0
            for steps, stop_after, rounds in ((5, 3, 3), (2, 3, 2), (5, 9, 5)):
                visits.run_rounds(steps, stop_after)
                launches += rounds
                assert visits.round[None] == rounds, (threads, n)
                assert (visits.first.to_numpy()[:n] == launches).all(), (threads, n)
                # the last round's second phase read its own round's first one and arg
                assert (visits.second.to_numpy()[:n] == launches + rounds - 1).all(), (threads, n)
                assert visits.third[0] == n * (launches + rounds - 1), (threads, n)


def test_the_step_gives_the_same_bits_with_plain_loops_and_one_step_a_launch(monkeypatch):
    import taichi_slosh.solver.step as step
    from taichi_slosh.solver.loops import PhasedLoop

    def state(phased):
        # two workers even on one core: they then run one after the other
        monkeypatch.setattr(step, "PhasedLoop",
                            lambda cpu, threads, phases, rounds: PhasedLoop(phased, 2, phases, rounds))
        sim = ts.Simulation(surge_case(dx=0.04, t_end=0.1, preset="consistent"))
        assert sim.solver.loop.workers == (2 if phased else 0)
        # the workers take several steps a launch, the plain loops one: the kernel's clock is the same
        assert sim._steps_per_launch == (step.MAX_STEPS if phased else 1)
        sim.run()
        return sim.solver.fluid.x.to_numpy(), sim.solver.fluid.v.to_numpy(), sim.solver.fluid.rho.to_numpy()

    for phased, plain in zip(state(True), state(False)):
        assert np.array_equal(phased, plain)


def test_a_launch_samples_the_probes_as_the_host_does_without_cutting_the_launch():
    """Without a listener that reads the state at a sample, the launch samples the probes
    itself (probes.ProbeSet): the same values at the same times, bit for bit, as the host's
    reading between launches cut at each sample, in fewer launches."""
    def run(host):
        sim = ts.Simulation(surge_case(dx=0.04, t_end=0.3, preset="consistent"))
        if host:
            sim.listeners.append(lambda sim, event: None)   # may read the state: the host samples
        launches = []
        sim.run(progress=lambda sim: launches.append(sim.steps))
        return sim, len(launches)

    (host, host_launches), (device, device_launches) = run(True), run(False)
    assert host.steps == device.steps
    assert device_launches < host_launches / 2, (device_launches, host_launches)
    interval = host.case.numerics.probe_interval
    for name in ("gauge", "wall"):
        (t_host, v_host), (t_device, v_device) = host.probe(name), device.probe(name)
        assert len(t_host) == round(0.3 / interval) + 1
        assert np.array_equal(t_host, t_device) and np.array_equal(v_host, v_device), name
        assert np.ptp(v_host) > 0   # the surge moves them both
    # each sample at the first step that reaches its time
    assert np.all(np.diff(t_host) > 0.5 * interval) and abs(t_host[-1] - 0.3) < 1e-9


def test_the_antisymmetric_momentum_computes_each_pair_once_and_gives_the_full_sums(monkeypatch):
    """The default's momentum runs by stripes, each fluid pair once with its reaction added to
    the partner, and gives the accelerations that every particle summing all its own pairs
    gives. The stripe phases cover every particle: one left out would keep its zeroed
    acceleration plus its partners' shares only."""
    from taichi_slosh.solver.particles import TermSet

    def accelerations(antisymmetric):
        monkeypatch.setattr(TermSet, "antisymmetric_momentum", property(lambda self: antisymmetric))
        sim = ts.Simulation(surge_case(dx=0.04, t_end=0.1, preset="consistent"))
        stripes = [p for p in sim.solver.phases if getattr(p.body, "__name__", "") == "_momentum_stripe"]
        assert len(stripes) == (2 if antisymmetric else 0)
        sim.run()
        order = np.argsort(sim.solver.fluid.pid.to_numpy())
        return sim.solver.fluid.acc.to_numpy()[order]

    once, both_sides = accelerations(True), accelerations(False)
    assert np.abs(once - both_sides).max() <= 1e-10 * np.abs(both_sides).max()


def test_a_particle_with_exactly_the_lists_room_keeps_every_pair(monkeypatch):
    """The candidates after a full list's last pair must not overwrite it."""
    _, _, count, capacity = rates_after_a_clump(monkeypatch, 3.0)
    lattice = capacity / 3.0   # about pi (2h / dx)^2
    crowded = np.sort(count[(count > np.percentile(count, 80)) & (count <= capacity)])
    room = int(crowded[len(crowded) // 2])   # a count that some particles have
    drho, acc, count, capacity = rates_after_a_clump(monkeypatch, (room - 0.5) / lattice)
    assert capacity == room and (count == capacity).sum() >= 1
    walked_drho, walked_acc, _, _ = rates_after_a_clump(monkeypatch, 0.01)
    assert np.abs(drho - walked_drho).max() <= 1e-9 * np.abs(walked_drho).max()
    assert np.abs(acc - walked_acc).max() <= 1e-9 * np.abs(walked_acc).max()


@pytest.mark.parametrize("preset", ["consistent", "improved"])
def test_a_kept_pair_list_gives_the_run_of_a_list_made_every_step(preset):
    """numerics.neighbour_skin: the list holds the pairs within 2h + skin and is kept, with the
    particles unsorted, while none can have moved half the skin; every pass tests each pair's
    distance and wall side. The pairs within 2h are then those of a list made every step, so
    the run is the same to round-off (the order of the sums). Wendland and its vectorised first
    pass (consistent); the cubic spline and its stored factors (improved)."""
    from taichi_slosh.solver.step import RELISTS
    case = surge_case(dx=0.04, t_end=0.4, preset=preset)
    every = ts.Simulation(ts.apply_overrides(case, settings={"numerics.neighbour_skin": 0.0}))
    every.run()
    kept = ts.Simulation(ts.apply_overrides(case, settings={"numerics.neighbour_skin": 0.3}))
    kept.run()
    assert kept.steps == every.steps
    made = kept.stats(consistency=False)["pair_lists_made"]
    assert made == kept.solver.list_state[RELISTS] and 3 <= made <= kept.steps / 10
    assert every.stats(consistency=False)["pair_lists_made"] == every.steps
    assert np.abs(kept.positions() - every.positions()).max() < 1e-13           # m
    assert np.abs(kept.velocities() - every.velocities()).max() < 1e-12         # m/s
    assert np.abs(kept.densities() - every.densities()).max() < 1e-9            # kg/m^3
    for name in ("gauge", "wall"):
        (t, v), (t_every, v_every) = kept.probe(name), every.probe(name)
        assert len(t) == len(t_every) and np.abs(t - t_every).max() < 1e-12     # dt: of the maxima
        assert np.abs(v - v_every).max() <= 1e-9 * np.abs(v_every).max()


def test_an_edit_of_the_positions_drops_a_kept_list(monkeypatch):
    """A clump pushed in from the host (Simulation.refresh) is listed anew, so its rates are the
    walk's, as without a skin; a kept list would miss the new pairs."""
    drho, acc, count, capacity = rates_after_a_clump(monkeypatch, 3.0, skin=0.3)
    assert count.max() > 3 * np.median(count)   # the clump's pairs are listed (28 at most before)
    walked_drho, walked_acc, _, _ = rates_after_a_clump(monkeypatch, 0.01)
    assert np.abs(drho - walked_drho).max() <= 1e-9 * np.abs(walked_drho).max()
    assert np.abs(acc - walked_acc).max() <= 1e-9 * np.abs(walked_acc).max()


def moved_after_its_list(seed):
    """A short surge with a skin of 1 dx, one step in, each particle then moved by up to 0.45
    of the skin in a random direction from the host, without refresh: the list and its bins
    stay those of the step. The Simulation and the moved positions."""
    case = ts.apply_overrides(surge_case(dx=0.04, t_end=0.1, preset="consistent"),
                              settings={"numerics.neighbour_skin": 1.0})
    sim = ts.Simulation(case)
    sim.step()
    x = sim.solver.fluid.x.to_numpy()
    rng = np.random.default_rng(seed)
    angle, reach = rng.uniform(0, 2 * np.pi, len(x)), 0.45 * sim.solver.skin * np.sqrt(rng.uniform(0, 1, len(x)))
    x = x + reach[:, None] * np.column_stack([np.cos(angle), np.sin(angle)])
    sim.solver.fluid.x.from_numpy(x)
    return sim, x


def test_walks_of_a_kept_lists_bins_find_every_pair():
    """The walks that do not use the list (the walls' values, the probes, the diagnostics, a
    particle with more pairs than the room) go through the bins of a kept list, which the
    particles may have left by up to half the skin. Here every particle is moved by up to
    0.45 of the skin after its list was made, and the diagnostics' walk still finds every
    neighbour within 2h: its sum_j m_j W_ij is the brute-force sum, to round-off, for every
    particle whose support holds no wall. With cells of 2h / 2 instead of (2h + skin) / 2 it
    misses pairs near r = 2h."""
    sim, x = moved_after_its_list(5)
    fl, h = sim.solver.fluid, sim.solver.h
    sim.diagnostics.density_consistency()
    walked = sim.diagnostics.mass_sum.to_numpy()
    r = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2)
    brute = (fl.mass.to_numpy()[None, :] * sim.solver.kernel.value_np(r)).sum(axis=1)
    length = sim.case.tank.length
    inner = (x[:, 0] > 2 * h + 0.1) & (x[:, 0] < length - 2 * h - 0.1) & (x[:, 1] > 2 * h + 0.1)
    assert inner.sum() > 100
    assert np.abs(walked - brute)[inner].max() <= 1e-12 * brute.max()


def test_a_kept_list_holds_every_pair_its_particles_move_into():
    """Every particle moved by up to 0.45 of the skin after its list was made: the passes
    over the kept list give the rates of a list made anew (refresh), to round-off; a list of
    the pairs within 2h alone would miss those that came into reach."""
    import math
    sim, _ = moved_after_its_list(7)
    fl = sim.solver.fluid

    def rates():
        order = np.argsort(fl.pid.to_numpy())
        return fl.drho.to_numpy()[order], fl.acc.to_numpy()[order]

    made = sim.solver.pair_lists_made(sim.steps)
    for _ in range(2):   # what refresh does, less making the list anew
        sim._advance(1, math.inf, math.inf, 0.0, count=False)
    assert sim.solver.pair_lists_made(sim.steps) == made   # the list was kept
    kept_drho, kept_acc = rates()
    sim.refresh()
    drho, acc = rates()
    assert np.abs(kept_drho - drho).max() <= 1e-9 * np.abs(drho).max()
    assert np.abs(kept_acc - acc).max() <= 1e-9 * np.abs(acc).max()
