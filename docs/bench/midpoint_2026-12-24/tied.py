import sys; sys.path.insert(0, sys.argv[1])
import numpy as np, taichi_slosh as ts
from taichi_slosh.settings import apply_overrides
name, dx, t_end = sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
for mid in (True, False):
    case = apply_overrides(ts.load_case(name), settings={"features.density_diffusion": 0.0, "features.midpoint_continuity": mid, "numerics.dx": dx})
    sim = ts.Simulation(case)
    lat = sim.solver.kernel.lattice_sum(dx)
    def offset():
        err, full = sim.diagnostics.density_consistency()
        rho = sim.solver.fluid.rho.to_numpy()
        o = np.argsort(sim.solver.fluid.pid.to_numpy())
        return (rho - (err + 1) * rho * lat)[o] / case.fluid.density
    a = offset()
    for t in np.linspace(t_end / 4, t_end, 4):
        sim.advance_to(t)
        d = offset() - a
        print(f"mid {mid} t {sim.t:.2f} steps {sim.steps}: max |change of (rho - sum)| / rho0 {np.abs(d).max():.2e}, mean {d.mean():+.2e}")
