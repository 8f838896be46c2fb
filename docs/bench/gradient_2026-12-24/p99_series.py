import sys
sys.path.insert(0, "/work/main")
import numpy as np, taichi_slosh as ts
dx = float(sys.argv[1])
extra = dict(a.split("=", 1) for a in sys.argv[2:]); extra = {k: (float(v) if v[0].isdigit() else v) for k, v in extra.items()}
case = ts.apply_overrides(ts.load_case("surge_t13"), settings={"numerics.dx": dx, "numerics.snapshot_interval": 0.0, **extra})
sim = ts.Simulation(case)
H = case.fluid_blocks[0].height
out = []
while sim.t < 10 - 1e-9:
    sim.advance_to(sim.t + 0.25)
    err, full = sim.diagnostics.density_consistency()
    x = sim.solver.fluid.x.to_numpy()
    e = err[full]; p99 = np.percentile(np.abs(e), 99)
    big = full & (np.abs(err) >= p99)
    out.append(f"t {sim.t:5.2f} p99 {p99:.2%} signed {e.mean():+.3%}; beyond p99: {big.sum()} particles, {int((err[big] > 0).sum())} positive, y {np.median(x[big,1]):.3f} (range {x[big,1].min():.2f}..{x[big,1].max():.2f}), x {np.median(x[big,0]):.2f}")
print("\n".join(out))
