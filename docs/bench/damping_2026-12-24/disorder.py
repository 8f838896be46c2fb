"""How the free mode's particles disorder over time: the spread of each particle's
nearest-neighbour distance (std / dx, and the 1st percentile / dx) over the particles more
than 3 dx from every wall and the surface, every 5 periods; AMP_MM = 0: the still tank.
usage: [TREE=..] disorder.py N AMP_MM PERIODS [key=value ...]"""
import math, os, sys
sys.path.insert(0, os.environ.get("TREE", "/work/main"))
import numpy as np
import taichi_slosh as ts
from taichi_slosh.settings import Case, FluidBlock, Numerics, Probe, Tank, apply_overrides, parse_value
from taichi_slosh.theory import natural_frequency

n, amp, periods = int(sys.argv[1]), float(sys.argv[2]) / 1000, int(sys.argv[3])
L, h = 0.3, 0.12
T = 2 * math.pi / natural_frequency(L, h)
dx = h / n
case = Case(name="free_mode", tank=Tank(L, 0.25), fluid_blocks=[FluidBlock(height=h, wave_amplitude=amp)],
            probes=[Probe("gauge", "wave_gauge", L / 4)],
            numerics=Numerics(dx=dx, t_end=periods * T, probe_interval=0.005, snapshot_interval=0.0))
over = {key: parse_value(value) for key, value in (a.split("=", 1) for a in sys.argv[4:])}   # as --set reads them
case = apply_overrides(case, settings=over)
sim = ts.Simulation(case)
print(f"n={n} A={amp*1000:g} mm {' '.join(sys.argv[4:])}")
for p in range(0, periods + 1, 5):
    if p:
        sim.advance_to(p * T)
    x = sim.positions()
    d = np.sqrt(((x[:, None, :] - x[None, :, :]) ** 2).sum(-1))
    np.fill_diagonal(d, np.inf)
    nearest = d.min(1)
    inner = (x[:, 0] > 3 * dx) & (x[:, 0] < L - 3 * dx) & (x[:, 1] > 3 * dx) & (x[:, 1] < h - 3 * dx - 0.01)
    v = np.linalg.norm(sim.velocities(), axis=1)
    print(f"  {p:2d} periods: nearest neighbour std {nearest[inner].std() / dx:.4f} dx, 1st percentile "
          f"{np.percentile(nearest[inner], 1) / dx:.3f} dx, mean {nearest[inner].mean() / dx:.4f} dx; "
          f"max |v| {v.max():.4f} m/s")
