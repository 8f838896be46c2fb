# every 0.05 s over t_end: the fastest particle over the baffle (|x - 0.865| < 0.25, y > 0.3), particle pressure max/min
import sys, os, time
sys.path.insert(0, os.environ.get("ROOT", "/work/main"))
import numpy as np, taichi_slosh as ts
dx, a, t_end = float(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3])
case = ts.apply_overrides(ts.load_case("baffle_d40"), settings={"dx": dx, "features.edge_summation": a, "snapshot_interval": 0.0})
sim = ts.Simulation(case); fl = sim.solver.fluid; t0 = time.time(); rows = []
for t in np.arange(0.05, t_end + 1e-9, 0.05):
    sim.advance_to(t)
    x = fl.x.to_numpy(); v = np.linalg.norm(fl.v.to_numpy(), axis=1); p = fl.p.to_numpy()
    over = (np.abs(x[:, 0] - 0.865) < 0.25) & (x[:, 1] > 0.3)
    rows.append((v[over].max(), p.max(), p.min(), (np.abs(p) > 1e4).sum()))
r = np.array(rows)
print(f"dx={dx} a={a}: fastest over the baffle median {np.median(r[:,0]):.3f} p90 {np.percentile(r[:,0],90):.3f} m/s; "
      f"particle p max {r[:,1].max():.0f} min {r[:,2].min():.0f} Pa; samples with |p| > 10 kPa {int((r[:,3] > 0).sum())} of {len(r)}; "
      f"wall {time.time()-t0:.0f} s", flush=True)
