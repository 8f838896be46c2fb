"""A registry case to its t_end with the default: the last state coloured by pressure, and the
pressure probes. python docs/bench/seventh_round/late_snapshot.py CASE (writes snap_CASE.png here)"""
import sys, os
sys.path[:0] = [os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..")]
import matplotlib; matplotlib.use("Agg"); import matplotlib.pyplot as plt
import taichi_slosh as ts
name = sys.argv[1]
case = ts.load_case(name); case.numerics.snapshot_interval = 0.0
sim = ts.Simulation(case); sim.run()
x, p = sim.positions(), sim.pressures()
fig, ax = plt.subplots(1, 2, figsize=(14, 4.5))
sc = ax[0].scatter(x[:, 0], x[:, 1], c=p, s=4, cmap="viridis"); fig.colorbar(sc, ax=ax[0]); ax[0].set_aspect("equal")
ax[0].set_title(f"{name} at t = {sim.t:.2f} s, pressure (Pa)")
for pr in case.probes:
    t, v = sim.probe(pr.name)
    if pr.kind == "pressure": ax[1].plot(t, v, lw=0.7, label=pr.name)
ax[1].legend(); ax[1].set_xlabel("t (s)")
fig.tight_layout(); fig.savefig(f"snap_{name}.png", dpi=80)
print(name, sim.density_consistency())
