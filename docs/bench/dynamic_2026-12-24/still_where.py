import sys, time; sys.path.insert(0, sys.argv[1]); sys.path.insert(0, sys.argv[1] + "/tools")
import numpy as np, taichi_slosh as ts
import accuracy_bench as ab
n = int(sys.argv[2]); extra = dict(a.split("=", 1) for a in sys.argv[3:])
case, _ = ab.PROBLEMS["still_water"](n)
case = ts.apply_overrides(case, settings=extra)
sim = ts.Simulation(case); dx = case.numerics.dx
g, H = 9.81, case.fluid_blocks[0].height; U = np.sqrt(g*H)
sim.advance_to(10.0)
x = sim.solver.fluid.x.to_numpy(); v = sim.solver.fluid.v.to_numpy()/U; W = x[:,0].max() + x[:,0].min()
d = np.minimum(x[:,0], W - x[:,0]); col = np.floor(d/dx).astype(int); row = np.floor((x[:,1].max()-x[:,1])/dx).astype(int)
print(extra)
print("by column from a side wall: rms |vx|, rms |vy|")
for c in range(0, 6): m = col == c; print(f"  col {c}: {np.sqrt((v[m,0]**2).mean()):.2e} {np.sqrt((v[m,1]**2).mean()):.2e} (n={m.sum()})")
print("  interior:", f"{np.sqrt((v[col>=6,0]**2).mean()):.2e} {np.sqrt((v[col>=6,1]**2).mean()):.2e}")
print("by row from the surface (interior columns >= 3): rms |vx|, |vy|")
for r in list(range(0, 5)) + [8, 12, 16]: m = (row == r) & (col >= 3); print(f"  row {r}: {np.sqrt((v[m,0]**2).mean()):.2e} {np.sqrt((v[m,1]**2).mean()):.2e}")
# wall column vertical velocity profile
m = col == 0; o = np.argsort(x[m,1]); print("col 0 vy by height (left/right mixed):", " ".join(f"{y:.2f}:{vy:+.1e}" for y, vy in zip(x[m,1][o][::2], v[m,1][o][::2])))
