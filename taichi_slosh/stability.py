"""Survival check for stress runs (tools/stress.py and the CI stress tests).

A run survives when it raises no instability (no NaN, no particle out of the tank or through
a baffle), keeps every density within `density_bound` of rho0 and keeps its kinetic energy
below the potential energy of dropping the whole fill through the tank's largest height span
under the motion (bounded energy, `energy_bound`).
A survivor also reports its drifts: volume, density, energy, centre of mass, and the
density consistency of Simulation.density_consistency.

`soak` runs a long case (tools/soak.py) and reports what it kept: particles lost, drifts of
volume and centre of mass, the density consistency, the extreme pressures and the wall time.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .settings import Case, CaseError
from .solver.geometry import peak_surge_motion


@dataclass
class Survival:
    survived: bool
    reason: str
    stats: dict = field(default_factory=dict)
    volume_drift: float = float("nan")        # sum(m / rho) / its start value - 1
    mean_density_drift: float = float("nan")  # mean rho / rho0 - 1 at the end
    energy_drift: float = float("nan")        # (E_end - E_0) / (m g H), tank-frame energy
    centre_drift: float = float("nan")        # centre-of-mass height change, m
    consistency: dict = field(default_factory=dict)  # Simulation.density_consistency() at the end


def energy_bound(case: Case, mass: float) -> float:
    """m g (H cos theta + L sin theta): the fill dropped through the tank's vertical extent
    tilted by theta, the largest tilt of the apparent gravity (the pitch amplitude plus
    atan(a / g) of the surge's peak acceleration); m g H for a tank at rest. With m g H alone,
    the 30-degree pitch of the stress sweep peaks at 1.00 (CFL 0.4) and 1.02 (CFL 0.5) of it
    at 1.1 s with no sign of instability, where the tilt alone can release 1.14 m g H
    (docs/benchmarks.md, thirteenth session)."""
    g = case.fluid.gravity
    pitch = case.motion.pitch
    tilt = abs(pitch.amplitude) if pitch is not None else 0.0
    if g > 0:
        tilt += math.atan(peak_surge_motion(case)[1] / g)
    tilt = min(tilt, math.pi / 2)
    return mass * g * (case.tank.height * math.cos(tilt) + case.tank.length * math.sin(tilt))


def check_times(t_end: float, every: float):
    """every, 2 every, ... up to and ending at t_end."""
    t = 0.0
    while t < t_end - 1e-12:
        t = min(t + every, t_end)
        yield t


def survives(case: Case, check_every: float = 0.1, density_bound: float = 0.1) -> Survival:
    """Run `case` to its t_end, checking the state every `check_every` seconds."""
    from .simulation import Simulation, SimulationUnstable
    try:
        sim = Simulation(case)
    except CaseError as e:
        return Survival(False, f"rejected: {e}")
    rho0 = case.fluid.density
    mass = sim.masses()
    energy_scale = mass.sum() * case.fluid.gravity * case.tank.height   # of the reported drift
    kinetic_bound = energy_bound(case, mass.sum())
    volume0 = np.sum(mass / sim.densities())
    energy0 = sim.energy()["total"]
    centre0 = sim.centre_of_mass()[1]
    for t in check_times(case.numerics.t_end, check_every):
        try:
            sim.advance_to(t)
        except SimulationUnstable as e:
            return Survival(False, str(e), sim.stats())
        rho = sim.densities()
        if np.abs(rho / rho0 - 1).max() > density_bound:
            return Survival(False, f"density {rho.min():.1f}..{rho.max():.1f} kg/m^3 outside "
                            f"rho0 +- {density_bound:.0%} at t = {sim.t:.3g} s", sim.stats())
        if sim.diagnostics.kinetic_energy() > kinetic_bound:
            return Survival(False, f"kinetic energy above {kinetic_bound / energy_scale:.3g} m g H "
                            f"(stability.energy_bound) at t = {sim.t:.3g} s", sim.stats())
    return Survival(True, "ok", sim.stats(),
                    volume_drift=float(np.sum(mass / sim.densities()) / volume0 - 1),
                    mean_density_drift=float(sim.densities().mean() / rho0 - 1),
                    energy_drift=float((sim.energy()["total"] - energy0) / energy_scale),
                    centre_drift=float(sim.centre_of_mass()[1] - centre0),
                    consistency=sim.density_consistency())


@dataclass
class Soak:
    """What a long run kept (tools/soak.py): nothing may be lost, drifts should stay small."""
    case: str
    t_end: float
    reached: float                 # s; below t_end when the run stopped
    status: str                    # "finished" or "unstable: ..."
    particles: int
    particles_lost: int            # outside the tank or non-finite at the end (an unstable run: all)
    volume_drift: float            # sum(m / rho) / its start value - 1
    centre_drift: tuple            # (x, y) centre-of-mass change, m
    consistency: dict              # Simulation.density_consistency() at the end
    pressure_probes: dict          # probe name -> (min, max) Pa over the run
    particle_pressure: tuple       # (min, max) Pa over the checks
    wall_time: float               # s, stepping only
    setup_time: float              # s, set-up and compilation
    steps: int


def _particles_lost(sim) -> int:
    """Particles outside the tank (beyond the repulsive row) or with a non-finite state."""
    x, rho = sim.positions(), sim.densities()
    e = sim.case.numerics.dx
    L, H = sim.case.tank.length, sim.case.tank.height
    inside = (x[:, 0] >= -e) & (x[:, 0] <= L + e) & (x[:, 1] >= -e) & (x[:, 1] <= H + e)
    return int(np.sum(~(inside & np.isfinite(x).all(axis=1) & np.isfinite(rho))))


def soak(case: Case, check_every: float = 0.5, progress=None) -> Soak:
    """Run `case` to its t_end, checking the particles every `check_every` seconds."""
    from .simulation import Simulation, SimulationUnstable
    sim = Simulation(case)
    mass = sim.masses()
    volume0 = np.sum(mass / sim.densities())
    p_low, p_high = np.inf, -np.inf
    status = "finished"
    for t in check_times(case.numerics.t_end, check_every):
        try:
            sim.advance_to(t)
        except SimulationUnstable as e:
            status = f"unstable: {e}"
            break
        p = sim.pressures()
        p_low, p_high = min(p_low, float(p.min())), max(p_high, float(p.max()))
        if progress is not None:
            progress(sim)
    stats = sim.stats()
    probes = {p.name: (float(np.min(v)), float(np.max(v))) for p in case.probes if p.kind == "pressure"
              for v in [sim.probe(p.name)[1]] if len(v)}
    lost = _particles_lost(sim) if status == "finished" else sim.solver.fluid.n
    return Soak(case=case.name, t_end=case.numerics.t_end, reached=sim.t, status=status,
                particles=sim.solver.fluid.n, particles_lost=lost,
                volume_drift=float(np.sum(mass / sim.densities()) / volume0 - 1),
                centre_drift=tuple(stats["centre_of_mass_drift"]), consistency=stats.get("density_consistency", {}),
                pressure_probes=probes, particle_pressure=(p_low, p_high), wall_time=sim.wall_time,
                setup_time=sim.setup_time, steps=sim.steps)
