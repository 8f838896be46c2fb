"""The rates of change as pair tasks: density (continuity, Eq. 5, with optional delta-SPH
diffusion) and acceleration (momentum, Eq. 6 and 24, with the wall's repulsion)."""
import taichi as ti

from . import terms as physics
from .frame import rotating_frame_acceleration
from .geometry import bulk_viscosity
from .kernel import DIM
from .structs import matrix, struct, vector

ContinuityState = struct(
    v=vector(DIM), rho=float,
    C=matrix(DIM, DIM),     # sum m_j v_ij (x) grad W: the KGC rate is L_i : C
    gravity=vector(DIM),    # for the hydrostatic form of the diffusion
    grad_rho=vector(DIM),   # for its renormalised form
    half_dt=float,          # for the midpoint continuity
    drho=float)

MomentumState = struct(
    v=vector(DIM), rho=float, inverse_rho=float, p=float, L=matrix(DIM, DIM),
    R=matrix(DIM, DIM), G=matrix(DIM, DIM), acc=vector(DIM))


@ti.data_oriented
class Rates:
    def __init__(self, case, fluid, walls, corrections, terms, kernel, sound_speed: float):
        f = case.features
        self.fluid_set, self.walls, self.corrections, self.terms = fluid, walls, corrections, terms
        self.kernel = kernel
        self.h = case.h_factor * case.numerics.dx
        self.c = sound_speed
        self.c2 = sound_speed**2
        self.rho0 = case.fluid.density
        self.nu = case.fluid.viscosity
        self.delta = f.density_diffusion
        self.av_alpha = f.artificial_viscosity
        self.riemann_eta = f.riemann_limiter
        self.nu4 = f.hyperviscosity * self.h**3 * sound_speed
        self.nu_vorticity = f.vorticity_viscosity * self.h * sound_speed
        self.zeta = bulk_viscosity(case, sound_speed)
        self.centre = tuple(float(v) for v in case.motion.centre)
        self.continuity = _Continuity(self)
        self.momentum = _Momentum(self)

    @ti.func
    def body_force(self, x, v, frame):
        g = frame.gravity
        if ti.static(self.terms.rotation):
            g = rotating_frame_acceleration(x, v, ti.Vector(self.centre), frame)
        return g

    @ti.func
    def centre_correction(self, i):
        """L_i as the pressure term uses it: everywhere for the reverse form, on complete
        supports only for the paper's KGC, the identity without either."""
        L = ti.Matrix.identity(float, DIM)
        if ti.static(self.terms.reverse_kgc):
            L = self.corrections.full(i)
        else:
            L = self.corrections.bulk(i)
        return L

    @ti.func
    def pressure(self, rho):
        return physics.gauge_pressure(rho, self.rho0, self.c2)

    @ti.func
    def momentum_pressure(self, j):
        """What the pressure term of Eq. (6) sees for fluid particle j: the equation of state's
        pressure and, with a bulk viscosity, -rho zeta div v = zeta drho/dt (this step's rate)."""
        fl = self.fluid_set
        p = self.pressure(fl.rho[j])
        if ti.static(self.terms.bulk_viscosity):
            p += self.zeta * fl.drho[j]
        return p

    @ti.func
    def update_density(self, i, dt):
        """rho_i += dt drho_i, with 1/rho_i and the momentum's pressure for the pairs."""
        fl = self.fluid_set
        fl.set_density(i, fl.rho[i] + dt * fl.drho[i])
        fl.p[i] = self.momentum_pressure(i)
        if ti.static(self.terms.antisymmetric_momentum):
            fl.acc[i] = ti.Vector.zero(float, DIM)   # the momentum's stripes add into it

    # ---------------------------------------------------------------- Eq. (5)
    @ti.func
    def continuity_begin(self, i, frame, dt):
        """dt: this step's, which took the particles from x - dt v to x."""
        fl = self.fluid_set
        s = ContinuityState(v=fl.v[i], rho=fl.rho[i], C=ti.Matrix.zero(float, DIM, DIM), gravity=frame.gravity,
                            grad_rho=ti.Vector.zero(float, DIM), half_dt=0.5 * dt, drho=0.0)
        if ti.static(self.terms.density_gradient):
            s.grad_rho = fl.grad_rho_previous[i]
        elif ti.static(self.terms.density_diffusion and self.terms.rotation):
            s.gravity = self.body_force(fl.x[i], ti.Vector.zero(float, DIM), frame)
        return s

    @ti.func
    def continuity_finish(self, i, s: ti.template()):
        """drho_i; with the paper's KGC in the continuity (kgc_continuity), L_i (known only once
        this walk is done) applied to the summed rate. The reverse KGC and `improved`'s KGC
        correct the momentum only: an uncorrected continuity is the rate of sum_j m_j W_ij,
        which keeps the volumes tied to the spacing (with L_j: -77 mm drift of the centre of
        mass over 10 s of surge_t13 at dx = 0.04, against +7 mm)."""
        drho = s.drho
        if ti.static(self.terms.kgc_continuity):
            drho += (self.corrections.bulk(i) * s.C).sum()
        self.fluid_set.drho[i] = drho

    @ti.func
    def density_rate(self, i, pairs: ti.template(), frame, dt, relist):
        """Eq. (5) for particle i as the step's first pass over the fluid (a case without the
        gradient pass); relist: its pairs are listed first (Neighbours.each_recording)."""
        s = self.continuity_begin(i, frame, dt)
        pairs.each_recording(i, self.continuity, s, relist)
        self.continuity_finish(i, s)

    # ---------------------------------------------------------------- Eq. (6), (24)
    @ti.func
    def acceleration(self, i, pairs: ti.template(), frame):
        fl = self.fluid_set
        x_i, v_i, rho_i = fl.x[i], fl.v[i], fl.rho[i]
        s = MomentumState(v=v_i, rho=rho_i, inverse_rho=fl.inverse_rho[i], p=fl.p[i], L=self.centre_correction(i),
                          R=ti.Matrix.zero(float, DIM, DIM), G=ti.Matrix.zero(float, DIM, DIM),
                          acc=ti.Vector.zero(float, DIM))
        if ti.static(self.terms.turbulence):
            s.R = fl.R[i]
        if ti.static(self.terms.reconstructed_jump):
            s.G = fl.grad_v[i]
        if ti.static(self.terms.antisymmetric_momentum):
            # by stripes: the lower partners have added their shares to acc_i (update_density zeroed it)
            pairs.each_listed_antisymmetric(i, self.momentum, s)
            fl.acc[i] = fl.acc[i] + s.acc + self.body_force(x_i, v_i, frame)
        else:
            pairs.each_listed(i, self.momentum, s)
            fl.acc[i] = s.acc + self.body_force(x_i, v_i, frame)

    @ti.func
    def add_continuity(self, s: ti.template(), m_j, v_ij, x_ij, r2, grad_w, moves: ti.template()):
        """moves: x_ij moved by dt v_ij over the step (a fluid pair; a wall pair with the wall's
        own velocity), so the midpoint continuity applies."""
        if ti.static(self.terms.kgc_continuity):
            s.C += m_j * v_ij.outer_product(grad_w)
        else:
            s.drho += physics.continuity_rate(m_j, v_ij, grad_w)
        if ti.static(moves and self.terms.midpoint_continuity):
            s.drho += physics.midpoint_continuity(m_j, s.half_dt, self.kernel.hessian_form(x_ij, r2, v_ij))

    @ti.func
    def viscous_reciprocal(self, rho_i, rho_j, r2, fluid_pair: ti.template()):
        """The pair's one division for the viscosities and, on fluid pairs, the Laplacian of
        the hyperviscosity (0 where no term takes it)."""
        reciprocal = 0.0
        if ti.static(self.terms.laminar_viscosity or self.terms.artificial_viscosity
                     or (fluid_pair and self.terms.hyperviscosity)):
            reciprocal = physics.viscous_reciprocal(rho_i, rho_j, r2, self.h)
        return reciprocal

    @ti.func
    def pair_acceleration(self, s: ti.template(), x_ij, r2, grad_w, v_j, jump, rho_j, inverse_rho_j, p_j, m_j,
                          R_j, L_j, reciprocal):
        """`jump` is the velocity difference the dissipation acts on; `reciprocal` is
        viscous_reciprocal."""
        grad_c = s.L @ grad_w
        v_ij = s.v - v_j
        acc = ti.Vector.zero(float, DIM)
        if ti.static(self.terms.reverse_kgc):
            acc = physics.reverse_pressure_acceleration(m_j, s.p, s.inverse_rho, p_j, inverse_rho_j, grad_c,
                                                        L_j @ grad_w)
        else:
            acc = physics.pressure_acceleration(m_j, s.p, s.inverse_rho, p_j, inverse_rho_j, grad_c)
        if ti.static(self.terms.laminar_viscosity):
            acc += physics.laminar_viscosity(self.nu, physics.laplacian_weight(m_j, x_ij, grad_w, reciprocal), v_ij)
        if ti.static(self.terms.turbulence):
            acc += physics.turbulent_stress_acceleration(m_j, s.R, s.inverse_rho, R_j, inverse_rho_j, grad_c)
        if ti.static(self.terms.artificial_viscosity):
            acc += physics.artificial_viscosity(m_j, self.av_alpha, self.c, self.h, x_ij, jump, grad_w, reciprocal)
        if ti.static(self.terms.riemann_dissipation):
            acc += physics.riemann_dissipation(m_j, self.riemann_eta, self.c, s.rho, s.inverse_rho, rho_j,
                                               inverse_rho_j, x_ij, ti.sqrt(r2), jump, grad_w)
        return acc


