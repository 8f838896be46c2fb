import sys, json; sys.path.insert(0, sys.argv[1]); sys.path.insert(0, sys.argv[1] + "/tools")
import numpy as np, taichi_slosh as ts
import accuracy_bench as ab
n = int(sys.argv[2]); T = float(sys.argv[3]); extra = {k: json.loads(v) if v in ("true", "false") or v[0] in "0123456789-" else v for k, v in (a.split("=", 1) for a in sys.argv[4:])}
case, _ = ab.PROBLEMS["still_water"](n)
case = ts.apply_overrides(case, settings=extra)
sim = ts.Simulation(case); U = np.sqrt(9.81 * case.fluid_blocks[0].height)
row = []
for t in np.arange(2, T + 0.01, 2):
    mx = 0
    while sim.t < t - 1e-9:
        sim.advance_to(min(t, sim.t + 0.05))
        if sim.t > t - 1.0 - 1e-9: mx = max(mx, np.linalg.norm(sim.solver.fluid.v.to_numpy(), axis=1).max() / U)
    row.append(f"{t:.0f}: {mx:.1e}")
print(f"n {n} {extra} largest max|v| over each second before t:", " ".join(row), flush=True)
