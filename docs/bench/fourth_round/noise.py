import sys, math, json; root = sys.argv[1]; sys.path.insert(0, root); sys.path.insert(0, root + "/tools")
import numpy as np
import taichi_slosh as ts
from taichi_slosh.settings import apply_overrides
import accuracy_bench as ab
n = int(sys.argv[2]); preset = sys.argv[3]; amp = float(sys.argv[4]); T = float(sys.argv[5])
sets = {a.split("=")[0]: (float(a.split("=")[1]) if a.split("=")[1][0].isdigit() else {"False": False, "True": True}.get(a.split("=")[1], a.split("=")[1])) for a in sys.argv[6:]}
case, _ = ab.free_mode(n)
case.fluid_blocks[0].wave_amplitude = amp
case.numerics.t_end = T
case = apply_overrides(case, preset=preset, settings=sets)
sim = ts.Simulation(case)
out = []
h = sim.solver.h
for t in np.linspace(T / 4, T, 4):
    sim.advance_to(t)
    x, v = sim.positions(), sim.velocities()
    d2 = ((x[:, None, :] - x[None, :, :]) ** 2).sum(-1)
    w = np.where(d2 < (2 * h) ** 2, (1 - np.sqrt(d2) / (2 * h)) ** 2, 0.0)
    # noise: v less a linear least-squares fit over the support (weighted)
    noise = np.zeros_like(v)
    for i in range(len(x)):
        k = w[i] > 0
        A = np.column_stack([np.ones(k.sum()), x[k] - x[i]]) * np.sqrt(w[i, k])[:, None]
        coef, *_ = np.linalg.lstsq(A, v[k] * np.sqrt(w[i, k])[:, None], rcond=None)
        noise[i] = v[i] - coef[0]
    L, H = 0.3, 0.12
    wall = (x[:, 0] < 2 * h) | (x[:, 0] > L - 2 * h) | (x[:, 1] < 2 * h)
    surf = x[:, 1] > H - 2 * h
    inner = ~wall & ~surf
    e = lambda m: float(np.sqrt((noise[m] ** 2).sum(1).mean()))
    out.append(dict(t=round(t, 3), wall=e(wall & ~surf), surf=e(surf), inner=e(inner), vrms=float(np.sqrt((v ** 2).sum(1).mean()))))
print(json.dumps(dict(n=n, preset=preset, amp=amp, sets=sets, rows=out)))
