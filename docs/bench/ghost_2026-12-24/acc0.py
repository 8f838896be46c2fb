# the still tank's accelerations at rest (after refresh at t = 0), by column from the side walls, in g
import sys; sys.path.insert(0, sys.argv[1]); sys.path.insert(0, sys.argv[1] + "/tests")
import numpy as np, taichi_slosh as ts
import test_consistency as tc
extra = dict(a.split("=", 1) for a in sys.argv[2:])
fix = extra.pop("fix", "no") == "yes"
case = tc.hydrostatic_case(preset="consistent", dx=0.03, t_end=1.0, **extra)
sim = ts.Simulation(case); sim.refresh()
if fix:
    w = sim.solver.walls; w.mass.from_numpy(w.mass.to_numpy() * w.rho.to_numpy() / 1000.0); sim.refresh()
x, a = sim.solver.fluid.x.to_numpy(), sim.solver.fluid.acc.to_numpy() / 9.81
dx = 0.03; top = x[:, 1].max()
col = np.floor(np.minimum(x[:, 0], 0.6 - x[:, 0]) / dx).astype(int)
sgn = np.where(x[:, 0] < 0.3, 1.0, -1.0)   # x away from the nearest wall
deep = (top - x[:, 1]) > 3 * dx
print(extra, " | ".join(f"col {c}: ay {a[(col==c)&deep,1].mean():+.1e} ax(in) {(sgn*a[:,0])[(col==c)&deep].mean():+.1e}" for c in (0, 1, 2, 3, 6)),
      f"| bottom row ay {a[x[:,1] < x[:,1].min() + 0.5*dx, 1].mean():+.1e} | top rows ay {a[~deep, 1].mean():+.1e}", flush=True)
