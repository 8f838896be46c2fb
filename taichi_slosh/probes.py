"""Probes, sampled in Taichi kernels on the solver's grids.

- wave gauge: free-surface elevation above the still level at x (tank frame). The surface
  is the highest point on the vertical line x where the fluid's Shepard colour
  sum_j V_j W(x - x_j) is 1/2; the line is sampled every dx/4 and the crossing interpolated.
- pressure probe: the Shepard-normalised pressure at the point over fluid and virtual
  particles, so a probe on a wall reads the wall face itself. A point the fluid does not
  reach (fluid colour below 0.1) reads 0 Pa.
"""

import numpy as np
import taichi as ti

from .settings import Case
from .solver.kernel import kernel_value
from .solver.step import Solver, real_array

WAVE_GAUGE, PRESSURE = 0, 1


@ti.data_oriented
class ProbeSet:
    def __init__(self, case: Case, solver: Solver):
        self.solver = solver
        self.names = [p.name for p in case.probes]
        self.kinds = [p.kind for p in case.probes]
        self.n = len(case.probes)
        self.still_level = case.still_level
        self.step = case.numerics.dx / 4.0
        self.samples = int(np.ceil(case.tank.height / self.step)) + 1
        self.kind = ti.field(ti.i32, self.n)
        self.point = ti.Vector.field(2, float, self.n)
        self.value = ti.field(float, self.n)
        self.colour = ti.field(float, (self.n, self.samples))
        self.kind.from_numpy(np.array([WAVE_GAUGE if k == "wave_gauge" else PRESSURE for k in self.kinds], np.int32))
        self.point.from_numpy(real_array([[p.x, p.y] for p in case.probes]))

    @ti.func
    def fluid_sums(self, x):
        s = self.solver
        colour, pressure = 0.0, 0.0
        c = s.fluid_grid.cell_coords(x)
        for off in range(s.fluid_grid.columns):
            begin, end = s.fluid_grid.column_range(c, off)
            for j in range(begin, end):
                r = (x - s.fluid.x[j]).norm()
                if r < s.support:
                    wv = kernel_value(r, s.h) * s.fluid.mass[j] / s.fluid.rho[j]
                    colour += wv
                    pressure += wv * s.pressure(s.fluid.rho[j])
        return colour, pressure

    @ti.kernel
    def sample(self):
        s = self.solver
        for k in range(self.n):
            self.value[k] = 0.0
        for k, m in ti.ndrange(self.n, self.samples):
            if self.kind[k] == WAVE_GAUGE:
                colour, _ = self.fluid_sums(ti.Vector([self.point[k][0], m * self.step]))
                self.colour[k, m] = colour
        for k in range(self.n):
            if self.kind[k] == PRESSURE:
                x = self.point[k]
                colour, weight, pressure = 0.0, 0.0, 0.0
                colour, pressure = self.fluid_sums(x)
                weight = colour
                c = s.wall_grid.cell_coords(x)
                for off in range(s.wall_grid.columns):
                    begin, end = s.wall_grid.column_range(c, off)
                    for b in range(begin, end):
                        r = (x - s.walls.x[b]).norm()
                        # the point may lie on the face itself: allow a hair behind it
                        if r < s.support and (x - s.walls.x[b]).dot(s.walls.normal[b]) > s.walls.depth[b] - 1e-6 * s.dx - s.walls.reach[b]:
                            wv = kernel_value(r, s.h) * s.walls.mass[b] / s.walls.rho[b]
                            weight += wv
                            pressure += wv * s.walls.p[b]
                if colour >= 0.1:
                    self.value[k] = pressure / weight

    def read(self) -> np.ndarray:
        self.sample()
        values = self.value.to_numpy()
        colour = self.colour.to_numpy()
        for k, kind in enumerate(self.kinds):
            if kind == "wave_gauge":
                values[k] = surface_height(colour[k], self.step) - self.still_level
        return values


def surface_height(colour: np.ndarray, step: float) -> float:
    """Highest height where a column of colour samples (every `step` from 0) crosses 1/2."""
    wet = np.nonzero(colour >= 0.5)[0]
    if len(wet) == 0:
        return 0.0
    m = wet[-1]
    if m + 1 >= len(colour):
        return m * step
    c0, c1 = colour[m], colour[m + 1]
    return (m + (c0 - 0.5) / (c0 - c1)) * step
