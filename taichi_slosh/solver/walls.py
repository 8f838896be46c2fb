"""The coupled dynamic solid boundary of Shao et al. (2012): one object owns the wall model.

Walls are layers of virtual particles (Fig. 1). We read the repulsive particles as the
wall's surface row, half a spacing outside the fluid's face, so that the fluid fills exactly
the tank's interior and the soft force (27) is zero at rest (r = dd). The ghost rows lie
further out at the same spacing. Every virtual particle carries the inward normal of its
face and its depth below that face: a fluid particle sees it only from the face's own side,
which lets a thin baffle have fluid on both sides.

- layout: `place_walls` (numpy, once); boundary "repulsive" keeps the surface row only;
- values: Shepard (or MLS) interpolation of the fluid onto the virtual particles, Eq. (29)
  for density or pressure, Eq. (30) for the (no-slip, mirrored) velocity;
- force: the soft repulsion of Eq. (25)-(28) from the repulsive row;
- visibility: `faces`, the one-sided test the neighbour walk applies.
A new wall model is a class with the same four parts and a switch in TermSet.
"""

from dataclasses import dataclass, fields as dc_fields

import numpy as np
import taichi as ti

from ..settings import Case, wall_rows
from . import terms as physics
from .frame import rotating_frame_acceleration
from .geometry import bulk_viscosity, column_rows, compressed_height, fluid_columns, spacing
from .kernel import DIM
from .structs import matrix, struct, vector

REPULSIVE, GHOST = 0, 1
UNBOUNDED = (-1e30, 1e30)   # a face without ends (the tank's walls)
# features.wall_wetness: the share of full_tank_support over which a virtual particle's fluid-only
# Shepard sum takes it from dry to wet (a smoothstep). On the still lattice the row level with the
# top fluid row reads 0.765 and the first row above the surface 0.235, so the ramp lies between them:
# a row counts once the fluid beside it has reached its height (benchmarks.md, "Twenty-seventh round")
WETNESS_RAMP = (0.3, 0.7)
# ... where full_tank_support is below this, the particle stays wet: a full tank barely reaches it
# (the second row behind a face: 0.011), and over so small a sum the ratio reads the fill's
# compression, not its presence (the rows above a plate's top, seen through its face: 0.003)
WETNESS_MIN_SUPPORT = 0.05
# ... or wet by its pressure: the fluid's, carried to the row with the body-force term (Adami's
# p_b before its clip), over rho0 |g| dx, is the row's depth under the fluid in dx (exactly so in
# still water: +0.5 for the row level with the top fluid row, -0.5 for the first above it)
WETNESS_DEPTH_RAMP = (-0.25, 0.25)


# ------------------------------------------------------------------------------ layout
@dataclass
class WallLayout:
    position: np.ndarray   # (M, 2)
    normal: np.ndarray     # (M, 2) unit, into the fluid
    depth: np.ndarray      # (M,) distance below the face along the normal
    reach: np.ndarray      # (M,) how far behind the face a fluid particle still sees it
    kind: np.ndarray       # (M,) REPULSIVE or GHOST
    mass: np.ndarray       # (M,)
    extent: np.ndarray     # (M, 2) a baffle face's ends, along it (y for a side, x for a top): seen only
                           # through the face between them (faces); UNBOUNDED for the tank's walls

    def subset(self, keep: np.ndarray) -> "WallLayout":
        return WallLayout(*(getattr(self, f.name)[keep] for f in dc_fields(WallLayout)))


