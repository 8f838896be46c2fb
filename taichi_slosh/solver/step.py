"""The step: which parts a case has, and velocity Verlet with the density as a position-like
variable, so that the acoustic mode (rho' ~ -div v, v' ~ -grad p) is integrated
symplectically:
    v += dt/2 a, x += dt v                       drift      (checks: inside tank, baffles; counts cells)
    re-bin and reorder fluid by cell             sort
    virtual particle values from the fluid       walls      (Eq. 29-30)
    one walk per particle, which lists its pairs first pass
      L_i, grad v, Reynolds stresses              (KGC, turbulence, renormalised diffusion only)
      drho(x, v)                                 (Eq. 5, delta-SPH)
    rho += dt drho
    virtual particle values again                walls      (new density and pressure)
    a(x, rho, v) over the listed pairs           momentum   (Eq. 6, 24-28; an antisymmetric pair once, by stripes)
    v += dt/2 a                                  kick       (+ max |v|, |a|, finiteness)
    every N steps: Shepard density               (Eq. 10-11)
Evaluating the pressure with a density that lags the positions (the usual one-evaluation
leapfrog) is unconditionally unstable for that mode without density diffusion.
"""
import taichi as ti

from ..settings import Case
from . import status
from .corrections import GradientCorrection, GradientSums, ShepardFilter
from .frame import Frame, make_frame
from .geometry import FluidLayout
from .grid import CellGrid
from .kernel import DIM, SmoothingKernel
from .loading import FieldLoader
from .loops import LIGHT_BLOCK, Phase, PhasedLoop
from .pairs import Neighbours
from .particles import FluidParticles, TermSet
from .rates import ContinuityState, Rates
from .walls import CoupledWalls, place_walls

STATUS_BLOCK = 64   # particles per reduction block of the step's maxima

StepArgs = ti.types.struct(dt=float, frame=Frame, shepard=ti.i32)
FirstPassState = ti.types.struct(gradient=GradientSums, continuity=ContinuityState)


@ti.data_oriented
class _GradientsAndContinuity:
    """The pair task of the gradient pass and the continuity together (one walk)."""
    includes_self = False

    def __init__(self, corrections, continuity):
        self.corrections, self.continuity = corrections, continuity

    @ti.func
    def fluid_gradient(self, i, j, x_ij, r2, grad_w, softened, s: ti.template()):
        self.corrections.fluid_gradient(i, j, x_ij, r2, grad_w, softened, s.gradient)
        self.continuity.fluid_gradient(i, j, x_ij, r2, grad_w, softened, s.continuity)

    @ti.func
    def virtual_gradient(self, i, b, x_ib, r2, grad_w, softened, s: ti.template()):
        self.corrections.virtual_gradient(i, b, x_ib, r2, grad_w, softened, s.gradient)
        self.continuity.virtual_gradient(i, b, x_ib, r2, grad_w, softened, s.continuity)


