"""The vorticity viscosity on the uniform lattice: a shear u = U sin(k y) against -nu k^2 u, a potential flow against it (printed, for the thirty-second round)."""
import os, sys, numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tests"))
import taichi_slosh as ts
from helpers import hydrostatic_case
from test_consistency import uniform_lattice, _by_particle as by_pid, _acceleration_for as acc


res = {}
for beta in (0.0, 0.01):
    case = hydrostatic_case(preset="consistent", dx=0.02, t_end=0.01, bulk_viscosity=0.0, vorticity_viscosity=beta)
    case.fluid.viscosity = 0.0
    sim = ts.Simulation(case); uniform_lattice(sim)
    x = by_pid(sim, sim.solver.fluid.x)
    k = 2*np.pi/0.2
    shear = np.column_stack([0.01*np.sin(k*x[:,1]), np.zeros(len(x))])
    phi_k = np.pi/0.6
    pot = 0.01*np.column_stack([-np.sin(phi_k*x[:,0])*np.cosh(phi_k*x[:,1]), np.cos(phi_k*x[:,0])*np.sinh(phi_k*x[:,1])])
    a0 = acc(sim, np.zeros_like(shear))
    res[beta] = (x, acc(sim, shear)-a0, acc(sim, pot)-a0, shear, pot, case)
x, a_s0, a_p0, shear, pot, case = res[0.0]
_, a_s1, a_p1, _, _, case1 = res[0.01]
h = case1.h_factor*case1.numerics.dx

print("h", h)
d_s = a_s1 - a_s0; d_p = a_p1 - a_p0
ys = x[:,1]; xs = x[:,0]
inner = (xs > 0.1) & (xs < 0.5) & (ys > 0.06) & (ys < 0.2)
k = 2*np.pi/0.2
# expected -nu k^2 u
ratio = d_s[inner,0] / (-k**2*shear[inner,0] + 1e-30)
sel = np.abs(shear[inner,0]) > 0.005
print("shear: nu_eff from a/(-k^2 u), median", np.median(ratio[sel]), "spread", np.percentile(ratio[sel],[10,90]))
print("shear a_y max", np.abs(d_s[inner,1]).max(), "a_x max", np.abs(d_s[inner,0]).max())
print("potential: |a| inner max", np.abs(d_p[inner]).max(), " all max", np.abs(d_p).max(), "u scale", np.abs(pot).max())
