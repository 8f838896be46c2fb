"""Speed: particle-steps per second against N, the cost of each optional term, memory per
particle and start-up time (cold and with Taichi's offline cache warm).

    python tools/speed_bench.py --quick     # 3k and 20k particles only, a minute or two
    python tools/speed_bench.py             # 3k, 20k, 80k and 320k
    python tools/speed_bench.py --arch cuda # on a GPU machine
    python tools/speed_bench.py --compare HEAD~1   # that revision against the working tree,
                                                   # in turn (A B A B), with the ratios

Writes docs/bench/speed.json.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

import taichi_slosh as ts  # noqa: E402
from taichi_slosh.settings import (Case, FluidBlock, Harmonic, Motion, Numerics, Probe, Tank,  # noqa: E402
                                   apply_overrides)
from taichi_slosh.settings import DEFAULT_PRESET  # noqa: E402


def tank(n_particles, moving, preset=DEFAULT_PRESET, probes=True, **settings):
    """A 2:1 tank half full, sized to hold about n_particles fluid particles."""
    L, h = 2.0, 0.5
    dx = (L * h / n_particles) ** 0.5
    case = Case(name="speed", tank=Tank(L, 1.0), fluid_blocks=[FluidBlock(height=h)],
                motion=Motion(surge=Harmonic(0.01, 1.5, 1.5707963)) if moving else Motion(),
                probes=[Probe("gauge", "wave_gauge", 0.05), Probe("wall", "pressure", 0.0, 0.1)] if probes else [],
                numerics=Numerics(dx=dx, t_end=1.0, snapshot_interval=0.0))
    return apply_overrides(case, preset=preset, settings=settings)


def rate(case, steps, arch, chunks=6):
    """Particle-steps per second as a run takes them (`advance_to`, which takes several steps
    a launch where it can, sampling the probes in the launch), best of `chunks` spans of about
    `steps` steps each (the shared machine's other load only ever slows a span down), the
    Simulation, and the median CPU time over wall time."""
    sim = ts.Simulation(case, arch=arch)
    sim.advance_to(5.5 * sim.dt)
    best, busy = float("inf"), []
    for _ in range(chunks):
        first = sim.steps
        cpu0, t0 = time.process_time(), time.perf_counter()
        sim.advance_to(sim.t + (steps - 0.5) * sim.dt)
        wall = time.perf_counter() - t0
        best = min(best, wall / (sim.steps - first))
        busy.append((time.process_time() - cpu0) / wall)
    return sim.solver.fluid.n / best, sim, float(np.median(busy))


def steps_per_second(sim) -> float:
    """Steps per simulated second at the current step size."""
    return 1.0 / sim.dt


def field_bytes(sim):
    """Bytes held in Taichi fields by the particles (fluid, walls) and the pair list, per particle."""
    import taichi as ti
    total = 0
    for owner in (sim.solver.fluid, sim.solver.walls, sim.solver.pairs):
        for value in vars(owner).values():
            if isinstance(value, (ti.Field, ti.MatrixField)):
                n = int(np.prod(value.shape))
                comps = value.n * value.m if isinstance(value, ti.MatrixField) else 1
                total += n * comps * (8 if value.dtype in (ti.f64, ti.i64) else 4)
    return total / (sim.solver.fluid.n + sim.solver.walls.n)


def startup(case_name, cache_dir):
    code = ("import time; t0 = time.perf_counter(); import taichi_slosh as ts; c = ts.load_case(%r); "
            "sim = ts.Simulation(c); sim.step(); print(time.perf_counter() - t0)" % case_name)
    env = dict(os.environ, TI_OFFLINE_CACHE_FILE_PATH=cache_dir) if cache_dir else None
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
    return float(out.stdout.strip().splitlines()[-1])


def term_row(label, case, steps, arch):
    """The term-cost table's row for one variant, printed as it is measured."""
    r, sim, _ = rate(case, max(10, steps // 6), arch)
    row = {"variant": label, "particle_steps_per_s": r, "compiled_terms": sim.stats()["compiled_terms"]}
    print(f"{label:36s} {r:.3g} particle-steps/s  terms: {' '.join(row['compiled_terms'])}", flush=True)
    return row


COMPARE_SIZES = ((3_000, DEFAULT_PRESET), (20_000, DEFAULT_PRESET), (80_000, DEFAULT_PRESET))


def rates_line(steps: int, arch: str) -> str:
    """One JSON line of particle-steps/s for COMPARE_SIZES (run inside the tree measured)."""
    out = {}
    for n, preset in COMPARE_SIZES:
        r, _, busy = rate(tank(n, moving=True, preset=preset), max(10, steps * 20_000 // n // 6), arch)
        out[f"{preset} {n}"] = r
        out[f"{preset} {n} CPU/wall"] = busy
    return json.dumps(out)


def compare(rev: str, rounds: int, steps: int, arch: str) -> None:
    """Revision `rev` (A) against the working tree (B), in turn, in one sitting."""
    import shutil
    root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
    tmp = tempfile.mkdtemp(prefix="speed_compare_")
    subprocess.run(["git", "-C", root, "worktree", "add", "--detach", "-q", tmp, rev], check=True)
    # this file measures both trees: a copy in the old one imports the old package
    os.makedirs(os.path.join(tmp, "tools"), exist_ok=True)
    shutil.copy(os.path.abspath(__file__), os.path.join(tmp, "tools", "_speed_compare.py"))
    shutil.copy(os.path.abspath(__file__), os.path.join(root, "tools", "_speed_compare.py"))
    runs = {"A": [], "B": []}
    try:
        for k in range(rounds):
            for label, tree in (("A", tmp), ("B", root)):
                script = os.path.join(tree, "tools", "_speed_compare.py")
                out = subprocess.run([sys.executable, script, "--rates-line", "--steps", str(steps), "--arch", arch],
                                     capture_output=True, text=True, check=True, cwd=tree)
                runs[label].append(json.loads(out.stdout.strip().splitlines()[-1]))
                print(f"round {k + 1} {label}: " + ", ".join(f"{key} {v:.3g}" for key, v in runs[label][-1].items()),
                      flush=True)
    finally:
        os.remove(os.path.join(root, "tools", "_speed_compare.py"))
        subprocess.run(["git", "-C", root, "worktree", "remove", "--force", tmp], check=False)
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"particle-steps/s, median of {rounds}; A = {rev}, B = working tree")
    for key in runs["A"][0]:
        a = float(np.median([r[key] for r in runs["A"]]))
        b = float(np.median([r[key] for r in runs["B"]]))
        print(f"  {key:26s} A {a:.3g}  B {b:.3g}  B/A {b / a:.3f}")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true")
    p.add_argument("--arch", default="cpu")
    p.add_argument("--steps", type=int, default=200)
    p.add_argument("--out", default="docs/bench")
    p.add_argument("--compare", metavar="REV", help="time revision REV against the working tree, in turn")
    p.add_argument("--rounds", type=int, default=2, help="A B rounds for --compare (default 2)")
    p.add_argument("--rates-line", action="store_true", help=argparse.SUPPRESS)
    p.add_argument("--f32-line", action="store_true", help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.rates_line:
        print(rates_line(args.steps, args.arch))
        return
    if args.f32_line:
        row = term_row(f"{DEFAULT_PRESET}, surge, probes, f32", tank(20_000, True, precision="f32"), args.steps,
                       args.arch)
        print(json.dumps(row))
        return
    if args.compare:
        compare(args.compare, args.rounds, args.steps, args.arch)
        return
    os.makedirs(args.out, exist_ok=True)
    result = {"arch": args.arch, "scaling": [], "terms": [], "startup": {}}

    with tempfile.TemporaryDirectory() as cache:
        result["startup"]["cold_s"] = startup("pitch", cache)
    startup("pitch", None)                      # fill the default offline cache
    result["startup"]["warm_s"] = startup("pitch", None)
    print(f"start-up to the first step (pitch): cold {result['startup']['cold_s']:.2f} s, "
          f"warm {result['startup']['warm_s']:.2f} s", flush=True)

    sizes = [3_000, 20_000] if args.quick else [3_000, 20_000, 80_000, 320_000]
    for n in sizes:
        r, sim, busy = rate(tank(n, moving=True), max(10, args.steps * 20_000 // n // 6), args.arch)
        row = {"particles": sim.solver.fluid.n, "virtual": sim.solver.walls.n, "particle_steps_per_s": r,
               "ns_per_particle_step": 1e9 / r, "cpu_per_wall": busy,
               "steps_per_simulated_s": steps_per_second(sim), "field_bytes_per_particle": field_bytes(sim),
               "phase_workers": sim.solver.loop.workers}
        result["scaling"].append(row)
        print(f"N = {row['particles']:7d}: {r:.3g} particle-steps/s ({DEFAULT_PRESET}, surge), "
              f"{row['ns_per_particle_step']:.0f} ns each, CPU/wall {row['cpu_per_wall']:.2f}, "
              f"{row['steps_per_simulated_s']:.0f} steps per simulated s, "
              f"{row['field_bytes_per_particle']:.0f} B of fields per particle", flush=True)

    n = 20_000
    variants = [
        (f"{DEFAULT_PRESET}, surge, probes", tank(n, True)),
        (f"{DEFAULT_PRESET}, still, probes", tank(n, False)),
        (f"{DEFAULT_PRESET}, still, no probes", tank(n, False, probes=False)),
        (f"{DEFAULT_PRESET}, artificial viscosity off", tank(n, True, artificial_viscosity=0.0)),
        (f"{DEFAULT_PRESET}, density diffusion off", tank(n, True, density_diffusion=0.0)),
        ("improved, surge", tank(n, True, preset="improved")),
        ("improved, kgc off", tank(n, True, preset="improved", kgc=False)),
        ("improved, turbulence off", tank(n, True, preset="improved", turbulence=False)),
        ("delta, surge", tank(n, True, preset="delta")),
        ("traditional, surge", tank(n, True, preset="traditional")),
        ("traditional, still, no probes", tank(n, False, preset="traditional", probes=False)),
    ]
    for label, case in variants:
        result["terms"].append(term_row(label, case, args.steps, args.arch))
    # f32 in a process of its own (it prints its row), as an f32 run would be: re-initialising
    # Taichi here would invalidate the f64 Simulations above
    out = subprocess.run([sys.executable, os.path.abspath(__file__), "--f32-line", "--steps", str(args.steps),
                          "--arch", args.arch], capture_output=True, text=True, check=True)
    lines = out.stdout.strip().splitlines()
    print(lines[-2], flush=True)
    result["terms"].append(json.loads(lines[-1]))
    with open(os.path.join(args.out, "speed.json"), "w") as f:
        json.dump(result, f, indent=1)


if __name__ == "__main__":
    main()
