"""Simulation: the scripting API. Builds the solver from a case, advances it, samples the
probes and hands out numpy arrays.

    import taichi_slosh as ts
    case = ts.load_case("pitch")
    case.numerics.dx = 0.003
    sim = ts.Simulation(case)
    sim.advance_to(0.5)
    t, eta = sim.probe("gauge")
"""
from __future__ import annotations

import math
import time
from typing import Callable, Optional

import numpy as np

from .eos import gauge_pressure
from .runtime import init_taichi
from .settings import Case, validate

def solver_fields(root) -> dict:
    """Every Taichi field reachable from the solver's attributes, by its shortest attribute
    path ("fluid.x", "walls.rho", "fluid_grid.order"): found, not listed, so a field a new
    scheme adds is in the checkpoint too. An owner's `rebuilt_each_step` names fields that
    every step writes before it reads them (the pair list), which need no saving."""
    import taichi as ti
    found, seen, queue = {}, {id(root)}, [("", root)]
    while queue:
        prefix, obj = queue.pop(0)
        skip = getattr(obj, "rebuilt_each_step", ())
        for key, value in sorted(vars(obj).items()):
            if id(value) in seen or key in skip:
                continue
            seen.add(id(value))
            path = f"{prefix}{key}"
            if isinstance(value, ti.Field):
                found[path] = value
            elif type(value).__module__.startswith("taichi_slosh.") and hasattr(value, "__dict__"):
                queue.append((path + ".", value))
    return found


# dt <= this h^2 / zeta for the bulk viscosity: zeta dt / h^2 = 0.6 (beta 1.5 at CFL 0.4) held in
# every bench and registry case and 1.2 in a released column; 1.35 (the surge at CFL 0.9) threw
# a particle out at 0.19 s, and 2.4 blew the column up (benchmarks.md, seventh round). At the
# default CFL it never binds: c + max |v| > c
BULK_STEP_FACTOR = 0.6

class SimulationUnstable(RuntimeError):
    """The state turned non-finite or a particle left the fluid's domain."""


