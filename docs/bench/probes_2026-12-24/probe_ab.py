import sys, time, numpy as np
sys.path.insert(0, sys.argv[1])
from taichi_slosh.registry import load_case
from taichi_slosh.simulation import Simulation
name, t_end = sys.argv[2], float(sys.argv[3])
out = {}
for mode in ("host", "device"):
    case = load_case(name)
    case.numerics.t_end = t_end
    sim = Simulation(case)
    if mode == "host":
        sim.listeners.append(lambda s, e: None)   # reads_state_on_probe defaults to True
    launches = [0]
    t0 = time.perf_counter()
    sim.advance_to(t_end, progress=lambda s: launches.__setitem__(0, launches[0] + 1))
    wall = time.perf_counter() - t0
    out[mode] = ({k: (np.array(v[0]), np.array(v[1])) for k, v in sim.series.items()}, sim.solver.fluid.x.to_numpy(), sim.steps, wall, launches[0])
    print(mode, "steps", sim.steps, "launches", launches[0], "wall %.2f" % wall, "samples", {k: len(v[0]) for k, v in sim.series.items()})
h, d = out["host"], out["device"]
print("steps equal", h[2] == d[2], "x max diff", np.abs(h[1] - d[1]).max())
for k in h[0]:
    th, vh = h[0][k]; td, vd = d[0][k]
    print(k, "n", len(th), len(td), "t diff", np.abs(th - td).max() if len(th) == len(td) else "len!", "v diff", np.abs(vh - vd).max() if len(vh) == len(vd) else "-", "range", vh.min(), vh.max())
