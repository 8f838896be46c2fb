import sys; sys.path.insert(0, sys.argv[1]); sys.path.insert(0, sys.argv[1] + "/tests")
import numpy as np, taichi_slosh as ts
import test_consistency as tc
case = tc.hydrostatic_case(preset="consistent", dx=0.03, t_end=10.0)
sim = ts.Simulation(case); sim.run()
print(sys.argv[1], f"max|v| at 10 s {np.abs(sim.velocities()).max() / np.sqrt(9.81 * 0.3):.2e} sqrt(gH)")
