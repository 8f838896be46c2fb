"""The still tank's bottom rows: height, speed per component (python rows.py ROOT N T1,T2,.. [k=v])."""
import math, os, sys
import numpy as np
ROOT = sys.argv[1]
sys.path[:0] = [os.path.join(ROOT, "tools"), ROOT]
import accuracy_bench as ab, taichi_slosh as ts
n = int(sys.argv[2]); times = [float(t) for t in sys.argv[3].split(",")]
over = {k: ts.settings.parse_value(v) for k, v in (x.split("=") for x in sys.argv[4:])}
case, _ = ab.still_water(n)
case = ab.apply_overrides(case, preset="consistent", settings=over)
sim = ts.Simulation(case)
u = math.sqrt(case.fluid.gravity * case.fluid_blocks[0].height)
dx = case.numerics.dx
x0 = sim.positions()
rows0 = np.round(x0[:, 1] / dx - 0.5).astype(int)
print("dx", dx, "H", case.fluid_blocks[0].height)
for t in times:
    sim.advance_to(t)
    x, v = sim.positions(), sim.velocities() / u
    out = []
    for r in range(3):
        k = rows0 == r
        out.append("row %d: y/dx %.4f (start %.4f) dy/dx rms %.1e, vx rms %.1e max %.1e, vy rms %.1e max %.1e" % (
            r, x[k, 1].mean() / dx, x0[k, 1].mean() / dx, np.std(x[k, 1]) / dx,
            np.sqrt((v[k, 0]**2).mean()), np.abs(v[k, 0]).max(), np.sqrt((v[k, 1]**2).mean()), np.abs(v[k, 1]).max()))
    bulk = rows0 >= 3
    print("t=%.2f " % t + " | ".join(out) + " | rest vmax %.1e" % np.abs(v[bulk]).max(), flush=True)
