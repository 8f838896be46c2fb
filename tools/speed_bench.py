"""Speed: particle-steps per second against N, the cost of each optional term, memory per
particle and start-up time (cold and with Taichi's offline cache warm).

    python tools/speed_bench.py --quick     # 20k particles only, a minute or two
    python tools/speed_bench.py             # 20k, 80k and 320k
    python tools/speed_bench.py --arch cuda # on a GPU machine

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


def tank(n_particles, moving, preset="improved", probes=True, **settings):
    """A 2:1 tank half full, sized to hold about n_particles fluid particles."""
    L, h = 2.0, 0.5
    dx = (L * h / n_particles) ** 0.5
    case = Case(name="speed", tank=Tank(L, 1.0), fluid_blocks=[FluidBlock(height=h)],
                motion=Motion(surge=Harmonic(0.01, 1.5, 1.5707963)) if moving else Motion(),
                probes=[Probe("gauge", "wave_gauge", 0.05), Probe("wall", "pressure", 0.0, 0.1)] if probes else [],
                numerics=Numerics(dx=dx, t_end=1.0, snapshot_interval=0.0))
    return apply_overrides(case, preset=preset, settings=settings)


def rate(case, steps, arch):
    sim = ts.Simulation(case, arch=arch)
    for _ in range(5):
        sim.step()
    t0 = time.perf_counter()
    for _ in range(steps):
        sim.step()
    wall = time.perf_counter() - t0
    return sim.solver.fluid.n * steps / wall, sim


def field_bytes(sim):
    """Bytes held in Taichi fields by the particles (fluid, walls), per particle."""
    import taichi as ti
    total = 0
    for owner in (sim.solver.fluid, sim.solver.walls):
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


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true")
    p.add_argument("--arch", default="cpu")
    p.add_argument("--steps", type=int, default=200)
    p.add_argument("--out", default="docs/bench")
    args = p.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    result = {"arch": args.arch, "scaling": [], "terms": [], "startup": {}}

    with tempfile.TemporaryDirectory() as cache:
        result["startup"]["cold_s"] = startup("pitch", cache)
    startup("pitch", None)                      # fill the default offline cache
    result["startup"]["warm_s"] = startup("pitch", None)
    print(f"start-up to the first step (pitch): cold {result['startup']['cold_s']:.2f} s, "
          f"warm {result['startup']['warm_s']:.2f} s", flush=True)

    sizes = [20_000] if args.quick else [20_000, 80_000, 320_000]
    for n in sizes:
        r, sim = rate(tank(n, moving=True), max(20, args.steps * 20_000 // n), args.arch)
        row = {"particles": sim.solver.fluid.n, "virtual": sim.solver.walls.n, "particle_steps_per_s": r,
               "field_bytes_per_particle": field_bytes(sim)}
        result["scaling"].append(row)
        print(f"N = {row['particles']:7d}: {r:.3g} particle-steps/s (improved, surge), "
              f"{row['field_bytes_per_particle']:.0f} B of fields per particle", flush=True)

    n = 20_000
    variants = [
        ("improved, surge, probes", tank(n, True)),
        ("improved, still, probes", tank(n, False)),
        ("improved, still, no probes", tank(n, False, probes=False)),
        ("improved, kgc off", tank(n, True, kgc=False)),
        ("improved, turbulence off", tank(n, True, turbulence=False)),
        ("improved, density correction off", tank(n, True, density_correction_interval=0)),
        ("improved, kgc and turbulence off", tank(n, True, kgc=False, turbulence=False)),
        ("delta, surge", tank(n, True, preset="delta")),
        ("traditional, surge", tank(n, True, preset="traditional")),
        ("traditional, still, no probes", tank(n, False, preset="traditional", probes=False)),
        ("improved, surge, probes, f32", tank(n, True, precision="f32")),  # last: f32 re-initialises Taichi
    ]
    for label, case in variants:
        r, sim = rate(case, args.steps, args.arch)
        result["terms"].append({"variant": label, "particle_steps_per_s": r,
                                "compiled_terms": sim.stats()["compiled_terms"]})
        print(f"{label:36s} {r:.3g} particle-steps/s  terms: {' '.join(sim.stats()['compiled_terms'])}", flush=True)
    with open(os.path.join(args.out, "speed.json"), "w") as f:
        json.dump(result, f, indent=1)


if __name__ == "__main__":
    main()
