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


def test_a_jittered_start_stays_within_its_bound_and_repeats_with_its_seed():
    """numerics.position_jitter moves each fluid particle by at most that fraction of dx on
    each axis, the same seed gives the same start and another seed another one."""
    import dataclasses
    from taichi_slosh.settings import CaseError, validate
    from taichi_slosh.solver.geometry import place_fluid
    case = hydrostatic_case(dx=0.03)
    lattice = place_fluid(case).position

    def start(jitter, seed):
        c = dataclasses.replace(case, numerics=dataclasses.replace(case.numerics, position_jitter=jitter,
                                                                    jitter_seed=seed))
        validate(c)
        return place_fluid(c).position
    moved = start(0.1, 3)
    offset = np.abs(moved - lattice) / 0.03
    assert offset.max() <= 0.1 and offset.max() > 0.09   # uniform in [-0.1, 0.1] dx: its edge is reached
    assert np.array_equal(moved, start(0.1, 3))
    assert not np.array_equal(moved, start(0.1, 4))
    assert np.array_equal(start(0.0, 3), lattice)
    with pytest.raises(CaseError, match=r"numerics.position_jitter: must lie in \[0.0, 0.25\], got 0.3"):
        start(0.3, 0)


def test_the_start_is_compressed_as_the_equation_of_state_holds_it():
    """Each column starts in discrete equilibrium: between rows, (p_k - p_k+1) / (y_k+1 - y_k)
    = rho g with p = c^2 (rho - rho0), and the volumes m / rho tile the compressed spacing, so
    sum_j m_j W_ij / rho_i is the kernel's lattice sum in the bulk (on the uncompressed lattice
    the same densities were 0.33% off on average)."""
    from taichi_slosh.solver.geometry import cfl_sound_speed, place_fluid
    case = hydrostatic_case(dx=0.02)
    c = cfl_sound_speed(case)
    layout = place_fluid(case, c)
    column = np.abs(layout.position[:, 0] - layout.position[0, 0]) < 1e-12
    y = layout.position[column, 1]
    order = np.argsort(y)
    y, depth = y[order], layout.depth[column][order]
    rho = RHO * (1 + G * depth / c**2)
    p = c**2 * (rho - RHO)
    slope = -np.diff(p) / np.diff(y)
    np.testing.assert_allclose(slope, G * 0.5 * (rho[1:] + rho[:-1]), rtol=1e-6)
    assert y[-1] < H - 0.5 * case.numerics.dx   # the column is shorter than the uncompressed fill
    np.testing.assert_allclose(layout.depth[column][order], H - (np.arange(len(y)) + 0.5) * 0.02, atol=1e-12)
    consistency = ts.Simulation(case).density_consistency()
    assert consistency["particles"] > 100 and consistency["mean"] < 5e-4, consistency


@pytest.mark.parametrize("wave", [0.0, 0.012])
def test_the_side_walls_rows_stand_level_with_the_fill_beside_them(wave):
    """Below its surface the column beside each side wall and the wall's rows share their
    heights and masses per depth; above, the rows are even up to the lid. Laid out on the tank's
    height (0.4 / 13 m against the fill's 0.03 m here), the rows stood out of step with the fill
    and the still tank slid along its walls (docs/benchmarks.md, "Thirteenth round")."""
    import dataclasses
    from taichi_slosh.solver.geometry import cfl_sound_speed, place_fluid
    from taichi_slosh.solver.walls import REPULSIVE, place_walls
    dx = 0.03
    case = hydrostatic_case(dx=dx)
    case = dataclasses.replace(case, fluid_blocks=[dataclasses.replace(case.fluid_blocks[0], wave_amplitude=wave)])
    c = cfl_sound_speed(case)
    fluid, walls = place_fluid(case, c), place_walls(case, c)
    L, top_of_tank = case.tank.length, case.tank.height
    for face_x, inward in ((0.0, 1.0), (L, -1.0)):
        x_column = fluid.position[np.argmin(inward * fluid.position[:, 0])][0]
        column = np.abs(fluid.position[:, 0] - x_column) < 1e-12
        fill = np.sort(fluid.position[column, 1])
        row = (walls.kind == REPULSIVE) & (walls.normal[:, 0] == inward) & (walls.normal[:, 1] == 0.0)
        assert np.allclose(walls.position[row, 0], face_x - inward * dx / 2)
        order = np.argsort(walls.position[row, 1])
        heights, mass = walls.position[row, 1][order], walls.mass[row][order]
        below = len(fill)
        np.testing.assert_allclose(heights[:below], fill, atol=1e-12)
        # the column's particles weigh rho0 sx sy; the wall's rows rho0 sy dx
        sx = np.diff(np.unique(fluid.position[:, 0]))[0]
        np.testing.assert_allclose(mass[:below] / dx, fluid.mass[column][0] / sx, rtol=1e-12)
        gaps = np.diff(heights[below - 1:])
        assert gaps[1:].max() - gaps[1:].min() < 1e-12   # even above the surface
        assert heights[-1] + gaps[-1] / 2 == pytest.approx(top_of_tank, abs=1e-12)


