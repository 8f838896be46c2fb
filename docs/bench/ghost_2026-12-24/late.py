import sys; sys.path.insert(0, sys.argv[1])
import numpy as np, taichi_slosh as ts, matplotlib; matplotlib.use("Agg"); import matplotlib.pyplot as plt
from taichi_slosh.settings import apply_overrides
fig, axes = plt.subplots(1, 2, figsize=(14, 4))
for ax, (name, T) in zip(axes, (("surge_t13", 10.0), ("pitch", 3.0))):
    case = apply_overrides(ts.load_case(name), settings={"numerics.t_end": T, "numerics.snapshot_interval": 0.0})
    sim = ts.Simulation(case); sim.run()
    x = sim.solver.fluid.x.to_numpy(); p = sim.solver.fluid.p.to_numpy()
    sc = ax.scatter(x[:, 0], x[:, 1], c=p, s=3, cmap="viridis"); fig.colorbar(sc, ax=ax)
    ax.set_aspect("equal"); ax.set_title(f"{name} at {T} s ({case.features.label}), tank frame, p (Pa)")
    c = sim.density_consistency(); print(name, c, flush=True)
fig.tight_layout(); fig.savefig(sys.argv[2], dpi=90)
