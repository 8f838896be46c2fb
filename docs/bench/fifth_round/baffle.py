"""baffle_d30 at a given dx: where the densities leave the spacing. baffle.py DX T [k=v]"""
import sys, os
sys.path.insert(0, os.getcwd())
import numpy as np
import taichi_slosh as ts
dx, T = float(sys.argv[1]), float(sys.argv[2])
over = {k: ts.settings.parse_value(v) for k, v in (a.split("=") for a in sys.argv[3:])}
case = ts.load_case("baffle_d30")
case = ts.apply_overrides(case, settings=dict(dx=dx, t_end=T, snapshot_interval=0.0, **over))
sim = ts.Simulation(case)
y0 = sim.centre_of_mass()[1]
for t in np.arange(1, T + 1e-9, 1.0):
    sim.advance_to(float(t))
    err, full = sim.diagnostics.density_consistency()
    x = sim.solver.fluid.x.to_numpy()
    e = np.abs(err)
    bad = full & (e > 0.02)
    print(f"t={t:.0f} com {1000*(sim.centre_of_mass()[1]-y0):+.1f} mm  full {full.sum()} bad(>2%) {bad.sum()} p99 {np.percentile(e[full],99):.3f}", flush=True)
    if bad.any():
        xb = x[bad] / dx
        print("   bad at x/dx:", np.round(np.percentile(xb[:,0],[5,50,95]),1), " y/dx:", np.round(np.percentile(xb[:,1],[5,50,95]),1),
              " near baffle (|x-0.865|<3dx):", int((np.abs(x[bad][:,0]-0.865) < 3*dx).sum()), " sign mean", float(np.sign(err[bad]).mean()))
