import sys, os
sys.path.insert(0, os.environ.get("ROOT", "/work/main"))
import numpy as np, taichi_slosh as ts
a = float(sys.argv[1]); t_end = float(sys.argv[2]) if len(sys.argv) > 2 else 6.0
case = ts.apply_overrides(ts.load_case("baffle_d40"), settings={"features.edge_summation": a, "snapshot_interval": 0.0, "dx": float(os.environ.get("DX", "0.02"))})
sim = ts.Simulation(case)
so = sim.solver
c2 = so.sound_speed ** 2; zeta = so.rates.zeta; rho0 = case.fluid.density
print("c", so.sound_speed, "zeta", zeta)
for t in np.arange(0.05, t_end + 1e-9, 0.05):
    sim.advance_to(t)
    fl = so.fluid
    p = fl.p.to_numpy(); x = fl.x.to_numpy(); rho = fl.rho.to_numpy(); drho = fl.drho.to_numpy(); v = fl.v.to_numpy()
    for k in (np.argmax(p), np.argmin(p)):
        if p[k] > 9000 or p[k] < -5000:
            d = np.linalg.norm(x - x[k], axis=1); d[k] = 9; nn = np.argsort(d)[:3]
            print(f"t={t:.2f} p {p[k]:.0f} eos {c2*(rho[k]-rho0):.0f} zeta*drho {zeta*drho[k]:.0f} at {np.round(x[k],3)} "
                  f"|v| {np.linalg.norm(v[k]):.2f} nn {np.round(d[nn]/case.numerics.dx,2)} nn-drho {np.round(zeta*drho[nn])}")
