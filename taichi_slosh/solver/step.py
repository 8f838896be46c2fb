"""The step: which parts a case has, and velocity Verlet with the density as a position-like
variable, so that the acoustic mode (rho' ~ -div v, v' ~ -grad p) is integrated
symplectically:
    v += dt/2 a, x += dt v                       drift      (checks: inside tank, baffles; counts cells)
    re-bin and reorder fluid by cell             sort       (a kept pair list: when it is made anew)
    rho toward sum_j m_j W_ij near an edge       edges      (baffles: corrections.EdgeSummation)
    virtual particle values from the fluid       walls      (Eq. 29-30; and each one's wetness)
    one walk per particle, which lists its pairs first pass (... where the list is made anew)
      L_i, grad v, Reynolds stresses              (KGC, turbulence, renormalised diffusion only)
      drho(x, v)                                 (Eq. 5, delta-SPH)
    rho += dt drho
    L_i <- its Shepard mean                      smoothing  (features.smoothed_correction)
    virtual particle values again                walls      (new density and pressure)
    a(x, rho, v) over the listed pairs           momentum   (Eq. 6, 24-28; an antisymmetric pair once, by stripes)
    v += dt/2 a                                  kick       (+ max |v|, |a|, finiteness)
    every N steps: Shepard density               (Eq. 10-11)
    the next step's dt and tank frame            step end   (serial; the launch may go on)
    where a sample is due: the probes            probes     (probes.ProbeSet; a case with probes)
Evaluating the pressure with a density that lags the positions (the usual one-evaluation
leapfrog) is unconditionally unstable for that mode without density diffusion.

One launch takes several steps (`Solver.advance`): a launch's fixed cost, and the second
thread's late start in it, were 13-30% of a step at 3k-20k particles. So the kernel works
out each step's dt from the last one's maxima and, for a harmonic motion, the tank frame
(`frame.DeviceMotion`); a measured motion's frame comes from the host, one step a launch.
The steps are the same, bit for bit, however many a launch takes.
"""
import taichi as ti

from ..settings import Case
from . import status
from .corrections import CorrectionSmoothing, EdgeSummation, GradientCorrection, GradientSums, ShepardFilter
from .frame import DeviceMotion, Frame, make_frame
from .geometry import FluidLayout
from .grid import CellGrid
from .kernel import DIM, SmoothingKernel
from .loading import FieldLoader
from .loops import LIGHT_BLOCK, Phase, PhasedLoop
from .pairs import Neighbours
from .particles import FluidParticles, TermSet
from .probes import ProbeSet
from .rates import ContinuityState, Rates
from .structs import struct
from .walls import CoupledWalls, place_walls

STATUS_BLOCK = 64   # particles per reduction block of the step's maxima
MAX_STEPS = 64      # steps one launch may take (Solver.advance); 16 before the probes were sampled in it
# dt <= this h^2 / zeta for the bulk viscosity (zeta = beta h c, so this is dt <= (F / beta) h / c):
# zeta dt / h^2 = 0.75 (beta 1.5 at the default CFL 0.5) held in every bench and registry case;
# with the limit binding at CFL 1.0, 1.0 held and 1.2 lost the surge within 0.1 s (benchmarks.md,
# thirteenth session; 1.35 and 2.4 in the seventh round). At the default CFL it never binds:
# c + max |v| > c
BULK_STEP_FACTOR = 0.75
# the launch's clock (Solver.clock, f64): this step's start and dt, the next dt, the frame at this
# step's end, its number (0: no Shepard), where the launch stops, and the steps it took
T, DT, NEXT_DT, GX, GY, ANGULAR_VELOCITY, ANGULAR_ACCELERATION, STEP_NUMBER, T_STOP, T_END, STEPS, DONE, STOP = range(13)
CLOCK_SLOTS = 13
# the kept pair list (numerics.neighbour_skin > 0; Solver.list_state, f64): whether this step keeps
# it, how far a particle may have moved since it was made (a whole skin: there is none), the last
# step's max |v| and |a|, and how many steps have made one
KEEP, MOVED, SPEED, ACCELERATION, RELISTS = range(5)
LIST_SLOTS = 5
STEP_REPORT_SLOTS = status.SLOTS + 2 + MAX_STEPS   # the status, the next dt, the steps taken, their dts;
                                                    # then the probes' part (ProbeSet.report_slots)

