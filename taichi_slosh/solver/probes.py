"""Probe samplers, one class per kind (probe_kinds.py says what each measures), each a pair
task on the solver's neighbour walk. A sampler gets its kind's probes in case order and
returns one value per probe.

- wave gauge: free-surface elevation above the still level at x (tank frame). The surface
  is the highest point on the vertical line x where the fluid's Shepard colour
  sum_j V_j W(x - x_j) is 1/2; the line is sampled every dx/4 and the crossing interpolated.
- pressure probe: the Shepard-normalised pressure at the point over fluid and virtual
  particles, so a probe on a wall reads the wall face itself. A point the fluid does not
  reach (fluid colour below 0.1) reads 0 Pa. With a bulk viscosity it reads the normal stress
  the wall feels, p + zeta drho/dt, as the ghosts carry it.
"""

import numpy as np
import taichi as ti


from ..probe_kinds import PRESSURE, WAVE_GAUGE
from ..settings import Case
from .geometry import compressed_height
from .kernel import DIM
from .structs import struct

PointSums = struct(colour=float, weight=float, pressure=float)


@ti.data_oriented
class _Sampler:
    includes_self = True

    def __init__(self, case: Case, solver, probes, loader):
        self.solver = solver
        self.n = len(probes)
        self.kernel = solver.kernel
        self.point = ti.Vector.field(DIM, float, self.n)
        loader.put(self.point, [[p.x, p.y] for p in probes])

    @ti.func
    def fluid(self, k, j, x_kj, r2, s: ti.template()):
        fl = self.solver.fluid
        wv = self.kernel.value(ti.sqrt(r2)) * fl.mass[j] / fl.rho[j]
        s.colour += wv
        s.weight += wv
        s.pressure += wv * self.solver.rates.momentum_pressure(j)

    @ti.func
    def virtual(self, k, b, x_kb, r2, s: ti.template()):
        w = self.solver.walls
        wv = self.kernel.value(ti.sqrt(r2)) * w.mass[b] / w.rho[b]
        s.weight += wv
        s.pressure += wv * w.p[b]


@ti.data_oriented
class WaveGauge(_Sampler):
    kind = WAVE_GAUGE

    def __init__(self, case: Case, solver, probes, loader):
        super().__init__(case, solver, probes, loader)
        # the level the fill stands at under the equation of state's compression (geometry.place_fluid):
        # lower than the mean depth H by about g H^2 / (2 c^2), 1.5 mm in surge_t13, an artefact of the
        # artificial sound speed, which a gauge on still water should not read as a wave
        self.still_level = float(compressed_height(case.still_level, 0.0, case.fluid.gravity, solver.sound_speed))
        self.step = case.numerics.dx / 4.0
        self.samples = int(np.ceil(case.tank.height / self.step)) + 1
        self.colour = ti.field(float, (self.n, self.samples))

    @ti.kernel
    def _sample(self):
        for k, m in ti.ndrange(self.n, self.samples):
            s = PointSums(colour=0.0, weight=0.0, pressure=0.0)
            self.solver.pairs.each_fluid(k, ti.Vector([self.point[k][0], m * self.step]), self, s)
            self.colour[k, m] = s.colour

    def values(self) -> np.ndarray:
        self._sample()
        colour = self.colour.to_numpy()
        return np.array([surface_height(c, self.step) - self.still_level for c in colour])


@ti.data_oriented
class PressureProbe(_Sampler):
    kind = PRESSURE

    def __init__(self, case: Case, solver, probes, loader):
        super().__init__(case, solver, probes, loader)
        self.value = ti.field(float, self.n)

    @ti.kernel
    def _sample(self):
        for k in range(self.n):
            s = PointSums(colour=0.0, weight=0.0, pressure=0.0)
            self.solver.pairs.each(k, self.point[k], self, s)
            value = 0.0
            if s.colour >= 0.1:
                value = s.pressure / s.weight
            self.value[k] = value

    def values(self) -> np.ndarray:
        self._sample()
        return self.value.to_numpy()


SAMPLERS = {cls.kind.name: cls for cls in (WaveGauge, PressureProbe)}


class ProbeSet:
    """Every probe of a case; `read()` gives their values in case order. The probe points
    go into the solver's `loader` (its one set-up kernel: loading.py)."""

    def __init__(self, case: Case, solver, loader):
        self.names = [p.name for p in case.probes]
        self.groups = []
        for kind, sampler in SAMPLERS.items():
            members = [k for k, p in enumerate(case.probes) if p.kind == kind]
            if members:
                self.groups.append((members, sampler(case, solver, [case.probes[k] for k in members], loader)))

    def read(self) -> np.ndarray:
        values = np.zeros(len(self.names))
        for members, sampler in self.groups:
            values[members] = sampler.values()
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
