import sys, os
sys.path.insert(0, "/work/main")
import numpy as np, taichi_slosh as ts
a = float(sys.argv[1])
case = ts.apply_overrides(ts.load_case("baffle_d40"), settings={"features.edge_summation": a, "snapshot_interval": 0.0, "numerics.neighbour_skin": float(sys.argv[2]) if len(sys.argv) > 2 else 0.3})
sim = ts.Simulation(case)
for t in np.arange(0.05, 10.001, 0.05):
    sim.advance_to(t)
    p = sim.solver.fluid.p.to_numpy(); x = sim.solver.fluid.x.to_numpy()
    k, j = np.argmax(p), np.argmin(p)
    if p[k] > 9000 or p[j] < -3000:
        print(f"t={t:.1f} max {p[k]:.0f} at {np.round(x[k],3)}  min {p[j]:.0f} at {np.round(x[j],3)}")
print("done")
c = sim.density_consistency(); print("end consistency mean/p99", round(c["mean"],4), round(c["p99"],4), "com", sim.stats()["centre_of_mass_drift"])
