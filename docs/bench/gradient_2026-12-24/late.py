# late snapshot of surge_t13 at 10 s: the default (grad rho with M^-1) against density_gradient_correction=blended,
# coloured by the consistency sum_j m_j W_ij / (rho_i S) - 1 (grey: no full support)
import sys
sys.path.insert(0, "/work/main")
import taichi_slosh as ts
import matplotlib; matplotlib.use("Agg"); import matplotlib.pyplot as plt
fig, axes = plt.subplots(1, 2, figsize=(14, 4.4))
for ax, correction in zip(axes, ("inverse", "blended")):
    case = ts.apply_overrides(ts.load_case("surge_t13"), settings={"numerics.snapshot_interval": 0.0,
                                                                   "features.density_gradient_correction": correction})
    sim = ts.Simulation(case); sim.run()
    x = sim.solver.fluid.x.to_numpy()
    err, full = sim.diagnostics.density_consistency()
    c = sim.density_consistency()
    ax.scatter(x[~full, 0], x[~full, 1], c="0.8", s=3)
    sc = ax.scatter(x[full, 0], x[full, 1], c=100 * err[full], s=3, cmap="coolwarm", vmin=-3, vmax=3)
    ax.set_aspect("equal"); ax.set_xlim(0, case.tank.length); ax.set_ylim(0, 0.8)
    ax.set_title(f"surge_t13, t = 10 s, grad rho {correction}{' (default)' if correction == 'inverse' else ''}: "
                 f"signed {c['signed_mean']:+.2%}, p99 {c['p99']:.2%}", fontsize=9)
fig.colorbar(sc, ax=axes.ravel().tolist(), label="sum m W / (rho S) - 1 (%)")
fig.savefig(sys.argv[1], dpi=70)