class _Rows:
    def __init__(self, case: Case):
        self.dx = case.numerics.dx
        self.rho0 = case.fluid.density
        self.rows = wall_rows(case.h_factor)
        self.parts = []

    def face(self, start, direction, length, normal, reach, extent=UNBOUNDED, stations=None):
        """Rows behind a straight face from `start` along `direction`, normal into the fluid:
        evenly spaced, or at `stations` = (distances along the face, the width each stands for)."""
        if stations is None:
            n, s = spacing(length, self.dx)
            stations = ((np.arange(n) + 0.5) * s, np.full(n, s))
        along, width = stations
        start, direction, normal = (np.asarray(v, float) for v in (start, direction, normal))
        for k in range(self.rows):
            depth = (k + 0.5) * self.dx
            p = start + along[:, None] * direction - depth * normal
            self.add(p, normal, depth, reach, REPULSIVE if k == 0 else GHOST, width * self.dx, extent)

    def corner(self, point, nx, ny, reach):
        """The square block of virtual particles beyond a convex tank corner."""
        point = np.asarray(point, float)
        for a in range(self.rows):
            for b in range(self.rows):
                offset = -(a + 0.5) * self.dx * np.asarray(nx, float) - (b + 0.5) * self.dx * np.asarray(ny, float)
                depth = float(np.hypot(*offset))
                normal = -offset / depth
                kind = REPULSIVE if a == 0 and b == 0 else GHOST
                self.add(point[None, :] + offset, normal, depth, reach, kind, self.dx**2)

    def add(self, p, normal, depth, reach, kind, area, extent=UNBOUNDED):
        p = np.atleast_2d(p)
        m = len(p)
        self.parts.append((p, np.tile(normal, (m, 1)), np.full(m, depth), np.full(m, reach),
                           np.full(m, kind, dtype=np.int32), np.broadcast_to(self.rho0 * np.asarray(area), (m,)),
                           np.tile(np.asarray(extent, float), (m, 1))))

    def layout(self) -> WallLayout:
        return WallLayout(*(np.concatenate(c) for c in zip(*self.parts)))


def face_stations(case: Case, face_x: float, side: int, limit: float, sound_speed: float | None):
    """Heights for the rows of a vertical face at face_x whose fluid lies on `side` (+1: at
    larger x), up to `limit`: level with the fluid column beside it, compressed as that column
    is, up to its surface, then evenly spaced. Rows laid out on the tank's height stood out of
    step with the fluid's (0.0308 m against 0.03 m at n = 10), and the still tank slid along the
    walls for its first four seconds (docs/benchmarks.md, "Thirteenth round"). None where no
    column stands within its spacing of the face: evenly spaced."""
    dx, g = case.numerics.dx, case.fluid.gravity
    xs, sxs, tops, _ = fluid_columns(case)
    gap = (xs - face_x) * side
    beside = (gap > 0.0) & (gap < sxs)
    if not beside.any():
        return None
    top = float(tops[np.argmin(np.where(beside, gap, np.inf))])
    low, widths, _ = column_rows(top, dx, g, sound_speed)
    surface = top if sound_speed is None else float(compressed_height(top, 0.0, g, sound_speed))
    low = low[low < limit]
    n = max(int(round((limit - surface) / dx)), 0)   # none in a sliver under the lid (a tank filled to it)
    s = (limit - surface) / max(n, 1)
    high = surface + (np.arange(n) + 0.5) * s
    return np.concatenate([low, high]), np.concatenate([np.full(len(low), widths), np.full(n, s)])


def place_walls(case: Case, sound_speed: float | None = None) -> WallLayout:
    """The tank's four walls, its corners and the baffles; the surface row only for the
    plain repulsive boundary. The side walls' rows follow the fill beside them, compressed
    as it is when the sound speed is given (side_wall_stations)."""
    L, H = case.tank.length, case.tank.height
    rows = _Rows(case)
    tank_reach = rows.dx  # fluid never lies behind a tank wall; keep repelling a particle that got there
    rows.face((0, 0), (1, 0), L, (0, 1), tank_reach)     # bottom
    rows.face((0, H), (1, 0), L, (0, -1), tank_reach)    # lid
    rows.face((0, 0), (0, 1), H, (1, 0), tank_reach, stations=face_stations(case, 0.0, 1, H, sound_speed))  # left
    rows.face((L, 0), (0, 1), H, (-1, 0), tank_reach, stations=face_stations(case, L, -1, H, sound_speed))   # right
    for point, nx, ny in (((0, 0), (1, 0), (0, 1)), ((L, 0), (-1, 0), (0, 1)),
                          ((0, H), (1, 0), (0, -1)), ((L, H), (-1, 0), (0, -1))):
        rows.corner(point, nx, ny, tank_reach)
    for b in case.baffles:
        left, right = b.x - b.thickness / 2, b.x + b.thickness / 2
        # each side's rows go on 2h above the top (not past the lid): seen only through the face
        # below the top (faces), they fill the plate's shadow there, where the fluid behind it
        # is hidden (plate_between); rows that ended at the top left the fluid just under it 5%
        # short of mass (baffle_d30 at rest). Level with the column beside each side.
        limit = min(b.height + 2.0 * case.h_factor * rows.dx, H)
        for x_face, side in ((left, -1), (right, 1)):
            stations = face_stations(case, x_face, side, limit, sound_speed)
            rows.face((x_face, 0), (0, 1), limit, (side, 0), 0.0, extent=(UNBOUNDED[0], b.height), stations=stations)
        # the top's rows stand for the plate's own width (a plate thinner than dx: one column
        # of that width). A plate of no thickness has none: above its top the fluid beside it
        # sees both sides, a spacing apart, and the column under the edge it had added 12% of
        # mass there (baffle_d30 at rest)
        if b.thickness > 0.0:
            rows.face((left, b.height), (1, 0), b.thickness, (0, 1), 0.0, extent=(left, right))
    layout = rows.layout()
    if case.features.boundary == "repulsive":
        layout = layout.subset(layout.kind == REPULSIVE)
    return layout


