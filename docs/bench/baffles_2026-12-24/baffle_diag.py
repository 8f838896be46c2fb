"""baffle_diag.py CASE DX T STEP still|moving [k=v]: consistency near the plate and elsewhere."""
import sys, os, dataclasses, time
sys.path.insert(0, os.environ.get("ROOT", "/work/main"))
import numpy as np
import taichi_slosh as ts
name, dx, T, dt_out, mode = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
over = {k: ts.settings.parse_value(v) for k, v in (a.split("=") for a in sys.argv[6:])}
case = ts.load_case(name)
case = ts.apply_overrides(case, settings=dict(dx=dx, t_end=T, snapshot_interval=0.0, **over))
if mode == "still":
    case.motion = ts.settings.Motion()
sim = ts.Simulation(case)
bx = case.baffles[0].x; top = case.baffles[0].height
y0 = sim.centre_of_mass()[1]
t0 = time.time()
for t in np.arange(0, T + 1e-9, dt_out):
    if t > 0:
        sim.advance_to(float(t))
    err, full = sim.diagnostics.density_consistency()
    x = sim.solver.fluid.x.to_numpy(); v = sim.solver.fluid.v.to_numpy()
    e = np.abs(err)
    near = np.abs(x[:, 0] - bx) < 3 * dx
    tipz = near & (np.abs(x[:, 1] - top) < 3 * dx)
    far = full & ~near
    def q(m):
        return f"{np.percentile(e[m], 99):.4f}/{e[m].max():.4f}" if m.any() else "-"
    print(f"t={t:5.2f} com {1000*(sim.centre_of_mass()[1]-y0):+6.2f} mm  p99/max far {q(far)}  near {q(full & near)} tip {q(full & tipz)}"
          f"  vmax far {np.abs(v[far]).max():.4f} near {np.abs(v[near]).max():.4f}  ({time.time()-t0:.0f}s)", flush=True)
if os.environ.get("DUMP"):
    np.savez(os.environ["DUMP"], x=x, err=err, full=full, v=v)
