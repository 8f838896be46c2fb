import sys, time; sys.path.insert(0, sys.argv[1]); sys.path.insert(0, sys.argv[1] + "/tools")
import numpy as np, speed_bench as sb, taichi_slosh as ts
n = int(sys.argv[2]); probes = sys.argv[3] == "probes"
case = sb.tank(n, True, probes=probes)
sim = ts.Simulation(case)
sim.advance_to(5.5 * sim.dt)
res = []
for _ in range(6):
    s0 = sim.steps; t0 = time.perf_counter(); c0 = time.process_time()
    sim.advance_to(sim.t + 600 * sim.dt)
    w = time.perf_counter() - t0
    res.append((w / (sim.steps - s0) / sim.solver.fluid.n * 1e9, (time.process_time() - c0) / w))
ns = [r[0] for r in res]; cw = [r[1] for r in res]
print(f"{sys.argv[1]} n {n} {sys.argv[3]}: ns/particle-step best {min(ns):.0f} median {np.median(ns):.0f}; cpu/wall median {np.median(cw):.2f} min {min(cw):.2f}")
