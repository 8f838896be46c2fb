"""Fluid physics of the improved SPH, one ti.func each, named after what they compute
(the equation of state is in eos.py, the wall's repulsion in walls.py).

Pair terms take particle i's and neighbour j's values and return i's share; `grad_w` is
grad_i W_ij, `grad_c` the gradient actually used for the term (L_i grad_i W_ij with KGC).
They take 1/rho (`inverse_rho_i`, kept per particle) and the viscosities' shared reciprocal
`viscous_reciprocal` rather than divide per pair: on these CPUs a pair's divisions cost as much
as the rest of its arithmetic. Equation numbers are those of Shao et al. (2012).
"""
import taichi as ti

from .. import eos
from .kernel import DIM, softened_square

# the equation of state, compiled from its one (numpy-shared) definition
gauge_pressure = ti.func(eos.gauge_pressure)
density_of_pressure = ti.func(eos.density_of_pressure)


@ti.func
def continuity_rate(m_j, v_ij, grad_c):
    """Eq. (5): m_j v_ij . grad_i W_ij."""
    return m_j * v_ij.dot(grad_c)


@ti.func
def midpoint_continuity(m_j, half_dt, hessian_form):
    """Eq. (5)'s rate moved from the step's end, where the pass takes it, to its midpoint:
    -(dt/2) m_j v_ij.(grad grad W_ij) v_ij, so that dt drho is the change of sum_j m_j W_ij over
    the step to O(dt^3). At the end alone it runs ahead of the positions by (dt/2) rho
    [(div v)^2 + grad v : grad v^T] a unit time, which never cancels (positive in a wave's strain):
    -1%/s in the density consistency of the registry's `pitch` (docs/benchmarks.md, "Eighteenth round")."""
    return -half_dt * m_j * hessian_form


@ti.func
def pressure_acceleration(m_j, p_i, inverse_rho_i, p_j, inverse_rho_j, grad_c):
    """Eq. (6), first term: -m_j (p_i / rho_i^2 + p_j / rho_j^2) grad_c."""
    return -m_j * (p_i * inverse_rho_i * inverse_rho_i + p_j * inverse_rho_j * inverse_rho_j) * grad_c


@ti.func
def reverse_pressure_acceleration(m_j, p_i, inverse_rho_i, p_j, inverse_rho_j, corrected_i, corrected_j):
    """Reverse KGC (Zhang, Adams & Hu 2024): -V_i sum_j V_j (p_i L_j + p_j L_i) grad W / m_i,
    with corrected_i = L_i grad W_ij, corrected_j = L_j grad W_ij. Antisymmetric in i, j."""
    return -m_j * inverse_rho_i * inverse_rho_j * (p_i * corrected_j + p_j * corrected_i)


@ti.func
def viscous_reciprocal(rho_i, rho_j, r2, h):
    """1 / ((rho_i + rho_j)(r^2 + 0.01 h^2)), the one division of the laminar and the
    artificial viscosity and the Laplacian of a pair."""
    return 1.0 / ((rho_i + rho_j) * softened_square(r2, h))


@ti.func
def laminar_viscosity(nu, k_ij, v_ij):
    """Eq. (6), second term (Morris et al. 1997), 4 m_j (mu_i + mu_j) x_ij.grad W v_ij /
    ((rho_i + rho_j)^2 (r^2 + 0.01 h^2)), with mu = rho nu: nu lap v, the pair's share nu k v_ij with
    k = laplacian_weight."""
    return nu * k_ij * v_ij


@ti.func
def turbulent_stress_acceleration(m_j, R_i, inverse_rho_i, R_j, inverse_rho_j, grad_c):
    """Eq. (24): (1/rho) div(rho R) with kinematic Reynolds stresses R."""
    return m_j * (R_i * inverse_rho_i + R_j * inverse_rho_j) @ grad_c


@ti.func
def artificial_viscosity(m_j, alpha, c, h, x_ij, v_ij, grad_w, reciprocal):
    """Monaghan's artificial viscosity, acting on approaching pairs only:
    m_j alpha c mu_ij / rho_bar grad W, mu_ij = h v_ij.x_ij / (r^2 + 0.01 h^2), rho_bar the mean."""
    acc = ti.Vector.zero(float, DIM)
    vx = v_ij.dot(x_ij)
    if vx < 0.0:
        acc = 2.0 * m_j * alpha * c * h * vx * reciprocal * grad_w
    return acc


