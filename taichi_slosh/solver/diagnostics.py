"""Checks on the solver's state, for tests and benches only: the step never calls these."""
import taichi as ti

from . import terms as physics
from .kernel import DIM
from .particles import real_array
from .structs import struct, vector

LinearGradient = struct(f=float, grad=vector(DIM))
SupportSums = struct(mass=float, gradient=vector(DIM))
SURFACE_GRADIENT = 0.3   # h |sum_j V_j grad W_ij|: 0 on a full lattice, 0.59 on its top row


@ti.data_oriented
class Diagnostics:
    includes_self = False

    def __init__(self, solver):
        self.solver = solver
        self.coefficients = ti.field(float, DIM + 1)   # f = a + b.x: a, b_x, b_y

    @ti.func
    def _linear(self, x):
        return self.coefficients[0] + ti.Vector([self.coefficients[k + 1] for k in ti.static(range(DIM))]).dot(x)

    @ti.func
    def fluid(self, i, j, x_ij, r2, s: ti.template()):
        fl = self.solver.fluid
        s.grad += fl.volume(j) * (self._linear(fl.x[j]) - s.f) * self.solver.kernel.gradient(x_ij, ti.sqrt(r2))

    @ti.func
    def virtual(self, i, b, x_ib, r2, s: ti.template()):
        w = self.solver.walls
        s.grad += w.volume(b) * (self._linear(w.x[b]) - s.f) * self.solver.kernel.gradient(x_ib, ti.sqrt(r2))

    @ti.kernel
    def _gradient_of_linear(self, out: ti.template()):
        fl = self.solver.fluid
        for i in range(fl.n):
            s = LinearGradient(f=self._linear(fl.x[i]), grad=ti.Vector.zero(float, DIM))
            self.solver.pairs.each(i, fl.x[i], self, s)
            out[i] = self.solver.corrections.full(i) @ s.grad

    def gradient_of_linear(self, a: float, b, out) -> None:
        """out_i = L_i sum_j V_j (f_j - f_i) grad W_ij for f = a + b.x over fluid and virtual
        neighbours: the KGC consistency check (exact for any linear f where L_i applies)."""
        self.coefficients.from_numpy(real_array([a, *b]))
        self._gradient_of_linear(out)

    @ti.kernel
    def _reverse_gradient(self, task: ti.template(), out: ti.template()):
        fl = self.solver.fluid
        for i in range(fl.n):
            s = LinearGradient(f=self._linear(fl.x[i]), grad=ti.Vector.zero(float, DIM))
            self.solver.pairs.each(i, fl.x[i], task, s)
            out[i] = s.grad

    def reverse_gradient_of_linear(self, a: float, b, out) -> None:
        """out_i = sum_j V_j (f_i L_j + f_j L_i) grad W_ij for f = a + b.x (walls with
        L_b = L_i): the reverse-KGC pressure gradient. Exact where the particles are
        relaxed (sum_j V_j (L_i + L_j) grad W_ij = 0), as on a lattice's bulk."""
        if not hasattr(self, "_reverse_task"):
            self._reverse_task = _ReverseGradient(self)
        self.coefficients.from_numpy(real_array([a, *b]))
        self._reverse_gradient(self._reverse_task, out)

    @ti.kernel
    def _support_pass(self, task: ti.template()):
        """Pass 1: sum_j m_j W_ij and the free-surface flag; pass 2 (task.count_surface):
        whether any free-surface particle is in reach."""
        fl = self.solver.fluid
        for i in range(fl.n):
            s = SupportSums(mass=0.0, gradient=ti.Vector.zero(float, DIM))
            if ti.static(task.count_surface):
                self.solver.pairs.each_fluid(i, fl.x[i], task, s)
                self.full[i] = int(s.mass == 0.0)   # mass: here the surface particles in reach
            else:
                self.solver.pairs.each(i, fl.x[i], task, s)
                self.mass_sum[i] = s.mass
                self.surface[i] = int(self.solver.h * s.gradient.norm() > SURFACE_GRADIENT)

    def density_consistency(self):
        """(sum_j m_j W_ij / (rho_i S) - 1, full) per fluid particle in slot order: the
        consistency of the densities with the spacing, and whether i's support is complete
        (no free-surface particle within 2h; walls complete it). S is the kernel's own sum on the
        start's square lattice (kernel.lattice_sum: 1.0105 for the Wendland kernel at h = 1.3 dx,
        0.99995 for the cubic spline), so a start in perfect order reads 0 with either kernel."""
        if not hasattr(self, "mass_sum"):
            n = self.solver.fluid.n
            self.mass_sum = ti.field(float, n)
            self.surface = ti.field(ti.i32, n)
            self.full = ti.field(ti.i32, n)
            self._sums_task = _SupportTask(self, count_surface=False)
            self._surface_task = _SupportTask(self, count_surface=True)
        self._support_pass(self._sums_task)
        self._support_pass(self._surface_task)
        rho = self.solver.fluid.rho.to_numpy()
        lattice = self.solver.kernel.lattice_sum(self.solver.dx)
        return self.mass_sum.to_numpy() / (rho * lattice) - 1.0, self.full.to_numpy().astype(bool)

    @ti.kernel
    def apply_shepard(self):
        """The Shepard filter alone, on the current state."""
        self.solver.shepard.apply(self.solver.pairs)

    @ti.kernel
    def kinetic_energy(self) -> float:
        fl = self.solver.fluid
        e = 0.0
        for i in range(fl.n):
            e += 0.5 * fl.mass[i] * fl.v[i].norm_sqr()
        return e


