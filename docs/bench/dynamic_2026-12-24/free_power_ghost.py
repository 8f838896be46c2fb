# time-averaged power of the terms on the still tank's flow, n = 20, from 3 to 10 s, every 0.05 s:
# P_term = sum_i m_i v_i . (a_all - a_without_term), split into the wall columns (3 dx) and the rest
import sys, json; sys.path.insert(0, sys.argv[1]); sys.path.insert(0, sys.argv[1] + "/tools")
import numpy as np, taichi_slosh as ts
import accuracy_bench as ab
PROBLEM = "free_mode"; n = int(sys.argv[2]); extra = {k: json.loads(v) if v in ("true", "false") or v[0] in "0123456789-" else v for k, v in (a.split("=", 1) for a in sys.argv[3:])}
case, _ = ab.PROBLEMS[PROBLEM](n)
base = ts.apply_overrides(case, settings=extra)
a = ts.Simulation(base)
variants = {"L_b = L_i against its mirror R L_i R": {"features.ghost_correction": "mirrored"}}
sims = {k: ts.Simulation(ts.apply_overrides(base, settings=s)) for k, s in variants.items()}
ref = ts.Simulation(base)
H = case.fluid_blocks[0].height; dx = case.numerics.dx
m = a.solver.fluid.mass.to_numpy(); scale = m.sum() * 9.81 * H
acc_p = {k: [0.0, 0.0] for k in variants}; K = []
def load(b, state, pid):
    pb = b.solver.fluid.pid.to_numpy(); order = np.argsort(pid)[np.argsort(np.argsort(pb))]
    for k, arr in state.items():
        getattr(b.solver.fluid, k).from_numpy(arr[order])
    b.refresh()
    return b.solver.fluid.acc.to_numpy()[np.argsort(order)] if False else b.solver.fluid.acc.to_numpy(), order
a.advance_to(0.2)
count = 0
while a.t < 2.6 - 1e-9:
    a.advance_to(a.t + 0.02)
    state = {k: getattr(a.solver.fluid, k).to_numpy() for k in ("x", "v", "rho")}
    pid = a.solver.fluid.pid.to_numpy()
    acc0, order = load(ref, state, pid)
    x = state["x"][order]; v = state["v"][order]; mm = m[order] if False else ref.solver.fluid.mass.to_numpy()
    W = x[:,0].max() + x[:,0].min(); wall = np.minimum(x[:,0], W - x[:,0]) < 3 * dx
    K.append((mm * (v**2).sum(1)).sum() / 2)
    for k, b in sims.items():
        acc1, order1 = load(b, state, pid)
        assert (order1 == order).all()
        p = mm * ((acc0 - acc1) * v).sum(1)
        acc_p[k][0] += p[wall].sum(); acc_p[k][1] += p[~wall].sum()
    count += 1
Km = np.mean(K)
print(f"n {n} {extra}: mean kinetic {Km/scale:.2e} m g H over 0.2-2.6 s ({count} samples); mean power of each term, per mean kinetic energy (1/s): walls (3 dx) / rest")
for k in variants:
    print(f"  {k}: {acc_p[k][0]/count/Km:+.3f} / {acc_p[k][1]/count/Km:+.3f}")
