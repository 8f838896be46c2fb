import sys, numpy as np
import taichi_slosh as ts
from taichi_slosh.settings import apply_overrides
preset = sys.argv[1]
for name in sys.argv[2:]:
    case = apply_overrides(ts.load_case(name), preset=preset, settings={})
    sim = ts.Simulation(case)
    cap = sim.solver.pairs.capacity
    worst, over = 0, 0
    t_end = min(sim.case.numerics.t_end, 4.0)
    for k in range(40):
        sim.advance_to(t_end * (k + 1) / 40)
        c = sim.solver.pairs.count.to_numpy()
        worst = max(worst, c.max()); over += int((c > cap).sum())
    print(preset, name, "capacity", cap, "max pairs", worst, "overflowing particle-samples", over, flush=True)
