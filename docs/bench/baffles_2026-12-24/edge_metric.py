import sys; sys.path.insert(0,'/work/main/tests'); sys.path.insert(0,'/work/main')
import numpy as np, taichi_slosh as ts
from helpers import baffle_case
for a in (0.1, 0.0):
    case = ts.apply_overrides(baffle_case(dx=0.04, t_end=4.0, moving=True), settings={"features.edge_summation": a})
    sim = ts.Simulation(case)
    for t in (1.0, 1.5, 2.0, 2.5, 3.0, 4.0):
        sim.advance_to(t)
        e, full = sim.diagnostics.density_consistency(); x = sim.solver.fluid.x.to_numpy()
        near = full & (np.hypot(x[:,0]-0.865, x[:,1]-0.3) < 4*sim.solver.h)
        print(a, t, "near: n", near.sum(), "mean", round(float(np.abs(e[near]).mean()),4), "p95", round(float(np.percentile(np.abs(e[near]),95)),4), "max", round(float(np.abs(e[near]).max()),4),
              "| all p99", round(float(np.percentile(np.abs(e[full]),99)),4), "mean", round(float(np.abs(e[full]).mean()),4))
