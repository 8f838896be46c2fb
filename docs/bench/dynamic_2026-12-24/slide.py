import sys, json; sys.path.insert(0, sys.argv[1]); sys.path.insert(0, sys.argv[1] + "/tools")
import numpy as np, taichi_slosh as ts
import accuracy_bench as ab
n = int(sys.argv[2]); extra = {k: json.loads(v) if v in ("true", "false") or v[0] in "0123456789-" else v for k, v in (a.split("=", 1) for a in sys.argv[3:])}
case, _ = ab.PROBLEMS["still_water"](n)
case = ts.apply_overrides(case, settings=extra)
sim = ts.Simulation(case); dx = case.numerics.dx; U = np.sqrt(9.81 * case.fluid_blocks[0].height)
row = []
for t in (2, 4, 6, 8, 10):
    vs = []
    while sim.t < t - 1e-9:
        sim.advance_to(min(t, sim.t + 0.05))
        if sim.t > t - 1.0 - 1e-9:
            x = sim.solver.fluid.x.to_numpy(); v = sim.solver.fluid.v.to_numpy()
            W = x[:,0].max() + x[:,0].min(); col0 = np.minimum(x[:,0], W - x[:,0]) < dx
            vs.append(v[col0, 1].mean() / U)
    row.append(f"{t}: {np.mean(vs):+.1e}")
print(f"n {n} {extra} mean vy of the columns beside the side walls, over the second before t:", " ".join(row))
