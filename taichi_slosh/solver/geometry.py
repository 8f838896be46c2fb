"""Particle placement for fills, tank walls and baffles (numpy, once at set-up).

Walls are layers of virtual particles (Shao et al. 2012, Fig. 1). We read the repulsive
particles as the wall's surface row, half a spacing outside the fluid's face, so that the
fluid fills exactly the tank's interior and the soft force (27) is zero at rest (r = dd).
The ghost rows lie further out at the same spacing. Every virtual particle carries the
inward normal of its face and its depth below that face: a fluid particle sees it only from
the face's own side, which lets a thin baffle have fluid on both sides.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..settings import Case, block_x_max, wall_rows

REPULSIVE, GHOST = 0, 1


@dataclass
class FluidLayout:
    position: np.ndarray   # (N, 2)
    mass: np.ndarray       # (N,)
    surface: np.ndarray    # (N,) initial surface height above each particle, for hydrostatics


@dataclass
class WallLayout:
    position: np.ndarray   # (M, 2)
    normal: np.ndarray     # (M, 2) unit, into the fluid
    depth: np.ndarray      # (M,) distance below the face along the normal
    reach: np.ndarray      # (M,) how far behind the face a fluid particle still sees it
    kind: np.ndarray       # (M,) REPULSIVE or GHOST
    mass: np.ndarray       # (M,)


def _spacing(length: float, dx: float) -> tuple[int, float]:
    n = max(1, int(round(length / dx)))
    return n, length / n


def place_fluid(case: Case) -> FluidLayout:
    dx = case.numerics.dx
    rho0 = case.fluid.density
    pos, mass, surf = [], [], []
    for b in case.fluid_blocks:
        x0, x1 = b.x_min, block_x_max(b, case.tank)
        nx, sx = _spacing(x1 - x0, dx)
        xs = x0 + (np.arange(nx) + 0.5) * sx
        surface = b.height + b.wave_amplitude * np.cos(b.wave_mode * np.pi * (xs - x0) / (x1 - x0))
        for x, top in zip(xs, surface):
            # each column fills exactly up to its surface: a wave smaller than dx survives
            n, sy = _spacing(top, dx)
            ys = (np.arange(n) + 0.5) * sy
            pos.append(np.column_stack([np.full(n, x), ys]))
            surf.append(np.full(n, top))
            mass.append(np.full(n, rho0 * sx * sy))
    pos, mass, surf = np.concatenate(pos), np.concatenate(mass), np.concatenate(surf)
    keep = np.ones(len(pos), bool)
    for b in case.baffles:  # no fluid inside a baffle or on its plate
        keep &= ~((np.abs(pos[:, 0] - b.x) < b.thickness / 2 + dx / 2) & (pos[:, 1] < b.height + dx / 2))
    return FluidLayout(pos[keep], mass[keep], surf[keep])


class _Walls:
    def __init__(self, case: Case):
        self.dx = case.numerics.dx
        self.rho0 = case.fluid.density
        self.rows = wall_rows(case.numerics.h_factor)
        self.parts = []

    def face(self, start, direction, length, normal, reach):
        """Rows behind a straight face from `start` along `direction`, normal into the fluid."""
        n, s = _spacing(length, self.dx)
        start, direction, normal = (np.asarray(v, float) for v in (start, direction, normal))
        along = (np.arange(n) + 0.5) * s
        for k in range(self.rows):
            depth = (k + 0.5) * self.dx
            p = start + along[:, None] * direction - depth * normal
            self._add(p, normal, depth, reach, REPULSIVE if k == 0 else GHOST, s * self.dx)

    def corner(self, point, nx, ny, reach):
        """The square block of virtual particles beyond a convex tank corner."""
        point = np.asarray(point, float)
        for a in range(self.rows):
            for b in range(self.rows):
                offset = -(a + 0.5) * self.dx * np.asarray(nx, float) - (b + 0.5) * self.dx * np.asarray(ny, float)
                depth = float(np.hypot(*offset))
                normal = -offset / depth
                kind = REPULSIVE if a == 0 and b == 0 else GHOST
                self._add(point[None, :] + offset, normal, depth, reach, kind, self.dx**2)

    def _add(self, p, normal, depth, reach, kind, area):
        p = np.atleast_2d(p)
        m = len(p)
        self.parts.append((p, np.tile(normal, (m, 1)), np.full(m, depth), np.full(m, reach),
                           np.full(m, kind, dtype=np.int32), np.full(m, self.rho0 * area)))

    def layout(self) -> WallLayout:
        cols = list(zip(*self.parts))
        return WallLayout(*(np.concatenate(c) for c in cols))


def place_walls(case: Case) -> WallLayout:
    L, H = case.tank.length, case.tank.height
    walls = _Walls(case)
    tank_reach = walls.dx  # fluid never lies behind a tank wall; keep repelling a particle that got there
    walls.face((0, 0), (1, 0), L, (0, 1), tank_reach)     # bottom
    walls.face((0, H), (1, 0), L, (0, -1), tank_reach)    # lid
    walls.face((0, 0), (0, 1), H, (1, 0), tank_reach)     # left
    walls.face((L, 0), (0, 1), H, (-1, 0), tank_reach)    # right
    for point, nx, ny in (((0, 0), (1, 0), (0, 1)), ((L, 0), (-1, 0), (0, 1)),
                          ((0, H), (1, 0), (0, -1)), ((L, H), (-1, 0), (0, -1))):
        walls.corner(point, nx, ny, tank_reach)
    for b in case.baffles:
        left, right = b.x - b.thickness / 2, b.x + b.thickness / 2
        walls.face((left, 0), (0, 1), b.height, (-1, 0), 0.0)
        walls.face((right, 0), (0, 1), b.height, (1, 0), 0.0)
        if b.thickness >= walls.dx:
            walls.face((left, b.height), (1, 0), b.thickness, (0, 1), 0.0)
        else:  # a thin plate's tip: one column under the top edge
            for k in range(walls.rows):
                depth = (k + 0.5) * walls.dx
                walls._add((b.x, b.height - depth), np.array([0.0, 1.0]), depth, 0.0,
                           REPULSIVE if k == 0 else GHOST, walls.dx**2)
    return walls.layout()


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


def peak_tank_motion(case: Case) -> tuple[float, float]:
    """Largest tank velocity and acceleration anywhere in the tank, for Eq. (9)."""
    v = a = 0.0
    m = case.motion
    if m.surge is not None:
        w = 2 * math.pi / m.surge.period
        v += abs(m.surge.amplitude) * w
        a += abs(m.surge.amplitude) * w**2
    if m.pitch is not None:
        w = 2 * math.pi / m.pitch.period
        cx, cy = m.centre
        L, H = case.tank.length, case.tank.height
        r = max(math.hypot(x - cx, y - cy) for x in (0, L) for y in (0, H))
        th = abs(m.pitch.amplitude)
        v += th * w * r
        a += th * w**2 * r + (th * w) ** 2 * r
    return v, a
