"""still tank diagnostics: usage still.py N T PRESET [k=v ...]; run from the tree to test"""
import sys, os, math
sys.path.insert(0, os.getcwd())
import numpy as np
import taichi_slosh as ts
from taichi_slosh.settings import Case, FluidBlock, Numerics, Probe, Tank, apply_overrides
n, T, preset = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
over = {}
for a in sys.argv[4:]:
    k, v = a.split("="); 
    try: v = float(v)
    except ValueError: pass
    over[k] = v
h = 0.3
case = Case(name="still", tank=Tank(0.6, 0.4), fluid_blocks=[FluidBlock(height=h)],
            probes=[Probe("bottom", "pressure", 0.3, 0.0)],
            numerics=Numerics(dx=h / n, t_end=T, snapshot_interval=0.0))
case = apply_overrides(case, preset=preset, settings=over)
sim = ts.Simulation(case)
U = math.sqrt(9.81 * h)
for k in range(1, int(T) + 1):
    sim.advance_to(float(k))
    v = np.linalg.norm(sim.velocities(), axis=1) / U
    x = sim.positions()
    top = np.argsort(v)[-3:]
    e = sim.energy()
    print(f"t={k:3d} vmax={v.max():.4f} median={np.median(v):.2e} p90={np.percentile(v,90):.2e} E={e['total']:.6g} KE={e['kinetic']:.3g} "
          f"fastest at {[tuple(np.round(x[i]/case.numerics.dx,1)) for i in top]} cons={sim.density_consistency()['p99']:.4f}", flush=True)
