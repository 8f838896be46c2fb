import sys
sys.path.insert(0, sys.argv[1])
import numpy as np
import taichi_slosh as ts
from taichi_slosh.settings import apply_overrides
case = apply_overrides(ts.load_case("pitch"), settings={"density_diffusion": 0.0})
sim = ts.Simulation(case)
t0, t1, dt_s = float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
sim.advance_to(t0)
lat = sim.solver.kernel.lattice_sum(case.numerics.dx)
hist = []
m = sim.solver.fluid.mass.to_numpy()
while sim.t < t1 - 1e-9:
    sim.advance_to(sim.t + dt_s)
    pid = sim.solver.fluid.pid.to_numpy()
    x = sim.solver.fluid.x.to_numpy(); rho = sim.solver.fluid.rho.to_numpy()
    err, full = sim.diagnostics.density_consistency()
    o = np.argsort(pid)
    hist.append((sim.t, err[o], full[o], x[o], rho[o], sim.solver.fluid.v.to_numpy()[o]))
t, err, full, x, rho, v = hist[-1]
bad = np.where(full & (err < -0.2))[0]
print("bad", len(bad), "at", t)
for p in bad[:3]:
    print("pid", p)
    for (t, e, f, xx, r, vv) in hist:
        print(f"  t {t:.3f} err {e[p]:+.4f} full {int(f[p])} x ({xx[p,0]:.4f},{xx[p,1]:.4f}) rho {r[p]:.2f} |v| {np.linalg.norm(vv[p]):.3f}")
