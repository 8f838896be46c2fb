"""The neighbour walk, written once. Every sum in the solver and the probes is a pair task
passed to `Neighbours.each`:

    class Task:
        includes_self = False      # visit r = 0 too (kernel sums) or not (gradients)
        @ti.func
        def fluid(self, i, j, x_ij, r2, state): ...     # fluid neighbour j
        @ti.func
        def virtual(self, i, b, x_ib, r2, state): ...   # virtual (wall) neighbour b

`state` is the caller's local struct (the centre's values and the sums), passed by
reference; Taichi inlines the task, so the indirection costs nothing. x_ij = x - x_j and
r2 = |x_ij|^2 < (2h)^2. A task that needs grad_i W_ij defines `fluid_gradient(i, j, x_ij,
r2, grad_w, softened, state)` and `virtual_gradient(...)` instead, and is handed it with
softened = 1 / (r2 + 0.01 h^2) (kernel.softened_inverse_square), which the first pass and a
walk take from the same division as grad W.

The step's own passes over the fluid (gradients, continuity, momentum) go through
`each_listed`: the pairs of the walk, recorded by the step's first pass (`each_recording`),
so the later passes skip the cell lookups and the candidates outside the support (about half of
the 5 x 5 cells around a particle). The list keeps the walk's order, so the sums are the
walk's to round-off (1e-15 relative). With the cubic spline it also keeps each pair's
dW/dr / r: the positions do not move between the first pass and the momentum pass, which then
skips a root, a division and the kernel's branches per pair (0.64 ms against 1.03 ms at 3k
particles on one thread). With the Wendland kernel the momentum takes the root and the cube
again, and the first pass, storing nothing per pair, runs four pairs at a time (vectorised by
LLVM: 6.2-6.4 ms against 9.0-9.2 at 20k particles on one thread, the momentum 8% slower). A
particle with more neighbours than the list holds walks instead.

A kept list (numerics.neighbour_skin, in dx; 0.3 by default): the list holds the pairs
within 2h + skin, and the step keeps it, with the particles left unsorted, while none can have
moved half the skin since it was made (Verlet's list; step.py bounds each drift by dt (max|v| +
dt/2 max|a|) of the last step). Two particles within 2h now were then within 2h + skin, so
every pair a pass needs is in the list; each pass tests each listed pair's distance and wall
side. The cells are (2h + skin) / SPAN wide, so a walk of the kept bins (the walls' values, the
probes, a particle with more pairs than the room) still finds every particle within 2h of it.
The sort and the list's cell walk, about half of the first pass, then run once in 18 steps
on `surge_t13` and once in 3-6 on `pitch`, whose bore is fast (a skin of 0.1 dx: 6 and 2).
The pairs within 2h are those of a list made every step, so a run differs from one by the
order of its sums (round-off).

A momentum whose pair term is antisymmetric (m_i a_i from j = -m_j a_j from i) goes through
`each_listed_antisymmetric`: each fluid pair of two listed particles is computed once, by the
lower index, which adds the upper one's share to its acceleration there and then. The list is
symmetric (a pair is r2 < (2h + skin)^2 both ways, bit for bit, and both walk the cells within
SPAN of each other's clamped cell), and the particles are sorted by cell, x-major, when the list
is made: the upper partners of a particle in cell column c lie in columns c to c + SPAN, of the
bins the list was made with. So the step runs the
momentum in stripes of STRIPE >= SPAN columns, the even stripes and then the odd ones: a
stripe writes only to itself and the next, one worker runs a stripe in index order, and the
sums come out the same whichever thread ran what.
"""
import math

import taichi as ti

from .grid import SPAN
from .kernel import softened_inverse_square

STRIPE = SPAN   # cell columns per stripe of the antisymmetric momentum (at least SPAN)
# A particle's list room, in neighbours of a regular lattice (pi (2h / dx)^2), by kernel. The most
# pairs seen on the registry's cases (40 samples over each one's first 4 s) were 1.46 times that
# with the Wendland kernel (`consistent`, baffle_d40) and 2.17 times with the cubic spline
# (`improved`, pitch: that kernel lets particles pair up). A particle with more walks its cells
# instead. Room beyond that costs memory traffic, not only memory: at 320k particles the step ran
# 0.80 times as fast with 3.0 as with 2.0 (docs/benchmarks.md, fourteenth session).
LIST_CAPACITY_FACTOR = {"wendland_c2": 2.0, "cubic_spline": 2.25}