def test_the_default_holds_the_bottom_rows_of_a_fine_still_tank():
    """At 40 particles across the depth the square start's bottom rows slid sideways under the
    hydrostatic pressure with the Wendland kernel at h = 1.5 dx, e-folding every 0.11 s: |v_x|
    rms 1.7e-3 sqrt(g H) at 0.5 s (the lattice sum of test_terms' row-sliding test is positive
    there). At the default's h / dx the rows are held (4.7e-5; docs/benchmarks.md,
    "Fourteenth round")."""
    dx = H / 40
    sim = ts.Simulation(hydrostatic_case("consistent", dx=dx, t_end=0.5))
    start = sim.positions()
    sim.advance_to(0.5)
    v = sim.velocities() / np.sqrt(G * H)
    for row in range(3):
        in_row = np.abs(start[:, 1] - (row + 0.5) * dx) < 0.25 * dx
        assert in_row.sum() > 70
        assert np.sqrt(np.mean(v[in_row, 0] ** 2)) < 3e-4, row


def _row_sliding_stiffness(sim, dx, row):
    """d a_x / d delta, in g / dx, of a patch of one fluid row (0: the bottom one) of the still
    start shifted sideways by delta, over the patch's middle: the solver's own version of
    kernel.row_sliding_stiffness, walls and correction included. Negative: the row is held."""
    f = sim.solver.fluid
    x = sim.positions()   # by particle id, as pid numbers them
    v, rho = sim.velocities(), sim.densities()
    L = x[:, 0].max() + x[:, 0].min()
    in_row = np.abs(x[:, 1] - x[:, 1].min() - row * dx) < 0.5 * dx
    patch = in_row & (np.abs(x[:, 0] - L / 2) < 0.25 * L)
    middle = in_row & (np.abs(x[:, 0] - L / 2) < 0.25 * L - 4 * dx)
    delta = 1e-2 * dx
    def acceleration(shift):
        pid = f.pid.to_numpy()   # each refresh may reorder the particles by cell
        for name, a in (("x", x + np.where(patch[:, None], [shift, 0.0], 0.0)), ("v", v), ("rho", rho)):
            getattr(f, name).from_numpy(a[pid])
        sim.refresh()
        return f.acc.to_numpy()[np.argsort(f.pid.to_numpy())]
    a_plus, a_minus = acceleration(delta), acceleration(-delta)
    acceleration(0.0)   # the start back, for the next row
    return (a_plus - a_minus)[middle, 0].mean() / (2 * delta) * dx / G