class Simulation:
    def __init__(self, case: Case, arch: str = "cpu"):
        validate(case)
        self.case = case
        t0 = time.perf_counter()
        init_taichi(case.numerics.precision, arch)
        from .solver.diagnostics import Diagnostics
        from .solver.geometry import cfl_sound_speed, place_fluid
        from .solver.probes import ProbeSet
        from .solver.step import Solver

        self.sound_speed = cfl_sound_speed(case)
        self.solver = Solver(case, place_fluid(case, self.sound_speed), self.sound_speed)
        self.diagnostics = Diagnostics(self.solver)
        self.probes = ProbeSet(case, self.solver) if case.probes else None
        self.t = 0.0
        self.steps = 0
        self.dt = 0.0
        self.series = {p.name: ([], []) for p in case.probes}
        self.listeners: list[Callable] = []   # called as f(sim, event) for "probe"/"snapshot"
        self._next_probe = 0.0
        self._next_snapshot = 0.0
        self.wall_time = 0.0
        from .solver import status
        self._status_vector = np.zeros(status.SLOTS)   # the step writes its status vector here
        self._evaluate()                       # rates at t = 0 (compiles the kernels)
        self._centre0 = self.centre_of_mass()
        self.setup_time = time.perf_counter() - t0

    # ------------------------------------------------------------------ stepping
    def _advance(self, dt: float, shepard: bool) -> None:
        from .solver.frame import frame_at
        from .solver.status import StepStatus
        self.solver.advance(dt, *frame_at(self.case, self.t), int(shepard), self._status_vector)
        self.status = StepStatus.from_vector(self._status_vector)
        self._check()
        self.dt = self._next_dt()

    def _evaluate(self):
        """Accelerations at t = 0."""
        self.refresh()

    def refresh(self) -> None:
        """Recompute what derives from the particle state (cell order, wall values,
        corrections, rates) after it was edited in the fields: two steps of length zero, as
        the density diffusion uses the previous step's density gradient."""
        self._advance(0.0, False)
        self._advance(0.0, False)

    def _next_dt(self) -> float:
        n = self.case.numerics
        h = self.solver.h
        vmax, amax, numax = self.status.max_speed, self.status.max_acceleration, self.status.max_eddy_viscosity
        dt = n.cfl * h / (self.sound_speed + vmax)
        if amax > 0:
            dt = min(dt, n.force_factor * math.sqrt(h / amax))
        nu = self.case.fluid.viscosity + numax
        if nu > 0:
            dt = min(dt, n.viscous_factor * h * h / nu)
        zeta = self.solver.rates.zeta
        if zeta > 0:
            dt = min(dt, BULK_STEP_FACTOR * h * h / zeta)
        return dt

    def _check(self):
        if self.status.error:
            slot = self.status.error_particle
            x = self.solver.fluid.x[slot]
            pid = self.solver.fluid.pid[slot]
            raise SimulationUnstable(
                f"{self.status.message} at t = {self.t:.6g} s, step {self.steps}: particle {pid} "
                f"at ({x[0]:.4g}, {x[1]:.4g}) m in the tank frame")

    def step(self) -> None:
        dt = self.dt
        self.t += dt
        self.steps += 1
        interval = self.case.features.density_correction_interval
        self._advance(dt, bool(interval) and self.steps % interval == 0)

    def advance_to(self, t_end: float, progress: Optional[Callable] = None) -> None:
        """Advance to t_end, sampling probes and snapshots on their intervals."""
        t0 = time.perf_counter()
        try:
            self._record()
            while self.t < t_end - 1e-12:
                self.dt = min(self.dt, t_end - self.t)
                self.step()
                self._record()
                if progress is not None:
                    progress(self)
        finally:
            self.wall_time += time.perf_counter() - t0

    def run(self, progress: Optional[Callable] = None) -> None:
        self.advance_to(self.case.numerics.t_end, progress)

    def _record(self):
        n = self.case.numerics
        if self.probes is not None and self.t >= self._next_probe - 1e-12:
            values = self.probes.read()
            for name, value in zip(self.probes.names, values):
                self.series[name][0].append(self.t)
                self.series[name][1].append(float(value))
            self._next_probe += n.probe_interval * max(1, math.floor((self.t - self._next_probe) / n.probe_interval) + 1)
            for f in self.listeners:
                f(self, "probe")
        if n.snapshot_interval > 0 and self.t >= self._next_snapshot - 1e-12:
            self._next_snapshot += n.snapshot_interval * max(1, math.floor((self.t - self._next_snapshot) / n.snapshot_interval) + 1)
            for f in self.listeners:
                f(self, "snapshot")

    # ------------------------------------------------------------------ reading
    def probe(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """(t, value) of a probe: wave gauges in m above the still level, pressures in Pa."""
        if name not in self.series:
            raise KeyError(f"probe {name!r}: this case has {', '.join(self.series) or 'no probes'}")
        t, v = self.series[name]
        return np.array(t), np.array(v)

    def _by_id(self, field) -> np.ndarray:
        order = np.argsort(self.solver.fluid.pid.to_numpy())
        return field.to_numpy()[order]

    def positions(self) -> np.ndarray:
        """Fluid particle positions (N, 2) in the tank frame, m, in initial order."""
        return self._by_id(self.solver.fluid.x)

    def velocities(self) -> np.ndarray:
        """Fluid velocities relative to the tank (N, 2), m/s."""
        return self._by_id(self.solver.fluid.v)

    def densities(self) -> np.ndarray:
        return self._by_id(self.solver.fluid.rho)

    def pressures(self) -> np.ndarray:
        """Gauge pressures, Pa (Eq. 7)."""
        return gauge_pressure(self.densities(), self.case.fluid.density, self.sound_speed**2)

    def masses(self) -> np.ndarray:
        return self._by_id(self.solver.fluid.mass)

    def eddy_viscosities(self) -> Optional[np.ndarray]:
        """RANS eddy viscosity nu_t, m^2/s, where turbulence is on; None otherwise."""
        return self._by_id(self.solver.fluid.nu_t) if self.solver.terms.turbulence else None

    def snapshot_arrays(self) -> dict:
        """What a particle snapshot holds, by name, in initial order (the outputs write these)."""
        out = {"position": self.positions(), "velocity": self.velocities(),
               "pressure": self.pressures(), "density": self.densities()}
        nu_t = self.eddy_viscosities()
        if nu_t is not None:
            out["eddy_viscosity"] = nu_t
        return out

    def wall_values(self) -> tuple[np.ndarray, np.ndarray]:
        """Virtual particle pressures (Pa) and densities of the last step, in wall_positions order."""
        return self.solver.walls.p.to_numpy(), self.solver.walls.rho.to_numpy()

    # ------------------------------------------------------------------ checkpoint state
    # Python-side numbers a step reads or a later output needs; with the solver's fields
    # they are the whole state (checkpoint.py writes them)
    STATE = ("t", "steps", "dt", "wall_time", "_next_probe", "_next_snapshot")

    def state(self) -> tuple[dict, dict]:
        """(numbers, arrays): the STATE numbers, the last step's status vector, the centre of
        mass at t = 0, and every Taichi field of the solver by its attribute path, exactly as
        stored (particles in their current cell order, so the next sort and every sum repeat
        bit for bit)."""
        numbers = {k: getattr(self, k) for k in self.STATE}
        arrays = {name: f.to_numpy() for name, f in solver_fields(self.solver).items()}
        arrays["_status"] = np.asarray(self._status_vector, dtype=np.float64)
        arrays["_centre0"] = np.asarray(self._centre0)
        return numbers, arrays

    def restore(self, numbers: dict, arrays: dict, series: dict) -> None:
        """Set the state that `state` returned (of a Simulation of the same case) and the
        probe series so far; the next step continues the run as if it had never stopped."""
        from .solver.status import StepStatus
        fields = solver_fields(self.solver)
        missing = set(fields) - set(arrays)
        if missing:
            raise ValueError(f"checkpoint: no data for solver field(s) {', '.join(sorted(missing))}")
        for name, f in fields.items():
            a, expected = arrays[name], f.to_numpy()
            if a.shape != expected.shape or a.dtype != expected.dtype:
                raise ValueError(f"checkpoint: field {name} is {a.dtype}{list(a.shape)}, the solver's "
                                 f"{expected.dtype}{list(expected.shape)} (another case or precision?)")
            f.from_numpy(a)
        self.solver.fluid_grid.count.fill(0)   # zero between bins (a checkpoint of an older revision kept counts)
        for k in self.STATE:
            setattr(self, k, type(getattr(self, k))(numbers[k]))
        self._status_vector[:] = arrays["_status"]
        self.status = StepStatus.from_vector(self._status_vector)
        self._centre0 = np.asarray(arrays["_centre0"])
        self.series = {name: (list(t), list(v)) for name, (t, v) in series.items()}

    def wall_positions(self) -> tuple[np.ndarray, np.ndarray]:
        """Virtual particle positions (M, 2) and kinds (0 repulsive, 1 ghost)."""
        return self.solver.walls.x.to_numpy(), self.solver.walls.kind.to_numpy()

    def energy(self) -> dict:
        """The fluid's energy in J per m depth: kinetic (relative to the tank), potential in
        the still tank's gravity, elastic sum m c^2 (ln(rho/rho0) + rho0/rho - 1) of the gauge
        equation of state, and their total. Conserved by the exact equations of a free run."""
        m = self.solver.fluid.mass.to_numpy()
        y = self.solver.fluid.x.to_numpy()[:, 1]
        rho = self.solver.fluid.rho.to_numpy()
        rho0 = self.case.fluid.density
        e = {"kinetic": float(self.diagnostics.kinetic_energy()),
             "potential": float(self.case.fluid.gravity * np.dot(m, y)),
             "elastic": float(self.sound_speed**2 * np.dot(m, np.log(rho / rho0) + rho0 / rho - 1.0))}
        e["total"] = e["kinetic"] + e["potential"] + e["elastic"]
        return e

    def centre_of_mass(self) -> np.ndarray:
        """(x, y) of the fluid's centre of mass in the tank frame, m."""
        m = self.solver.fluid.mass.to_numpy()
        return m @ self.solver.fluid.x.to_numpy() / m.sum()

    def density_consistency(self) -> dict:
        """How far the densities have left the spacing: |sum_j m_j W_ij / (rho_i S) - 1| over the
        particles with a complete support (walls included, no free surface within 2h), S the
        kernel's own sum on the start lattice (kernel.lattice_sum). A continuity that tracks the
        particles keeps it near 1e-4; particles packing at a constant density raise it."""
        error, full = self.diagnostics.density_consistency()
        e = np.abs(error[full])
        if len(e) == 0:
            return {"particles": 0, "mean": float("nan"), "p99": float("nan"), "worst": float("nan")}
        return {"particles": int(len(e)), "mean": float(e.mean()), "p99": float(np.percentile(e, 99)),
                "worst": float(e.max())}

    def stats(self, consistency: bool = True) -> dict:
        """Run statistics; consistency=False leaves out the density consistency (its kernels
        compile on first use, about a second)."""
        s = self.solver
        particles = s.fluid.n
        centre = self.centre_of_mass()
        return {
            "fluid_particles": particles,
            "virtual_particles": s.walls.n,
            "steps": self.steps,
            "time": self.t,
            "dt_last": self.dt,
            "sound_speed": self.sound_speed,
            "setup_time_s": self.setup_time,
            "wall_time_s": self.wall_time,
            "particle_steps_per_s": particles * self.steps / self.wall_time if self.wall_time > 0 else 0.0,
            "kgc_fallback_particles": self.status.kgc_fallbacks if s.terms.kgc else 0,
            "max_speed": self.status.max_speed,
            "centre_of_mass": [float(v) for v in centre],
            "centre_of_mass_drift": [float(v) for v in centre - self._centre0],
            "compiled_terms": s.terms.compiled(),
            **({"density_consistency": self.density_consistency()} if consistency else {}),
        }
