"""Corrections of the improved SPH: kernel gradient correction (Eq. 16-17), the velocity
gradient for the eddy viscosity (Eq. 20-24) and the Shepard density filter (Eq. 10-11)."""
import taichi as ti

from . import status, terms as physics
from .kernel import DIM
from .structs import matrix, struct, vector

GradientSums = struct(
    v=vector(DIM),        # v_i
    rho=float,            # rho_i
    M=matrix(DIM, DIM),   # sum V_j grad W (x) (x_j - x_i): L_i^-1
    G=matrix(DIM, DIM),   # sum V_j (v_j - v_i) (x) grad W: grad v
    D=vector(DIM),        # sum V_j (rho_j - rho_i) grad W: grad rho
    hydrostatic=vector(DIM),  # rho0 g / c^2, the frame's uniform hydrostatic grad rho (the dynamic diffusion form)
    support=float,        # sum V_j W_ij, self included: 1 inside the fluid (KGC only)
    # the hyperviscosity's Laplacian, over the fluid alone: sum_j k_ij v_ij / m_i and sum_j k_ij x_ij / m_i
    # (terms.laplacian_weight), and M and sum V_j (v_j - v_i) (x) grad W for the velocity's linear part
    # (with it, M and G above hold the wall pairs' shares until `finish`)
    laplacian_v=vector(DIM), laplacian_x=vector(DIM),
    fluid_M=matrix(DIM, DIM), fluid_G=matrix(DIM, DIM),
    spin=float,           # theta', the tank's angular velocity: the vorticity viscosity acts on the absolute vorticity
)

ShepardSums = struct(mass=float, volume=float)   # sum m_j W_ij, sum V_j W_ij
CorrectionSums = struct(L=matrix(DIM, DIM), volume=float)   # sum V_j W_ij L_j, sum V_j W_ij, self included