@ti.func
def riemann_dissipation(m_j, eta, c, rho_i, inverse_rho_i, rho_j, inverse_rho_j, x_ij, r, jump, grad_w):
    """The dissipative part of the Riemann pressure p* (Zhang, Hu & Adams 2017):
    p_d = rho_bar c beta dU / 2 with the low-dissipation limiter beta = min(eta dU / c, 1),
    dU = -(v_ij . e_ij) > 0 on approaching pairs only; its share of -2 m_j p* / (rho_i rho_j) grad W."""
    acc = ti.Vector.zero(float, DIM)
    approach = -jump.dot(x_ij) / r
    if approach > 0.0:
        beta = ti.min(eta * approach / c, 1.0)
        p_d = 0.25 * (rho_i + rho_j) * c * beta * approach
        acc = -2.0 * m_j * p_d * inverse_rho_i * inverse_rho_j * grad_w
    return acc


@ti.func
def mirrored(L, n):
    """R L R with R = I - 2 n n^T, the reflection in the plane of unit normal n: the correction
    matrix of a particle's mirror image."""
    R = ti.Matrix.identity(float, DIM) - 2.0 * n.outer_product(n)
    return R @ L @ R


@ti.func
def density_diffusion(delta, h, c, V_j, rho_i, rho_j, hydrostatic_jump, x_ij, grad_w, softened):
    """delta-SPH (Molteni & Colagrossi 2009) on the dynamic density, 2 delta h c psi
    (-x_ij.grad W) / (r^2 + 0.01 h^2) V_j: the hydrostatic difference rho0 g.(x_j - x_i)/c^2 is
    taken out so a still tank stays still (Fourtakas et al. 2019)."""
    psi = (rho_j - rho_i) - hydrostatic_jump
    return 2.0 * delta * h * c * psi * (-x_ij.dot(grad_w)) * softened * V_j


@ti.func
def laplacian_weight(m_j, x_ij, grad_w, reciprocal):
    """k_ij / m_i of the Laplacian lap v_i = sum_j k_ij (v_i - v_j) / m_i (Morris et al. 1997),
    k_ij = 4 m_i m_j / (rho_i + rho_j) x_ij . grad W / (r^2 + 0.01 h^2), with `reciprocal` =
    viscous_reciprocal: symmetric in i and j, so sum_i m_i u_i . lap w_i is symmetric in u and w,
    and never positive for u = w."""
    return 4.0 * m_j * x_ij.dot(grad_w) * reciprocal


@ti.func
def hyperviscosity(nu4, k_ij, laplacian_i, laplacian_j):
    """-nu4 lap(lap v)_i, one pair's share, k_ij = m_i laplacian_weight. The pair's m_i a_i is
    antisymmetric (momentum is kept), and with the plain lap v the kinetic energy falls at
    exactly nu4 sum_i m_i |lap v_i|^2. It damps a mode of wavenumber k as (k h)^4: particle
    noise (k h ~ 2) ten thousand times faster than a wave with k h = 0.2."""
    return -nu4 * k_ij * (laplacian_i - laplacian_j)


@ti.func
def vorticity_viscosity(nu, vorticity_i, inverse_rho_i, corrected_i, vorticity_j, inverse_rho_j, corrected_j):
    """P_ij of a_i = sum_j m_j P_ij = -(1 / m_i) d/dv_i of nu/2 sum_k m_k w_k^2, with
    w_k = sum_j V_j (v_j - v_k) x L_k grad W_kj: a viscosity on the vorticity alone, exactly
    dissipative and antisymmetric. A potential flow (a wave) has no vorticity to damp, so it
    feels this only through the sums' error; corrected_i = L_i grad W_ij."""
    return nu * (vorticity_i * inverse_rho_j * ti.Vector([corrected_i[1], -corrected_i[0]])
                 + vorticity_j * inverse_rho_i * ti.Vector([corrected_j[1], -corrected_j[0]]))


@ti.func
def strain_rate(grad_v):
    """Eq. (23): S = (grad v + grad v^T) / 2, grad_v[a, b] = dv_a/dx_b."""
    return 0.5 * (grad_v + grad_v.transpose())


@ti.func
def eddy_viscosity(S, cs, h):
    """Eq. (22): nu_t = (C_s h)^2 sqrt(2 S:S)."""
    return (cs * h) ** 2 * ti.sqrt(2.0 * (S * S).sum())


@ti.func
def reynolds_stress(S, nu_t, ci, h):
    """Eq. (21) with the isotropic part modelled as k = C_I h^2 |S|^2 (SPS closure)."""
    k = ci * h * h * 2.0 * (S * S).sum()
    return 2.0 * nu_t * S - (2.0 / 3.0) * k * ti.Matrix.identity(float, DIM)
