"""Run time against error on problems with a known answer (VALIDATION.md), per preset and
resolution. Writes a JSON and CSV table and one log-log plot per problem (error against wall
time, one curve per preset, points labelled by particles across the depth).

    python tools/accuracy_bench.py --quick            # minutes
    python tools/accuracy_bench.py                    # the full sweep, about an hour
    python tools/accuracy_bench.py --problems surge_t13 --presets traditional improved delta

Problems:
  hydrostatic   still 0.3 m fill in a 0.6 x 0.4 m tank: |mean bottom pressure / rho g h - 1|
  free_mode     first mode of a 0.3 m tank, 0.12 m fill, four periods: |period / linear theory - 1|
  surge_offres  1.73 m tank, 0.6 m fill, A = 2 mm at 0.7 omega_1 (linear regime): RMS gauge
                error against the linear transient, relative to its peak
  surge_t13     the paper's 1.73 m tank at T = 1.3 s, A = 32 mm, 10 s: RMS gauge difference
                from linear theory relative to its peak (not a linear regime: a comparison)
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

import taichi_slosh as ts  # noqa: E402
from taichi_slosh.settings import (Case, FluidBlock, Harmonic, Motion, Numerics, Probe, Tank,  # noqa: E402
                                   apply_overrides)
from taichi_slosh.theory import fitted_period, natural_frequency, wave_elevation  # noqa: E402

RHO, G = 1000.0, 9.81


# ---------------------------------------------------------------------------- problems
def hydrostatic(n_depth):
    h = 0.3
    case = Case(name="hydrostatic", tank=Tank(0.6, 0.4), fluid_blocks=[FluidBlock(height=h)],
                probes=[Probe("bottom", "pressure", 0.3, 0.0)],
                numerics=Numerics(dx=h / n_depth, t_end=1.0, snapshot_interval=0.0))

    def error(sim):
        t, p = sim.probe("bottom")
        return abs(np.mean(p[t >= 0.5]) / (RHO * G * h) - 1)
    return case, error


def free_mode(n_depth):
    L, h = 0.3, 0.12
    case = Case(name="free_mode", tank=Tank(L, 0.25), fluid_blocks=[FluidBlock(height=h, wave_amplitude=0.003)],
                probes=[Probe("gauge", "wave_gauge", L / 4)],
                numerics=Numerics(dx=h / n_depth, t_end=2.7, probe_interval=0.005, snapshot_interval=0.0))
    expected = 2 * math.pi / natural_frequency(L, h)

    def error(sim):
        t, eta = sim.probe("gauge")
        return abs(fitted_period(t, eta, expected) / expected - 1)
    return case, error


def _surge(name, n_depth, amplitude, period, t_end):
    h = 0.6
    case = Case(name=name, tank=Tank(1.73, 1.15), fluid_blocks=[FluidBlock(height=h)],
                motion=Motion(surge=Harmonic(amplitude, period, math.pi / 2)),
                probes=[Probe("gauge", "wave_gauge", 0.05)],
                numerics=Numerics(dx=h / n_depth, t_end=t_end, snapshot_interval=0.0))

    def error(sim):
        t, eta = sim.probe("gauge")
        ref = wave_elevation(case, 0.05, t)
        return float(np.sqrt(np.mean((eta - ref) ** 2)) / np.abs(ref).max())
    return case, error


def surge_offres(n_depth):
    w1 = natural_frequency(1.73, 0.6)
    return _surge("surge_offres", n_depth, 0.002, 2 * math.pi / (0.7 * w1), 2 * 2 * math.pi / (0.7 * w1))


def surge_t13(n_depth):
    return _surge("surge_t13", n_depth, 0.032, 1.3, 10.0)


PROBLEMS = {"hydrostatic": hydrostatic, "free_mode": free_mode, "surge_offres": surge_offres, "surge_t13": surge_t13}
FULL = {"hydrostatic": [10, 20, 40, 80], "free_mode": [10, 16, 24, 32, 48],
        "surge_offres": [10, 15, 20, 30], "surge_t13": [10, 15, 20, 30]}
QUICK = {"hydrostatic": [10, 15, 20, 30], "free_mode": [10, 13, 16, 20],
         "surge_offres": [8, 10, 12, 15], "surge_t13": [10]}


def run_one(problem, n_depth, preset, overrides):
    case, error = PROBLEMS[problem](n_depth)
    case = apply_overrides(case, preset=preset, settings=overrides)
    t0 = time.perf_counter()
    sim = ts.Simulation(case)
    compile_time = time.perf_counter() - t0
    status = "ok"
    try:
        sim.run()
        err = error(sim)
    except ts.SimulationUnstable as e:
        status, err = f"unstable: {e}", float("nan")
    st = sim.stats()
    return {
        "problem": problem, "preset": preset + "".join(f",{k}={v}" for k, v in overrides.items()),
        "n_depth": n_depth, "dx": case.numerics.dx, "particles": st["fluid_particles"],
        "virtual_particles": st["virtual_particles"], "steps": st["steps"],
        "wall_time_s": st["wall_time_s"], "compile_time_s": compile_time,
        "particle_steps_per_s": st["particle_steps_per_s"], "error": err, "status": status,
        "compiled_terms": " ".join(st["compiled_terms"]),
    }


def convergence_order(rows):
    ok = [r for r in rows if r["status"] == "ok" and r["error"] > 0]
    if len(ok) < 3:
        return float("nan")
    slope = np.polyfit(np.log([r["dx"] for r in ok]), np.log([r["error"] for r in ok]), 1)[0]
    return float(slope)


def plot(rows, problem, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for preset in sorted({r["preset"] for r in rows}):
        pr = sorted((r for r in rows if r["preset"] == preset and r["status"] == "ok"), key=lambda r: r["wall_time_s"])
        if not pr:
            continue
        ax.loglog([r["wall_time_s"] for r in pr], [max(r["error"], 1e-6) for r in pr], "o-", label=preset)
        for r in pr:
            ax.annotate(str(r["n_depth"]), (r["wall_time_s"], max(r["error"], 1e-6)), fontsize=7,
                        textcoords="offset points", xytext=(3, 3))
    ax.set_xlabel("wall time (s, excluding compilation)")
    ax.set_ylabel("error")
    ax.set_title(f"{problem}: error against run time (labels: particles across the depth)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true")
    p.add_argument("--problems", nargs="*", default=list(PROBLEMS), choices=list(PROBLEMS))
    p.add_argument("--presets", nargs="*", default=["traditional", "improved", "delta"])
    p.add_argument("--switch", action="append", default=[], metavar="PRESET,KEY=VALUE",
                   help="an extra curve: a preset with single-feature switches, e.g. improved,kgc=off")
    p.add_argument("--resolutions", type=int, nargs="*", help="particles across the depth (overrides the sweep)")
    p.add_argument("--out", default="docs/bench")
    args = p.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    variants = [(preset, {}) for preset in args.presets]
    for spec in args.switch:
        preset, *kv = spec.split(",")
        variants.append((preset, {k: ts.settings.parse_value(v) for k, v in (x.split("=") for x in kv)}))
    sweep = QUICK if args.quick else FULL
    rows = []
    for problem in args.problems:
        for preset, overrides in variants:
            for n in args.resolutions or sweep[problem]:
                r = run_one(problem, n, preset, overrides)
                rows.append(r)
                print(f"{problem:13s} {r['preset']:28s} n={n:3d} N={r['particles']:6d} steps={r['steps']:6d} "
                      f"wall={r['wall_time_s']:7.1f}s compile={r['compile_time_s']:5.1f}s "
                      f"{r['particle_steps_per_s']:.3g} p-steps/s error={r['error']:.4g} {r['status'][:60]}", flush=True)
        prows = [r for r in rows if r["problem"] == problem]
        plot(prows, problem, os.path.join(args.out, f"{problem}.png"))
    orders = {f"{pb}/{pr}": convergence_order([r for r in rows if r["problem"] == pb and r["preset"] == pr])
              for pb in args.problems for pr in {r["preset"] for r in rows}}
    with open(os.path.join(args.out, "accuracy.json"), "w") as f:
        json.dump({"rows": rows, "convergence_order": orders}, f, indent=1)
    with open(os.path.join(args.out, "accuracy.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    for k, v in orders.items():
        print(f"convergence order (error ~ dx^p) {k}: p = {v:.2f}")


if __name__ == "__main__":
    main()
