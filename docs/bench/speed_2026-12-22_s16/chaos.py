# ROOT=tree python chaos.py CASE SKIN OUT: fluid states at several times, in particle order
import os, sys
sys.path.insert(0, os.environ["ROOT"])
import numpy as np
import taichi_slosh as ts
c = ts.apply_overrides(ts.load_case(sys.argv[1]), settings={"numerics.neighbour_skin": float(sys.argv[2])})
sim = ts.Simulation(c)
out = []
for t in [0.25, 0.5, 0.75, 1.0, 1.25, 1.5]:
    sim.advance_to(t)
    f = sim.solver.fluid
    order = np.argsort(f.pid.to_numpy())
    out.append(f.x.to_numpy()[order])
np.save(sys.argv[3], np.array(out))