@pytest.mark.parametrize("repulsion, held", [("flat", True), ("radial", False)])
def test_the_wall_holds_the_bottom_row_as_the_fluid_holds_its_rows(repulsion, held):
    """Eq. (25)'s radial repulsion makes each particle of the wall's row a bump under a column of
    the fluid. At 40 particles across the depth the bottom row, pressed onto them by the
    hydrostatic compression, was held against sliding along the bottom at -0.004 g / dx, against
    -0.08 for the row above it: a still tank's bottom row slipped along the bottom after 20-30 s
    at 40-80 rows. The flat repulsion (features.wall_repulsion) pushes along the wall's normal
    only, and the bottom row is held at -0.11 (docs/benchmarks.md, "Twenty-ninth round")."""
    dx = H / 40
    sim = ts.Simulation(hydrostatic_case("consistent", dx=dx, t_end=0.1, wall_repulsion=repulsion))
    bottom, above = _row_sliding_stiffness(sim, dx, 0), _row_sliding_stiffness(sim, dx, 1)
    assert above < -0.05
    if held:
        assert bottom < 0.7 * above
    else:
        assert bottom > 0.2 * above


def test_the_wave_gauge_reads_the_still_level_on_still_water():
    """At 10 particles across the depth, the default's gauge on still water reads within 0.02 dx
    of zero over 1-1.5 s, at mid-tank and at a quarter (the accuracy issue measured -7 mm, 0.12 dx,
    on an earlier revision; it reads -0.003 dx now, and -0.006 dx at n = 20 and 40)."""
    from taichi_slosh.settings import Probe
    case = hydrostatic_case(preset="consistent", dx=H / 10, t_end=1.5)
    case.probes += [Probe("middle", "wave_gauge", 0.3), Probe("quarter", "wave_gauge", 0.15)]
    sim = ts.Simulation(case)
    sim.run()
    for name in ("middle", "quarter"):
        t, eta = sim.probe(name)
        assert abs(np.mean(eta[t >= 1.0])) < 0.02 * case.numerics.dx
        assert np.abs(eta).max() < 0.05 * case.numerics.dx


def test_the_wall_rows_above_the_surface_are_dry_and_those_beside_the_fill_wet():
    """A virtual particle counts in the fluid's correction and momentum with its wetness, from
    its fluid-only Shepard sum over the one a full tank gives it, or from its depth under the
    fluid that the carried pressure says (features.wall_wetness). On the still lattice every row
    within reach of the fluid and below its top row is wet, and every side-wall row above the
    surface that a full tank reaches is dry."""
    from taichi_slosh.solver.walls import WETNESS_MIN_SUPPORT
    dx = 0.03
    case = hydrostatic_case("consistent", dx=dx, t_end=0.01)
    sim = ts.Simulation(case)
    sim.advance_to(0.005)
    w = sim.solver.walls
    x, wet, full = w.x.to_numpy(), w.wetness.to_numpy(), w.full_support.to_numpy()
    fluid = sim.positions()
    top = fluid[:, 1].max()
    reach = 2 * case.h_factor * dx
    near = np.sqrt(((x[:, None, :] - fluid[None, :, :]) ** 2).sum(2)).min(1) < reach
    below = near & (x[:, 1] < top - 0.25 * dx)
    side_above = near & (x[:, 1] > top + 0.25 * dx) & (np.abs(w.normal.to_numpy()[:, 0]) > 0.5) \
        & (full >= WETNESS_MIN_SUPPORT)
    assert below.sum() > 50 and side_above.sum() >= 4
    np.testing.assert_allclose(wet[below], 1.0)
    np.testing.assert_allclose(wet[side_above], 0.0)


def test_the_contact_line_stays_put_at_the_start():
    """At 10 particles across the depth, the still tank's first second moved at 1.7e-2 sqrt(g H):
    the side walls' rows above the surface, counted whole in the fluid's M and momentum, pushed
    each contact-line particle down and off the wall. With the rows counted by their wetness
    (features.wall_wetness) it moves at 1.8e-3 (docs/benchmarks.md, "Twenty-seventh round")."""
    largest = {}
    for wet in (False, True):
        sim = ts.Simulation(hydrostatic_case("consistent", dx=H / 10, t_end=1.0, wall_wetness=wet))
        speed = 0.0
        while sim.t < 1.0 - 1e-9:
            sim.advance_to(min(1.0, sim.t + 0.02))
            speed = max(speed, np.linalg.norm(sim.velocities(), axis=1).max())
        largest[wet] = speed / np.sqrt(G * H)
    assert largest[True] < 5e-3
    assert largest[False] > 1e-2
