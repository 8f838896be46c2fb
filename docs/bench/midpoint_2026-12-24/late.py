# late snapshots, the default (midpoint continuity) against midpoint_continuity=off, coloured by the
# consistency sum_j m_j W_ij / (rho_i S) - 1 (grey: no full support): surge_t13 at 10 s, pitch at 20 s
import sys
sys.path.insert(0, "/work/main")
import numpy as np, taichi_slosh as ts
import matplotlib; matplotlib.use("Agg"); import matplotlib.pyplot as plt
fig, axes = plt.subplots(2, 2, figsize=(14, 7), gridspec_kw={"height_ratios": [2.2, 1]})
for row, (name, t_end) in enumerate((("surge_t13", 10.0), ("pitch", 20.0))):
    for col, mid in enumerate((True, False)):
        case = ts.apply_overrides(ts.load_case(name), settings={"numerics.snapshot_interval": 0.0, "numerics.t_end": t_end,
                                                               "features.midpoint_continuity": mid})
        sim = ts.Simulation(case); sim.run()
        x = sim.solver.fluid.x.to_numpy()
        err, full = sim.diagnostics.density_consistency()
        c = sim.density_consistency()
        ax = axes[row, col]
        ax.scatter(x[~full, 0], x[~full, 1], c="0.8", s=3)
        sc = ax.scatter(x[full, 0], x[full, 1], c=100 * err[full], s=3, cmap="coolwarm", vmin=-10, vmax=10)
        ax.set_aspect("equal"); ax.set_xlim(0, case.tank.length); ax.set_ylim(0, case.tank.height)
        ax.set_title(f"{name}, t = {t_end:g} s, {'midpoint (default)' if mid else 'end of step'}: "
                     f"signed {c['signed_mean']:+.2%}, p99 {c['p99']:.2%}", fontsize=9)
fig.colorbar(sc, ax=axes.ravel().tolist(), label="sum m W / (rho S) - 1 (%)")
fig.savefig(sys.argv[1], dpi=70)
