# late snapshot (10 s) of the two baffle cases, default against edge_summation=0, coloured by pressure
import sys, os
sys.path.insert(0, "/work/main")
import numpy as np, taichi_slosh as ts
import matplotlib; matplotlib.use("Agg"); import matplotlib.pyplot as plt
fig, axes = plt.subplots(2, 2, figsize=(14, 8))
for row, name in enumerate(("baffle_d30", "baffle_d40")):
    for col, a in enumerate((None, 0.0)):
        sets = {"snapshot_interval": 0.0}
        if a is not None:
            sets["features.edge_summation"] = a
        case = ts.apply_overrides(ts.load_case(name), settings=sets)
        sim = ts.Simulation(case); sim.run()
        x = sim.solver.fluid.x.to_numpy(); p = sim.solver.fluid.p.to_numpy()
        ax = axes[row, col]
        sc = ax.scatter(x[:, 0], x[:, 1], c=p, s=4, cmap="viridis", vmin=0, vmax=6500)
        b = case.baffles[0]; ax.plot([b.x, b.x], [0, b.height], "r-", lw=2)
        ax.set_aspect("equal"); ax.set_xlim(0, 1.73); ax.set_ylim(0, 0.8)
        ax.set_title(f"{name} t = 10 s, {'default (edge_summation 0.005)' if a is None else 'edge_summation 0'}; p {p.min():.0f}..{p.max():.0f} Pa")
fig.colorbar(sc, ax=axes.ravel().tolist(), label="p (Pa)")
fig.savefig(sys.argv[1], dpi=70)
