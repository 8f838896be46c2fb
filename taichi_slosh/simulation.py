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


# a launch takes as many steps as make about this many particle-steps (at most step.MAX_STEPS,
# at least one): 1.28 / 1.14 / 1.10 times the particle-steps/s of one step a launch at 3k /
# 20k / 80k particles, against 1.20 / 1.01 / 1.03 with 50k (benchmarks.md, "Speed, 2026-12-20
# (twelfth session)"); a progress bar still hears from the run every 0.2 s or so
PARTICLE_STEPS_PER_LAUNCH = 320_000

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
        from .solver.particles import real_array
        from .solver.step import Solver

        self.sound_speed = cfl_sound_speed(case)
        fluid = place_fluid(case, self.sound_speed)
        self.solver = Solver(case, fluid, self.sound_speed)
        self.diagnostics = Diagnostics(self.solver)
        self.probes = self.solver.probes
        self.t = 0.0
        self.steps = 0
        self.dt = 0.0
        self.series = {p.name: ([], []) for p in case.probes}
        # called as f(sim, event) for "probe"/"snapshot". At a "probe" event a listener may read
        # the whole state, so the launches stop at each sample, unless every listener says
        # reads_state_on_probe = False (it reads sim.series only): then a launch samples the probes
        # itself and calls the listeners after it, once per sample (ResultsWriter)
        self.listeners: list[Callable] = []
        self._next_probe = 0.0
        self._next_snapshot = 0.0
        self._stop_by = math.inf
        self.wall_time = 0.0
        from .solver import status
        from .solver.step import STEP_REPORT_SLOTS
        self._report = np.zeros(self.solver.report_slots)   # Solver.advance writes its report here
        self._status_vector = self._report[:status.SLOTS]
        self._probe_report = self._report[STEP_REPORT_SLOTS:]
        n = self.solver.fluid.n
        self._steps_per_launch = max(1, min(self.solver.steps_per_launch, PARTICLE_STEPS_PER_LAUNCH // max(n, 1)))
        self._evaluate()                       # rates at t = 0 (compiles the kernels)
        # from the set-up's arrays, as the fields hold them: to_numpy compiles two kernels (40 ms)
        mass, position = (real_array(a).astype(np.float64) for a in (fluid.mass, fluid.position))
        self._centre0 = mass @ position / mass.sum()
        self.setup_time = time.perf_counter() - t0

    # ------------------------------------------------------------------ stepping
    def _advance(self, steps: int, t_stop: float, t_end: float, dt: float = -1.0, count: bool = True,
                 sample: bool = False) -> None:
        """Up to `steps` steps in one launch, stopping after the first that ends at or past
        t_stop (Solver.advance); dt >= 0 fixes the first step's (refresh: 0), else each is
        the last step's bound, clipped to t_end. count: the steps are the run's (a refresh's
        are not: no time passes, no Shepard filter). sample: the launch samples the probes
        as they fall due."""
        from .solver.frame import frame_at
        from .solver.status import StepStatus
        from .solver import status
        frame = (0.0, 0.0, 0.0, 0.0)
        if not self.solver.motion.available:   # the host's frame: one step a launch
            steps = 1
            if dt < 0:
                dt = min(self.dt, t_end - self.t)
            frame = frame_at(self.case, self.t + dt)
        sample = sample and count and self.probes is not None
        next_sample = self._next_probe if sample else math.inf
        self.solver.advance(steps, self.t, t_stop, t_end, dt, self.steps + 1 if count else 0, *frame, next_sample,
                            self._report)
        done = int(self._report[status.SLOTS + 1])
        taken = []
        if sample:
            self._next_probe, taken = self.probes.taken(self._probe_report)
        if count:
            times = []
            for k in range(done):   # the same sums as the kernel's clock
                self.t += float(self._report[status.SLOTS + 2 + k])
                times.append(self.t)
            self.steps += done
            for step, values in taken:
                self._append_probes(times[step], values)
        self.status = StepStatus.from_vector(self._status_vector)
        self.dt = float(self._report[status.SLOTS])
        self._check()

    def _evaluate(self):
        """Accelerations at t = 0."""
        self.refresh()

    def refresh(self) -> None:
        """Recompute what derives from the particle state (cell order, wall values,
        corrections, rates) after it was edited in the fields: two steps of length zero, as
        the density diffusion uses the previous step's density gradient. A kept pair list
        is made anew (the edit may have moved particles)."""
        self.solver.drop_pair_list()
        self._advance(1, math.inf, math.inf, 0.0, count=False)
        self._advance(1, math.inf, math.inf, 0.0, count=False)

    def _check(self):
        if self.status.error:
            slot = self.status.error_particle
            x = self.solver.fluid.x[slot]
            pid = self.solver.fluid.pid[slot]
            raise SimulationUnstable(
                f"{self.status.message} at t = {self.t:.6g} s, step {self.steps}: particle {pid} "
                f"at ({x[0]:.4g}, {x[1]:.4g}) m in the tank frame")

    def step(self) -> None:
        """One step, of the last step's dt bound."""
        self._advance(1, math.inf, math.inf)

    def advance_to(self, t_end: float, progress: Optional[Callable] = None) -> None:
        """Advance to t_end, sampling probes and snapshots on their intervals: each launch
        takes steps until the next sample is due."""
        t0 = time.perf_counter()
        n = self.case.numerics
        try:
            self._record()
            # the launch samples the probes itself unless a listener reads the state at each sample
            sample = not any(getattr(f, "reads_state_on_probe", True) for f in self.listeners)
            while self.t < t_end - 1e-12:
                t_stop = t_end
                if self.probes is not None and not sample:
                    t_stop = min(t_stop, self._next_probe)
                if n.snapshot_interval > 0:
                    t_stop = min(t_stop, self._next_snapshot)
                t_stop, self._stop_by = min(t_stop, self._stop_by), math.inf
                self._advance(self._steps_per_launch, t_stop, t_end, sample=sample)
                self._record()
                if progress is not None:
                    progress(self)
        finally:
            self.wall_time += time.perf_counter() - t0

    def stop_by(self, t: float) -> None:
        """End the next launch at the first step that reaches t, at the latest (a frame
        recorder's next frame time); asked anew before each launch."""
        self._stop_by = min(self._stop_by, t)

    def run(self, progress: Optional[Callable] = None) -> None:
        self.advance_to(self.case.numerics.t_end, progress)

    def _record(self):
        n = self.case.numerics
        if self.probes is not None and self.t >= self._next_probe - 1e-12:
            # the same reckoning as a launch's (probes.ProbeSet.decide)
            self._next_probe += n.probe_interval * max(1, math.floor((self.t - self._next_probe) / n.probe_interval) + 1)
            self._append_probes(self.t, self.probes.read())
        if n.snapshot_interval > 0 and self.t >= self._next_snapshot - 1e-12:
            self._next_snapshot += n.snapshot_interval * max(1, math.floor((self.t - self._next_snapshot) / n.snapshot_interval) + 1)
            for f in self.listeners:
                f(self, "snapshot")

    def _append_probes(self, t: float, values) -> None:
        for name, value in zip(self.probes.names, values):
            self.series[name][0].append(t)
            self.series[name][1].append(float(value))
        for f in self.listeners:
            f(self, "probe")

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
        from .solver.step import NEXT_DT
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
        self.solver.clock[NEXT_DT] = self.dt   # the first step's dt after the restart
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
        particles keeps it near 1e-4; particles packing at a constant density raise it.
        `signed_mean` keeps the sign: below 0 the particles stand farther apart than their
        densities say (the water covers more area than its volume), above 0 they pack."""
        error, full = self.diagnostics.density_consistency()
        e = np.abs(error[full])
        if len(e) == 0:
            return {"particles": 0, "mean": float("nan"), "signed_mean": float("nan"), "p99": float("nan"),
                    "worst": float("nan")}
        return {"particles": int(len(e)), "mean": float(e.mean()), "signed_mean": float(error[full].mean()),
                "p99": float(np.percentile(e, 99)), "worst": float(e.max())}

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
            "pair_lists_made": s.pair_lists_made(self.steps),
            **({"density_consistency": self.density_consistency()} if consistency else {}),
        }
