import sys
sys.path.insert(0, "/work/main")
import numpy as np, taichi_slosh as ts
case = ts.apply_overrides(ts.load_case("pitch"), settings={"t_end": 20.0, "snapshot_interval": 0.0})
sim = ts.Simulation(case); c = sim.sound_speed; top = []
for t in np.arange(0.5, 20.001, 0.5):
    sim.advance_to(t); v = np.linalg.norm(sim.velocities(), axis=1); top.append(v.max())
top = np.array(top)
print(f"pitch: c = {c:.2f} m/s; fastest particle over 0.5 s samples: median {np.median(top):.2f}, max {top.max():.2f} m/s; Mach max {top.max()/c:.2f}; samples over 0.1 c: {(top > 0.1*c).sum()} of {len(top)}")
