import sys, os
sys.path.insert(0, os.getcwd())
import numpy as np
import taichi_slosh as ts
from taichi_slosh.settings import Case, FluidBlock, Numerics, Tank, apply_overrides
n = int(sys.argv[1]); h = 0.3
case = apply_overrides(Case(name="s", tank=Tank(0.6, 0.4), fluid_blocks=[FluidBlock(height=h)],
            numerics=Numerics(dx=h / n, t_end=0.01, snapshot_interval=0.0)), preset="consistent", settings={})
sim = ts.Simulation(case); sim.advance_to(0.001)
fl = sim.solver.fluid
L = fl.L.to_numpy(); x = fl.x.to_numpy() / case.numerics.dx
detM = 1 / np.linalg.det(L)
for row in sorted(set(np.round(x[:, 1], 1)))[-5:]:
    m = np.abs(x[:, 1] - row) < 0.2
    mid = m & (np.abs(x[:, 0] - 10) < 4)
    wall = m & (x[:, 0] < 1)
    print(f"y={row}: det M mid {detM[mid].mean():.4f} by wall {detM[wall].mean():.4f}")
m = np.abs(x[:,1]-5)<0.3
print("y~5 by x:", np.round(detM[m][np.argsort(x[m,0])][:4],4))