@ti.data_oriented
class _SupportTask:
    """sum_j m_j W_ij and sum_j V_j grad W_ij over fluid and walls; or, with count_surface,
    the number of free-surface particles in reach."""
    includes_self = True

    def __init__(self, diagnostics, count_surface: bool):
        self.diagnostics = diagnostics
        self.solver = diagnostics.solver
        self.count_surface = count_surface

    @ti.func
    def fluid(self, i, j, x_ij, r2, s: ti.template()):
        fl = self.solver.fluid
        if ti.static(self.count_surface):
            s.mass += float(self.diagnostics.surface[j])
        else:
            self._add(s, fl.mass[j], fl.rho[j], x_ij, r2)

    @ti.func
    def virtual(self, i, b, x_ib, r2, s: ti.template()):
        w = self.solver.walls
        if ti.static(not self.count_surface):
            self._add(s, w.mass[b], w.rho[b], x_ib, r2)

    @ti.func
    def _add(self, s: ti.template(), m, rho, x_ij, r2):
        r = ti.sqrt(r2)
        s.mass += m * self.solver.kernel.value(r)
        if r2 > 0.0:
            s.gradient += m / rho * self.solver.kernel.gradient(x_ij, r)


@ti.data_oriented
class _ReverseGradient:
    includes_self = False

    def __init__(self, diagnostics):
        self.diagnostics = diagnostics
        self.solver = diagnostics.solver

    """The solver's own reverse-KGC pressure term with f as the pressure, times -rho_i."""

    @ti.func
    def _add(self, s: ti.template(), i, x_ij, r2, m_j, f_j, rho_j, L_j):
        fl = self.solver.fluid
        g = self.solver.kernel.gradient(x_ij, ti.sqrt(r2))
        s.grad -= fl.rho[i] * physics.reverse_pressure_acceleration(m_j, s.f, 1.0 / fl.rho[i], f_j, 1.0 / rho_j,
                                                                    fl.L[i] @ g, L_j @ g)

    @ti.func
    def fluid(self, i, j, x_ij, r2, s: ti.template()):
        fl = self.solver.fluid
        self._add(s, i, x_ij, r2, fl.mass[j], self.diagnostics._linear(fl.x[j]), fl.rho[j], fl.L[j])

    @ti.func
    def virtual(self, i, b, x_ib, r2, s: ti.template()):
        w = self.solver.walls
        self._add(s, i, x_ib, r2, w.mass[b], self.diagnostics._linear(w.x[b]), w.rho[b], self.solver.fluid.L[i])
