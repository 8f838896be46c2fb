import sys; sys.path.insert(0, sys.argv[1]); sys.path.insert(0, sys.argv[1] + "/tests")
import numpy as np, taichi_slosh as ts
import test_consistency as tc
form = sys.argv[2]
case = tc.hydrostatic_case(preset="consistent", dx=0.03, t_end=2.0, density_diffusion_form=form)
sim = ts.Simulation(case); c2 = sim.sound_speed**2; U = np.sqrt(9.81 * 0.3); dx = 0.03
for t in (0.5, 1.0, 1.5):
    sim.advance_to(t)
    x, v, rho, drho = (sim.solver.fluid.x.to_numpy(), sim.solver.fluid.v.to_numpy(), sim.solver.fluid.rho.to_numpy(),
                       sim.solver.fluid.drho.to_numpy())
    hydro = 1000.0 * (1 + 9.81 * (0.3 - x[:, 1]) / c2)
    d = np.minimum(x[:, 0], 0.6 - x[:, 0])
    for c in (0, 1):
        m = (d >= c * dx) & (d < (c + 1) * dx); o = np.argsort(-x[m, 1])
        print(f"{form} t {t} col {c} by depth (row: vy/U, (rho-hydro)/(rho0 gH/c2) %):",
              " ".join(f"{k}:{v[m,1][o][k]/U:+.1e},{(rho[m]-hydro[m])[o][k]/1000*c2/(9.81*0.3)*100:+.1f}" for k in range(0, m.sum(), 2)), flush=True)
