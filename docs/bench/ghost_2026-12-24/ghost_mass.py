# the still tank's slide with the ghosts' masses at their rest density (m_b = rho_b(0) x area) instead of rho0 x area
import sys; sys.path.insert(0, sys.argv[1]); sys.path.insert(0, sys.argv[1] + "/tests")
import numpy as np, taichi_slosh as ts
import test_consistency as tc
fix = sys.argv[2] == "fix"; extra = dict(a.split("=", 1) for a in sys.argv[3:])
case = tc.hydrostatic_case(preset="consistent", dx=float(extra.pop("dx", 0.03)), t_end=float(extra.pop("T", 2.0)), **extra)
sim = ts.Simulation(case)
if fix:
    sim.refresh(); w = sim.solver.walls
    w.mass.from_numpy(w.mass.to_numpy() * w.rho.to_numpy() / 1000.0)
    sim.refresh()
U = np.sqrt(9.81 * 0.3); dx = case.numerics.dx; speeds = []; mx = 0; T = case.numerics.t_end
sim.advance_to(T - 1.0)
while sim.t < T - 1e-9:
    sim.advance_to(min(T, sim.t + 0.05))
    x, v = sim.solver.fluid.x.to_numpy(), sim.solver.fluid.v.to_numpy()
    beside = np.minimum(x[:, 0], case.tank.length - x[:, 0]) < dx
    speeds.append(v[beside, 1].mean()); mx = max(mx, np.linalg.norm(v, axis=1).max())
print(sys.argv[2:], f"slide over the last second {abs(np.mean(speeds))/U:.2e}, largest {mx/U:.2e}", flush=True)
