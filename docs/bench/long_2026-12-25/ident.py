# bit-identity check: a short run of a case, positions and velocities saved by particle id
import sys; tree = sys.argv[1]; sys.path.insert(0, tree); sys.path.insert(0, tree + "/tools")
import numpy as np, taichi_slosh as ts, accuracy_bench as ab
from taichi_slosh.settings import parse_value
problem, n, T, out = sys.argv[2], int(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
extra = {k: parse_value(v) for k, v in (a.split("=", 1) for a in sys.argv[6:])}
case = ts.apply_overrides(ab.PROBLEMS[problem](n)[0], settings=extra)
sim = ts.Simulation(case); sim.advance_to(T)
f = sim.solver.fluid; i = np.argsort(f.pid.to_numpy())
np.savez(out, x=f.x.to_numpy()[i], v=f.v.to_numpy()[i], rho=f.rho.to_numpy()[i])
