# still tank: in each 2 s window the largest speed (sqrt(g H)) with where it was (distance from the nearer side
# wall, depth under the top, in dx), and the largest speed of each region at the window's end: the bottom row,
# the columns beside the side walls, the surface's top two rows, the rest; the state at the largest speed
# after 10 s goes to OUT.npz. usage: trace_regions.py TREE N T OUT [k=v ...]
import sys; tree = sys.argv[1]; sys.path.insert(0, tree); sys.path.insert(0, tree + "/tools")
import numpy as np, taichi_slosh as ts, accuracy_bench as ab
from taichi_slosh.settings import parse_value
n, T, out_file = int(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
extra = {k: parse_value(v) for k, v in (a.split("=", 1) for a in sys.argv[5:])}
case = ts.apply_overrides(ab.PROBLEMS["still_water"](n)[0], settings=extra)
sim = ts.Simulation(case); dx = case.numerics.dx; U = np.sqrt(9.81 * case.fluid_blocks[0].height)
best, late, lines = (0, None), 0.0, []
while sim.t < T - 1e-9:
    sim.advance_to(min(T, sim.t + 0.05))
    x, v = sim.positions(), sim.velocities() / U
    sp = np.linalg.norm(v, axis=1); k = sp.argmax()
    W = x[:, 0].max() + x[:, 0].min()
    wall = np.minimum(x[:, 0], W - x[:, 0]) / dx; depth = (x[:, 1].max() - x[:, 1]) / dx
    if sp[k] > best[0]:
        best = (sp[k], f"t {sim.t:.2f} wall {wall[k]:.1f} depth {depth[k]:.1f} v {v[k,0]:+.1e},{v[k,1]:+.1e}")
    if sim.t > 10 - 1e-9 and sp[k] > late:
        late = sp[k]; np.savez(out_file, t=sim.t, x=x, v=v, dx=dx)
    if abs(sim.t / 2 - round(sim.t / 2)) < 1e-6:
        bottom = x[:, 1] < x[:, 1].min() + 0.5 * dx
        side = (wall < 1.0) & ~bottom
        top = (depth < 1.5) & ~side
        rest = ~(bottom | side | top)
        regions = " ".join(f"{name} {sp[r].max():.1e}" for name, r in (("bottom", bottom), ("side", side), ("top", top), ("rest", rest)))
        lines.append(f"{sim.t:.0f} s: {best[0]:.1e} ({best[1]}); at {sim.t:.0f} s: {regions}"); best = (0, None)
print(f"n {n} {extra}:", *lines, sep="\n  ", flush=True)
