import sys; root = sys.argv[1]; sys.path.insert(0, root); sys.path.insert(0, root + "/tests"); sys.path.insert(0, root + "/tools")
import numpy as np, math
import taichi_slosh as ts
from taichi_slosh.settings import apply_overrides
import accuracy_bench as ab
n = int(sys.argv[2]); B = float(sys.argv[3])
case, _ = ab.free_mode(n)
case.fluid_blocks[0].wave_amplitude = 0.0
case = apply_overrides(case, preset="low_dissipation", settings={"features.hyperviscosity": B})
case.fluid.viscosity = 0.0
sim = ts.Simulation(case)
sim.solver.fluid.rho.fill(1000.0)
dis = float(sys.argv[4]) if len(sys.argv) > 4 else 0.0
if dis:
    xx = sim.solver.fluid.x.to_numpy(); xx += np.random.default_rng(3).uniform(-dis, dis, xx.shape) * case.numerics.dx; sim.solver.fluid.x.from_numpy(xx); sim.refresh()
order = sim.solver.fluid.pid.to_numpy(); inv = np.argsort(order)
x = sim.solver.fluid.x.to_numpy()[inv]; m = sim.solver.fluid.mass.to_numpy()[inv]
L, H = 0.3, 0.12; k = math.pi / L
def acc(v):
    sim.solver.fluid.v.from_numpy(v[order]); sim.refresh()
    return sim.solver.fluid.acc.to_numpy()[inv]
rest = acc(np.zeros_like(x))
# first mode velocity: phi = cos(k x) cosh(k y) -> u = -k sin cosh, v = k cos sinh
u = np.column_stack([-np.sin(k * x[:, 0]) * np.cosh(k * x[:, 1]), np.cos(k * x[:, 0]) * np.sinh(k * x[:, 1])]) * 1e-2
a = acc(u) - rest
rate = -float((m[:, None] * u * a).sum()) / float((m[:, None] * u * u).sum())
# as nu: energy decays at 4 nu k^2 -> K rate = 2 * (amplitude rate); -P/(2K) = amplitude rate = 2 nu k^2
print(f"{root} n={n} B={B} disorder={dis}: filter's amplitude decay {rate:.4g}/s = nu {rate / (2 * k * k):.3g} m^2/s")
h = sim.solver.h
top = x[:, 1] > H - 2.6 * h
P = m[:, None] * u * a
print("  share of -P from surface rows", float(P[top].sum() / P.sum()), " walls", float(P[(~top) & ((x[:, 0] < 2.6 * h) | (x[:, 0] > L - 2.6 * h) | (x[:, 1] < 2.6 * h))].sum() / P.sum()))