def full_tank_support(case: Case, layout: WallLayout, kernel, h: float) -> np.ndarray:
    """Each virtual particle's fluid-only Shepard sum, sum_j V_j W_bj over the fluid it sees
    (`faces`, a baffle face's ends included), with the tank filled to its lid on the fill's own
    lattice (the columns of a block as long and as high as the tank): what that sum reads where
    the particle is wet, the reference of its wetness (features.wall_wetness). Numpy, once; a
    loop over cells of 2h, not over particles. Its visibility test is `faces`, in numpy: a
    change to one is a change to the other."""
    from ..settings import FluidBlock
    from .geometry import column_tops
    dx, H = case.numerics.dx, case.tank.height
    xs, sxs, _, floors = column_tops(FluidBlock(height=H), case)
    points, volumes = [], []
    for x, sx, floor in zip(xs, sxs, floors):
        ys, sy, _ = column_rows(H - floor, dx, case.fluid.gravity, None)   # uncompressed, as place_fluid's
        points.append(np.stack([np.full(len(ys), x), floor + ys], 1))
        volumes.append(np.full(len(ys), sx * sy))
    points, volumes = np.concatenate(points), np.concatenate(volumes)
    reach, tolerance = 2.0 * h, 1e-6 * dx
    cell = lambda q: np.floor(q / reach).astype(np.int64)
    point_cells = cell(points)
    by_cell = {}
    for k, key in enumerate(map(tuple, point_cells)):
        by_cell.setdefault(key, []).append(k)
    by_cell = {key: np.array(v) for key, v in by_cell.items()}
    wall_cells = cell(layout.position)
    support = np.zeros(len(layout.position))
    for key in set(map(tuple, wall_cells)):
        mine = np.flatnonzero((wall_cells == key).all(1))
        near = [by_cell[(key[0] + a, key[1] + b)] for a in (-1, 0, 1) for b in (-1, 0, 1)
                if (key[0] + a, key[1] + b) in by_cell]
        if not near:
            continue
        near = np.concatenate(near)
        xb, n = layout.position[mine], layout.normal[mine]
        d = points[near][None, :, :] - xb[:, None, :]                 # (walls, points, 2)
        above = (d * n[:, None, :]).sum(2)
        seen = above > (layout.depth[mine] - layout.reach[mine])[:, None] - tolerance
        low, high = layout.extent[mine, 0], layout.extent[mine, 1]
        ends = high < UNBOUNDED[1]
        if ends.any():
            crossing = xb[:, None, :] + (layout.depth[mine][:, None] / np.maximum(above, tolerance))[:, :, None] * d
            along = np.where((np.abs(n[:, 0]) > 0.5)[:, None], crossing[:, :, 1], crossing[:, :, 0])
            seen &= ~ends[:, None] | ((along >= low[:, None] - tolerance) & (along <= high[:, None] + tolerance))
        w = kernel.value_np(np.sqrt((d * d).sum(2)))
        support[mine] = (np.where(seen, w, 0.0) * volumes[near][None, :]).sum(1)
    return support


@ti.func
def wetness(value, low, high):
    """0 below low, 1 above high, a smoothstep between."""
    t = ti.min(ti.max((value - low) / (high - low), 0.0), 1.0)
    return t * t * (3.0 - 2.0 * t)


