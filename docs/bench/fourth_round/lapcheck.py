import sys; root = sys.argv[1]; sys.path.insert(0, root); sys.path.insert(0, root + "/tests")
import numpy as np, math
import taichi_slosh as ts
from helpers import hydrostatic_case
case = hydrostatic_case(preset="consistent", dx=0.01, t_end=0.01, artificial_viscosity=0.0, hyperviscosity=0.01)
case.fluid.viscosity = 0.0
sim = ts.Simulation(case)
sim.solver.fluid.rho.fill(1000.0)
order = sim.solver.fluid.pid.to_numpy()
x = sim.solver.fluid.x.to_numpy()[np.argsort(order)]
L, H = 0.6, 0.3
k = 2 * math.pi / L   # second mode: even images at both side walls, bottom cosh
u = np.column_stack([np.sin(k * x[:, 0]) * np.cosh(k * x[:, 1]), -np.cos(k * x[:, 0]) * np.sinh(k * x[:, 1])]) * 1e-2
# potential flow: u = grad phi, phi = -cos(kx) cosh(ky)/k: ux = sin cosh, uy = -cos sinh ; lap u = 0
sim.solver.fluid.v.from_numpy(u[order]); sim.refresh()
lap = sim.solver.fluid.laplacian_v.to_numpy()[np.argsort(order)]
h = sim.solver.h
dist_wall = np.minimum(np.minimum(x[:, 0], L - x[:, 0]), x[:, 1])
surf = H - x[:, 1]
scale = 1e-2 * k * k
for lo, hi in ((0, 1), (1, 2), (2, 3), (3, 10)):
    sel = (dist_wall >= lo * h) & (dist_wall < hi * h) & (surf > 2.5 * h)
    print(f"wall dist {lo}-{hi} h: n={sel.sum()} max|lap|/(k^2 u) = {np.abs(lap[sel]).max() / scale:.3g}  rms {np.sqrt((lap[sel]**2).mean()) / scale:.3g}")
sel = surf < 2 * h
print(f"surface rows: max {np.abs(lap[sel]).max() / scale:.3g}")
