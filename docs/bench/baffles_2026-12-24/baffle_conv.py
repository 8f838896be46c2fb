"""baffle_conv.py CASE DX OUT.npz: a registry baffle case at DX to its t_end: centre of mass,
consistency and probes (ROOT = the tree; EDGE_SUMMATION = a value for features.edge_summation,
else the preset's)."""
import sys, os, time
sys.path.insert(0, os.environ.get("ROOT", "/work/main"))
import numpy as np
import taichi_slosh as ts
name, dx, out = sys.argv[1], float(sys.argv[2]), sys.argv[3]
edge = {"features.edge_summation": float(os.environ["EDGE_SUMMATION"])} if "EDGE_SUMMATION" in os.environ else {}
case = ts.apply_overrides(ts.load_case(name), settings=dict(dx=dx, snapshot_interval=0.0, **edge))
sim = ts.Simulation(case)
T, period = case.numerics.t_end, case.motion.surge.period
y0 = sim.centre_of_mass()[1]
ts_, com, cmean, cp99 = [], [], [], []
t0 = time.time()
for t in np.arange(0.1, T + 1e-9, 0.1):
    sim.advance_to(float(t))
    ts_.append(t); com.append(sim.centre_of_mass()[1] - y0)
    if abs(t - round(t)) < 1e-9:
        c = sim.density_consistency(); cmean.append(c["mean"]); cp99.append(c["p99"])
wall = time.time() - t0
ts_, com = np.array(ts_), np.array(com)
last = ts_ > T - period - 1e-9
gt, g = sim.probe("gauge"); pt, p = sim.probe("left_wall")
np.savez(out, t=ts_, com=com, cmean=cmean, cp99=cp99, gt=gt, g=g, pt=pt, p=p, wall=wall, dx=dx,
         n=sim.solver.fluid.n, steps=sim.steps)
print(f"{name} dx={dx}: {sim.solver.fluid.n} particles, {sim.steps} steps, {wall:.0f} s; centre of mass over the last period "
      f"{1000*com[last].mean():+.2f} mm = {com[last].mean()/dx:+.3f} dx; consistency mean/p99 at the end {cmean[-1]:.4f}/{cp99[-1]:.4f}, "
      f"worst p99 {max(cp99):.4f}", flush=True)