@ti.data_oriented
class Neighbours:
    # the step's first pass writes the list before any pass reads it: no checkpoint needs it
    # (n x 51 int32 for the Wendland kernel, 65 MB at 320k particles; the cubic spline's
    # factors add n x 48 floats)
    rebuilt_each_step = ("neighbour", "fluid_count", "lower_count", "count", "gradient_factor")

    def __init__(self, fluid, fluid_grid, walls, wall_grid, kernel, dx: float, skin: float = 0.0):
        support = 2.0 * kernel.h
        self.kernel = kernel
        self.fluid = fluid
        self.fluid_grid = fluid_grid
        self.walls = walls
        self.wall_grid = wall_grid
        self.support2 = support * support
        self.screened = len(walls.plates) > 0   # a baffle hides the fluid behind it (walls.plate_between)
        # with a skin the list is kept over steps (module docstring): it holds the pairs within
        # 2h + skin, every pass tests each pair's distance and the wall's side, and a checkpoint
        # keeps it (and the bins it was made with)
        self.keeps = skin > 0
        self.reach2 = (support + skin) ** 2
        self.capacity = max(1, int(math.ceil(LIST_CAPACITY_FACTOR[kernel.kind] * math.pi * ((support + skin) / dx) ** 2)))
        if self.keeps:
            self.rebuilt_each_step = ("gradient_factor",)
        n = max(fluid.n, 1)
        # fluid j, then virtual b; and a last slot that takes the candidates after a full list
        self.neighbour = ti.field(ti.i32, (n, self.capacity + 1))
        self.fluid_count = ti.field(ti.i32, n)
        self.lower_count = ti.field(ti.i32, n)   # fluid pairs with j < i: the list's first, it being ascending
        self.count = ti.field(ti.i32, n)   # all pairs; one past the room for a particle that walks
        # dW/dr / r of each listed pair, from the first pass: positions do not move before the
        # momentum pass, which then takes grad W = x_ij dW/dr / r without a root or a division.
        # The cubic spline's only: the Wendland kernel's is a root and a cube, which the momentum
        # takes again at no cost measured (fourteenth session), and a first pass that stores
        # nothing per pair is one that LLVM vectorises (_listed_first_pass)
        self.stores_factors = not kernel.wendland
        self.gradient_factor = ti.field(float, (n, self.capacity)) if self.stores_factors else None
        self.h = kernel.h

    @ti.func
    def each_recording(self, i, task: ti.template(), state: ti.template(), relist):
        """`each` for fluid particle i, listing its pairs first where relist (the step's first
        pass over the fluid, after the sort; a kept list is not listed again)."""
        if relist:
            self.record(i)
        self._each_listed(i, task, state, True, False)

    @ti.func
    def record(self, i):
        x = self.fluid.x[i]
        count, lower = self._list(self.fluid_grid, self.fluid.x, x, i, 0, False)
        self.fluid_count[i] = count
        self.lower_count[i] = lower
        self.count[i], _ = self._list(self.wall_grid, self.walls.x, x, i, count, True)

    @ti.func
    def _list(self, grid: ti.template(), points: ti.template(), x, i, count, virtual: ti.template()):
        """Branch-free: every candidate is written at the next free slot, and the count moves
        on only for a pair (whether a candidate is in range is a coin toss, and a mispredicted
        branch on it cost more than the distance itself). A full list's later candidates land
        in the spare slot past it (they overwrote its last pair before). A particle with more
        pairs than the room walks its cells, so its count stops at one past the room: that exit
        also keeps LLVM from unrolling these loops eight times, which was a fifth of the step's
        code (0.17 s of a warm start), at no cost measured. Also the count when the walk
        reaches i itself: the fluid pairs with j < i (the columns are walked in order of index)."""
        cell = grid.cell_coords(x)
        lower = 0
        near = self._near_plate(x)
        for column in range(grid.columns):
            begin, end = grid.column_range(cell, column)
            for j in range(begin, end):
                if count > self.capacity:   # it walks its cells
                    break
                r2 = (x - points[j]).norm_sqr()
                pair = ti.select(r2 < self.reach2, ti.select(r2 > 0.0, 1, 0), 0)
                if ti.static(not self.keeps):   # a kept list's passes test the side and the sight
                    if ti.static(virtual):
                        pair = ti.select(self.walls.faces(j, x), pair, 0)
                    elif ti.static(self.screened):
                        if near:
                            pair = ti.select(self.walls.plate_between(x, points[j]), 0, pair)
                self.neighbour[i, ti.min(count, self.capacity)] = j
                if ti.static(not virtual):
                    lower = ti.select(j == i, count, lower)
                count += pair
        return count, lower

    @ti.func
    def each_listed(self, i, task: ti.template(), state: ti.template()):
        """`each` for fluid particle i from the step's list (a task without the self pair);
        a particle with more pairs than the list holds walks its cells instead."""
        self._each_listed(i, task, state, False, False)

    @ti.func
    def listed(self, i):
        return self.count[i] <= self.capacity

    @ti.func
    def each_listed_antisymmetric(self, i, task: ti.template(), state: ti.template()):
        """`each_listed` for a task whose fluid pair term is antisymmetric, run stripe by
        stripe (module docstring): the task defines `fluid_pair_term(i, j, x_ij, r2, grad_w,
        softened, state)`, which returns P_ij with a_i = sum_j m_j P_ij and P_ji = -P_ij. The
        lower index of a pair computes it, and adds -m_i P_ij to fluid.acc[j] there and then
        where j > i is listed: a listed particle skips the pairs with j < i, the first
        `lower_count` of its list; one that walks its cells computes all of its own, and its
        listed lower partners leave them to it. fluid.acc must be zero before the first stripe."""
        self._each_listed(i, task, state, False, True)

    def stripes(self) -> int:
        """Stripes of STRIPE cell columns over the fluid grid (each_listed_antisymmetric)."""
        return (self.fluid_grid.shape[0] + STRIPE - 1) // STRIPE

    @ti.func
    def stripe_range(self, stripe):
        """The first and one past the last fluid particle of a stripe (an empty range past
        the last one)."""
        g = self.fluid_grid
        first = ti.min(stripe * STRIPE, g.shape[0]) * g.shape[1]
        last = ti.min((stripe + 1) * STRIPE, g.shape[0]) * g.shape[1]
        return g.start[first], g.start[last]

    @ti.func
    def _each_listed(self, i, task: ti.template(), state: ti.template(), recording: ti.template(),
                     antisymmetric: ti.template()):
        """antisymmetric: the fluid pairs as each_listed_antisymmetric takes them."""
        ti.static_assert(not task.includes_self, "the list holds no self pairs")
        x = self.fluid.x[i]
        listed = self.listed(i)
        split = self.fluid_count[i]
        self._visit(self.fluid_grid, self.fluid.x, i, x, task, state, False, listed, 0, split, recording,
                    antisymmetric)
        self._visit(self.wall_grid, self.walls.x, i, x, task, state, True, listed, split, self.count[i], recording,
                    False)

    @ti.func
    def _visit(self, grid: ti.template(), points: ti.template(), i, x, task: ti.template(),
               state: ti.template(), virtual: ti.template(), listed, first, last, recording: ti.template(),
               antisymmetric: ti.template()):
        """Slots first..last of the list as one column, or the cell walk: one loop, so each
        task is compiled in once (a second copy for the walk cost start-up time). The first
        pass's listed fluid pairs with the Wendland kernel are the exception, as the one loop
        that LLVM vectorises (_listed_first_pass)."""
        cell = grid.cell_coords(x)
        near = self._near_plate(x)
        columns = 1
        if not listed:
            columns = grid.columns
        if ti.static(recording and not virtual and not self.stores_factors):
            if listed:
                self._listed_first_pass(i, x, first, last, task, state)
                columns = 0
        for column in range(columns):
            begin, end = first, last
            if not listed:
                begin, end = grid.column_range(cell, column)
            elif ti.static(antisymmetric):
                begin += self.lower_count[i]   # the pairs with j < i: j, the lower index, computed them
            for k in range(begin, end):
                j = k
                if listed:
                    j = self.neighbour[i, k]
                x_ij = x - points[j]
                r2 = x_ij.norm_sqr()
                visit = True
                tested = not listed
                if ti.static(self.keeps):
                    tested = True
                if tested:
                    visit = 0.0 < r2 < self.support2
                    if ti.static(virtual):
                        if visit:
                            visit = self.walls.faces(j, x)
                    elif ti.static(self.screened):
                        if visit and near:
                            visit = not self.walls.plate_between(x, points[j])
                if visit:
                    # dW/dr / r: computed by the recording pass and a walk (with the Wendland kernel, by
                    # every pass), listed for the passes after it (with the cubic spline)
                    factor, softened = 0.0, 0.0
                    if ti.static(hasattr(task, "fluid_gradient")):
                        if ti.static(recording or not self.stores_factors):
                            factor, softened = self.kernel.gradient_factor_and_softened(r2)
                            if ti.static(recording and self.stores_factors):
                                if listed:
                                    self.gradient_factor[i, k] = factor
                        elif listed:
                            factor = self.gradient_factor[i, k]
                            softened = softened_inverse_square(r2, self.h)   # compiled out where unused
                        else:
                            factor, softened = self.kernel.gradient_factor_and_softened(r2)
                    if ti.static(antisymmetric):
                        term = task.fluid_pair_term(i, j, x_ij, r2, factor * x_ij, softened, state)
                        state.acc += self.fluid.mass[j] * term
                        if j > i:
                            if self.listed(j):   # a plain store: this stripe is j's one writer now
                                self.fluid.acc[j] = self.fluid.acc[j] - self.fluid.mass[i] * term
                    else:
                        self._hand(i, j, x_ij, r2, factor, softened, task, state, virtual)

    @ti.func
    def _near_plate(self, x):
        """Whether a fluid pair of point x could pass through a baffle: x lies within the list's
        reach of a baffle's width. Elsewhere plate_between is false for every pair, so it is
        not evaluated (it cost 8% of a step on baffle_d30)."""
        near = False
        if ti.static(self.screened):
            margin = ti.static(math.sqrt(self.reach2))
            for k in ti.static(range(len(self.walls.plates))):
                left, right, _ = ti.static(self.walls.plates[k])
                if left - margin < x[0] < right + margin:
                    near = True
        return near

    @ti.func
    def _listed_first_pass(self, i, x, first, last, task: ti.template(), state: ti.template()):
        """The first pass over particle i's listed fluid pairs: with no branch and no store in
        the loop (the task's sums are its state's), LLVM vectorises it four pairs wide, and
        reorders the sums (round-off). A store of each pair's factor kept it scalar. A kept
        list's pairs beyond 2h add exact zeros: every term of this pass carries W or grad W,
        which the Wendland kernel clamps to zero there (kernel.py)."""
        near = self._near_plate(x)
        for k in range(first, last):
            j = self.neighbour[i, k]
            x_ij = x - self.fluid.x[j]
            r2 = x_ij.norm_sqr()
            if ti.static(self.keeps and self.screened):   # a pair behind a baffle adds zeros too
                if near:
                    r2 = ti.select(self.walls.plate_between(x, self.fluid.x[j]), 4.0 * self.support2, r2)
            factor, softened = self.kernel.gradient_factor_and_softened(r2)
            self._hand(i, j, x_ij, r2, factor, softened, task, state, False)

    @ti.func
    def _hand(self, i, j, x_ij, r2, factor, softened, task: ti.template(), state: ti.template(),
              virtual: ti.template()):
        """One pair to the task: with grad W = factor x_ij to a task that takes it."""
        if ti.static(hasattr(task, "fluid_gradient")):
            if ti.static(virtual):
                task.virtual_gradient(i, j, x_ij, r2, factor * x_ij, softened, state)
            else:
                task.fluid_gradient(i, j, x_ij, r2, factor * x_ij, softened, state)
        elif ti.static(virtual):
            task.virtual(i, j, x_ij, r2, state)
        else:
            task.fluid(i, j, x_ij, r2, state)

    @ti.func
    def each(self, i, x, task: ti.template(), state: ti.template()):
        """The fluid within the support of point x, then the virtual particles whose face x
        lies on (a wall acts on its own side only)."""
        self.each_fluid(i, x, task, state)
        self.each_virtual(i, x, task, state, True)

    @ti.func
    def each_fluid(self, i, x, task: ti.template(), state: ti.template()):
        """The fluid within the support of point x that no baffle hides from it."""
        self._walk(self.fluid_grid, self.fluid.x, i, x, task, state, False, True)

    @ti.func
    def each_fluid_around(self, b, x, task: ti.template(), state: ti.template()):
        """All the fluid within the support of virtual particle b at x, on both sides of its
        baffle: b's rows lie behind its face, and its task keeps the fluid in front of it."""
        self._walk(self.fluid_grid, self.fluid.x, b, x, task, state, False, False)

    @ti.func
    def each_virtual(self, i, x, task: ti.template(), state: ti.template(), facing: ti.template()):
        """facing=False visits every virtual particle in range (a wall's own interpolation)."""
        self._walk(self.wall_grid, self.walls.x, i, x, task, state, True, facing)

    @ti.func
    def _walk(self, grid: ti.template(), points: ti.template(), i, x, task: ti.template(),
              state: ti.template(), virtual: ti.template(), facing: ti.template()):
        """facing: for a virtual particle, only from the side of its face; for fluid, only in
        sight (walls.plate_between)."""
        cell = grid.cell_coords(x)
        near = self._near_plate(x)
        for column in range(grid.columns):
            begin, end = grid.column_range(cell, column)
            for j in range(begin, end):
                x_ij = x - points[j]
                r2 = x_ij.norm_sqr()
                # r = 0 only for the particle itself: kernel sums take it, gradients cannot
                if ti.static(-1.0 if task.includes_self else 0.0) < r2 < self.support2:
                    visit = True
                    if ti.static(virtual and facing):
                        visit = self.walls.faces(j, x)
                    if ti.static(not virtual and facing and self.screened):
                        if near:
                            visit = not self.walls.plate_between(x, points[j])
                    if visit:
                        factor, softened = 0.0, 0.0
                        if ti.static(hasattr(task, "fluid_gradient")):
                            factor, softened = self.kernel.gradient_factor_and_softened(r2)
                        self._hand(i, j, x_ij, r2, factor, softened, task, state, virtual)
