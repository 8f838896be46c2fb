import sys; sys.path.insert(0, sys.argv[1]); sys.path.insert(0, sys.argv[1] + "/tests")
import numpy as np, taichi_slosh as ts
import test_consistency as tc
extra = dict(a.split("=", 1) for a in sys.argv[2:])
case = tc.hydrostatic_case(preset="consistent", dx=0.03, t_end=1.0, **extra)
sim = ts.Simulation(case); sim.refresh()
x, a = sim.solver.fluid.x.to_numpy(), sim.solver.fluid.acc.to_numpy() / 9.81
drho = sim.solver.fluid.drho.to_numpy()
d = np.minimum(x[:, 0], 0.6 - x[:, 0]); dx = 0.03
for c in (0, 1, 2, 5):
    m = (d >= c * dx) & (d < (c + 1) * dx); o = np.argsort(-x[m, 1])
    print(extra, f"col {c} ay/g by row:", " ".join(f"{k}:{a[m,1][o][k]:+.1e}" for k in range(0, 8)), "| drho rows 0-3:", " ".join(f"{drho[m][o][k]:+.1e}" for k in range(4)), flush=True)
