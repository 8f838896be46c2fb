"""Experiment: density by summation near the plate's tip every INTERVAL s (numpy, between
launches). tip_summation.py CASE DX T INTERVAL RADIUS_IN_H"""
import sys, os, time
sys.path.insert(0, os.environ.get("ROOT", "/work/main"))
import numpy as np
import taichi_slosh as ts
name, dx, T, every, radius = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
case = ts.apply_overrides(ts.load_case(name), settings=dict(dx=dx, t_end=T, snapshot_interval=0.0))
sim = ts.Simulation(case)
b = case.baffles[0]; tip = np.array([b.x, b.height])
lat = sim.solver.kernel.lattice_sum(dx)
y0 = sim.centre_of_mass()[1]
t = 0.0; t0 = time.time(); out = []
while t < T - 1e-9:
    t = min(t + every, T)
    sim.advance_to(t)
    if radius > 0:
        err, full = sim.diagnostics.density_consistency()
        x = sim.solver.fluid.x.to_numpy()
        near = full & (np.linalg.norm(x - tip, axis=1) < radius * sim.solver.h)
        if near.any():
            rho = sim.solver.fluid.rho.to_numpy()
            rho[near] = sim.diagnostics.mass_sum.to_numpy()[near] / lat
            sim.solver.fluid.rho.from_numpy(rho)
            sim.refresh()
    if abs(t - round(t)) < 1e-9:
        c = sim.density_consistency()
        out.append((t, sim.centre_of_mass()[1] - y0, c["mean"], c["p99"]))
        print(f"t={t:.0f} com {1000*out[-1][1]:+.2f} mm  mean {c['mean']:.4f} p99 {c['p99']:.4f} ({time.time()-t0:.0f} s)", flush=True)
