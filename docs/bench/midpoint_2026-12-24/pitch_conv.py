import sys, time
sys.path.insert(0, sys.argv[1])
import taichi_slosh as ts
from taichi_slosh.settings import apply_overrides
t_end = float(sys.argv[2])
print("| dx (mm) | continuity | signed mean at 5 s / 10 s | mean at 10 s | p99 at 10 s | steps | wall time (s) |")
print("|---|---|---|---|---|---|---|")
for dx in (0.005, 0.004, 0.003):
    for mid in (True, False):
        case = apply_overrides(ts.load_case("pitch"), settings={"features.midpoint_continuity": mid, "numerics.dx": dx,
                                                                "numerics.snapshot_interval": 0.0})
        sim = ts.Simulation(case)
        t0 = time.perf_counter()
        out = []
        try:
            for t in (t_end / 2, t_end):
                sim.advance_to(t)
                out.append(sim.density_consistency())
            w = time.perf_counter() - t0
            a, b = out
            print(f"| {1000*dx:g} | {'midpoint' if mid else 'end'} | {a['signed_mean']:+.2%} / {b['signed_mean']:+.2%} | {b['mean']:.2%} | {b['p99']:.2%} | {sim.steps} | {w:.0f} |", flush=True)
        except Exception as e:
            print(f"| {1000*dx:g} | {'midpoint' if mid else 'end'} | failed at {sim.t:.2f} s: {e} |", flush=True)
