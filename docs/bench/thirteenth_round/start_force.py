"""The start's imbalance: the mean vertical velocity of each bottom row after 5 ms, over g t (python start_force.py ROOT N ...)."""
import math, os, sys
import numpy as np
ROOT = sys.argv[1]
sys.path[:0] = [os.path.join(ROOT, "tools"), ROOT]
import accuracy_bench as ab, taichi_slosh as ts
t1 = 0.005
for n in [int(a) for a in sys.argv[2:]]:
    case, _ = ab.still_water(n)
    case = ab.apply_overrides(case, preset="consistent", settings={})
    sim = ts.Simulation(case)
    x0 = sim.positions().copy()
    sim.advance_to(t1)
    v = sim.velocities(); dx = case.numerics.dx; L = case.tank.length
    rows = np.round(x0[:, 1] / dx - 0.5).astype(int)
    inner = np.minimum(x0[:, 0], L - x0[:, 0]) > 3 * dx
    out = []
    for k in range(4):
        sel = (rows == k) & inner
        out.append("row %d: vy %+.2e  |vx| %.1e" % (k, v[sel, 1].mean() / (9.81 * t1), np.abs(v[sel, 0]).max() / (9.81 * t1)))
    top = (rows == rows.max()) & inner
    print("n=%d" % n, "; ".join(out), "; top row vy %+.2e" % (v[top, 1].mean() / (9.81 * t1)), flush=True)
