# the still tank with a settling start: v zeroed every `every` s for the first `S` s; then the largest max|v| over each 2 s
import sys; sys.path.insert(0, sys.argv[1]); sys.path.insert(0, sys.argv[1] + "/tools")
import numpy as np, taichi_slosh as ts
import accuracy_bench as ab
n, S, T = int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]); every = 0.01
case, _ = ab.PROBLEMS["still_water"](n)
sim = ts.Simulation(case); U = np.sqrt(9.81 * case.fluid_blocks[0].height)
while sim.t < S - 1e-9:
    sim.advance_to(min(S, sim.t + every)); sim.solver.fluid.v.fill(0.0)
row = []
for t in np.arange(S + 2, S + T + 0.01, 2):
    mx = 0
    while sim.t < t - 1e-9:
        sim.advance_to(min(t, sim.t + 0.05))
        mx = max(mx, np.linalg.norm(sim.solver.fluid.v.to_numpy(), axis=1).max() / U)
    row.append(f"{t - S:.0f}: {mx:.1e}")
print(f"n {n} settle {S} s: largest max|v| over each 2 s after it:", " ".join(row), flush=True)
