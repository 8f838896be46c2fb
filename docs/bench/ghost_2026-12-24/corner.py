import sys; sys.path.insert(0, sys.argv[1]); sys.path.insert(0, sys.argv[1] + "/tests")
import numpy as np, taichi_slosh as ts
import test_consistency as tc
case = tc.hydrostatic_case(preset="consistent", dx=0.015, t_end=0.01, density_diffusion_form="dynamic")
sim = ts.Simulation(case)
drho = tc._rates_on_a_linear_density(sim, 1.0)
x = sim.solver.fluid.x.to_numpy(); top = x[:, 1].max(); L = sim.case.tank.length; h = sim.solver.h
top_rows = x[:, 1] > top - 2 * h
corner = top_rows & ((x[:, 0] < 4.5 * h) | (x[:, 0] > L - 4.5 * h))
wall = (~top_rows) & ((x[:, 0] < 4.5 * h) | (x[:, 0] > L - 4.5 * h)) & (x[:, 1] > 4.5 * h)
bottom = x[:, 1] < 4.5 * h
print(f"corners {np.abs(drho[corner]).max():.2e}  side walls {np.abs(drho[wall]).max():.2e}  bottom {np.abs(drho[bottom]).max():.2e}  all {np.abs(drho).max():.2e}")
o = np.argsort(-np.abs(drho))[:6]
print(" ".join(f"({x[k,0]/0.015:.1f},{(top-x[k,1])/0.015:.1f} dx below top: {drho[k]:+.1e})" for k in o))
