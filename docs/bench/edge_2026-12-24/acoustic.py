# each 0.05 s: RMS of zeta drho (Pa) in the bulk and in the top 3 dx of the fill above the baffle region
import sys, os
sys.path.insert(0, os.environ.get("ROOT", "/work/main"))
import numpy as np, taichi_slosh as ts
t_end = float(sys.argv[1]); sets = {k: float(v) for k, v in (kv.split("=") for kv in sys.argv[2:])}
case = ts.apply_overrides(ts.load_case("baffle_d40"), settings=dict(sets, snapshot_interval=0.0))
sim = ts.Simulation(case); so = sim.solver; fl = so.fluid; zeta = so.rates.zeta; dx = case.numerics.dx
rows = []
for t in np.arange(0.05, t_end + 1e-9, 0.05):
    sim.advance_to(t)
    x = fl.x.to_numpy(); q = zeta * (fl.compression_rate.to_numpy() if os.environ.get("Q") == "c" else fl.drho.to_numpy())
    bulk = (x[:, 1] < 0.3) & (x[:, 0] > 0.1) & (x[:, 0] < 1.63)
    edge = np.linalg.norm(x - np.array([0.865, 0.4]), axis=1) < 0.06
    top = (x[:, 1] > 0.5) & (np.abs(x[:, 0] - 0.865) < 0.25)
    rows.append((np.sqrt((q[bulk]**2).mean()), np.sqrt((q[edge]**2).mean()) if edge.any() else 0, np.sqrt((q[top]**2).mean()), np.abs(q[top]).max()))
r = np.array(rows)
for lo, hi in ((0, 1), (1, 3), (3, 6), (6, 10)):
    m = slice(int(lo / 0.05), int(hi / 0.05))
    print(f"{lo}-{hi} s: zeta drho RMS bulk {np.median(r[m,0]):.0f} Pa, near edge {np.median(r[m,1]):.0f}, top over baffle {np.median(r[m,2]):.0f}, top max {r[m,3].max():.0f}")
