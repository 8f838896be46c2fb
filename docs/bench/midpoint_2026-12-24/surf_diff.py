import sys; sys.path.insert(0, "/work/main/tests"); sys.path.insert(0, "/work/main")
import numpy as np, taichi_slosh as ts
from helpers import hydrostatic_case
for correction in ("inverse", "blended"):
    case = hydrostatic_case(preset="consistent", dx=0.015, t_end=0.01, density_gradient_correction=correction)
    sim = ts.Simulation(case)
    x = sim.solver.fluid.x.to_numpy()
    slope = 3 * 1000.0 * 9.81 / sim.sound_speed**2
    sim.solver.fluid.rho.from_numpy(1000.0 + slope * (0.3 - x[:, 1])); sim.solver.fluid.v.fill(0.0); sim.refresh()
    drho = sim.solver.fluid.drho.to_numpy(); top = x[:, 1].max(); L = case.tank.length
    surface = (x[:, 1] > top - 2 * sim.solver.h) & (x[:, 0] > 4.5 * sim.solver.h) & (x[:, 0] < L - 4.5 * sim.solver.h)
    scale = case.features.density_diffusion * sim.solver.h * sim.sound_speed * slope / sim.solver.h
    print(correction, surface.sum(), "worst", np.abs(drho[surface]).max() / scale, "mean signed (rows under the surface, y < top - dx)", (drho[surface & (x[:,1] < top - 0.5*case.numerics.dx)]).mean() / scale)