@ti.data_oriented
class GradientCorrection:
    """Fills L_i (KGC) and, with turbulence, nu_t and the Reynolds stress R_i."""
    includes_self = False

    def __init__(self, case, fluid, walls, terms, kernel, status_field, sound_speed):
        f = case.features
        self.hydrostatic_scale = case.fluid.density / sound_speed**2
        self.fluid_set, self.walls, self.terms, self.status = fluid, walls, terms, status_field
        self.h = case.h_factor * case.numerics.dx
        self.kernel = kernel
        self.min_det = f.kgc_min_det
        self.min_support = f.kgc_min_support
        self.blend = f.kgc_blend
        self.blend_floor = f.kgc_blend_floor
        self.smagorinsky = f.smagorinsky
        self.isotropic_coefficient = f.isotropic_coefficient

    @ti.func
    def _add(self, s: ti.template(), V, x_ij, r2, gw, v_j, rho_j, fluid_pair: ti.template()):
        """One pair's share of the sums; gw = grad_i W_ij at distance sqrt(r2). With the
        hyperviscosity or the vorticity viscosity, a fluid pair's M and G go into the fluid's own
        sums only (`finish` adds them to the walls')."""
        M = V * gw.outer_product(-x_ij)
        G = V * (v_j - s.v).outer_product(gw)
        if ti.static(fluid_pair and self.terms.fluid_velocity_gradient):
            s.fluid_M += M
            s.fluid_G += G
        else:
            s.M += M
            if ti.static(self.terms.velocity_gradient):
                s.G += G
        if ti.static(self.terms.density_gradient):
            jump = rho_j - s.rho
            if ti.static(self.terms.dynamic_density_gradient):
                jump += s.hydrostatic.dot(x_ij)   # of rho less the frame's rho0 g.x / c^2
            s.D += V * jump * gw
        if ti.static(self.terms.kgc):
            s.support += V * self.kernel.value(ti.sqrt(r2))

    @ti.func
    def fluid_gradient(self, i, j, x_ij, r2, gw, softened, s: ti.template()):
        """A fluid pair, with grad W given (the step's pair list computes it once per pair)."""
        fl = self.fluid_set
        rho_j, v_j = fl.rho[j], fl.v[j]
        self._add(s, fl.step_volume(j), x_ij, r2, gw, v_j, rho_j, True)
        if ti.static(self.terms.hyperviscosity):
            # the fluid alone: walls and surface are free boundaries of the noise filter
            k = physics.laplacian_weight(fl.mass[j], x_ij, gw, softened / (s.rho + rho_j))
            s.laplacian_v += k * (s.v - v_j)
            s.laplacian_x += k * x_ij

    @ti.func
    def virtual_gradient(self, i, b, x_ib, r2, gw, softened, s: ti.template()):
        w = self.walls
        rho_b = w.rho[b]
        if ti.static(self.terms.dynamic_density_gradient):
            rho_b = w.linear_rho[b]
        self._add(s, w.step_volume(b) * w.counted_share(b), x_ib, r2, gw, w.v[b], rho_b, False)

    @ti.func
    def blend_weight(self, det, floor: ti.template()):
        """The weight w of M^-1 in the reverse KGC's L = w M^-1 + (1 - w) I: with a floor, rising
        linearly from 0 at det M = floor to 1 at `blend`; without, det / blend up to `blend`."""
        w = 0.0
        if ti.static(floor > 0.0):
            w = ti.min(ti.max((det - floor) / (self.blend - floor), 0.0), 1.0)
        else:
            w = det / (det + ti.max(self.blend - det, 0.0))
        return w

    @ti.func
    def blended_inverse(self, M, floor: ti.template()):
        """Reverse KGC: M^-1 where the support is complete, going over to the identity as
        det M falls below `blend` (a truncated support, a splash)."""
        det = M.determinant()
        L = ti.Matrix.identity(float, DIM)
        if det > 1e-12:
            L = self.toward_identity(M.inverse(), self.blend_weight(det, floor))
        return L

    @ti.func
    def toward_identity(self, inverse, w):
        return w * inverse + (1.0 - w) * ti.Matrix.identity(float, DIM)

    @ti.func
    def linear_part_matrix(self, M, L, inverse: ti.template()):
        """The correction of a gradient whose linear part a term takes out (the diffusion's grad
        rho, the filter's grad v): with `inverse`, M^-1 itself wherever det M > kgc_min_det (the
        renormalisation of Antuono et al. 2010), L below. The blended L reads a truncated
        support's gradient short (by about a fifth at det M = 0.5). In the diffusion, psi_ij of a
        pair with a surface particle is then not zero at rest, and density moves out of the rows
        under the surface: their sums stood 1.9% above their densities after 10 s of surge_t13
        (99th percentile, n = 20; 1.3% with the inverse; benchmarks.md, "Nineteenth round"). In
        the filter, a fifth of a wave's gradient at the surface counts as noise ("Twentieth round")."""
        G = L
        if ti.static(inverse):
            if M.determinant() > self.min_det:
                G = M.inverse()
        return G

    @ti.func
    def begin(self, i, frame):
        """The sums of fluid particle i before its walk."""
        fl = self.fluid_set
        hydrostatic = ti.Vector.zero(float, DIM)
        if ti.static(self.terms.dynamic_density_gradient):
            hydrostatic = self.hydrostatic_scale * frame.gravity
        return GradientSums(v=fl.v[i], rho=fl.rho[i], M=ti.Matrix.zero(float, DIM, DIM),
                            G=ti.Matrix.zero(float, DIM, DIM), D=ti.Vector.zero(float, DIM), hydrostatic=hydrostatic,
                            support=self.kernel.value(0.0) * fl.mass[i] / fl.rho[i],
                            laplacian_v=ti.Vector.zero(float, DIM), laplacian_x=ti.Vector.zero(float, DIM),
                            fluid_M=ti.Matrix.zero(float, DIM, DIM), fluid_G=ti.Matrix.zero(float, DIM, DIM),
                            spin=frame.angular_velocity)

    @ti.func
    def finish(self, i, s: ti.template()):
        """L_i, grad rho, grad v and the Reynolds stress from the walked sums."""
        fl = self.fluid_set
        if ti.static(self.terms.fluid_velocity_gradient):
            s.M += s.fluid_M
            s.G += s.fluid_G
        L = ti.Matrix.identity(float, DIM)
        if ti.static(self.terms.kgc):
            if s.M.determinant() > self.min_det:
                L = s.M.inverse()
            else:
                ti.atomic_add(self.status[status.KGC_FALLBACKS], 1.0)
        L_gradient = L
        if ti.static(self.terms.correction_matrix and not self.terms.kgc):
            det = s.M.determinant()
            if det > 1e-12:
                inverse = s.M.inverse()
                L = self.toward_identity(inverse, self.blend_weight(det, self.blend_floor))
                L_gradient = L
                if ti.static(self.blend_floor > 0.0):
                    # the floor is the pressure pair's alone: the diffusion's grad rho (and the
                    # filter's linear part) would then read the wave's gradient short at the surface
                    L_gradient = self.toward_identity(inverse, self.blend_weight(det, 0.0))
        if ti.static(self.terms.correction_matrix):
            fl.L[i] = L
        if ti.static(self.terms.vorticity_viscosity):
            # w_i = sum_j V_j (u_j - u_i) x L_i grad W over the fluid (free-slip walls shed none),
            # -curl u, of u = v + theta' z x x, the velocity in the inertial frame, in which an ideal
            # fluid started at rest has none. The tank's rotation goes through the same sum
            # (theta' J sum_j V_j (x_j - x_i) (x) grad W, J = z x), so that fluid at rest has w = 0 also
            # where the sum reads a gradient short, at the surface (terms.vorticity_viscosity)
            G = s.fluid_G
            if ti.static(self.terms.rotation):
                G += s.spin * ti.Matrix([[0.0, -1.0], [1.0, 0.0]]) @ s.fluid_M.transpose()
            G = G @ L.transpose()
            fl.vorticity[i] = G[0, 1] - G[1, 0]
        if ti.static(self.terms.kgc):
            fl.support_sum[i] = s.support
        if ti.static(self.terms.density_gradient):
            fl.grad_rho[i] = self.linear_part_matrix(s.M, L_gradient, self.terms.inverse_density_gradient) @ s.D
        if ti.static(self.terms.hyperviscosity):
            # of v_ij less G x_ij, its linear part: a linear field (a wave, locally) leaves nothing,
            # particle noise all of its Laplacian. Without this, nu_num of the free mode at n = 24
            # was 9.7e-4 against 6.3e-4 (hyperviscosity 0.02)
            grad_v = s.fluid_G @ self.linear_part_matrix(s.fluid_M, self.blended_inverse(s.fluid_M, 0.0),
                                                         self.terms.inverse_filter_gradient).transpose()
            fl.laplacian_v[i] = s.laplacian_v - grad_v @ s.laplacian_x
        if ti.static(self.terms.reconstructed_jump):
            fl.grad_v[i] = s.G @ L.transpose()
        if ti.static(self.terms.turbulence):
            S = physics.strain_rate(s.G @ L.transpose())
            nu_t = physics.eddy_viscosity(S, self.smagorinsky, self.h)
            fl.nu_t[i] = nu_t
            fl.R[i] = physics.reynolds_stress(S, nu_t, self.isotropic_coefficient, self.h)

    @ti.func
    def full(self, i):
        """L_i, or the identity where none is computed."""
        L = ti.Matrix.identity(float, DIM)
        if ti.static(self.terms.correction_matrix):
            L = self.fluid_set.L[i]
        return L

    @ti.func
    def bulk(self, i):
        """L_i for the pressure term (6) and the continuity (5) only where the kernel support
        is complete. On a free-surface particle L_i amplifies the p_i sum_j grad W push of the
        symmetric form (the column no longer rests on the bottom: -3.7% bottom pressure), and
        in the continuity it grows surface noise with resolution (first-mode gauge RMS 0.41
        of the amplitude at 24 particles across, 0.26 without)."""
        L = ti.Matrix.identity(float, DIM)
        if ti.static(self.terms.kgc):
            if self.fluid_set.support_sum[i] >= self.min_support:
                L = self.fluid_set.L[i]
        return L


