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

A launch of several steps samples the probes itself, at the end of each step where a sample
is due (`ProbeSet.decide`, then its two phases in the step's loop), so that the probes do not
cut launches short: a short launch pays the second thread's late wake (loops.py). The host
reads them between launches (`ProbeSet.read`) where a listener needs the state at each
sample. Both compute the same arithmetic.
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

        self.height = ti.field(ti.f64, self.n)

    @property
    def items(self) -> int:
        return self.n * self.samples

    @ti.func
    def sample_item(self, item):
        """The colour at one point of a gauge's line."""
        k, m = item // self.samples, item % self.samples
        s = PointSums(colour=0.0, weight=0.0, pressure=0.0)
        self.solver.pairs.each_fluid(k, ti.Vector([self.point[k][0], m * ti.static(self.step)]), self, s)
        self.colour[k, m] = s.colour

    @ti.func
    def value(self, k):
        """The highest height on gauge k's line where the colour crosses 1/2, in f64; 0 where
        the line is dry."""
        top = -1
        m = self.samples - 1
        while m >= 0:
            if self.colour[k, m] >= 0.5:
                top = m
                break
            m -= 1
        height = 0.0
        if top >= 0:
            height = ti.cast(top, ti.f64) * ti.static(self.step)
            if top + 1 < self.samples:
                c0, c1 = ti.cast(self.colour[k, top], ti.f64), ti.cast(self.colour[k, top + 1], ti.f64)
                height = (ti.cast(top, ti.f64) + (c0 - 0.5) / (c0 - c1)) * ti.static(self.step)
        return height - ti.static(self.still_level)

    @ti.kernel
    def _sample(self):
        for item in range(self.items):
            self.sample_item(item)
        for k in range(self.n):
            self.height[k] = self.value(k)

    def values(self) -> np.ndarray:
        self._sample()
        return self.height.to_numpy()


@ti.data_oriented
class PressureProbe(_Sampler):
    kind = PRESSURE

    def __init__(self, case: Case, solver, probes, loader):
        super().__init__(case, solver, probes, loader)
        self.pressure = ti.field(float, self.n)

    @property
    def items(self) -> int:
        return self.n

    @ti.func
    def sample_item(self, k):
        s = PointSums(colour=0.0, weight=0.0, pressure=0.0)
        self.solver.pairs.each(k, self.point[k], self, s)
        pressure = 0.0
        if s.colour >= 0.1:
            pressure = s.pressure / s.weight
        self.pressure[k] = pressure

    @ti.func
    def value(self, k):
        return ti.cast(self.pressure[k], ti.f64)

    @ti.kernel
    def _sample(self):
        for k in range(self.n):
            self.sample_item(k)

    def values(self) -> np.ndarray:
        self._sample()
        return self.pressure.to_numpy().astype(np.float64)


SAMPLERS = {cls.kind.name: cls for cls in (WaveGauge, PressureProbe)}


# ProbeSet.clock (f64): the next sample's time, whether this step takes one, which step of the
# launch it is, and how many the launch has taken
NEXT, DUE, STEP, TAKEN = range(4)


@ti.data_oriented
class ProbeSet:
    """Every probe of a case; `read()` gives their values in case order. The probe points
    go into the solver's `loader` (its one set-up kernel: loading.py). In a launch: `decide`
    at a step's end, then `sample_item` over `items` and `record`, the two phases that take
    the sample, up to `capacity` samples a launch (one a step)."""
    rebuilt_each_step = ("clock", "samples", "sample_step")   # every launch starts them (no checkpoint)

    def __init__(self, case: Case, solver, loader, capacity: int):
        self.names = [p.name for p in case.probes]
        self.count = len(self.names)
        self.interval = case.numerics.probe_interval
        self.groups = []
        offset = 0
        for kind, sampler in SAMPLERS.items():
            members = [k for k, p in enumerate(case.probes) if p.kind == kind]
            if members:
                group = sampler(case, solver, [case.probes[k] for k in members], loader)
                self.groups.append((members, group, offset))
                offset += group.items
        self.items = offset
        self.capacity = capacity
        self.clock = ti.field(ti.f64, 4)
        self.samples = ti.field(ti.f64, (capacity, self.count))
        self.sample_step = ti.field(ti.i32, capacity)

    def read(self) -> np.ndarray:
        values = np.zeros(len(self.names))
        for members, sampler, _ in self.groups:
            values[members] = sampler.values()
        return values

    # ------------------------------------------------------------ in a launch
    @property
    def report_slots(self) -> int:
        """The launch's report: the next sample's time, the samples taken, and each one's step
        and values."""
        return 2 + self.capacity * (1 + self.count)

    @ti.func
    def start(self, next_sample):
        """A launch's first step; next_sample = inf: the launch takes none."""
        self.clock[NEXT] = next_sample
        self.clock[DUE] = 0.0
        self.clock[TAKEN] = 0.0

    @ti.func
    def decide(self, t, step, error):
        """At the end of the launch's step `step`, now at t: whether it takes a sample, and
        the next sample's time after it (as Simulation._record reckons it on the host)."""
        c = ti.static(self.clock)
        due = not error and t >= c[NEXT] - 1e-12
        c[DUE] = ti.select(due, 1.0, 0.0)
        if due:
            interval = ti.static(self.interval)
            c[NEXT] += interval * ti.max(1.0, ti.floor((t - c[NEXT]) / interval) + 1.0)
            c[STEP] = ti.cast(step, ti.f64)

    @ti.func
    def sample_item(self, item):
        if self.clock[DUE] != 0.0:
            for g in ti.static(range(len(self.groups))):
                _, sampler, offset = ti.static(self.groups[g])
                if offset <= item < ti.static(offset + sampler.items):
                    sampler.sample_item(item - offset)

    @ti.func
    def record(self):
        c = ti.static(self.clock)
        if c[DUE] != 0.0:
            taken = ti.cast(c[TAKEN], ti.i32)
            self.sample_step[taken] = ti.cast(c[STEP], ti.i32)
            for g in ti.static(range(len(self.groups))):
                members, sampler, _ = ti.static(self.groups[g])
                for k in ti.static(range(len(members))):
                    self.samples[taken, ti.static(members[k])] = sampler.value(k)
            c[TAKEN] = ti.cast(taken + 1, ti.f64)

    @ti.func
    def write_report(self, report: ti.template(), base: ti.template()):
        report[base] = self.clock[NEXT]
        report[base + 1] = self.clock[TAKEN]
        ti.loop_config(serialize=True)   # a parallel loop would wake the threads once more
        for k in range(ti.cast(self.clock[TAKEN], ti.i32)):
            report[base + 2 + k] = ti.cast(self.sample_step[k], ti.f64)
            for j in ti.static(range(self.count)):
                report[base + 2 + ti.static(self.capacity) + k * ti.static(self.count) + j] = self.samples[k, j]

    def taken(self, report: np.ndarray):
        """From a launch's report part: the next sample's time, and [(step, values)] in order."""
        steps = report[2:2 + self.capacity]
        values = report[2 + self.capacity:].reshape(self.capacity, self.count)
        return float(report[0]), [(int(steps[k]), values[k]) for k in range(int(report[1]))]
