"""The free mode (or the still tank, AMP_MM = 0) from a hexagonal start instead of the square
one: columns sx = dx (sqrt(3)/2)^(1/2) apart, rows dx^2 / sx apart in each, every other column
offset by half a row (its end particles carry 1.5 masses, so no volume is lost), compressed as
geometry.place_fluid does. Prints each 5 periods' decay (as amp_decay.py), the bulk's
nearest-neighbour spread and max |v|. usage: [TREE=..] hex_start.py N AMP_MM PERIODS [square]"""
import math, os, sys
sys.path.insert(0, os.environ.get("TREE", "/work/main"))
import numpy as np
import taichi_slosh as ts
from taichi_slosh.settings import Case, FluidBlock, Numerics, Probe, Tank
from taichi_slosh.solver import geometry
from taichi_slosh.theory import natural_frequency

n, amp, periods = int(sys.argv[1]), float(sys.argv[2]) / 1000, int(sys.argv[3])
square = len(sys.argv) > 4 and sys.argv[4] == "square"
L, h = 0.3, 0.12
T, k = 2 * math.pi / natural_frequency(L, h), math.pi / L
dx = h / n


def place_fluid_hex(case, sound_speed=None):
    rho0, g = case.fluid.density, case.fluid.gravity
    block = case.fluid_blocks[0]
    nx, sx = geometry.spacing(L, dx * (math.sqrt(3) / 2) ** 0.5)
    xs = (np.arange(nx) + 0.5) * sx
    tops = block.height + block.wave_amplitude * np.cos(math.pi * xs / L)
    pos, mass, depth = [], [], []
    for i, (x, top) in enumerate(zip(xs, tops)):
        rows, sy = geometry.spacing(top, dx * dx / sx)
        if i % 2 == 0:
            ys, m = (np.arange(rows) + 0.5) * sy, np.full(rows, rho0 * sx * sy)
        else:
            ys, m = (np.arange(rows - 1) + 1.0) * sy, np.full(rows - 1, rho0 * sx * sy)
            m[0] *= 1.5
            m[-1] *= 1.5
        d = top - ys
        y = geometry.compressed_height(top, d, g, sound_speed) if sound_speed is not None else ys
        pos.append(np.column_stack([np.full(len(ys), x), y]))
        mass.append(m)
        depth.append(d)
    return geometry.FluidLayout(np.concatenate(pos), np.concatenate(mass), np.concatenate(depth))


if not square:
    geometry.place_fluid = place_fluid_hex
case = Case(name="free_mode", tank=Tank(L, 0.25), fluid_blocks=[FluidBlock(height=h, wave_amplitude=amp)],
            probes=[Probe("gauge", "wave_gauge", L / 4)],
            numerics=Numerics(dx=dx, t_end=periods * T, probe_interval=0.005, snapshot_interval=0.0))
sim = ts.Simulation(case)
print(f"n={n} A={amp*1000:g} mm, {'square' if square else 'hexagonal'} start, {sim.solver.fluid.n} particles")


def order():
    x = sim.positions()
    d = np.sqrt(((x[:, None, :] - x[None, :, :]) ** 2).sum(-1))
    np.fill_diagonal(d, np.inf)
    nearest = d.min(1)
    inner = (x[:, 0] > 3 * dx) & (x[:, 0] < L - 3 * dx) & (x[:, 1] > 3 * dx) & (x[:, 1] < h - 3 * dx - 0.01)
    return nearest[inner].std() / nearest[inner].mean()


print(f"  0 periods: nearest-neighbour spread {order():.4f} of the mean")
for p in range(5, periods + 1, 5):
    sim.advance_to(p * T)
    t, e = sim.probe("gauge")
    amps = np.array([0.5 * np.ptp(e[(t >= q * T) & (t < (q + 1) * T)]) for q in range(p - 5, p)])
    rate = -np.polyfit((np.arange(p - 5, p) + 0.5) * T, np.log(np.maximum(amps, 1e-12)), 1)[0] if amp > 0 else float("nan")
    print(f"  {p:2d} periods: amplitude at L/4 {amps[0]*1000:.3f} -> {amps[-1]*1000:.3f} mm, decay {rate:.4f}/s; "
          f"spread {order():.4f}; max |v| {np.linalg.norm(sim.velocities(), axis=1).max() / math.sqrt(9.81 * h):.2e} sqrt(g h)")