class _RateTask:
    includes_self = False

    def __init__(self, rates: Rates):
        self.rates = rates


@ti.data_oriented
class _Continuity(_RateTask):
    """Takes grad W from the pair list (Neighbours.gradient_factor)."""

    @ti.func
    def fluid_gradient(self, i, j, x_ij, r2, grad_w, softened, s: ti.template()):
        rt, fl = self.rates, self.rates.fluid_set
        m_j, rho_j = fl.mass[j], fl.rho[j]
        rt.add_continuity(s, m_j, s.v - fl.v[j], x_ij, r2, grad_w, True)
        if ti.static(rt.terms.density_diffusion):
            jump = 0.0   # rho_j - rho_i of the smooth field, taken out of the diffusion
            if ti.static(rt.terms.density_gradient):
                jump = -0.5 * (s.grad_rho + fl.grad_rho_previous[j]).dot(x_ij)
            if ti.static(rt.terms.dynamic_density_gradient or not rt.terms.density_gradient):
                # the hydrostatic part; in the dynamic form grad rho is that of rho less it
                jump += rt.rho0 * s.gravity.dot(-x_ij) / rt.c2
            s.drho += physics.density_diffusion(rt.delta, rt.h, rt.c, fl.step_volume(j), s.rho, rho_j, jump, x_ij,
                                                grad_w, softened)

    @ti.func
    def virtual_gradient(self, i, b, x_ib, r2, grad_w, softened, s: ti.template()):
        rt, w = self.rates, self.rates.walls
        v_b = w.v[b]
        if ti.static(rt.terms.continuity_walls_at_rest):
            v_b = ti.Vector.zero(float, DIM)   # the wall's own velocity in the tank frame
        rt.add_continuity(s, w.mass[b], s.v - v_b, x_ib, r2, grad_w, rt.terms.continuity_walls_at_rest)


