"""free standing first mode in any tank: fm.py L H N AMP_MM PERIODS PRESET [k=v ...]"""
import sys, os, math, time
sys.path.insert(0, os.getcwd())
import numpy as np
import taichi_slosh as ts
from taichi_slosh.settings import Case, FluidBlock, Numerics, Probe, Tank, apply_overrides
from taichi_slosh.theory import natural_frequency, fitted_wave, numerical_viscosity
L, H, n, amp, periods, preset = float(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4]) / 1000, float(sys.argv[5]), sys.argv[6]
over = {}
for a in sys.argv[7:]:
    k, v = a.split("=")
    try: v = float(v)
    except ValueError: pass
    over[k] = v
T0 = 2 * math.pi / natural_frequency(L, H)
case = Case(name="fm", tank=Tank(L, 2 * H), fluid_blocks=[FluidBlock(height=H, wave_amplitude=amp)],
            probes=[Probe("gauge", "wave_gauge", L / 4)],
            numerics=Numerics(dx=H / n, t_end=periods * T0, probe_interval=T0 / 100, snapshot_interval=0.0))
case = apply_overrides(case, preset=preset, settings=over)
sim = ts.Simulation(case); t0 = time.time(); sim.run()
t, eta = sim.probe("gauge")
P, dec = fitted_wave(t, eta, T0)
print(f"L={L} H={H} n={n} a={amp*1000}mm {preset} {over}: period err {P/T0-1:+.4f} nu_num {numerical_viscosity(dec, L):.3g} "
      f"c={sim.solver.sound_speed:.1f} wall {time.time()-t0:.0f}s", flush=True)
