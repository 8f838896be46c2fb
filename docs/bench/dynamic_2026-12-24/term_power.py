# The time-averaged power of terms on a run's flow: at states along the run, each term's
# sum_i m_i v_i . (a - a without the term), split into the particles within 3 dx of a side wall
# and the rest, over the mean kinetic energy (1/s).
#   python term_power.py TREE still_water 20 [KEY=VALUE ...]            # 3-10 s every 0.05 s
#   python term_power.py TREE free_mode 24 --variants ghost [KEY=VALUE ...]   # 0.2-2.6 s every 0.02 s
# --variants terms: the reverse KGC's non-conservative part, the filter, the bulk viscosity, the
# diffusion through the bulk viscosity; ghost: L_b = L_i against its mirror R L_i R
import argparse
import json
import sys

import numpy as np

p = argparse.ArgumentParser()
p.add_argument("tree")
p.add_argument("problem", choices=("still_water", "free_mode"))
p.add_argument("n", type=int)
p.add_argument("--variants", choices=("terms", "ghost"), default="terms")
p.add_argument("settings", nargs="*", metavar="KEY=VALUE")
args = p.parse_args()
sys.path.insert(0, args.tree)
sys.path.insert(0, args.tree + "/tools")
import accuracy_bench as ab  # noqa: E402
import taichi_slosh as ts  # noqa: E402

extra = {k: json.loads(v) if v in ("true", "false") or v[0] in "0123456789-" else v
         for k, v in (a.split("=", 1) for a in args.settings)}
VARIANTS = {
    "terms": {"reverse KGC's non-conservative part": {"features.reverse_kgc": False},
              "filter": {"features.hyperviscosity": 0.0},
              "bulk viscosity": {"features.bulk_viscosity": 0.0},
              "diffusion (through the bulk viscosity)": {"features.density_diffusion": 0.0}},
    "ghost": {"L_b = L_i against its mirror R L_i R": {"features.ghost_correction": "mirrored"}},
}[args.variants]
start, end, every = {"still_water": (3.0, 10.0, 0.05), "free_mode": (0.2, 2.6, 0.02)}[args.problem]

case, _ = ab.PROBLEMS[args.problem](args.n)
base = ts.apply_overrides(case, settings=extra)
run = ts.Simulation(base)
reference = ts.Simulation(base)
without = {k: ts.Simulation(ts.apply_overrides(base, settings=s)) for k, s in VARIANTS.items()}
H, dx = case.fluid_blocks[0].height, case.numerics.dx
scale = run.solver.fluid.mass.to_numpy().sum() * 9.81 * H


def acceleration_at(sim, state, pid):
    """sim's accelerations at the run's state, in sim's slot order, and that order."""
    slots = sim.solver.fluid.pid.to_numpy()
    order = np.argsort(pid)[np.argsort(np.argsort(slots))]
    for k, arr in state.items():
        getattr(sim.solver.fluid, k).from_numpy(arr[order])
    sim.refresh()
    return sim.solver.fluid.acc.to_numpy(), order


power = {k: [0.0, 0.0] for k in VARIANTS}
kinetic = []
run.advance_to(start)
while run.t < end - 1e-9:
    run.advance_to(run.t + every)
    state = {k: getattr(run.solver.fluid, k).to_numpy() for k in ("x", "v", "rho")}
    pid = run.solver.fluid.pid.to_numpy()
    a0, order = acceleration_at(reference, state, pid)
    x, v, m = state["x"][order], state["v"][order], reference.solver.fluid.mass.to_numpy()
    W = x[:, 0].max() + x[:, 0].min()
    wall = np.minimum(x[:, 0], W - x[:, 0]) < 3 * dx
    kinetic.append((m * (v ** 2).sum(1)).sum() / 2)
    for k, sim in without.items():
        a1, order1 = acceleration_at(sim, state, pid)
        assert (order1 == order).all()
        pw = m * ((a0 - a1) * v).sum(1)
        power[k][0] += pw[wall].sum()
        power[k][1] += pw[~wall].sum()
K, count = np.mean(kinetic), len(kinetic)
print(f"n {args.n} {extra}: mean kinetic {K / scale:.2e} m g H over {start:g}-{end:g} s ({count} samples); "
      "mean power of each term, per mean kinetic energy (1/s): walls (3 dx) / rest")
for k in VARIANTS:
    print(f"  {k}: {power[k][0] / count / K:+.3f} / {power[k][1] / count / K:+.3f}")
