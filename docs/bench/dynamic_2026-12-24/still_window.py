# still tank: max|v| at 10 s, and over 9-10 s the largest max|v| and the rms, in sqrt(gH)
import sys, time; sys.path.insert(0, sys.argv[1]); sys.path.insert(0, sys.argv[1] + "/tools")
import numpy as np, taichi_slosh as ts
import accuracy_bench as ab
n = int(sys.argv[2]); import json
extra = {k: json.loads(v) if v in ("true", "false") or v[0] in "0123456789-" else v for k, v in (a.split("=", 1) for a in sys.argv[3:])}
case, _ = ab.PROBLEMS["still_water"](n)
case = ts.apply_overrides(case, settings=extra)
sim = ts.Simulation(case); t0 = time.perf_counter()
g, H = 9.81, case.fluid_blocks[0].height; U = np.sqrt(g*H)
sim.advance_to(9.0); mx, rms = [], []
while sim.t < 10 - 1e-9:
    sim.advance_to(sim.t + 0.02)
    sp = np.linalg.norm(sim.solver.fluid.v.to_numpy(), axis=1); mx.append(sp.max()/U); rms.append(np.sqrt((sp**2).mean())/U)
x = sim.solver.fluid.x.to_numpy(); dx = case.numerics.dx; Wd = x[:,0].max() + x[:,0].min(); dw = np.minimum(x[:,0], Wd - x[:,0])
sink = (x[dw < dx, 1].max() - x[dw > 6*dx, 1].max()) / dx
print(f"n {n} {extra}: wall column top less interior top {sink:+.2f} dx; max|v| at 10 s {mx[-1]:.2e}; over 9-10 s: largest {max(mx):.2e}, smallest {min(mx):.2e}, rms {np.sqrt(np.mean(np.square(rms))):.2e}; wall {time.perf_counter()-t0:.0f} s", flush=True)
