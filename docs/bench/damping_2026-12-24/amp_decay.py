"""The free mode's decay against its amplitude: the first mode of the bench's 0.3 m tank
(0.12 m fill, gauge at L/4), started at AMP_MM at the walls, for PERIODS periods; each
window's amplitude (half the peak-to-peak of each period) and decay rate, and nu = rate / 2k^2.
usage: [TREE=..] amp_decay.py N AMP_MM PERIODS [key=value ...]"""
import math, os, sys, time
sys.path.insert(0, os.environ.get("TREE", "/work/main"))
import numpy as np
import taichi_slosh as ts
from taichi_slosh.settings import Case, FluidBlock, Numerics, Probe, Tank, apply_overrides, parse_value
from taichi_slosh.theory import natural_frequency

n, amp, periods = int(sys.argv[1]), float(sys.argv[2]) / 1000, int(sys.argv[3])
over = {key: parse_value(value) for key, value in (a.split("=", 1) for a in sys.argv[4:])}   # as --set reads them
L, h = 0.3, 0.12
T, k = 2 * math.pi / natural_frequency(L, h), math.pi / L
case = Case(name="free_mode", tank=Tank(L, 0.25), fluid_blocks=[FluidBlock(height=h, wave_amplitude=amp)],
            probes=[Probe("gauge", "wave_gauge", L / 4)],
            numerics=Numerics(dx=h / n, t_end=periods * T, probe_interval=0.005, snapshot_interval=0.0,
                              position_jitter=float(os.environ.get("JITTER", 0.0))))
case = apply_overrides(case, settings=over)
sim = ts.Simulation(case)
t0 = time.time(); sim.run(); wall = time.time() - t0
t, e = sim.probe("gauge")
amps = np.array([0.5 * np.ptp(e[(t >= p * T) & (t < (p + 1) * T)]) for p in range(periods)])
label = " ".join(sys.argv[4:]) or "default"
print(f"n={n} A={amp*1000:g} mm {label}: {wall:.0f} s")
step = 5
for a in range(0, periods, step):
    b = min(a + step, periods)
    rate = -np.polyfit((np.arange(a, b) + 0.5) * T, np.log(amps[a:b]), 1)[0]
    print(f"  periods {a:2d}-{b:2d}: amplitude at L/4 {amps[a]*1000:.3f} -> {amps[b-1]*1000:.3f} mm "
          f"({amps[a]/case.numerics.dx:.2f} dx), decay {rate:.4f}/s, nu {rate / (2 * k * k):.2e}")
np.savez(os.path.join(os.environ.get("OUTDIR", "/tmp/s22"), f"amp_decay_{n}_{amp*1000:g}_{'_'.join(sys.argv[4:])}.npz"), t=t, eta=e)