# ------------------------------------------------------------------------------ the model
WallSums = struct(
    moment=matrix(3, 3),       # MLS: sum V W P P^T with P = (1, x_j - x_b); Shepard: [0, 0] only
    rhs=matrix(3, 3),          # sum V W P q^T, q = (scalar, v_x, v_y)
    body_force=vector(DIM),    # at the virtual particle, for the Adami term
    low=float, high=float,     # MLS: the range of the scalar seen, for its bound
    for_momentum=ti.i32,       # the update before the momentum pass: it carries the fluid's bulk-viscous
                               # pressure and keeps the carried L_b
    L=matrix(DIM, DIM), L_weight=float,   # the fluid's correction matrix around b (ghost_correction=carried)
)


@ti.data_oriented
class CoupledWalls:
    """Repulsive and ghost particles, fixed in the tank frame, laid out by cell once."""
    rebuilt_each_step = ("inverse_rho",)   # the step's wall values set it before a pass reads it

    def __init__(self, case: Case, layout: WallLayout, order: np.ndarray, fluid, terms, kernel,
                 sound_speed: float, centre, loader):
        m = len(layout.position)
        self.n = m
        self.terms = terms
        self.dx = case.numerics.dx
        self.h = case.h_factor * case.numerics.dx
        self.kernel = kernel
        self.rho0 = case.fluid.density
        self.c2 = sound_speed**2
        self.centre = centre
        self.face_tolerance = 1e-6 * self.dx   # a probe on the face itself sees the wall
        self.x = ti.Vector.field(DIM, float, m)
        self.normal = ti.Vector.field(DIM, float, m)
        self.depth = ti.field(float, m)
        self.reach = ti.field(float, m)
        self.kind = ti.field(ti.i32, m)
        self.mass = ti.field(float, m)
        self.rho = ti.field(float, m)
        self.inverse_rho = ti.field(float, m)   # 1/rho, for the fluid's pair terms (set with rho)
        self.v = ti.Vector.field(DIM, float, m)
        self.p = ti.field(float, m)
        self.wet = ti.field(float, m)   # Shepard sum of a repulsive particle's fluid neighbours
        if terms.carried_ghost_correction:   # the reverse KGC's L_b: the fluid's L around b
            self.L = ti.Matrix.field(DIM, DIM, float, m)
        if terms.dynamic_density_gradient:
            # the density before the clip to p >= 0: the dynamic diffusion's grad rho reads the
            # ghosts above the fill on the fluid's linear field, not at rest
            self.linear_rho = ti.field(float, m)
            loader.fill(self.linear_rho, self.rho0)
        for field, values in ((self.x, layout.position), (self.normal, layout.normal), (self.depth, layout.depth),
                              (self.reach, layout.reach), (self.kind, layout.kind), (self.mass, layout.mass)):
            loader.put(field, values[order])
        # each baffle as (left face, right face, top): fluid pairs across one are not pairs
        self.plates = tuple((b.x - b.thickness / 2, b.x + b.thickness / 2, b.height) for b in case.baffles)
        self.has_ends = bool((layout.extent[:, 1] < UNBOUNDED[1]).any())
        if self.has_ends:
            self.extent = ti.Vector.field(2, float, m)
            loader.put(self.extent, layout.extent[order])
        loader.fill(self.rho, self.rho0)
        if terms.wall_wetness:
            # a ghost above the fluid beside it stands for air (features.wall_wetness)
            self.wetness = ti.field(float, m)
            self.full_support = ti.field(float, m)
            loader.fill(self.wetness, 1.0)
            loader.put(self.full_support, full_tank_support(case, layout, kernel, self.h)[order])
        # before the momentum pass a ghost carries the fluid's bulk-viscous pressure too, as
        # it carries its pressure (zero normal gradient); without it the wall row met the
        # fluid's zeta drho with none and the released column's ringing was not damped
        self._on_wall = _FluidOnWall(self, fluid, bulk_viscosity(case, sound_speed))

    # ---------------------------------------------------------------- visibility
    @ti.func
    def faces(self, b, x):
        """True when point x lies on the fluid side of virtual particle b's face and, behind a
        baffle's face, sees b through that face: the line from x to b crosses the face's plane
        between the face's ends. Without it a particle passing over a plate's top saw the whole
        of one side's rows and then at once the other's, and the densities there left the
        spacing (baffle_d30: consistency p99 26%); beside a thick baffle's top corner, the top's
        rows and the side's stood in the same place (+6% of mass). full_tank_support applies
        the same test in numpy."""
        above = (x - self.x[b]).dot(self.normal[b])
        seen = above > self.depth[b] - self.reach[b] - self.face_tolerance
        if ti.static(self.has_ends):
            low, high = self.extent[b][0], self.extent[b][1]
            if seen and high < UNBOUNDED[1]:
                crossing = self.x[b] + self.depth[b] / ti.max(above, self.face_tolerance) * (x - self.x[b])
                along = crossing[0]
                if ti.abs(self.normal[b][0]) > 0.5:   # a side: its ends are heights
                    along = crossing[1]
                seen = low - self.face_tolerance <= along <= high + self.face_tolerance
        return seen

    @ti.func
    def plate_between(self, a, b):
        """True when the segment between fluid points a and b passes through a baffle below its
        top. Such a pair is no pair: each side of a plate sees the other's fluid only past the
        top, and its own face's rows in its place. A thin plate's side saw both, so the fluid
        beside it summed 23% too much mass (baffle_d30 at rest). Bit-symmetric in a and b."""
        hidden = False
        if ti.static(len(self.plates) > 0):
            p, q = a, b
            if b[0] < a[0]:
                p, q = b, a
            for k in ti.static(range(len(self.plates))):
                left, right, top = ti.static(self.plates[k])
                if p[0] < right and q[0] > left:
                    lowest = ti.min(p[1], q[1])   # a vertical segment over a thick baffle
                    run = q[0] - p[0]
                    if run > 0.0:   # the segment's lowest point over the baffle's width
                        slope = (q[1] - p[1]) / run
                        lowest = ti.min(p[1] + slope * (ti.max(p[0], left) - p[0]),
                                        p[1] + slope * (ti.min(q[0], right) - p[0]))
                    if lowest < top:
                        hidden = True
        return hidden

    @ti.func
    def volume(self, b):
        return self.mass[b] / self.rho[b]

    @ti.func
    def step_volume(self, b):
        """m_b / rho_b within the step's passes (after the wall values of the step)."""
        return self.mass[b] * self.inverse_rho[b]

    @ti.func
    def counted_share(self, b):
        """How much of virtual b the fluid's correction and momentum sums count: its wetness
        (features.wall_wetness), or all of it. The continuity counts all of it: it is the rate of
        sum_j m_j W_ij, and a particle that rises toward the rows above the surface does gain
        that sum."""
        share = 1.0
        if ti.static(self.terms.wall_wetness):
            share = self.wetness[b]
        return share

    # ---------------------------------------------------------------- force, Eq. (25)-(28)
    @ti.func
    def repulsion(self, b, x_ib, r2):
        """Acceleration of a fluid particle at x_ib (|x_ib|^2 = r2) from virtual b: the soft
        force of a repulsive particle, nothing from a ghost. Radial (the paper's), each particle
        of the row is a bump: the fluid's columns stand on them, and a particle pressed onto
        one is pushed sideways at d F_x / d x = F / r. At the bottom of a still tank that took
        96-99% of the hold the pressure pair has on the bottom row's sliding, which then slipped
        along the bottom at 40-80 rows of depth. Flat: the force is taken on the distance d to
        the row along its normal n and shared by the hat max(1 - t / dx, 0) of the offset t
        along the row, which sums to one over a row at the spacing: a flat wall, the force
        F(d) n, with nothing along it (docs/benchmarks.md, "Twenty-ninth round")."""
        force = ti.Vector.zero(float, DIM)
        if self.kind[b] == REPULSIVE:
            if ti.static(self.terms.flat_repulsion):
                n = self.normal[b]
                d = x_ib.dot(n)
                along = ti.sqrt(ti.max(r2 - d * d, 0.0))
                share = ti.max(1.0 - along / self.dx, 0.0)
                # behind the row (d < 0) it still pushes into the fluid
                d = ti.max(ti.abs(d), 1e-3 * self.dx)
                force = share * repulsive_force(d * n, d, self.h, self.dx, self.c2)
            else:
                force = repulsive_force(x_ib, ti.sqrt(r2), self.h, self.dx, self.c2)
        return force

    # ---------------------------------------------------------------- values, Eq. (29)-(30)
    @ti.func
    def update(self, b, pairs: ti.template(), frame, ghost, for_momentum):
        """Virtual particle b's values if it is a repulsive particle (ghost = 0), or a ghost
        (ghost = 1): the step updates every repulsive particle from the fluid first, then the
        ghosts from the fluid and the wet repulsive particles behind the same face. Before the
        momentum pass (for_momentum = 1) they carry the bulk-viscous pressure too. Both are
        runtime values, so the four updates of a step compile to one copy of this."""
        if self.kind[b] == ti.select(ghost, GHOST, REPULSIVE):
            self._interpolate(pairs, frame, b, ghost, for_momentum)

    @ti.func
    def _interpolate(self, pairs: ti.template(), frame, b, ghost, for_momentum):
        xb = self.x[b]
        task = self._on_wall
        sums = WallSums(moment=ti.Matrix.zero(float, 3, 3), rhs=ti.Matrix.zero(float, 3, 3),
                        body_force=frame.gravity, low=1e300, high=-1e300, for_momentum=for_momentum,
                        L=ti.Matrix.zero(float, DIM, DIM), L_weight=0.0)
        if ti.static(self.terms.rotation):
            sums.body_force = rotating_frame_acceleration(xb, ti.Vector.zero(float, DIM),
                                                          ti.Vector(self.centre), frame)
        pairs.each_fluid_around(b, xb, task, sums)
        fluid_share = 1.0   # the fluid's sum over the full tank's, before the wet repulsive rows join it
        if ti.static(self.terms.wall_wetness):
            fluid_share = sums.moment[0, 0] / ti.max(self.full_support[b], 1e-12)
        if ghost:
            pairs.each_virtual(b, xb, task, sums, False)
        else:
            self.wet[b] = sums.moment[0, 0]
        if ti.static(self.terms.carried_ghost_correction):
            if for_momentum:
                L = ti.Matrix.identity(float, DIM)
                if sums.L_weight > 1e-6:
                    L = sums.L / sums.L_weight
                if ti.static(self.terms.mirrored_ghost_correction):
                    L = physics.mirrored(L, self.normal[b])
                self.L[b] = L
        value = ti.Vector([0.0, 0.0, 0.0])
        if sums.moment[0, 0] > 1e-6:
            value = ti.Vector([sums.rhs[0, 0], sums.rhs[0, 1], sums.rhs[0, 2]]) / sums.moment[0, 0]   # Shepard
            if ti.static(self.terms.mls_walls):
                moment = sums.moment
                if ti.abs(moment.determinant()) > 1e-6 * moment[0, 0] ** 3 * self.h**4:
                    # the pressure (or density) only: a velocity extrapolated to the wall row
                    # and then mirrored is no no-slip image (the slope keeps its sign, -v(-d)
                    # instead of -v(+d)), and it threw a particle through the wall within
                    # 0.11 s of surge_t13; velocities keep Eq. (30)'s Shepard mirror
                    # and a bound: the fit extrapolates from a one-sided support, and where
                    # that is a sliver (a wall particle at the free surface or in a corner) its
                    # slope is noise; a linear field's value at the wall rows lies within one
                    # range of the data beyond that data
                    spread = sums.high - sums.low
                    value[0] = ti.min(ti.max((moment.inverse() @ sums.rhs)[0, 0], sums.low - spread),
                                      sums.high + spread)
            scalar = value[0]
            p = 0.0
            if ti.static(self.terms.wall_hydrostatic):
                p = scalar
            else:
                p = physics.gauge_pressure(scalar, self.rho0, self.c2)
            if ti.static(self.terms.wall_wetness):
                if self.full_support[b] >= WETNESS_MIN_SUPPORT:
                    # wet where the fluid reaches the row, or where its pressure, carried to the
                    # row with the body-force term, says the row lies under the fluid: a jet
                    # arriving at a dry wall compresses and sees the wall whole
                    depth = p / (self.rho0 * ti.max(sums.body_force.norm(), 1e-12) * self.dx)
                    self.wetness[b] = ti.max(wetness(fluid_share, *WETNESS_RAMP), wetness(depth, *WETNESS_DEPTH_RAMP))
            # a wall pushes, it does not pull: with suction, a film running up a wall is drawn
            # through the gaps of the repulsive row (measured in the pitch case)
            if ti.static(self.terms.dynamic_density_gradient):
                self.linear_rho[b] = physics.density_of_pressure(p, self.rho0, self.c2)
            p = ti.max(p, 0.0)
            self.rho[b] = physics.density_of_pressure(p, self.rho0, self.c2)
            self.p[b] = p
            self.v[b] = -ti.Vector([value[1], value[2]])  # no-slip, walls at rest (30)
        else:  # no fluid near: the rest state
            self.rho[b] = self.rho0
            if ti.static(self.terms.dynamic_density_gradient):
                self.linear_rho[b] = self.rho0
            self.p[b] = 0.0
            self.v[b] = ti.Vector.zero(float, DIM)
        self.inverse_rho[b] = 1.0 / self.rho[b]

    @ti.func
    def carried(self, rho_j, x_bj, body_force):
        """What a neighbour contributes to the virtual scalar: its pressure with the body-force
        term rho_j g.(x_b - x_j) (Adami et al. 2012), or its density (Eq. 29)."""
        s = rho_j
        if ti.static(self.terms.wall_hydrostatic):
            s = physics.gauge_pressure(rho_j, self.rho0, self.c2) + rho_j * body_force.dot(x_bj)
        return s

    @ti.func
    def accumulate(self, sums: ti.template(), wv, d, scalar, v):
        P = ti.Vector([1.0, d[0], d[1]])
        q = ti.Vector([scalar, v[0], v[1]])
        if ti.static(self.terms.mls_walls):
            sums.moment += wv * P.outer_product(P)
            sums.rhs += wv * P.outer_product(q)
            sums.low = ti.min(sums.low, scalar)
            sums.high = ti.max(sums.high, scalar)
        else:
            sums.moment[0, 0] += wv
            for c in ti.static(range(3)):
                sums.rhs[0, c] += wv * q[c]


