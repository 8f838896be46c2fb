"""A box vortex psi = A sin(pi x / L) sin(pi y / H) in the still tank: its kinetic energy
decays at 2 nu (kx^2 + ky^2) under a viscosity nu."""
import os, sys, numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tests"))
import taichi_slosh as ts
from helpers import hydrostatic_case

dx = float(sys.argv[1]) if len(sys.argv) > 1 else 0.03
for beta in (0.0, 0.01):
    case = hydrostatic_case(preset="consistent", dx=dx, t_end=0.6, vorticity_viscosity=beta)
    case.fluid.viscosity = 0.0
    sim = ts.Simulation(case)
    sim.advance_to(0.1)
    x = sim.solver.fluid.x.to_numpy()
    L, H = 0.6, 0.3
    A = 0.002
    u = A * np.pi / H * np.sin(np.pi * x[:, 0] / L) * np.cos(np.pi * x[:, 1] / H)
    v = -A * np.pi / L * np.cos(np.pi * x[:, 0] / L) * np.sin(np.pi * x[:, 1] / H)
    base = sim.solver.fluid.v.to_numpy()
    sim.solver.fluid.v.from_numpy(base + np.column_stack([u, v]))
    sim.refresh()
    t0 = sim.t
    ts_, ke = [], []
    for k in range(11):
        sim.advance_to(t0 + 0.05 * k)
        ts_.append(sim.t - t0); ke.append(sim.energy()["kinetic"])
    ts_, ke = np.array(ts_), np.array(ke)
    rate = -np.polyfit(ts_, np.log(ke), 1)[0]
    nu = beta * case.h_factor * dx * sim.sound_speed
    k2 = np.pi**2 * (1 / L**2 + 1 / H**2)
    print(f"dx {dx} beta {beta}: KE {ke[0]:.3e} -> {ke[-1]:.3e}, rate {rate:.3f}/s, 2 nu k^2 {2*nu*k2:.3f}/s (nu {nu:.2e})")
