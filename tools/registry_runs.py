"""Every registry case to its own t_end at its own dx: what a change to a default must be
checked on before it lands (drift shows only in long runs).

    python tools/registry_runs.py                          # the default preset
    python tools/registry_runs.py --set cfl=0.4 --out /tmp/cfl04.md
    python tools/registry_runs.py --cases surge_t13 pitch

Per case: how it ended, the wall time, the density consistency at the end (mean and p99 of
|sum_j m_j W_ij / rho_i - 1|), how far the centre of mass moved (mm), the density range and
largest speed of the last state, and each probe's range. Writes a markdown table.
"""
from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

import taichi_slosh as ts  # noqa: E402
from taichi_slosh.settings import DEFAULT_PRESET, apply_overrides, parse_value  # noqa: E402
from taichi_slosh.simulation import SimulationUnstable  # noqa: E402


def run(name: str, preset: str, settings: dict) -> str:
    case = apply_overrides(ts.load_case(name), preset=preset, settings=settings)
    case.numerics.snapshot_interval = 0.0
    sim = ts.Simulation(case)
    centre0 = sim.centre_of_mass()
    t0 = time.perf_counter()
    try:
        sim.run()
        status = f"finished at {sim.t:g} s"
    except SimulationUnstable as e:
        status = f"stopped at {sim.t:.3g} s: {str(e).splitlines()[0][:60]}"
    wall = time.perf_counter() - t0
    c = sim.density_consistency()
    moved = 1e3 * (sim.centre_of_mass() - centre0)[1]
    rho = sim.densities()
    speed = np.linalg.norm(sim.velocities(), axis=1).max()
    probes = ", ".join(f"{p} {sim.probe(p)[1].min():.3g} .. {sim.probe(p)[1].max():.3g}" for p in sim.series)
    return (f"| {name} | {status} | {wall:.0f} | {sim.steps} | {100 * c['mean']:.2f}% / {100 * c['p99']:.2f}% | "
            f"{moved:+.1f} | {rho.min():.0f}-{rho.max():.0f} kg/m^3, {speed:.2f} m/s | {probes} |")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--preset", default=DEFAULT_PRESET)
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    p.add_argument("--cases", nargs="*", default=[name for name, _ in ts.list_cases()])
    p.add_argument("--out", default=None, help="markdown file to write (default: print only)")
    args = p.parse_args(argv)
    settings = {k.strip(): parse_value(v) for k, v in (a.split("=", 1) for a in args.set)}
    lines = [f"preset {args.preset}, settings {settings or 'none'}", "",
             "| case | status | wall (s) | steps | consistency mean / p99 | centre of mass moved (mm) | "
             "last state: rho range, max speed | probes (min .. max) |", "|---|---|---|---|---|---|---|---|"]
    print("\n".join(lines), flush=True)
    for name in args.cases:
        lines.append(run(name, args.preset, settings))
        print(lines[-1], flush=True)
    if args.out:
        with open(args.out, "w") as f:
            f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
