# (run on a tree with wall_work.diff applied) the ghost pairs' work along the side walls on the free-mode wave: sum_i m_i v_i,y a_ghost,y over
# particles within 3 dx of a side wall (an exact free-slip wall: zero), and the normal part's, per mean kinetic energy
import sys, json; sys.path.insert(0, sys.argv[1]); sys.path.insert(0, sys.argv[1] + "/tools")
import numpy as np, taichi_slosh as ts
import accuracy_bench as ab
n = int(sys.argv[2]); extra = {k: json.loads(v) if v in ("true", "false") or v[0] in "0123456789-" else v for k, v in (a.split("=", 1) for a in sys.argv[3:])}
case, _ = ab.PROBLEMS["free_mode"](n)
sim = ts.Simulation(ts.apply_overrides(case, settings=extra)); dx = case.numerics.dx
m = sim.solver.fluid.mass.to_numpy()
P_t, P_n, K = [], [], []
sim.advance_to(0.2)
while sim.t < 2.6 - 1e-9:
    sim.advance_to(sim.t + 0.02)
    x = sim.solver.fluid.x.to_numpy(); v = sim.solver.fluid.v.to_numpy(); g = sim.solver.fluid.ghost_acc.to_numpy()
    W = case.tank.length; side = np.minimum(x[:,0], W - x[:,0]) < 3 * dx
    P_t.append((m[side] * v[side,1] * g[side,1]).sum()); P_n.append((m[side] * v[side,0] * g[side,0]).sum())
    K.append(0.5 * (m[:,None] * v * v).sum())
Km = np.mean(K)
print(f"n {n} {extra}: side-wall ghost pairs' power per mean kinetic energy (1/s): along the wall {np.mean(P_t)/Km:+.4f}, normal {np.mean(P_n)/Km:+.4f}")
