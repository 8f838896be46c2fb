"""The registry's `pitch` to its t_end with and without the smoothed correction: the density consistency's
p99 (%) every 0.25 s. usage: pitch_consistency.py"""
import taichi_slosh as ts
for sm in (True, False):
    case = ts.apply_overrides(ts.load_case("pitch"), settings={"features.smoothed_correction": sm, "numerics.snapshot_interval": 0.0})
    sim = ts.Simulation(case); out = []
    while sim.t < case.numerics.t_end - 1e-9:
        sim.advance_to(min(case.numerics.t_end, sim.t + 0.25))
        s = sim.density_consistency()
        out.append(f"{sim.t:.2f}:{100*s['p99']:.1f}")
    print("smoothed", sm, " ".join(out), flush=True)
