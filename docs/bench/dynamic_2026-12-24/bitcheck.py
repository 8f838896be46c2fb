import sys; sys.path.insert(0, sys.argv[1])
import numpy as np, taichi_slosh as ts
out = []
for name, dx in (("surge_t13", 0.04), ("pitch", 0.005)):
    case = ts.apply_overrides(ts.load_case(name), settings={"numerics.dx": dx, "numerics.snapshot_interval": 0.0, **dict(a.split("=", 1) for a in sys.argv[3:])})
    sim = ts.Simulation(case); sim.advance_to(0.3)
    out.append(sim.solver.fluid.x.to_numpy()); out.append(sim.solver.fluid.rho.to_numpy())
np.savez(sys.argv[2], *out)
