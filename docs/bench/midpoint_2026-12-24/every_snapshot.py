# issue 10's surge_t13 bounds at every snapshot: the consistency (mean, p99) every 0.5 s and the
# centre of mass averaged over each forcing period (T = 1.3 s), 10 s at n = 15, 20, 30, 40, with a
# feature switch on and off in turn: usage every_snapshot.py [TREE [SWITCH]], SWITCH midpoint_continuity
# unless named (the twenty-seventh round: wall_wetness)
import sys, time
sys.path.insert(0, sys.argv[1] if len(sys.argv) > 1 else "/work/main")
import numpy as np, taichi_slosh as ts
switch = sys.argv[2] if len(sys.argv) > 2 else "midpoint_continuity"
print(f"| n | dx | {switch} | worst mean / p99 over the snapshots (every 0.5 s) | centre of mass per forcing period, furthest from the start (dx) | wall (s) |")
print("|---|---|---|---|---|---|")
for n, dx in ((15, 0.04), (20, 0.03), (30, 0.02), (40, 0.015)):
    for mid in (True, False):
        case = ts.apply_overrides(ts.load_case("surge_t13"), settings={"numerics.dx": dx, "numerics.snapshot_interval": 0.0,
                                                                       f"features.{switch}": mid})
        sim = ts.Simulation(case)
        T = case.motion.surge.period
        t0 = time.perf_counter()
        worst_mean = worst_p99 = 0.0
        heights, times = [], []
        while sim.t < 10.0 - 1e-9:
            sim.advance_to(min(10.0, sim.t + 0.05))
            heights.append(sim.centre_of_mass()[1])
            times.append(sim.t)
            if abs(sim.t / 0.5 - round(sim.t / 0.5)) < 1e-6:
                c = sim.density_consistency()
                worst_mean, worst_p99 = max(worst_mean, c["mean"]), max(worst_p99, c["p99"])
        wall = time.perf_counter() - t0
        h, tt = np.array(heights) - sim._centre0[1], np.array(times)
        per = [h[(tt > k * T) & (tt <= (k + 1) * T)].mean() for k in range(int(10.0 / T))]
        far = max(per, key=abs) / dx
        print(f"| {n} | {dx} | {'on' if mid else 'off'} | {worst_mean:.2%} / {worst_p99:.2%} | {far:+.3f} | {wall:.0f} |", flush=True)
