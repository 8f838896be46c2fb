# The stress sweep's 30-degree pitch (dx = 0.005, to 1.5 s) at a given CFL: kinetic energy over m g H
# (stability.survives fails a run above 1) and the largest speed, every 0.05 s. python pitch30.py CFL
import math, os, sys
sys.path.insert(0, os.environ.get("ROOT", "/work/main"))
import numpy as np
import taichi_slosh as ts
from taichi_slosh.settings import apply_overrides
cfl = float(sys.argv[1])
case = apply_overrides(ts.load_case("pitch"), settings={"numerics.dx": 0.005, "numerics.t_end": 1.5,
                                                        "numerics.cfl": cfl})
case.motion.pitch.amplitude = math.radians(30)
sim = ts.Simulation(case)
scale = sim.masses().sum() * case.fluid.gravity * case.tank.height
for k in range(1, 31):
    try:
        sim.advance_to(0.05 * k)
    except Exception as e:
        print(f"cfl {cfl}: stopped at {sim.t:.3f} s: {e}"); break
    v = np.linalg.norm(sim.velocities(), axis=1)
    print(f"cfl {cfl} t {sim.t:.2f} steps {sim.steps} KE/mgH {sim.diagnostics.kinetic_energy() / scale:.3f} "
          f"max|v| {v.max():.2f} m/s", flush=True)
