"""Where the fastest particles of the still tank are, every 0.5 s (python where.py N PRESET [KEY=VALUE ...])."""
import math, os, sys
import numpy as np
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..")
sys.path[:0] = [os.path.join(ROOT, "tools"), ROOT]
import accuracy_bench as ab, taichi_slosh as ts
n = int(sys.argv[1]); preset = sys.argv[2]
over = {k: ts.settings.parse_value(v) for k, v in (x.split("=") for x in sys.argv[3:])}
case, _ = ab.still_water(n)
case = ab.apply_overrides(case, preset=preset, settings=over)
sim = ts.Simulation(case)
u = math.sqrt(case.fluid.gravity * case.fluid_blocks[0].height)
for t in np.arange(0.5, 10.01, 0.5):
    sim.advance_to(t)
    v = np.linalg.norm(sim.velocities(), axis=1); x = sim.positions()
    top = np.argsort(v)[-5:][::-1]
    print("t=%4.1f vmax %.1e  v99 %.1e  vmean %.1e  fastest at" % (t, v.max()/u, np.percentile(v, 99)/u, v.mean()/u),
          " ".join("(%.3f,%.3f)" % tuple(x[i]) for i in top), flush=True)
