# still tank: the largest speed in each 2 s window, with where it was (distance from the nearer side wall, depth, in dx)
import sys; tree = sys.argv[1]; sys.path.insert(0, tree); sys.path.insert(0, tree + "/tools")
import numpy as np, taichi_slosh as ts, accuracy_bench as ab
from taichi_slosh.settings import parse_value
n, T = int(sys.argv[2]), float(sys.argv[3])
extra = {k: parse_value(v) for k, v in (a.split("=", 1) for a in sys.argv[4:])}
case = ts.apply_overrides(ab.PROBLEMS["still_water"](n)[0], settings=extra)
sim = ts.Simulation(case); dx = case.numerics.dx; U = np.sqrt(9.81 * case.fluid_blocks[0].height)
best = (0, None); out = []
while sim.t < T - 1e-9:
    sim.advance_to(min(T, sim.t + 0.05))
    x = sim.solver.fluid.x.to_numpy(); v = sim.solver.fluid.v.to_numpy() / U; sp = np.linalg.norm(v, axis=1); k = sp.argmax()
    if sp[k] > best[0]:
        W = x[:, 0].max() + x[:, 0].min()
        best = (sp[k], f"t {sim.t:.2f} wall {min(x[k,0], W - x[k,0]) / dx:.1f} depth {(x[:,1].max() - x[k,1]) / dx:.1f} v {v[k,0]:+.1e},{v[k,1]:+.1e}")
    if abs(sim.t / 2 - round(sim.t / 2)) < 1e-6:
        out.append(f"{sim.t:.0f} s: {best[0]:.1e} ({best[1]})"); best = (0, None)
print(f"n {n} {extra}:", *out, sep="\n  ", flush=True)
