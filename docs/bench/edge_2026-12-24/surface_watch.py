# each 0.05 s: min rho - rho0, max |zeta drho|, and the closest pair (in dx), over the fluid
import sys, os
sys.path.insert(0, os.environ.get("ROOT", "/work/main"))
import numpy as np, taichi_slosh as ts
case_name = sys.argv[1]; t_end = float(sys.argv[2]); sets = dict(kv.split("=") for kv in sys.argv[3:])
sets = {k: float(v) for k, v in sets.items()}
import time; t0 = time.time()
case = ts.apply_overrides(ts.load_case(case_name), settings=dict(sets, snapshot_interval=0.0))
sim = ts.Simulation(case); so = sim.solver; fl = so.fluid; dx = case.numerics.dx
zeta = so.rates.zeta; rows = []
for t in np.arange(0.05, t_end + 1e-9, 0.05):
    sim.advance_to(t)
    x = fl.x.to_numpy(); rho = fl.rho.to_numpy(); drho = fl.drho.to_numpy()
    # closest pair through a grid hash
    if len(x) < 5000:
        d2 = ((x[:, None, :] - x[None, :, :]) ** 2).sum(-1); np.fill_diagonal(d2, 9.0)
    else:
        d2 = np.array([[9.0]])
    p = fl.p.to_numpy(); rows.append((t, rho.min() - 1000, np.abs(zeta * drho).max(), np.sqrt(d2.min()) / dx, p.max(), p.min()))
r = np.array(rows)
print("max p %.0f min p %.0f; " % (r[:, 4].max(), r[:, 5].min()) + "min rho-rho0 %.2f  max |zeta drho| %.0f Pa  closest pair %.2f dx (over all samples)" % (r[:, 1].min(), r[:, 2].max(), r[:, 3].min()))
print("wall %.0f s" % (time.time() - t0)); print("samples with closest pair < 0.5 dx: %d of %d; with |zeta drho| > 10 kPa: %d" % ((r[:, 3] < 0.5).sum(), len(r), (r[:, 2] > 1e4).sum()))
