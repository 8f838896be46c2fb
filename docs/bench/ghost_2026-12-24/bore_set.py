import sys; sys.path.insert(0, sys.argv[1])
import numpy as np, taichi_slosh as ts
from taichi_slosh.settings import apply_overrides
extra = dict(a.split("=", 1) for a in sys.argv[2:])
case = apply_overrides(ts.load_case("pitch"), settings={"numerics.t_end": 1.7, **extra})
sim = ts.Simulation(case); sim.run()
t, g = sim.probe("gauge_right")
w = (t > 1.0)
first = t[w][np.argmax(g[w] > 0.03)]
print(f"{case.features.label}: right gauge first above 30 mm at {first:.3f} s, peak {g[w].max()*1000:.0f} mm at {t[w][g[w].argmax()]:.3f} s; above 10 mm at {t[w][np.argmax(g[w] > 0.01)]:.3f} s", flush=True)