@ti.data_oriented
class _WallValues:
    """The phases that update the virtual particles (walls.update), one kind at a time:
    param = ghost + 2 for_momentum."""

    def __init__(self, walls, pairs):
        self.walls, self.pairs = walls, pairs

    @ti.func
    def body(self, b, args, param):
        self.walls.update(b, self.pairs, args.frame, param % 2, param // 2)


@ti.data_oriented
class Solver:
    def __init__(self, case: Case, fluid: FluidLayout, sound_speed: float):
        self.case = case
        self.terms = TermSet.for_case(case)
        n = case.numerics
        self.dx = n.dx
        self.h = case.h_factor * n.dx
        self.support = 2.0 * self.h
        self.kernel = SmoothingKernel.for_case(case)
        self.sound_speed = sound_speed
        self.rho0 = case.fluid.density
        self.tank = (case.tank.length, case.tank.height)
        self.baffle_spans = [(b.x - b.thickness / 2, b.x + b.thickness / 2, b.height) for b in case.baffles]
        self.status = ti.field(float, status.SLOTS)

        layout = place_walls(case, sound_speed)
        pad = (layout.depth.max() if len(layout.depth) else 0.0) + self.support
        lower, upper = (-pad, -pad), (self.tank[0] + pad, self.tank[1] + pad)
        self.fluid_grid = CellGrid(lower, upper, self.support, len(fluid.position))
        self.wall_grid = CellGrid(lower, upper, self.support, len(layout.position))
        c2 = sound_speed**2
        rho = self.rho0 * (1.0 + case.fluid.gravity * fluid.depth / c2)
        loader = FieldLoader()
        self.fluid = FluidParticles(fluid.position, fluid.mass, rho, self.terms, loader)
        self.walls = CoupledWalls(case, layout, self.wall_grid.bin_static(layout.position, loader), self.fluid,
                                  self.terms, self.kernel, sound_speed, tuple(float(v) for v in case.motion.centre), loader)
        loader.load()
        self.pairs = Neighbours(self.fluid, self.fluid_grid, self.walls, self.wall_grid, self.kernel, n.dx)
        self.corrections = GradientCorrection(case, self.fluid, self.walls, self.terms, self.kernel, self.status)
        self.shepard = ShepardFilter(self.fluid, self.walls, self.kernel)
        self.rates = Rates(case, self.fluid, self.walls, self.corrections, self.terms, sound_speed)
        self.first_pass = _GradientsAndContinuity(self.corrections, self.rates.continuity)
        self.wall_values = _WallValues(self.walls, self.pairs)
        self.phases = self._phases()
        config = ti.lang.impl.current_cfg()
        self.loop = PhasedLoop(config.arch == ti.cpu, config.cpu_max_num_threads, len(self.phases))

    def _phases(self) -> tuple:
        """The step of the module docstring as loops, in order (loops.PhasedLoop)."""
        n = self.fluid.n
        phases = [Phase(self._drift, n, LIGHT_BLOCK), Phase(self._sort, 1, serial=True),
                  Phase(self._reorder, n, LIGHT_BLOCK)]
        phases += self._wall_values(for_momentum=False)
        phases += [Phase(self._first_pass, n), Phase(self._density_update, n, LIGHT_BLOCK)]
        phases += self._wall_values(for_momentum=True)
        if self.terms.antisymmetric_momentum:   # each pair once, by stripes (pairs.each_listed_antisymmetric)
            stripes = self.pairs.stripes()
            phases += [Phase(self._momentum_stripe, (stripes + 1 - colour) // 2, 1, param=colour) for colour in (0, 1)]
        else:
            phases += [Phase(self._momentum, n)]
        phases += [Phase(self._kick, n, LIGHT_BLOCK),
                   Phase(self._kick_maxima, (n + STATUS_BLOCK - 1) // STATUS_BLOCK, LIGHT_BLOCK // STATUS_BLOCK)]
        if self.terms.density_correction:
            phases += [Phase(self._shepard_density, n), Phase(self._shepard_copy, n, LIGHT_BLOCK)]
        return tuple(phases)

    def _wall_values(self, for_momentum: bool) -> list:
        """Repulsive particles from the fluid, then ghosts (which read the wet repulsive ones)."""
        kinds = (0, 1) if self.terms.ghost_layers else (0,)
        return [Phase(self.wall_values.body, self.walls.n, param=ghost + 2 * for_momentum) for ghost in kinds]

    @ti.kernel
    def advance(self, dt: float, gx: float, gy: float, angular_velocity: float, angular_acceleration: float,
                shepard: ti.i32, report: ti.types.ndarray(dtype=ti.f64, ndim=1)):
        """The whole step of the module docstring in one kernel, its loops the phases of one
        `PhasedLoop` (launch overhead once, and on the CPU one wake of the threads). (gx, gy, ...) is the
        tank frame at the step's end (frame.frame_at). The status vector goes into the numpy
        array `report`: a second launch to read it cost 0.2 ms a step, and a returned vector
        75 us more than this."""
        args = StepArgs(dt=dt, frame=make_frame(gx, gy, angular_velocity, angular_acceleration), shepard=shepard)
        for k in ti.static((status.MAX_SPEED, status.MAX_ACCELERATION, status.MAX_EDDY_VISCOSITY,
                            status.KGC_FALLBACKS)):
            self.status[k] = 0.0
        self.loop.run(self.phases, args)
        for k in ti.static(range(status.SLOTS)):
            report[k] = ti.cast(self.status[k], ti.f64)

    # ---------------------------------------------------------------- the phases, per item
    @ti.func
    def _sort(self, _, args):
        self.fluid_grid.bin_counted(self.fluid.n)

    @ti.func
    def _reorder(self, k, args):
        self.fluid.reorder(k, self.fluid_grid.order)

    @ti.func
    def _density_update(self, i, args):
        self.rates.update_density(i, args.dt)

    @ti.func
    def _shepard_density(self, i, args):
        if args.shepard:
            self.shepard.filtered(i, self.pairs)

    @ti.func
    def _shepard_copy(self, i, args):
        if args.shepard:
            self.fluid.set_density(i, self.fluid.rho_s[i])

    @ti.func
    def _first_pass(self, i, args):
        """The step's first pass over the fluid, for particle i. With the gradient pass, one
        walk for L_i, grad rho, grad v and drho_i: the density diffusion's linear part uses the
        previous step's grad rho (this walk is what computes the neighbours' new ones), which
        removes the hydrostatic and linear jump, and one step's lag changes it by O(dt)."""
        frame = args.frame
        if ti.static(self.terms.gradients):
            s = FirstPassState(gradient=self.corrections.begin(i), continuity=self.rates.continuity_begin(i, frame))
            self.pairs.each_recording(i, self.first_pass, s)
            self.corrections.finish(i, s.gradient)
            self.rates.continuity_finish(i, s.continuity)
        else:
            self.rates.density_rate(i, self.pairs, frame)

    @ti.func
    def _momentum(self, i, args):
        self.rates.acceleration(i, self.pairs, args.frame)

    @ti.func
    def _momentum_stripe(self, k, args, colour):
        first, last = self.pairs.stripe_range(2 * k + colour)
        for i in range(first, last):
            self.rates.acceleration(i, self.pairs, args.frame)

    @ti.func
    def flag(self, code, i):
        old = ti.atomic_max(self.status[status.ERROR_CODE], float(code))
        if old < code:
            self.status[status.ERROR_PARTICLE] = float(i)

    @ti.func
    def _drift(self, i, args):
        L, H = ti.static(self.tank)
        e = ti.static(0.5 * self.dx)  # the repulsive row: no fluid particle gets behind it
        dt = args.dt
        v = self.fluid.v[i] + 0.5 * dt * self.fluid.acc[i]
        old = self.fluid.x[i]
        new = old + dt * v
        self.fluid.stage(i, new, v)
        self.fluid_grid.count_in(i, new)
        if not (-e <= new[0] <= L + e and -e <= new[1] <= H + e):
            self.flag(status.LEFT_TANK, i)
        if ti.static(self.terms.baffles):
            for k in ti.static(range(len(self.baffle_spans))):
                left, right, top = ti.static(self.baffle_spans[k])
                if new[1] < top:
                    inside = left < new[0] < right
                    swapped = (old[0] <= left and new[0] >= right) or (old[0] >= right and new[0] <= left)
                    if inside or swapped:
                        self.flag(status.CROSSED_BAFFLE, i)

    @ti.func
    def _kick(self, i, args):
        fl = self.fluid
        fl.v[i] += 0.5 * args.dt * fl.acc[i]
        v, rho = fl.v[i], fl.rho[i]
        if not (ti.abs(v.sum() + rho) < 1e30):  # NaN compares false
            self.flag(status.NON_FINITE, i)
        fl.v_s[i] = ti.Vector([v.norm_sqr(), fl.acc[i].norm_sqr()])   # reorder scratch, free here

    @ti.func
    def _kick_maxima(self, block, args):
        """The maxima of a block of particles, then one atomic per block: an atomic_max per
        particle on the same slot serialised the loop (1.3 ms of a 14 ms step at 20k particles)."""
        fl = self.fluid
        top = ti.Vector.zero(float, DIM)
        nu_t = 0.0
        for i in range(block * STATUS_BLOCK, ti.min(fl.n, (block + 1) * STATUS_BLOCK)):
            top = ti.max(top, fl.v_s[i])
            if ti.static(self.terms.turbulence):
                nu_t = ti.max(nu_t, fl.nu_t[i])
        ti.atomic_max(self.status[status.MAX_SPEED], ti.sqrt(top[0]))
        ti.atomic_max(self.status[status.MAX_ACCELERATION], ti.sqrt(top[1]))
        if ti.static(self.terms.turbulence):
            ti.atomic_max(self.status[status.MAX_EDDY_VISCOSITY], nu_t)
