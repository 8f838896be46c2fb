"""Stability stress tests: push the cases to where they break and report the edge.

    python tools/stress.py --quick      # a coarse envelope in minutes
    python tools/stress.py              # finer sweeps, longer runs

A run survives when it raises no instability (no NaN, no particle out of the tank or
through a baffle), keeps every density within 10% of rho0 and keeps its kinetic energy
below the potential energy of lifting the whole fill by the tank height (bounded energy).
Writes docs/bench/stress.json and prints the envelope per preset.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

import taichi_slosh as ts  # noqa: E402
from taichi_slosh.settings import apply_overrides  # noqa: E402
from taichi_slosh.theory import natural_frequency  # noqa: E402


def survives(case, check_every=0.1):
    """(survived, reason, stats) of running `case` to its t_end."""
    try:
        sim = ts.Simulation(case)
    except ts.CaseError as e:
        return False, f"rejected: {e}", {}
    g = case.fluid.gravity
    mass = sim.masses().sum()
    energy_bound = mass * g * case.tank.height
    rho0 = case.fluid.density
    v0 = np.sum(sim.masses() / sim.densities())
    t = 0.0
    while t < case.numerics.t_end - 1e-12:
        t = min(t + check_every, case.numerics.t_end)
        try:
            sim.advance_to(t)
        except ts.SimulationUnstable as e:
            return False, str(e), sim.stats()
        rho = sim.densities()
        if np.abs(rho / rho0 - 1).max() > 0.1:
            return False, f"density {rho.min():.1f}..{rho.max():.1f} kg/m^3 at t = {sim.t:.3g} s", sim.stats()
        if sim.solver.kinetic_energy() > energy_bound:
            return False, f"kinetic energy above m g H at t = {sim.t:.3g} s", sim.stats()
    st = sim.stats()
    st["volume_drift"] = float(np.sum(sim.masses() / sim.densities()) / v0 - 1)
    st["mean_density_drift"] = float(sim.densities().mean() / rho0 - 1)
    return True, "ok", st


def scenario_cases(quick):
    """(scenario, parameter, case) to try, mildest first within each scenario."""
    out = []
    # resonance: surge at the first natural period
    surge = ts.load_case("surge")
    T1 = 2 * math.pi / natural_frequency(1.73, 0.6)
    for periods in ([3] if quick else [5, 20]):
        c = apply_overrides(surge, settings={"numerics.dx": 0.04 if quick else 0.02,
                                             "numerics.t_end": periods * T1})
        c.motion.surge.period = T1
        out.append(("resonance_surge_periods", periods, c))
    # pitch amplitude
    for deg in ([6, 10, 15] if quick else [6, 8, 10, 12, 15, 20]):
        c = apply_overrides(ts.load_case("pitch"), settings={"numerics.dx": 0.005, "numerics.t_end": 1.5 if quick else 3.0})
        c.motion.pitch.amplitude = math.radians(deg)
        out.append(("pitch_amplitude_deg", deg, c))
    # few particles across the shallow pitch fill
    for n in ([6, 8] if quick else [6, 8, 10, 12]):
        c = apply_overrides(ts.load_case("pitch"), settings={"numerics.dx": 0.03 / n, "numerics.t_end": 1.5 if quick else 3.0})
        out.append(("pitch_particles_across", n, c))
    # time-step factor
    for cfl in ([0.25, 0.4, 0.6, 0.9] if quick else [0.25, 0.3, 0.4, 0.5, 0.6, 0.75, 0.9]):
        c = apply_overrides(surge, settings={"numerics.dx": 0.04, "numerics.t_end": 2.0,
                                             "numerics.cfl": cfl, "numerics.force_factor": cfl})
        out.append(("cfl", cfl, c))
    # precision (last: f32 re-initialises Taichi, and the next f64 run re-initialises it back)
    for prec in ["f64", "f32"]:
        c = apply_overrides(surge, settings={"numerics.dx": 0.04, "numerics.t_end": 3.0, "numerics.precision": prec})
        out.append(("precision", prec, c))
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true")
    p.add_argument("--presets", nargs="*", default=["traditional", "improved", "delta"])
    p.add_argument("--scenarios", nargs="*", help="only these scenarios")
    p.add_argument("--out", default="docs/bench")
    args = p.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for preset in args.presets:
        for scenario, value, case in scenario_cases(args.quick):
            if args.scenarios and scenario not in args.scenarios:
                continue
            case = apply_overrides(case, preset=preset)
            ok, reason, st = survives(case)
            rows.append({"preset": preset, "scenario": scenario, "value": value, "survived": ok, "reason": reason,
                         "steps": st.get("steps"), "wall_time_s": st.get("wall_time_s"),
                         "volume_drift": st.get("volume_drift"), "mean_density_drift": st.get("mean_density_drift")})
            print(f"{preset:12s} {scenario:26s} {str(value):6s} {'survived' if ok else 'FAILED'}: {reason[:90]}", flush=True)
    envelope = {}
    for preset in args.presets:
        env = {}
        for scenario in sorted({r["scenario"] for r in rows}):
            vals = [r for r in rows if r["preset"] == preset and r["scenario"] == scenario]
            good = [r["value"] for r in vals if r["survived"]]
            env[scenario] = {"survived": good, "failed": [r["value"] for r in vals if not r["survived"]]}
        envelope[preset] = env
    with open(os.path.join(args.out, "stress.json"), "w") as f:
        json.dump({"rows": rows, "envelope": envelope}, f, indent=1, default=str)
    for preset, env in envelope.items():
        print(f"\n{preset}:")
        for scenario, v in env.items():
            print(f"  {scenario:26s} survived {v['survived']}  failed {v['failed']}")


if __name__ == "__main__":
    main()
