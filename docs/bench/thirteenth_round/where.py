"""Where the still tank moves, every second (python where.py ROOT N T_END [KEY=VALUE ...]; ROOT the checkout to run)."""
import math, os, sys
import numpy as np
ROOT = sys.argv[1]
sys.path[:0] = [os.path.join(ROOT, "tools"), ROOT]
import accuracy_bench as ab, taichi_slosh as ts
n = int(sys.argv[2]); t_end = float(sys.argv[3])
over = {k: ts.settings.parse_value(v) for k, v in (x.split("=") for x in sys.argv[4:])}
case, _ = ab.still_water(n)
case = ab.apply_overrides(case, preset="consistent", settings=over)
sim = ts.Simulation(case)
u = math.sqrt(case.fluid.gravity * case.fluid_blocks[0].height)
L = case.tank.length; T = case.fluid_blocks[0].height; dx = case.numerics.dx
for t in np.arange(1.0, t_end + 0.01, 1.0):
    sim.advance_to(t)
    v = np.abs(sim.velocities()).max(axis=1) / u; x = sim.positions()
    wall = np.minimum(x[:, 0], L - x[:, 0]) < 3 * dx
    top = (T - x[:, 1]) < 3 * dx
    bottom = x[:, 1] < 3 * dx
    bulk = ~(wall | top | bottom)
    i = np.argmax(v)
    print("t=%4.1f vmax %.1e at (%.3f, %.3f); max near side walls %.1e, surface %.1e, bottom %.1e, bulk %.1e; v99 %.1e" % (
        t, v.max(), *x[i], v[wall].max(), v[top].max(), v[bottom].max(), v[bulk].max(), np.percentile(v, 99)), flush=True)
