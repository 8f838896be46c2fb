import sys, os, time
sys.path.insert(0, os.environ.get("ROOT", "/work/main"))
import numpy as np, taichi_slosh as ts
import matplotlib; matplotlib.use("Agg"); import matplotlib.pyplot as plt
case = ts.apply_overrides(ts.load_case("pitch"), settings={"t_end": 20.0, "snapshot_interval": 0.0})
sim = ts.Simulation(case); y0 = sim.centre_of_mass()[1]; dx = case.numerics.dx
shots = {3.0: None, 10.0: None, 20.0: None}; rows = []
for t in np.arange(1.0, 20.0001, 1.0):
    sim.advance_to(float(t)); c = sim.density_consistency()
    err, full = sim.diagnostics.density_consistency()
    rows.append((t, c["mean"], c["p99"], full.mean(), (sim.centre_of_mass()[1] - y0) / dx, np.mean(err[full])))
    print(f"t={t:4.1f} consistency {100*c['mean']:.2f}% / {100*c['p99']:.1f}%  full support {100*full.mean():.0f}% of particles  signed mean {100*np.mean(err[full]):+.2f}%  com {rows[-1][4]:+.2f} dx", flush=True)
    if t in shots:
        shots[t] = (sim.solver.fluid.x.to_numpy(), err, full)
fig, axes = plt.subplots(3, 1, figsize=(10, 7))
for ax, (t, (x, err, full)) in zip(axes, shots.items()):
    sc = ax.scatter(x[:, 0], x[:, 1], c=np.where(full, err, np.nan), s=3, cmap="coolwarm", vmin=-0.3, vmax=0.3)
    ax.set_aspect("equal"); ax.set_xlim(0, 0.64); ax.set_ylim(0, 0.14); ax.set_title(f"pitch, t = {t} s: consistency error (grey: not full support)")
fig.colorbar(sc, ax=axes.ravel().tolist()); fig.savefig(os.environ.get("PNG", "/tmp/exp/pitch_long.png"), dpi=70)