StepArgs = struct(dt=float, frame=Frame, shepard=ti.i32, relist=ti.i32)
FirstPassState = struct(gradient=GradientSums, continuity=ContinuityState)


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
    # set at every launch; the clock's one lasting value, the next dt, is the Simulation's dt
    # (Simulation.restore puts it back)
    rebuilt_each_step = ("clock", "reported", "step_dt")

    def __init__(self, case: Case, fluid: FluidLayout, sound_speed: float):
        self.case = case
        self.terms = TermSet.for_case(case)
        n = case.numerics
        self.dx = n.dx
        self.h = case.h_factor * n.dx
        self.support = 2.0 * self.h
        self.skin = n.neighbour_skin * n.dx
        self.kernel = SmoothingKernel.for_case(case)
        self.sound_speed = sound_speed
        self.rho0 = case.fluid.density
        self.tank = (case.tank.length, case.tank.height)
        self.status = ti.field(float, status.SLOTS)
        self.reported = ti.field(float, status.SLOTS)   # the status of the launch's last step
        self.clock = ti.field(ti.f64, CLOCK_SLOTS)
        self.step_dt = ti.field(ti.f64, MAX_STEPS)
        self.motion = DeviceMotion(case)
        self.cfl, self.force_factor, self.viscous_factor = case.cfl, n.force_factor, n.viscous_factor
        self.viscosity = case.fluid.viscosity

        layout = place_walls(case, sound_speed)
        reach = self.support + self.skin   # the pair list's radius
        pad = (layout.depth.max() if len(layout.depth) else 0.0) + reach
        lower, upper = (-pad, -pad), (self.tank[0] + pad, self.tank[1] + pad)
        # cells of reach / SPAN: a walk of the bins a kept list was made with still finds every
        # particle within 2h of the walker, each having moved less than half the skin since
        self.fluid_grid = CellGrid(lower, upper, reach, len(fluid.position))
        self.wall_grid = CellGrid(lower, upper, reach, len(layout.position))
        c2 = sound_speed**2
        rho = self.rho0 * (1.0 + case.fluid.gravity * fluid.depth / c2)
        loader = FieldLoader()
        self.list_state = None
        if self.skin > 0:
            self.list_state = ti.field(ti.f64, LIST_SLOTS)
            loader.put(self.list_state, [self.skin if k == MOVED else 0.0 for k in range(LIST_SLOTS)])
        self.fluid = FluidParticles(fluid.position, fluid.mass, rho, self.terms, loader)
        self.walls = CoupledWalls(case, layout, self.wall_grid.bin_static(layout.position, loader), self.fluid,
                                  self.terms, self.kernel, sound_speed, tuple(float(v) for v in case.motion.centre), loader)
        self.pairs = Neighbours(self.fluid, self.fluid_grid, self.walls, self.wall_grid, self.kernel, n.dx, self.skin)
        self.corrections = GradientCorrection(case, self.fluid, self.walls, self.terms, self.kernel, self.status,
                                              sound_speed)
        self.shepard = ShepardFilter(self.fluid, self.walls, self.kernel)
        self.edge_summation = EdgeSummation(case, self.fluid, self.walls, self.kernel, n.dx) if self.terms.edge_summation else None
        self.rates = Rates(case, self.fluid, self.walls, self.corrections, self.terms, self.kernel, sound_speed)
        self.first_pass = _GradientsAndContinuity(self.corrections, self.rates.continuity)
        self.correction_smoothing = CorrectionSmoothing(self.fluid, self.kernel) if self.terms.smoothed_correction else None
        self.wall_values = _WallValues(self.walls, self.pairs)
        self.probes = ProbeSet(case, self, loader, MAX_STEPS) if case.probes else None
        self.has_probes = self.probes is not None
        self.phases = self._phases()
        config = ti.lang.impl.current_cfg()
        self.loop = PhasedLoop(config.arch == ti.cpu, config.cpu_max_num_threads, len(self.phases), MAX_STEPS)
        loader.load()   # one kernel fills every field the set-up gave values (loading.py)

    def _phases(self) -> tuple:
        """The step of the module docstring as loops, in order (loops.PhasedLoop)."""
        n = self.fluid.n
        phases = [Phase(self._drift, n, LIGHT_BLOCK), Phase(self._sort, 1, serial=True),
                  Phase(self._reorder, n, LIGHT_BLOCK)]
        if self.terms.edge_summation:
            phases += [Phase(self._edge_sums, n), Phase(self._edge_densities, n, LIGHT_BLOCK)]
        phases += self._wall_values(for_momentum=False)
        phases += [Phase(self._first_pass, n), Phase(self._density_update, n, LIGHT_BLOCK)]
        if self.terms.smoothed_correction:   # before the ghosts carry L_b from it
            phases += [Phase(self._smooth_correction, n), Phase(self._take_smoothed_correction, n, LIGHT_BLOCK)]
        phases += self._wall_values(for_momentum=True)
        if self.terms.antisymmetric_momentum:   # each pair once, by stripes (pairs.each_listed_antisymmetric)
            # both colours count (stripes + 1) // 2 (an odd count's last odd stripe is empty), so
            # they share one compiled copy of the momentum (loops.Phase.code)
            half = (self.pairs.stripes() + 1) // 2
            phases += [Phase(self._momentum_stripe, half, 1, param=colour) for colour in (0, 1)]
        else:
            phases += [Phase(self._momentum, n)]
        phases += [Phase(self._kick, n, LIGHT_BLOCK),
                   Phase(self._kick_maxima, (n + STATUS_BLOCK - 1) // STATUS_BLOCK, LIGHT_BLOCK // STATUS_BLOCK)]
        if self.terms.density_correction:
            phases += [Phase(self._shepard_density, n), Phase(self._shepard_copy, n, LIGHT_BLOCK)]
        phases += [Phase(self._step_end, 1, serial=True)]
        if self.probes is not None:
            phases += [Phase(self._probe_points, self.probes.items), Phase(self._probe_record, 1, serial=True)]
        return tuple(phases)

    def _wall_values(self, for_momentum: bool) -> list:
        """Repulsive particles from the fluid, then ghosts (which read the wet repulsive ones)."""
        kinds = (0, 1) if self.terms.ghost_layers else (0,)
        return [Phase(self.wall_values.body, self.walls.n, param=ghost + 2 * for_momentum) for ghost in kinds]

    def pair_lists_made(self, steps: int) -> int:
        """How many of the run's steps sorted the fluid and listed its pairs: every one
        without a skin."""
        return steps if self.list_state is None else int(self.list_state[RELISTS])

    def drop_pair_list(self) -> None:
        """The next step sorts and lists the pairs anew (numerics.neighbour_skin > 0)."""
        if self.list_state is not None:
            self.list_state[MOVED] = self.skin

    @property
    def steps_per_launch(self) -> int:
        """How many steps `advance` may take: with the CPU's workers, where the kernel can
        work out the tank frame itself, MAX_STEPS; else one."""
        return MAX_STEPS if self.loop.workers and self.motion.available else 1

    @property
    def report_slots(self) -> int:
        return STEP_REPORT_SLOTS + (self.probes.report_slots if self.probes is not None else 0)

    @ti.kernel
    def advance(self, steps: ti.i32, t: ti.f64, t_stop: ti.f64, t_end: ti.f64, dt: ti.f64, step_number: ti.i32,
                gx: float, gy: float, angular_velocity: float, angular_acceleration: float, next_sample: ti.f64,
                report: ti.types.ndarray(dtype=ti.f64, ndim=1)):
        """Up to `steps` steps of the module docstring from time t in one kernel, their loops the
        phases of one `PhasedLoop` (launch overhead once, and on the CPU one wake of the
        threads): at most steps_per_launch, and it stops after the first step that ends at or
        past t_stop, or that raises an error. dt >= 0: the first step's dt; else each step's
        is the last one's bound (`_step_end`), clipped to t_end. (gx, gy, ...) is the frame at
        the first step's end where the kernel cannot work it out (frame.frame_at). Step
        number k > 0 runs the Shepard filter where k is a multiple of its interval. The probes
        are sampled from next_sample on, on their interval (inf: none). `report` gets the last
        step's status vector, the next dt, the steps taken and their dts, and the samples: a
        second launch to read them cost 0.2 ms a step, and a returned vector 75 us more than
        this."""
        c = ti.static(self.clock)
        c[T] = t
        c[T_STOP] = t_stop
        c[T_END] = t_end
        c[STEPS] = steps
        c[DONE] = 0
        c[STOP] = 0
        c[STEP_NUMBER] = step_number
        first_dt = dt
        if dt < 0:
            first_dt = ti.min(c[NEXT_DT], t_end - t)
        self._start_step(t, first_dt)   # one call: the frame's code is compiled in once per call
        if ti.static(not self.motion.available):
            c[GX] = gx
            c[GY] = gy
            c[ANGULAR_VELOCITY] = angular_velocity
            c[ANGULAR_ACCELERATION] = angular_acceleration
        self._clear_maxima()   # a restored checkpoint of an older revision may hold some
        if ti.static(self.has_probes):
            self.probes.start(next_sample)
        self.loop.run_steps(self.phases, self, steps)
        for k in ti.static(range(status.SLOTS)):
            report[k] = ti.cast(self.reported[k], ti.f64)
        report[status.SLOTS] = c[NEXT_DT]
        report[status.SLOTS + 1] = c[DONE]
        ti.loop_config(serialize=True)   # a parallel loop would wake the threads once more
        for k in range(ti.cast(c[DONE], ti.i32)):
            report[status.SLOTS + 2 + k] = self.step_dt[k]
        if ti.static(self.has_probes):
            self.probes.write_report(report, STEP_REPORT_SLOTS)

    # ---------------------------------------------------------------- the launch's steps
    @ti.func
    def args(self):
        """This step's arguments, from the clock (PhasedLoop.run_steps)."""
        c = ti.static(self.clock)
        interval = ti.static(self.case.features.density_correction_interval)
        shepard = 0
        if ti.static(interval > 0):
            number = ti.cast(c[STEP_NUMBER], ti.i32)
            shepard = ti.select(number > 0 and number % interval == 0, 1, 0)
        relist = 1
        if ti.static(self.skin > 0):
            relist = ti.select(self.list_state[KEEP] > 0.0, 0, 1)
        return StepArgs(dt=ti.cast(c[DT], float),
                        frame=make_frame(ti.cast(c[GX], float), ti.cast(c[GY], float),
                                         ti.cast(c[ANGULAR_VELOCITY], float), ti.cast(c[ANGULAR_ACCELERATION], float)),
                        shepard=shepard, relist=relist)

    @ti.func
    def stopped(self):
        return self.clock[STOP] != 0.0

    @ti.func
    def _start_step(self, t, dt):
        """The clock of a step from t of length dt: with the motion on the device, the frame
        at its end. With a skin, whether the step keeps the pair list: while no particle can
        have moved half the skin since it was made, every pair within 2h is in it (the drift
        moves a particle by dt |v + dt/2 a| <= dt (max|v| + dt/2 max|a|) of the last step)."""
        c = ti.static(self.clock)
        c[DT] = dt
        if ti.static(self.skin > 0):
            kept = ti.static(self.list_state)
            moved = kept[MOVED] + dt * (kept[SPEED] + 0.5 * dt * kept[ACCELERATION])
            keep = moved < ti.static(0.5 * self.skin)
            kept[KEEP] = ti.select(keep, 1.0, 0.0)
            kept[MOVED] = ti.select(keep, moved, 0.0)
            kept[RELISTS] += ti.select(keep, 0.0, 1.0)
        if ti.static(self.motion.available):
            frame = self.motion.frame_at(t + dt)
            for k in ti.static(range(4)):
                c[GX + k] = frame[k]

    @ti.func
    def _clear_maxima(self):
        for k in ti.static((status.MAX_SPEED, status.MAX_ACCELERATION, status.MAX_EDDY_VISCOSITY,
                            status.KGC_FALLBACKS)):
            self.status[k] = 0.0

    @ti.func
    def dt_bound(self, speed, acceleration, eddy_viscosity):
        """The step after one with these maxima: dt <= cfl h / (c + |v|max), force_factor
        sqrt(h / |a|max), viscous_factor h^2 / nu and BULK_STEP_FACTOR h^2 / zeta."""
        h = ti.static(self.h)
        dt = ti.static(self.cfl * self.h) / (ti.static(self.sound_speed) + speed)
        if acceleration > 0:
            dt = ti.min(dt, ti.static(self.force_factor) * ti.sqrt(h / acceleration))
        nu = ti.static(self.viscosity) + eddy_viscosity
        if nu > 0:
            dt = ti.min(dt, ti.static(self.viscous_factor * self.h * self.h) / nu)
        if ti.static(self.rates.zeta > 0):
            dt = ti.min(dt, ti.static(BULK_STEP_FACTOR * self.h * self.h / self.rates.zeta))
        return dt

    @ti.func
    def _step_end(self, _, args):
        """The step's status for the report, the next step's dt from its maxima, and whether
        the launch goes on: then the next step's clock (dt clipped to t_end, frame, number)."""
        c, st = ti.static(self.clock, self.status)
        for k in ti.static(range(status.SLOTS)):
            self.reported[k] = st[k]
        c[NEXT_DT] = self.dt_bound(ti.cast(st[status.MAX_SPEED], ti.f64), ti.cast(st[status.MAX_ACCELERATION], ti.f64),
                                   ti.cast(st[status.MAX_EDDY_VISCOSITY], ti.f64))
        if ti.static(self.skin > 0):
            kept = ti.static(self.list_state)
            kept[SPEED] = ti.cast(st[status.MAX_SPEED], ti.f64)
            kept[ACCELERATION] = ti.cast(st[status.MAX_ACCELERATION], ti.f64)
        self._clear_maxima()
        done = ti.cast(c[DONE], ti.i32)
        self.step_dt[done] = c[DT]
        done += 1
        c[DONE] = done
        t = c[T] + c[DT]
        c[T] = t
        if ti.static(self.has_probes):
            self.probes.decide(t, done - 1, st[status.ERROR_CODE] > 0)
        stop = st[status.ERROR_CODE] > 0 or t >= c[T_STOP] - 1e-12 or done >= ti.cast(c[STEPS], ti.i32)
        if ti.static(not self.motion.available):
            stop = True
        if stop:
            c[STOP] = 1
        else:
            self._start_step(t, ti.min(c[NEXT_DT], c[T_END] - t))
            c[STEP_NUMBER] += 1

    # ---------------------------------------------------------------- the phases, per item
    @ti.func
    def _probe_points(self, item, args):
        self.probes.sample_item(item)

    @ti.func
    def _probe_record(self, _, args):
        self.probes.record()

    @ti.func
    def _sort(self, _, args):
        if args.relist:
            self.fluid_grid.bin_counted(self.fluid.n)

    @ti.func
    def _reorder(self, k, args):
        if args.relist:
            self.fluid.reorder(k, self.fluid_grid.order[k])
        else:
            self.fluid.settle(k)

    @ti.func
    def _smooth_correction(self, i, args):
        self.correction_smoothing.smoothed(i, self.pairs)

    @ti.func
    def _take_smoothed_correction(self, i, args):
        self.fluid.L[i] = self.fluid.L_smoothed[i]

    @ti.func
    def _density_update(self, i, args):
        self.rates.update_density(i, args.dt)

    @ti.func
    def _edge_sums(self, i, args):
        self.edge_summation.summed(i, self.pairs)

    @ti.func
    def _edge_densities(self, i, args):
        self.edge_summation.assign(i)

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
            s = FirstPassState(gradient=self.corrections.begin(i, frame), continuity=self.rates.continuity_begin(i, frame, args.dt))
            self.pairs.each_recording(i, self.first_pass, s, args.relist)
            self.corrections.finish(i, s.gradient)
            self.rates.continuity_finish(i, s.continuity)
        else:
            self.rates.density_rate(i, self.pairs, frame, args.dt, args.relist)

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
        if args.relist:
            self.fluid.stage(i, new, v)
            self.fluid_grid.count_in(i, new)
        else:   # a kept list keeps the order: no staging, no gather
            self.fluid.x[i] = new
            self.fluid.v[i] = v
        if not (-e <= new[0] <= L + e and -e <= new[1] <= H + e):
            self.flag(status.LEFT_TANK, i)
        if ti.static(self.terms.baffles):
            for k in ti.static(range(len(self.walls.plates))):
                left, right, top = ti.static(self.walls.plates[k])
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
