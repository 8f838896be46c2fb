"""Twin runs of pitch_pressure_4deg at dx = 0.04: the term's torque on fluid turning with the tank and on fluid at rest in the inertial frame."""
import os, sys, numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tests"))
import taichi_slosh as ts
from taichi_slosh.settings import apply_overrides
from test_consistency import _by_particle as by_pid, _acceleration_for as acc


sims = {}
for beta in (0.0, 0.01):
    case = ts.load_case("pitch_pressure_4deg")
    case = apply_overrides(case, settings=dict(dx=0.04, vorticity_viscosity=beta))
    sims[beta] = ts.Simulation(case)
sim = sims[0.01]
x = by_pid(sim, sim.solver.fluid.x); m = by_pid(sim, sim.solver.fluid.mass)
c = np.array(sim.case.motion.centre)
from taichi_slosh.solver.frame import frame_at
W = frame_at(sim.case, sim.t)[2]
print("theta'", W, "t", sim.t)
r = x - c
rest_inertial = -W * np.column_stack([-r[:, 1], r[:, 0]])
for name, v in (("co-rotating", np.zeros_like(x)), ("inertial rest", rest_inertial)):
    d = acc(sims[0.01], v) - acc(sims[0.0], v)
    torque = (m * (r[:, 0] * d[:, 1] - r[:, 1] * d[:, 0])).sum()
    print(name, "torque", torque, "max |da|", np.abs(d).max())
