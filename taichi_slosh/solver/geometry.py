"""Fluid placement for fills and dam-break blocks, and the sound speed of Eq. (9) (numpy,
once at set-up). The walls lay themselves out (walls.py)."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..settings import Case, block_x_max


@dataclass
class FluidLayout:
    position: np.ndarray   # (N, 2)
    mass: np.ndarray       # (N,)
    depth: np.ndarray      # (N,) the fill's uncompressed depth above each particle: rho = rho0 (1 + g depth / c^2)


def spacing(length: float, dx: float) -> tuple[int, float]:
    """n equal intervals close to dx over length, and their size."""
    n = max(1, int(round(length / dx)))
    return n, length / n


def compressed_height(top, depth, gravity: float, sound_speed: float):
    """Height above the bottom of the point an uncompressed depth below the top T of a column at
    rest, compressed as the equation of state holds it: (ln(1 + a T) - ln(1 + a depth)) / a with
    a = g / c^2 (place_fluid); at depth 0, the level the compressed column stands at."""
    a = gravity / sound_speed**2
    return (np.log1p(a * top) - np.log1p(a * depth)) / a


def column_tops(block, case: Case):
    """The lattice columns of a fluid block: their x, their spacings, the surface each fills up
    to (the still height plus the block's standing-wave perturbation) and the floor it stands
    on. The block is cut at each baffle that stands in it, and each part between faces is filled
    by its own columns, so that the columns beside a plate stand half their spacing from it, as
    beside a wall, wherever the plate stands; over a thick baffle the columns stand on its top.
    On one lattice over the whole block, a plate at x = 0.52 at dx = 0.02 had its columns 0.004
    and 0.016 m from it."""
    x0, x1 = block.x_min, block_x_max(block, case.tank)
    cuts, floors = [x0], [0.0]
    for b in sorted(case.baffles, key=lambda b: b.x):
        left, right = b.x - b.thickness / 2, b.x + b.thickness / 2
        if x0 < left and right < x1:
            cuts += [left, right]
            floors += [b.height, 0.0]
    cuts.append(x1)
    xs, sxs, under = [], [], []
    for a, b, floor in zip(cuts[:-1], cuts[1:], floors):
        if b - a <= 0.0:
            continue   # a plate of no thickness
        nx, sx = spacing(b - a, case.numerics.dx)
        xs.append(a + (np.arange(nx) + 0.5) * sx)
        sxs.append(np.full(nx, sx))
        under.append(np.full(nx, floor))
    xs, sxs, under = np.concatenate(xs), np.concatenate(sxs), np.concatenate(under)
    tops = block.height + block.wave_amplitude * np.cos(block.wave_mode * np.pi * (xs - x0) / (x1 - x0))
    return xs, sxs, tops, under


def fluid_columns(case: Case):
    """Every block's columns: their x, spacings, surfaces and floors (column_tops)."""
    parts = [column_tops(b, case) for b in case.fluid_blocks]
    return tuple(np.concatenate(c) for c in zip(*parts))


def column_rows(top: float, dx: float, gravity: float, sound_speed: float | None):
    """One column's particle heights, their uncompressed spacing and the depths above them. It
    fills exactly up to its surface, so a wave smaller than dx survives; with the sound speed the
    rows are compressed as the equation of state holds them at rest (compressed_height)."""
    n, sy = spacing(top, dx)
    ys = (np.arange(n) + 0.5) * sy
    depth = top - ys
    if sound_speed is not None:
        ys = compressed_height(top, depth, gravity, sound_speed)
    return ys, sy, depth


def place_fluid(case: Case, sound_speed: float | None = None) -> FluidLayout:
    """The fill on a lattice. With the sound speed, each column is compressed as the
    equation of state holds it at rest: the particle whose uncompressed height is y (the mass
    below it, over rho0) sits at y' with rho0 int_0^y' exp(g (T' - s) / c^2) ds = rho0 y, so
    that rho = rho0 (1 + g (T - y) / c^2) gives dp/dy' = -rho g exactly and the volumes
    m / rho match the spacing. On the uncompressed lattice the same densities are 0.5% too
    heavy at the bottom (g H / c^2), and the column sank into a state whose bottom pressure read
    0.45% above rho0 g H at every resolution (docs/benchmarks.md, "Eleventh round")."""
    dx = case.numerics.dx
    rho0 = case.fluid.density
    pos, mass, surf = [], [], []
    for x, sx, top, floor in zip(*fluid_columns(case)):
        if top <= floor:
            continue   # a baffle's top above the fill
        ys, sy, depth = column_rows(top - floor, dx, case.fluid.gravity, sound_speed)
        pos.append(np.column_stack([np.full(len(ys), x), floor + ys]))
        surf.append(depth)
        mass.append(np.full(len(ys), rho0 * sx * sy))
    pos, mass, surf = np.concatenate(pos), np.concatenate(mass), np.concatenate(surf)
    if case.numerics.position_jitter > 0:
        # at most dx / 4 off a lattice whose particles sit dx / 2 from every wall: all stay inside
        rng = np.random.default_rng(case.numerics.jitter_seed)
        pos = pos + rng.uniform(-1.0, 1.0, pos.shape) * case.numerics.position_jitter * dx
    return FluidLayout(pos, mass, surf)


def cfl_sound_speed(case: Case) -> float:
    """Eq. (9): c^2 = max(Vb^2/delta, nu Vb/(delta l), F l/delta)."""
    if case.numerics.sound_speed is not None:
        return case.numerics.sound_speed
    g = case.fluid.gravity
    delta = case.numerics.density_variation
    l = max(b.height + abs(b.wave_amplitude) for b in case.fluid_blocks)
    v_tank, a_tank = peak_tank_motion(case)
    # free fall from the highest point the liquid can reach: the top of the fill, raised by
    # the tilt of a pitched tank (its far end lifts L sin(theta0) above the near one)
    drop = l
    if case.motion.pitch is not None:
        drop += case.tank.length * math.sin(min(abs(case.motion.pitch.amplitude), math.pi / 2))
    v_bulk = max(math.sqrt(2.0 * g * drop), v_tank)
    force = g + a_tank
    c2 = max(v_bulk**2 / delta, case.fluid.viscosity * v_bulk / (delta * l), force * l / delta)
    return math.sqrt(c2)


def bulk_viscosity(case: Case, sound_speed: float) -> float:
    """zeta = beta h c (m^2/s) of features.bulk_viscosity; 0: off."""
    h = case.h_factor * case.numerics.dx
    return case.features.bulk_viscosity * h * sound_speed


def peak_surge_motion(case: Case) -> tuple[float, float]:
    """The surge's largest velocity and acceleration (0, 0 without one)."""
    m = case.motion
    if m.surge is None:
        return 0.0, 0.0
    w = 2 * math.pi / m.surge.period
    return abs(m.surge.amplitude) * w, abs(m.surge.amplitude) * w**2


def peak_tank_motion(case: Case) -> tuple[float, float]:
    """Largest tank velocity and acceleration anywhere in the tank, for Eq. (9)."""
    v, a = peak_surge_motion(case)
    m = case.motion
    if m.pitch is not None:
        w = 2 * math.pi / m.pitch.period
        cx, cy = m.centre
        L, H = case.tank.length, case.tank.height
        r = max(math.hypot(x - cx, y - cy) for x in (0, L) for y in (0, H))
        th = abs(m.pitch.amplitude)
        v += th * w * r
        a += th * w**2 * r + (th * w) ** 2 * r
    return v, a
