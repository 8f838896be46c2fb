"""surge_offres diagnosis: RMS error / peak against the linear transient at several gauges
and amplitudes. usage: offres.py N PRESET AMP_MM [key=value ...]"""
import math, os, sys, time
sys.path.insert(0, os.environ.get("TREE", "/work/main"))   # TREE, OUTDIR: twenty-fourth round
import numpy as np
import taichi_slosh as ts
from taichi_slosh.settings import Case, FluidBlock, Harmonic, Motion, Numerics, Probe, Tank, apply_overrides
from taichi_slosh.theory import natural_frequency, wave_elevation

n, preset, amp = int(sys.argv[1]), sys.argv[2], float(sys.argv[3]) / 1000
over = dict(a.split("=") for a in sys.argv[4:])
for k, v in over.items():
    try: over[k] = float(v)
    except ValueError: pass
h, L = 0.6, 1.73
w1 = natural_frequency(L, h)
T = 2 * math.pi / (0.7 * w1)
xs = [0.05, 0.1, 0.2, 0.4, L / 2 - 0.2]
case = Case(name="offres", tank=Tank(L, 1.15), fluid_blocks=[FluidBlock(height=h)],
            motion=Motion(surge=Harmonic(amp, T, math.pi / 2)),
            probes=[Probe(f"g{i}", "wave_gauge", x) for i, x in enumerate(xs)],
            numerics=Numerics(dx=h / n, t_end=2 * T, snapshot_interval=0.0))
case = apply_overrides(case, preset=preset, settings=over)
sim = ts.Simulation(case)
t0 = time.time(); sim.run(); wall = time.time() - t0
out = {}
for i, x in enumerate(xs):
    t, eta = sim.probe(f"g{i}")
    ref = wave_elevation(case, x, t)
    peak = np.abs(ref).max()
    err = eta - ref
    # least-squares gain of the reference in the signal: eta ~ g ref + c
    A = np.column_stack([ref, np.ones_like(ref)])
    (gain, off), *_ = np.linalg.lstsq(A, eta, rcond=None)
    res = eta - (gain * ref + off)
    out[x] = (np.sqrt(np.mean(err**2)) / peak, gain, off / peak, np.sqrt(np.mean(res**2)) / peak)
    print(f"n={n} {preset} {over} A={amp*1000:.0f}mm x={x:.3f}: rms/peak {out[x][0]:.4f} gain {gain:.4f} "
          f"offset/peak {off/peak:+.4f} resid/peak {out[x][3]:.4f} peak {peak*1000:.1f} mm", flush=True)
np.savez(os.path.join(os.environ.get("OUTDIR", "/tmp/r5"), f"offres_{preset}_{n}_{int(amp*1000)}_{'_'.join(f'{k}{v}' for k,v in over.items())}.npz"),
         **{f"t{i}": sim.probe(f'g{i}')[0] for i in range(len(xs))}, **{f"e{i}": sim.probe(f'g{i}')[1] for i in range(len(xs))})
print("wall", round(wall, 1))
