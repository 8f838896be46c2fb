# the real scheme's hold on a row (or a column beside the left wall) sliding as a whole: shift a patch of it by
# +-delta along the row (the column), K = d a / d delta over its middle, in g / dx (negative: held).
# usage: [D=1e-2] stiffness.py TREE N T_SETTLE ROWS [k=v ...], ROWS e.g. 0,1,10,c0 (c0: the column beside the left wall)
import sys; tree = sys.argv[1]; sys.path.insert(0, tree); sys.path.insert(0, tree + "/tools")
import numpy as np, taichi_slosh as ts, accuracy_bench as ab
from taichi_slosh.settings import parse_value
n, T, rows = int(sys.argv[2]), float(sys.argv[3]), sys.argv[4].split(",")
extra = {k: parse_value(v) for k, v in (a.split("=", 1) for a in sys.argv[5:])}
case = ts.apply_overrides(ab.PROBLEMS["still_water"](n)[0], settings=extra)
sim = ts.Simulation(case); dx = case.numerics.dx; g = 9.81
if T > 0: sim.advance_to(T)
f = sim.solver.fluid
x0 = f.x.to_numpy(); v0 = f.v.to_numpy(); r0 = f.rho.to_numpy(); pid = f.pid.to_numpy()
L = x0[:, 0].max() + x0[:, 0].min()
ids = np.argsort(pid); assert (pid[ids] == np.arange(len(pid))).all()
V0, R0 = v0[ids], r0[ids]                   # by particle id
def acc(x):
    slots = f.pid.to_numpy()
    for k, a in (("x", x), ("v", V0), ("rho", R0)): getattr(f, k).from_numpy(a[slots])
    sim.refresh()
    srt = np.argsort(f.pid.to_numpy()); return f.acc.to_numpy()[srt]
X = x0[ids]
ybot = X[:, 1].min()
out = []
xl = X[:, 0].min(); H = X[:, 1].max() - ybot
for row in rows:
    if row.startswith("c"):   # a column beside the left wall, sliding vertically over the middle of the depth
        k = int(row[1:]); inrow = np.abs(X[:, 0] - (xl + k * dx)) < 0.5 * dx; ax = 1
        patch = inrow & (np.abs(X[:, 1] - ybot - H / 2) < 0.3 * H)
        mid = inrow & (np.abs(X[:, 1] - ybot - H / 2) < 0.3 * H - 4 * dx)
    else:
        k = int(row); inrow = np.abs(X[:, 1] - (ybot + k * dx)) < 0.5 * dx; ax = 0
        patch = inrow & (np.abs(X[:, 0] - L / 2) < 0.25 * L)
        mid = inrow & (np.abs(X[:, 0] - L / 2) < 0.25 * L - 4 * dx)
    d = float(__import__("os").environ.get("D", "1e-2")) * dx
    e = np.zeros(2); e[ax] = d
    ap = acc(X + np.where(patch[:, None], e, 0.0)); am = acc(X - np.where(patch[:, None], e, 0.0))
    K = ((ap - am)[mid, ax].mean() / (2 * d)) * dx / g
    out.append(f"{row}: K {K:+.4f} ({mid.sum()})")
print(f"n {n} t {T} {extra}: " + "; ".join(out), flush=True)
