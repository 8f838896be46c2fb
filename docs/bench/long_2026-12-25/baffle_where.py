# where in baffle_d40 the density consistency is worst: the top 1% of full-support particles by |error|,
# binned by distance to the plate (x, y in m), at T s, with and without the floor
import sys; sys.path.insert(0, sys.argv[1])
import numpy as np, taichi_slosh as ts
from taichi_slosh.settings import parse_value
T = float(sys.argv[2]); extra = {k: parse_value(v) for k, v in (a.split("=", 1) for a in sys.argv[3:])}
case = ts.apply_overrides(ts.load_case("baffle_d40"), settings=extra)
sim = ts.Simulation(case); sim.advance_to(T)
err, full = sim.diagnostics.density_consistency()
x = sim.solver.fluid.x.to_numpy()
e = np.abs(err); cut = np.percentile(e[full], 99)
worst = full & (e >= cut)
print(f"t = {T} s {extra}: p99 {cut:.4f}, {worst.sum()} particles above it of {full.sum()} full")
print("baffles:", [(b.x if hasattr(b, 'x') else b) for b in getattr(case, 'baffles', [])][:3])
for k in np.argsort(-e * worst)[:15]:
    print(f"  x {x[k,0]:.3f} y {x[k,1]:.3f} err {err[k]:+.4f}")
