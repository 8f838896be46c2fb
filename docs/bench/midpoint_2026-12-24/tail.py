import sys; sys.path.insert(0, sys.argv[1])
import numpy as np, taichi_slosh as ts
from taichi_slosh.settings import apply_overrides
name, t_end, mid = sys.argv[2], float(sys.argv[3]), sys.argv[4] == "1"
case = apply_overrides(ts.load_case(name), settings={"features.midpoint_continuity": mid})
sim = ts.Simulation(case)
sim.advance_to(t_end)
err, full = sim.diagnostics.density_consistency()
x = sim.solver.fluid.x.to_numpy()
e = err[full]
print(f"mid {mid}: full {full.sum()}, signed pct 0.5/1/50/99/99.5: {np.percentile(e,[0.5,1,50,99,99.5])*100}")
big = full & (np.abs(err) > 0.015)
H = case.fluid_blocks[0].height
print("  tail n", big.sum(), "neg", (big & (err<0)).sum(), "y (m):", np.round(np.sort(x[big,1]),3)[:40], "x:", np.round(x[big,0],2)[:40])
