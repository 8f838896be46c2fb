import sys; sys.path.insert(0, sys.argv[1]); sys.path.insert(0, sys.argv[1] + "/tests")
import numpy as np, taichi_slosh as ts
import test_consistency as tc
for g in sys.argv[2:]:
    case = tc.hydrostatic_case(preset="consistent", dx=0.03, t_end=2.0, ghost_correction=g)
    sim = ts.Simulation(case); sim.advance_to(1.0); speeds = []; mx = 0
    while sim.t < 2.0 - 1e-9:
        sim.advance_to(min(2.0, sim.t + 0.05))
        x, v = sim.solver.fluid.x.to_numpy(), sim.solver.fluid.v.to_numpy()
        beside = np.minimum(x[:, 0], case.tank.length - x[:, 0]) < case.numerics.dx
        speeds.append(v[beside, 1].mean()); mx = max(mx, np.linalg.norm(v, axis=1).max())
    U = np.sqrt(9.81 * 0.3)
    print(g, f"slide {abs(np.mean(speeds))/U:.2e} largest {mx/U:.2e}", flush=True)
