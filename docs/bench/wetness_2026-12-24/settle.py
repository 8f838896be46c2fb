"""Still tank from a settled start: the velocities zeroed every `every` s for S s (kinetic
damping), then run free for T s; the largest speed over each 2 s after the settle."""
import sys; sys.path.insert(0, sys.argv[1]); sys.path.insert(0, sys.argv[1] + "/tools")
import numpy as np, taichi_slosh as ts
from taichi_slosh.settings import parse_value
import accuracy_bench as ab
n = int(sys.argv[2]); S = float(sys.argv[3]); T = float(sys.argv[4]); every = float(sys.argv[5])
extra = {k: parse_value(v) for k, v in (a.split("=", 1) for a in sys.argv[6:])}
case, _ = ab.PROBLEMS["still_water"](n)
case = ts.apply_overrides(case, settings=extra)
import os
if os.environ.get("TANK_H"): case.tank.height = float(os.environ["TANK_H"])
sim = ts.Simulation(case); U = np.sqrt(9.81 * case.fluid_blocks[0].height)
v = sim.solver.fluid.v
while sim.t < S - 1e-9:
    sim.advance_to(min(S, sim.t + every))
    if abs(sim.t - round(sim.t)) < 1e-6: print(f"settle t {sim.t:.0f} max v before zeroing {np.linalg.norm(v.to_numpy(), axis=1).max() / U:.2e}", flush=True)
    if abs(sim.t - round(sim.t)) < 1e-6 and round(sim.t) % 5 == 0:
        vv = v.to_numpy(); xx = sim.solver.fluid.x.to_numpy(); sp = np.linalg.norm(vv, axis=1); o = np.argsort(-sp)[:8]
        dx = case.numerics.dx
        for k in o: print(f"   x/dx {xx[k,0]/dx:6.2f} y/dx {xx[k,1]/dx:6.2f} v/U {vv[k,0]/U:+.1e} {vv[k,1]/U:+.1e}")
    v.fill(0.0)
t0 = sim.t; row = []; overall = 0.0
for t in np.arange(2, T + 0.01, 2):
    mx = 0
    while sim.t < t0 + t - 1e-9:
        sim.advance_to(min(t0 + t, sim.t + 0.05))
        mx = max(mx, np.linalg.norm(v.to_numpy(), axis=1).max() / U)
    row.append(f"{t:.0f}: {mx:.1e}")
    if t > 10: overall = max(overall, mx)
print(f"n {n} settle {S} s every {every} {extra}: max over 10-{T:.0f} s after {overall:.2e} |", " ".join(row), flush=True)