@ti.data_oriented
class CorrectionSmoothing:
    """The reverse KGC's L_i as the Shepard mean of the fluid's L over i's support
    (features.smoothed_correction). The pair's departure from the symmetric, energy-conserving
    term, p_i (L_j - I) + p_j (L_i - I), does work on the flow; with L's particle-scale part in
    it, that work grows the particle noise that the hydrostatic pressure multiplies, and only the
    (k h)^4 filter held it down (without it the free mode's particles reach 2.5 times the wave's
    speed within 2 s at n = 12). The mean keeps the part a gradient needs under a wave's strain
    and beside the walls, and on a lattice it is L itself; under the surface it spreads the
    surface rows' correction 2h down (the still tank's bottom pressure 0.25% high at n = 10,
    0.04% at n = 20-40; docs/benchmarks.md, "Twenty-sixth round")."""
    includes_self = False

    def __init__(self, fluid, kernel):
        self.fluid_set, self.kernel = fluid, kernel

    @ti.func
    def fluid_gradient(self, i, j, x_ij, r2, grad_w, softened, s: ti.template()):
        fl = self.fluid_set
        weight = fl.step_volume(j) * self.kernel.value(ti.sqrt(r2))
        s.L += weight * fl.L[j]
        s.volume += weight

    @ti.func
    def virtual_gradient(self, i, b, x_ib, r2, grad_w, softened, s: ti.template()):
        pass   # the fluid's own L: a ghost's is carried from it after this pass

    @ti.func
    def smoothed(self, i, pairs: ti.template()):
        fl = self.fluid_set
        own = fl.step_volume(i) * self.kernel.value(0.0)
        s = CorrectionSums(L=own * fl.L[i], volume=own)
        pairs.each_listed(i, self, s)
        fl.L_smoothed[i] = s.L / s.volume


