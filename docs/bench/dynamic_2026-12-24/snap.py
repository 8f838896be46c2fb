# surge_t13 consistency worst mean/p99 over snapshots every 0.5 s, CoM per period: snap.py TREE NLIST k=v ...
import sys, time
sys.path.insert(0, sys.argv[1])
import numpy as np, taichi_slosh as ts
ns = [int(a) for a in sys.argv[2].split(",")]
extra = dict(a.split("=", 1) for a in sys.argv[3:]); extra = {k: (float(v) if v[0].isdigit() else v) for k, v in extra.items()}
DX = {15: 0.04, 20: 0.03, 30: 0.02, 40: 0.015}
for n in ns:
    dx = DX[n]
    case = ts.apply_overrides(ts.load_case("surge_t13"), settings={"numerics.dx": dx, "numerics.snapshot_interval": 0.0, **extra})
    sim = ts.Simulation(case)
    T = case.motion.surge.period
    t0 = time.perf_counter()
    worst_mean = worst_p99 = 0.0; heights, times = [], []; p99s = []
    while sim.t < 10.0 - 1e-9:
        sim.advance_to(min(10.0, sim.t + 0.05))
        heights.append(sim.centre_of_mass()[1]); times.append(sim.t)
        if abs(sim.t / 0.5 - round(sim.t / 0.5)) < 1e-6:
            c = sim.density_consistency()
            worst_mean, worst_p99 = max(worst_mean, c["mean"]), max(worst_p99, c["p99"]); p99s.append(c["p99"])
    wall = time.perf_counter() - t0
    h, tt = np.array(heights) - sim._centre0[1], np.array(times)
    per = [h[(tt > k * T) & (tt <= (k + 1) * T)].mean() for k in range(int(10.0 / T))]
    far = max(per, key=abs) / dx
    print(f"| {n} | {extra} | {worst_mean:.2%} / {worst_p99:.2%} | end p99 {p99s[-1]:.2%} | {far:+.3f} | {wall:.0f} |", flush=True)