@ti.data_oriented
class _FluidOnWall:
    """Pair task of the interpolation onto virtual b: the fluid on b's side of its face and,
    for a ghost, the wet repulsive particles of the same face."""
    includes_self = True

    def __init__(self, walls: CoupledWalls, fluid, zeta: float):
        self.walls = walls
        self.fluid_set = fluid
        self.zeta = zeta   # the bulk viscosity whose pressure zeta drho/dt is carried (sums.for_momentum); 0: none

    @ti.func
    def fluid(self, b, j, x_bj, r2, sums: ti.template()):
        fl, w = self.fluid_set, self.walls
        if w.faces(b, fl.x[j]):
            rho_j = fl.rho[j]
            wv = w.kernel.value(ti.sqrt(r2)) * fl.mass[j] / rho_j
            scalar = w.carried(rho_j, x_bj, sums.body_force)
            if ti.static(self.zeta > 0):
                if sums.for_momentum:
                    bulk = self.zeta * fl.drho[j]
                    if ti.static(not w.terms.wall_hydrostatic):
                        bulk /= w.c2   # the density that carries that pressure
                    scalar += bulk
            w.accumulate(sums, wv, -x_bj, scalar, fl.v[j])
            if ti.static(w.terms.carried_ghost_correction):
                if sums.for_momentum:
                    sums.L += wv * fl.L[j]
                    sums.L_weight += wv

    @ti.func
    def virtual(self, b, j, x_bj, r2, sums: ti.template()):
        w = self.walls
        if w.kind[j] == REPULSIVE and w.normal[j].dot(w.normal[b]) > 0.0 and w.wet[j] > 0.0:
            rho_j = w.rho[j]
            if ti.static(w.terms.dynamic_density_gradient):
                rho_j = w.linear_rho[j]   # the ghost continues the fluid's linear field too
            wv = w.kernel.value(ti.sqrt(r2)) * w.mass[j] / rho_j
            # repulsive velocities are mirrored; un-mirror before using them
            w.accumulate(sums, wv, -x_bj, w.carried(rho_j, x_bj, sums.body_force), -w.v[j])


@ti.func
def repulsive_force(x_ij, r, h, dd, c2):
    """Eq. (25)-(28): soft repulsion from a repulsive particle, an acceleration."""
    force = ti.Vector.zero(float, DIM)
    if 0.0 < r < dd:
        chi = 1.0 - r / dd                    # (27)
        eta = r / (0.75 * h)                  # (26)
        f = 0.0                               # (28)
        if eta <= 2.0 / 3.0:
            f = 2.0 / 3.0
        elif eta <= 1.0:
            f = 2.0 * eta - 1.5 * eta * eta
        elif eta < 2.0:
            f = 0.5 * (2.0 - eta) ** 2
        force = 0.01 * c2 * chi * f * x_ij / (r * r)  # (25)
    return force