@ti.data_oriented
class _Momentum(_RateTask):
    """Takes grad W from the pair list (Neighbours.gradient_factor)."""

    @ti.func
    def fluid_pair_term(self, i, j, x_ij, r2, grad_w, softened, s: ti.template()):
        """P_ij, with a_i = sum_j m_j P_ij; P_ji = -P_ij where terms.antisymmetric_momentum."""
        rt, fl = self.rates, self.rates.fluid_set
        rho_j = fl.rho[j]
        R_j = ti.Matrix.zero(float, DIM, DIM)
        if ti.static(rt.terms.turbulence):
            R_j = fl.R[j]
        L_j = ti.Matrix.identity(float, DIM)
        if ti.static(rt.terms.reverse_kgc):
            L_j = fl.L[j]
        v_j = fl.v[j]
        jump = s.v - v_j
        if ti.static(rt.terms.reconstructed_jump):
            # the jump between the two sides' linear reconstructions at the midpoint
            # (v_j = v_i - G x_ij on a linear field), so waves see almost no dissipation
            jump -= 0.5 * (s.G + fl.grad_v[j]) @ x_ij
        reciprocal = rt.viscous_reciprocal(s.rho, rho_j, r2, True)
        term = rt.pair_acceleration(s, x_ij, r2, grad_w, v_j, jump, rho_j, fl.inverse_rho[j], fl.p[j],
                                    1.0, R_j, L_j, reciprocal)
        if ti.static(rt.terms.hyperviscosity):
            k = physics.laplacian_weight(1.0, x_ij, grad_w, reciprocal)
            term += physics.hyperviscosity(rt.nu4, k, fl.laplacian_v[i], fl.laplacian_v[j])
        if ti.static(rt.terms.vorticity_viscosity):
            L_i = s.L   # the reverse KGC's L_i, as the vorticity took it (not so with smoothed_correction,
            # whose L_i replaces it after the vorticity: the pair is then not exactly the adjoint)
            if ti.static(not rt.terms.reverse_kgc):
                L_i, L_j = fl.L[i], fl.L[j]
            term += physics.vorticity_viscosity(rt.nu_vorticity, fl.vorticity[i], s.inverse_rho, L_i @ grad_w,
                                                fl.vorticity[j], fl.inverse_rho[j], L_j @ grad_w)
        return term

    @ti.func
    def fluid_gradient(self, i, j, x_ij, r2, grad_w, softened, s: ti.template()):
        s.acc += self.rates.fluid_set.mass[j] * self.fluid_pair_term(i, j, x_ij, r2, grad_w, softened, s)

    @ti.func
    def virtual_gradient(self, i, b, x_ib, r2, grad_w, softened, s: ti.template()):
        rt, w = self.rates, self.rates.walls
        # a wall carries the stress of the fluid beside it (zero normal gradient)
        # ... and its correction: L_b = L_i (an identity there would leave p_i (L_i - I) sum grad W),
        # or its mirror image R L_i R: with L_b = L_i, a shear part of L_i turns the ghosts' large
        # wall-normal push into a force along the wall, which slid the columns beside the side
        # walls of a still tank (docs/benchmarks.md, "Twenty-second round"); but the mirror's
        # departure from L_i, p_i (L_b - L_i) sum_b V_b grad W, damps waves at any resolution
        # ("Twenty-third round"). Or the fluid's own L around the ghost, carried as its p and v are.
        jump = s.v - w.v[b]
        if ti.static(rt.terms.wall_normal_jump):
            # Eq. (30)'s no-slip image doubles the tangential velocity into the jump, and alpha
            # then makes a numerical boundary layer of viscosity ~ alpha h c / 8 (water's own is
            # far thinner than dx), which damps the waves and lengthens their period; the normal
            # part still damps a particle that approaches the wall (docs/benchmarks.md, "Sixth round")
            jump = jump.dot(w.normal[b]) * w.normal[b]
        if ti.static(rt.terms.wall_slip_jump):
            # ... or, tangentially, a free-slip image: the particle's velocity less that of the
            # fluid beside the wall (w.v = -that, Eq. 30), so the noise is damped, the shear not
            n = w.normal[b]
            jump += 2.0 * (w.v[b] - w.v[b].dot(n) * n)
        rho_b = w.rho[b]
        L_b = s.L
        if ti.static(rt.terms.carried_ghost_correction):
            L_b = w.L[b]
        elif ti.static(rt.terms.mirrored_ghost_correction):
            L_b = physics.mirrored(s.L, w.normal[b])
        s.acc += rt.pair_acceleration(s, x_ib, r2, grad_w, w.v[b], jump, rho_b, w.inverse_rho[b], w.p[b],
                                      w.mass[b] * w.counted_share(b), s.R, L_b, rt.viscous_reciprocal(s.rho, rho_b, r2, False))
        s.acc += w.repulsion(b, x_ib, r2)