@ti.data_oriented
class ShepardFilter:
    """Eq. (10)-(11): rho_i = sum m_j W_ij / sum V_j W_ij over fluid and walls, self included."""
    includes_self = True

    def __init__(self, fluid, walls, kernel):
        self.fluid_set, self.walls = fluid, walls
        self.kernel = kernel

    @ti.func
    def _add(self, s: ti.template(), m, rho, r2):
        w = self.kernel.value(ti.sqrt(r2))
        s.mass += m * w
        s.volume += m / rho * w

    @ti.func
    def fluid(self, i, j, x_ij, r2, s: ti.template()):
        self._add(s, self.fluid_set.mass[j], self.fluid_set.rho[j], r2)

    @ti.func
    def virtual(self, i, b, x_ib, r2, s: ti.template()):
        self._add(s, self.walls.mass[b], self.walls.rho[b], r2)

    @ti.func
    def filtered(self, i, pairs: ti.template()):
        """Particle i's filtered density, into rho_s (the step copies it over rho after every
        particle's is computed)."""
        fl = self.fluid_set
        s = ShepardSums(mass=0.0, volume=0.0)
        pairs.each(i, fl.x[i], self, s)
        fl.rho_s[i] = s.mass / s.volume

    @ti.func
    def apply(self, pairs: ti.template()):
        fl = self.fluid_set
        for i in range(fl.n):
            self.filtered(i, pairs)
        for i in range(fl.n):
            fl.set_density(i, fl.rho_s[i])


@ti.data_oriented
class EdgeSummation(ShepardFilter):
    """The density drawn to its sum within 2h of a baffle's top edge: each step,
    rho_i += a (sum_j m_j W_ij / S - rho_i) over fluid and walls, a = features.edge_summation
    (0.005, the default: the way over about 200 steps, 100 h / c), S the kernel's own sum on
    the start's lattice (kernel.lattice_sum), and only with a full support (sum_j V_j W_ij >=
    MIN_SUPPORT S; a free surface there keeps the continuity's density). A pair whose line of
    sight sweeps past the edge swaps at once, at a finite distance, the fluid behind the plate
    for the rows in its place (walls.plate_between, walls.faces). Its sum jumps, and no
    continuity follows a jump: without this the particles that passed the edge kept 10-14% of
    consistency error at every resolution, and with a = 0.005 or 0.1 they keep 2-5%. Each
    correction is a pressure change that the fill carries as sound: at 0.1 the wall probes were
    2-7 times as noisy, at 0.005 1.0-1.4 times. The whole way each step (a = 1) shook the still
    tank. With it the flow over the edge runs faster, and particle pressures at the free
    surface above the baffle spike (tens of kPa, rho c dv of surface particles that collide),
    as they do without it at half the dx (docs/benchmarks.md, "Seventeenth round")."""
    MIN_SUPPORT = 0.95   # the Shepard filter's sums, sum_j m_j W_ij and sum_j V_j W_ij

    def __init__(self, case, fluid, walls, kernel, dx: float):
        super().__init__(fluid, walls, kernel)
        self.rate = case.features.edge_summation
        self.lattice_sum = kernel.lattice_sum(dx)
        self.reach2 = (2.0 * kernel.h) ** 2
        # a thin plate's edge; a thick baffle's two top corners (walls.plates: left, right, top)
        self.edges = tuple(corner for left, right, top in walls.plates
                           for corner in (((left, top), (right, top)) if left < right else ((left, top),)))

    @ti.func
    def near_edge(self, x):
        near = False
        for k in ti.static(range(len(self.edges))):
            if (x - ti.Vector(self.edges[k])).norm_sqr() < self.reach2:
                near = True
        return near

    @ti.func
    def summed(self, i, pairs: ti.template()):
        """Particle i's new density into rho_s, where it takes one (`assign` then sets it, once
        every particle's sum has read the old densities)."""
        fl = self.fluid_set
        if self.near_edge(fl.x[i]):
            s = ShepardSums(mass=0.0, volume=0.0)
            pairs.each(i, fl.x[i], self, s)
            fl.rho_s[i] = ti.select(s.volume >= self.MIN_SUPPORT * self.lattice_sum,
                                    fl.rho[i] + self.rate * (s.mass / self.lattice_sum - fl.rho[i]), fl.rho[i])

    @ti.func
    def assign(self, i):
        fl = self.fluid_set
        if self.near_edge(fl.x[i]):
            fl.set_density(i, fl.rho_s[i])
