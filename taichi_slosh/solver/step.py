"""The solver: fields grouped by owner, the one place that decides which terms compile in,
and the time integration.

A step is velocity Verlet with the density as a position-like variable, so that the
acoustic mode (rho' ~ -div v, v' ~ -grad p) is integrated symplectically:
    v += dt/2 a, x += dt v                       drift      (checks: inside tank, baffles)
    re-bin and reorder fluid by cell             sort
    virtual particle values from the fluid       walls      (Eq. 29-30, coupled SBT only)
    L_i, grad v and Reynolds stresses            gradients  (KGC and/or turbulence only)
    rho += dt drho(x, v)                         density    (Eq. 5, delta-SPH)
    virtual particle values again                walls      (new density and pressure)
    a(x, rho, v)                                 momentum   (Eq. 6, 24-28)
    v += dt/2 a                                  kick       (+ max |v|, |a|, finiteness)
    every N steps: Shepard density               (Eq. 10-11)
Evaluating the pressure with a density that lags the positions (the usual one-evaluation
leapfrog) is unconditionally unstable for that mode without density diffusion.
"""

import math
from dataclasses import dataclass, fields as dc_fields

import numpy as np
import taichi as ti

from ..settings import Case
from .geometry import GHOST, REPULSIVE, FluidLayout, WallLayout
from .grid import CellGrid
from .kernel import DIM, kernel_derivative, kernel_value
from .motion import frame_acceleration
from . import terms

# status codes, worst wins
OK, LEFT_TANK, CROSSED_BAFFLE, NON_FINITE = 0, 1, 2, 3
STATUS_TEXT = {LEFT_TANK: "particle left the tank", CROSSED_BAFFLE: "particle passed through a baffle",
               NON_FINITE: "non-finite velocity or density"}


def real_array(a):
    """a in Taichi's default float type (f32 fields take f32 arrays without a warning)."""
    return np.asarray(a, dtype=np.float32 if ti.lang.impl.get_runtime().default_fp == ti.f32 else np.float64)


@dataclass(frozen=True)
class TermSet:
    """Which terms a case needs: decided here, once, from its settings. Everything off is
    compiled out with ti.static."""
    ghost_layers: bool           # coupled SBT: ghost rows behind the repulsive row (Eq. 29-30)
    mls_walls: bool              # MLS instead of Shepard for virtual values
    wall_hydrostatic: bool       # body-force term in the ghost pressure
    density_correction: bool     # Shepard re-normalisation (Eq. 10-11)
    kgc: bool                    # kernel gradient correction (Eq. 16-17)
    turbulence: bool             # RANS eddy viscosity (Eq. 20-24)
    laminar_viscosity: bool      # Eq. (6) second term, off for an inviscid fluid
    density_diffusion: bool      # delta-SPH
    artificial_viscosity: bool   # Monaghan's alpha
    motion: bool                 # tank-frame body force of a moving tank
    rotation: bool               # its rotational part
    baffles: bool                # baffle crossing check

    @classmethod
    def for_case(cls, case: Case) -> "TermSet":
        f = case.features
        coupled = f.boundary == "coupled"
        return cls(
            ghost_layers=coupled,
            mls_walls=f.interpolation == "mls",
            wall_hydrostatic=coupled and f.wall_hydrostatic,
            density_correction=f.density_correction_interval > 0,
            kgc=f.kgc,
            turbulence=f.turbulence,
            laminar_viscosity=case.fluid.viscosity > 0,
            density_diffusion=f.density_diffusion > 0,
            artificial_viscosity=f.artificial_viscosity > 0,
            motion=case.motion.moving,
            rotation=case.motion.pitch is not None,
            baffles=len(case.baffles) > 0,
        )

    def compiled(self) -> list[str]:
        return [f.name for f in dc_fields(self) if getattr(self, f.name)]


@ti.data_oriented
class FluidParticles:
    """Moving particles, reordered by cell every step. `pid` follows each particle."""

    def __init__(self, n: int, terms_: TermSet):
        self.n = n
        self.x = ti.Vector.field(DIM, float, n)
        self.v = ti.Vector.field(DIM, float, n)
        self.rho = ti.field(float, n)
        self.mass = ti.field(float, n)
        self.pid = ti.field(ti.i32, n)
        self.acc = ti.Vector.field(DIM, float, n)
        self.drho = ti.field(float, n)
        # reorder scratch
        self.x_s = ti.Vector.field(DIM, float, n)
        self.v_s = ti.Vector.field(DIM, float, n)
        self.rho_s = ti.field(float, n)
        self.mass_s = ti.field(float, n)
        self.pid_s = ti.field(ti.i32, n)
        # per-particle gradient data, only where a term needs it
        if terms_.kgc:
            self.L = ti.Matrix.field(DIM, DIM, float, n)
            self.support_sum = ti.field(float, n)   # sum_j V_j W_ij, fluid and walls: 1 inside
        if terms_.turbulence:
            self.R = ti.Matrix.field(DIM, DIM, float, n)
            self.nu_t = ti.field(float, n)

    @ti.kernel
    def reorder(self, order: ti.template()):
        self._reorder(order)

    @ti.func
    def _reorder(self, order: ti.template()):
        for k in range(self.n):
            i = order[k]
            self.x_s[k] = self.x[i]
            self.v_s[k] = self.v[i]
            self.rho_s[k] = self.rho[i]
            self.mass_s[k] = self.mass[i]
            self.pid_s[k] = self.pid[i]
        for k in range(self.n):
            self.x[k] = self.x_s[k]
            self.v[k] = self.v_s[k]
            self.rho[k] = self.rho_s[k]
            self.mass[k] = self.mass_s[k]
            self.pid[k] = self.pid_s[k]


@ti.data_oriented
class VirtualParticles:
    """Repulsive and ghost particles, fixed in the tank frame, laid out by cell once."""

    def __init__(self, layout: WallLayout, order: np.ndarray):
        m = len(layout.position)
        self.n = m
        self.x = ti.Vector.field(DIM, float, m)
        self.normal = ti.Vector.field(DIM, float, m)
        self.depth = ti.field(float, m)
        self.reach = ti.field(float, m)
        self.kind = ti.field(ti.i32, m)
        self.mass = ti.field(float, m)
        self.rho = ti.field(float, m)
        self.v = ti.Vector.field(DIM, float, m)
        self.p = ti.field(float, m)
        self.wet = ti.field(float, m)   # Shepard sum of a repulsive particle's fluid neighbours
        self.x.from_numpy(real_array(layout.position[order]))
        self.normal.from_numpy(real_array(layout.normal[order]))
        self.depth.from_numpy(real_array(layout.depth[order]))
        self.reach.from_numpy(real_array(layout.reach[order]))
        self.kind.from_numpy(layout.kind[order].astype(np.int32))
        self.mass.from_numpy(real_array(layout.mass[order]))

    @ti.func
    def faces(self, b, x):
        """True when point x lies on the fluid side of virtual particle b's face."""
        return (x - self.x[b]).dot(self.normal[b]) > self.depth[b] - self.reach[b]


@ti.data_oriented
class Solver:
    def __init__(self, case: Case, fluid: FluidLayout, walls: WallLayout, sound_speed: float):
        self.case = case
        self.terms = TermSet.for_case(case)
        n = case.numerics
        self.dx = n.dx
        self.h = n.h_factor * n.dx
        self.support = 2.0 * self.h
        self.c = sound_speed
        self.c2 = sound_speed**2
        self.rho0 = case.fluid.density
        self.mu = case.fluid.density * case.fluid.viscosity
        self.nu = case.fluid.viscosity
        f = case.features
        self.kgc_min_det = f.kgc_min_det
        self.kgc_min_support = f.kgc_min_support
        self.cs = f.smagorinsky
        self.ci = f.isotropic_coefficient
        self.delta = f.density_diffusion
        self.alpha = f.artificial_viscosity
        self.centre = tuple(float(v) for v in case.motion.centre)
        self.tank = (case.tank.length, case.tank.height)
        self.baffle_list = [(b.x - b.thickness / 2, b.x + b.thickness / 2, b.height) for b in case.baffles]

        pad = (walls.depth.max() if len(walls.depth) else 0.0) + self.support
        lower = (-pad, -pad)
        upper = (self.tank[0] + pad, self.tank[1] + pad)
        self.fluid_grid = CellGrid(lower, upper, self.support, len(fluid.position))
        self.wall_grid = CellGrid(lower, upper, self.support, len(walls.position))
        self.fluid = FluidParticles(len(fluid.position), self.terms)
        self.walls = VirtualParticles(walls, self.wall_grid.bin_static(walls.position))

        # [0] max |v|, [1] max |a|, [2] max nu_t, [3] KGC fallbacks, [4] error code, [5] its slot
        self.status = ti.field(float, 6)

        rho = self.rho0 * (1.0 + case.fluid.gravity * (fluid.surface - fluid.position[:, 1]) / self.c2)
        self.fluid.x.from_numpy(real_array(fluid.position))
        self.fluid.rho.from_numpy(real_array(rho))
        self.fluid.mass.from_numpy(real_array(fluid.mass))
        self.fluid.pid.from_numpy(np.arange(self.fluid.n, dtype=np.int32))
        self.walls.rho.fill(self.rho0)

    # ---------------------------------------------------------------- helpers
    @ti.func
    def pressure(self, rho):
        return terms.gauge_pressure(rho, self.rho0, self.c2)

    @ti.func
    def body_force(self, x, v, gx: float, gy: float, omega: float, alpha: float):
        g = ti.Vector([gx, gy])
        if ti.static(self.terms.rotation):
            g = frame_acceleration(x, v, ti.Vector(self.centre), g, omega, alpha)
        return g

    @ti.func
    def flag(self, code, i):
        old = ti.atomic_max(self.status[4], float(code))
        if old < code:
            self.status[5] = float(i)

    # ---------------------------------------------------------------- integration
    @ti.func
    def _drift(self, dt: float):
        L, H = ti.static(self.tank)
        e = ti.static(0.5 * self.dx)  # the repulsive row: no fluid particle gets behind it
        for i in range(self.fluid.n):
            self.fluid.v[i] += 0.5 * dt * self.fluid.acc[i]
            old = self.fluid.x[i]
            new = old + dt * self.fluid.v[i]
            self.fluid.x[i] = new
            if not (-e <= new[0] <= L + e and -e <= new[1] <= H + e):
                self.flag(LEFT_TANK, i)
            if ti.static(self.terms.baffles):
                for k in ti.static(range(len(self.baffle_list))):
                    left, right, top = ti.static(self.baffle_list[k])
                    if new[1] < top:
                        inside = left < new[0] < right
                        swapped = (old[0] <= left and new[0] >= right) or (old[0] >= right and new[0] <= left)
                        if inside or swapped:
                            self.flag(CROSSED_BAFFLE, i)

    @ti.func
    def _kick(self, dt: float):
        for k in ti.static(range(3)):
            self.status[k] = 0.0
        for i in range(self.fluid.n):
            self.fluid.v[i] += 0.5 * dt * self.fluid.acc[i]
            v, a, rho = self.fluid.v[i], self.fluid.acc[i], self.fluid.rho[i]
            if not (ti.abs(v.sum() + rho) < 1e30):  # NaN compares false
                self.flag(NON_FINITE, i)
            ti.atomic_max(self.status[0], v.norm())
            ti.atomic_max(self.status[1], a.norm())
            if ti.static(self.terms.turbulence):
                ti.atomic_max(self.status[2], self.fluid.nu_t[i])

    def sort(self):
        self.fluid_grid.bin(self.fluid.x, self.fluid.n)
        self.fluid.reorder(self.fluid_grid.order)

    # ---------------------------------------------------------------- walls (Eq. 29-30)
    @ti.func
    def virtual_value(self, b, gx, gy, omega, alpha, from_repulsive: ti.template()):
        """Normalised interpolation of density (or pressure), velocity onto virtual b."""
        xb = self.walls.x[b]
        gb = self.body_force(xb, ti.Vector.zero(float, DIM), gx, gy, omega, alpha)
        moment = ti.Matrix.zero(float, 3, 3)           # MLS: sum W V P P^T, P = (1, x_j - x_b)
        rhs = ti.Matrix.zero(float, 3, 3)              # columns: scalar, v_x, v_y
        cb = self.fluid_grid.cell_coords(xb)
        for off in range(self.fluid_grid.columns):
            begin, end = self.fluid_grid.column_range(cb, off)
            for j in range(begin, end):
                xj = self.fluid.x[j]
                r = (xb - xj).norm()
                if r < self.support and self.walls.faces(b, xj):
                    rhoj = self.fluid.rho[j]
                    wv = kernel_value(r, self.h) * self.fluid.mass[j] / rhoj
                    moment, rhs = self._accumulate(moment, rhs, wv, xj - xb, self._carried(rhoj, xb - xj, gb), self.fluid.v[j])
        if ti.static(from_repulsive):
            wb = self.wall_grid.cell_coords(xb)
            for off in range(self.wall_grid.columns):
                begin, end = self.wall_grid.column_range(wb, off)
                for j in range(begin, end):
                    if self.walls.kind[j] == REPULSIVE and self.walls.normal[j].dot(self.walls.normal[b]) > 0.0:
                        xj = self.walls.x[j]
                        r = (xb - xj).norm()
                        if r < self.support and self.walls.wet[j] > 0.0:
                            rhoj = self.walls.rho[j]
                            wv = kernel_value(r, self.h) * self.walls.mass[j] / rhoj
                            # repulsive velocities are mirrored; un-mirror before using them
                            moment, rhs = self._accumulate(moment, rhs, wv, xj - xb, self._carried(rhoj, xb - xj, gb), -self.walls.v[j])
        value = ti.Vector([0.0, 0.0, 0.0])
        if ti.static(not from_repulsive):
            self.walls.wet[b] = moment[0, 0]
        if moment[0, 0] > 1e-6:
            value = ti.Vector([rhs[0, 0], rhs[0, 1], rhs[0, 2]]) / moment[0, 0]   # Shepard
            if ti.static(self.terms.mls_walls):
                if ti.abs(moment.determinant()) > 1e-6 * moment[0, 0] ** 3 * self.h**4:
                    coeff = moment.inverse() @ rhs
                    value = ti.Vector([coeff[0, 0], coeff[0, 1], coeff[0, 2]])
            scalar = value[0]
            rho, p = 0.0, 0.0
            if ti.static(self.terms.wall_hydrostatic):
                p = scalar
            else:
                p = self.pressure(scalar)
            # a wall pushes, it does not pull: with suction, a film running up a wall is drawn
            # through the gaps of the repulsive row (measured in the pitch case)
            p = ti.max(p, 0.0)
            rho = self.rho0 + p / self.c2
            self.walls.rho[b] = rho
            self.walls.p[b] = p
            self.walls.v[b] = -ti.Vector([value[1], value[2]])  # no-slip, walls at rest (30)
        else:  # no fluid near: the rest state
            self.walls.rho[b] = self.rho0
            self.walls.p[b] = 0.0
            self.walls.v[b] = ti.Vector.zero(float, DIM)

    @ti.func
    def _carried(self, rhoj, x_bj, gb):
        """What a neighbour contributes to the virtual scalar: its pressure with the body-force
        term rho_j g.(x_b - x_j) (Adami et al. 2012), or its density (Eq. 29)."""
        s = rhoj
        if ti.static(self.terms.wall_hydrostatic):
            s = self.pressure(rhoj) + rhoj * gb.dot(x_bj)
        return s

    @ti.func
    def _accumulate(self, moment, rhs, wv, d, scalar, v):
        P = ti.Vector([1.0, d[0], d[1]])
        if ti.static(self.terms.mls_walls):
            moment += wv * P.outer_product(P)
        else:
            moment[0, 0] += wv
        q = ti.Vector([scalar, v[0], v[1]])
        if ti.static(self.terms.mls_walls):
            rhs += wv * P.outer_product(q)
        else:
            for c in ti.static(range(3)):
                rhs[0, c] += wv * q[c]
        return moment, rhs

    @ti.kernel
    def interpolate_repulsive(self, gx: float, gy: float, omega: float, alpha: float):
        self._interpolate_repulsive(gx, gy, omega, alpha)

    @ti.func
    def _interpolate_repulsive(self, gx: float, gy: float, omega: float, alpha: float):
        for b in range(self.walls.n):
            if self.walls.kind[b] == REPULSIVE:
                self.virtual_value(b, gx, gy, omega, alpha, False)

    @ti.kernel
    def interpolate_ghosts(self, gx: float, gy: float, omega: float, alpha: float):
        self._interpolate_ghosts(gx, gy, omega, alpha)

    @ti.func
    def _interpolate_ghosts(self, gx: float, gy: float, omega: float, alpha: float):
        for b in range(self.walls.n):
            if self.walls.kind[b] == GHOST:
                self.virtual_value(b, gx, gy, omega, alpha, True)

    def interpolate_walls(self, gx, gy, omega, alpha):
        """Repulsive particles from the fluid, then ghosts from fluid and repulsive particles."""
        self.interpolate_repulsive(gx, gy, omega, alpha)
        if self.terms.ghost_layers:
            self.interpolate_ghosts(gx, gy, omega, alpha)

    # ---------------------------------------------------------------- KGC and turbulence
    @ti.kernel
    def prepare_gradients(self):
        self._prepare_gradients()

    @ti.func
    def _prepare_gradients(self):
        """L_i (Eq. 17) and, with turbulence, the Reynolds stress R_i (Eq. 21-23)."""
        self.status[3] = 0.0
        for i in range(self.fluid.n):
            xi, vi = self.fluid.x[i], self.fluid.v[i]
            M = ti.Matrix.zero(float, DIM, DIM)   # sum V_j grad W (x) (x_j - x_i)
            support = kernel_value(0.0, self.h) * self.fluid.mass[i] / self.fluid.rho[i]
            G = ti.Matrix.zero(float, DIM, DIM)   # sum V_j (v_j - v_i) (x) grad W
            ci = self.fluid_grid.cell_coords(xi)
            for off in range(self.fluid_grid.columns):
                begin, end = self.fluid_grid.column_range(ci, off)
                for j in range(begin, end):
                    x_ij = xi - self.fluid.x[j]
                    r = x_ij.norm()
                    if 0.0 < r < self.support:
                        gw = x_ij / r * kernel_derivative(r, self.h)
                        V = self.fluid.mass[j] / self.fluid.rho[j]
                        M += V * gw.outer_product(-x_ij)
                        G += V * (self.fluid.v[j] - vi).outer_product(gw)
                        support += V * kernel_value(r, self.h)
            wi = self.wall_grid.cell_coords(xi)
            for off in range(self.wall_grid.columns):
                begin, end = self.wall_grid.column_range(wi, off)
                for b in range(begin, end):
                    x_ib = xi - self.walls.x[b]
                    r = x_ib.norm()
                    if 0.0 < r < self.support and self.walls.faces(b, xi):
                        gw = x_ib / r * kernel_derivative(r, self.h)
                        V = self.walls.mass[b] / self.walls.rho[b]
                        M += V * gw.outer_product(-x_ib)
                        G += V * (self.walls.v[b] - vi).outer_product(gw)
                        support += V * kernel_value(r, self.h)
            L = ti.Matrix.identity(float, DIM)
            if ti.static(self.terms.kgc):
                if M.determinant() > self.kgc_min_det:
                    L = M.inverse()
                else:
                    ti.atomic_add(self.status[3], 1.0)
                self.fluid.L[i] = L
                self.fluid.support_sum[i] = support
            if ti.static(self.terms.turbulence):
                S = terms.strain_rate(G @ L.transpose())
                nu_t = terms.eddy_viscosity(S, self.cs, self.h)
                self.fluid.nu_t[i] = nu_t
                self.fluid.R[i] = terms.reynolds_stress(S, nu_t, self.ci, self.h)

    # ---------------------------------------------------------------- density (Eq. 5)
    @ti.func
    def _update_density(self, dt: float, gx: float, gy: float, omega: float, alpha: float):
        for i in range(self.fluid.n):
            xi, vi, rhoi = self.fluid.x[i], self.fluid.v[i], self.fluid.rho[i]
            Li = self.bulk_correction(i)
            gi = ti.Vector([gx, gy])
            if ti.static(self.terms.density_diffusion and self.terms.rotation):
                gi = self.body_force(xi, ti.Vector.zero(float, DIM), gx, gy, omega, alpha)
            drho = 0.0
            ci = self.fluid_grid.cell_coords(xi)
            for off in range(self.fluid_grid.columns):
                begin, end = self.fluid_grid.column_range(ci, off)
                for j in range(begin, end):
                    x_ij = xi - self.fluid.x[j]
                    r2 = x_ij.norm_sqr()
                    if 0.0 < r2 < self.support**2:
                        r = ti.sqrt(r2)
                        grad_w = x_ij / r * kernel_derivative(r, self.h)
                        mj = self.fluid.mass[j]
                        drho += terms.continuity_rate(mj, vi - self.fluid.v[j], Li @ grad_w)
                        if ti.static(self.terms.density_diffusion):
                            rhoj = self.fluid.rho[j]
                            jump = self.rho0 * gi.dot(-x_ij) / self.c2
                            drho += terms.density_diffusion(self.delta, self.h, self.c, mj / rhoj, rhoi, rhoj,
                                                            jump, x_ij, r2, grad_w)
            wi = self.wall_grid.cell_coords(xi)
            for off in range(self.wall_grid.columns):
                begin, end = self.wall_grid.column_range(wi, off)
                for b in range(begin, end):
                    x_ib = xi - self.walls.x[b]
                    r2 = x_ib.norm_sqr()
                    if 0.0 < r2 < self.support**2 and self.walls.faces(b, xi):
                        r = ti.sqrt(r2)
                        grad_w = x_ib / r * kernel_derivative(r, self.h)
                        drho += terms.continuity_rate(self.walls.mass[b], vi - self.walls.v[b], Li @ grad_w)
            self.fluid.drho[i] = drho
        for i in range(self.fluid.n):
            self.fluid.rho[i] += dt * self.fluid.drho[i]

    @ti.func
    def correction(self, i):
        L = ti.Matrix.identity(float, DIM)
        if ti.static(self.terms.kgc):
            L = self.fluid.L[i]
        return L

    @ti.func
    def bulk_correction(self, i):
        """L_i for the pressure term (6) and the continuity (5) only where the kernel support
        is complete. On a free-surface particle L_i amplifies the p_i sum_j grad W push of the
        symmetric form (the column no longer rests on the bottom: -3.7% bottom pressure), and
        in the continuity it grows surface noise with resolution (first-mode gauge RMS 0.41
        of the amplitude at 24 particles across, 0.26 without)."""
        L = ti.Matrix.identity(float, DIM)
        if ti.static(self.terms.kgc):
            if self.fluid.support_sum[i] >= self.kgc_min_support:
                L = self.fluid.L[i]
        return L

    # ---------------------------------------------------------------- momentum (Eq. 6)
    @ti.func
    def _momentum(self, gx: float, gy: float, omega: float, alpha: float):
        for i in range(self.fluid.n):
            xi, vi, rhoi = self.fluid.x[i], self.fluid.v[i], self.fluid.rho[i]
            pi = self.pressure(rhoi)
            Li = self.bulk_correction(i)
            Ri = ti.Matrix.zero(float, DIM, DIM)
            if ti.static(self.terms.turbulence):
                Ri = self.fluid.R[i]
            acc = ti.Vector.zero(float, DIM)
            ci = self.fluid_grid.cell_coords(xi)
            for off in range(self.fluid_grid.columns):
                begin, end = self.fluid_grid.column_range(ci, off)
                for j in range(begin, end):
                    x_ij = xi - self.fluid.x[j]
                    r2 = x_ij.norm_sqr()
                    if 0.0 < r2 < self.support**2:
                        rhoj = self.fluid.rho[j]
                        Rj = ti.Matrix.zero(float, DIM, DIM)
                        if ti.static(self.terms.turbulence):
                            Rj = self.fluid.R[j]
                        acc += self.pair_acceleration(x_ij, r2, vi - self.fluid.v[j], rhoi, pi, rhoj,
                                                      self.pressure(rhoj), self.fluid.mass[j], Li, Ri, Rj)
            wi = self.wall_grid.cell_coords(xi)
            for off in range(self.wall_grid.columns):
                begin, end = self.wall_grid.column_range(wi, off)
                for b in range(begin, end):
                    x_ib = xi - self.walls.x[b]
                    r2 = x_ib.norm_sqr()
                    if 0.0 < r2 < self.support**2 and self.walls.faces(b, xi):
                        # a wall carries the stress of the fluid beside it (zero normal gradient)
                        acc += self.pair_acceleration(x_ib, r2, vi - self.walls.v[b], rhoi, pi, self.walls.rho[b],
                                                      self.walls.p[b], self.walls.mass[b], Li, Ri, Ri)
                        if self.walls.kind[b] == REPULSIVE:
                            acc += terms.repulsive_force(x_ib, ti.sqrt(r2), self.h, self.dx, self.c2)
            acc += self.body_force(xi, vi, gx, gy, omega, alpha)
            self.fluid.acc[i] = acc

    @ti.func
    def pair_acceleration(self, x_ij, r2, v_ij, rhoi, pi, rhoj, pj, mj, Li, Ri, Rj):
        r = ti.sqrt(r2)
        grad_w = x_ij / r * kernel_derivative(r, self.h)
        grad_c = Li @ grad_w
        acc = terms.pressure_acceleration(mj, pi, rhoi, pj, rhoj, grad_c)
        if ti.static(self.terms.laminar_viscosity):
            acc += terms.laminar_viscosity(mj, self.mu * rhoi / self.rho0, self.mu * rhoj / self.rho0,
                                           rhoi, rhoj, x_ij, r2, v_ij, grad_w, self.h)
        if ti.static(self.terms.turbulence):
            acc += terms.turbulent_stress_acceleration(mj, Ri, rhoi, Rj, rhoj, grad_c)
        if ti.static(self.terms.artificial_viscosity):
            acc += terms.artificial_viscosity(mj, self.alpha, self.c, self.h, rhoi, rhoj, x_ij, r2, v_ij, grad_w)
        return acc

    # ---------------------------------------------------------------- density correction
    @ti.kernel
    def shepard_density(self):
        self._shepard_density(1)

    @ti.func
    def _shepard_density(self, run: ti.i32):
        """Eq. (10)-(11): rho_i = sum m_j W_ij / sum V_j W_ij, self included."""
        for i in range(self.fluid.n):
            if not run:
                continue
            xi = self.fluid.x[i]
            mass_sum = 0.0
            volume_sum = 0.0
            ci = self.fluid_grid.cell_coords(xi)
            for off in range(self.fluid_grid.columns):
                begin, end = self.fluid_grid.column_range(ci, off)
                for j in range(begin, end):
                    r = (xi - self.fluid.x[j]).norm()
                    if r < self.support:
                        w = kernel_value(r, self.h)
                        mass_sum += self.fluid.mass[j] * w
                        volume_sum += self.fluid.mass[j] / self.fluid.rho[j] * w
            wi = self.wall_grid.cell_coords(xi)
            for off in range(self.wall_grid.columns):
                begin, end = self.wall_grid.column_range(wi, off)
                for b in range(begin, end):
                    r = (xi - self.walls.x[b]).norm()
                    if r < self.support and self.walls.faces(b, xi):
                        w = kernel_value(r, self.h)
                        mass_sum += self.walls.mass[b] * w
                        volume_sum += self.walls.mass[b] / self.walls.rho[b] * w
            self.fluid.rho_s[i] = mass_sum / volume_sum
        for i in range(self.fluid.n):
            if run:
                self.fluid.rho[i] = self.fluid.rho_s[i]

    # ---------------------------------------------------------------- one step, one launch
    @ti.kernel
    def advance(self, dt: float, gx: float, gy: float, omega: float, alpha: float,
                shepard: ti.i32) -> ti.types.vector(6, float):
        """The whole step of the module docstring in one kernel: each phase's loop is a
        top-level loop, so they run in order, each in parallel (launch overhead once).
        Returns `status` (a second launch to read it cost 0.2 ms a step)."""
        self._drift(dt)
        self.fluid_grid._bin(self.fluid.x, self.fluid.n)
        self.fluid._reorder(self.fluid_grid.order)
        self._interpolate_repulsive(gx, gy, omega, alpha)
        if ti.static(self.terms.ghost_layers):
            self._interpolate_ghosts(gx, gy, omega, alpha)
        if ti.static(self.terms.kgc or self.terms.turbulence):
            self._prepare_gradients()
        self._update_density(dt, gx, gy, omega, alpha)
        self._interpolate_repulsive(gx, gy, omega, alpha)
        if ti.static(self.terms.ghost_layers):
            self._interpolate_ghosts(gx, gy, omega, alpha)
        self._momentum(gx, gy, omega, alpha)
        self._kick(dt)
        if ti.static(self.terms.density_correction):
            self._shepard_density(shepard)
        return ti.Vector([self.status[k] for k in ti.static(range(6))])

    # ---------------------------------------------------------------- diagnostics
    @ti.kernel
    def gradient_of_linear(self, a: float, bx: float, by: float, out: ti.template()):
        """sum_j V_j (f_j - f_i) L_i grad W for f = a + b.x over fluid and virtual neighbours:
        the KGC consistency check (exact for any linear f where L_i is applied)."""
        for i in range(self.fluid.n):
            xi = self.fluid.x[i]
            b = ti.Vector([bx, by])
            fi = a + b.dot(xi)
            g = ti.Vector.zero(float, DIM)
            ci = self.fluid_grid.cell_coords(xi)
            for off in range(self.fluid_grid.columns):
                begin, end = self.fluid_grid.column_range(ci, off)
                for j in range(begin, end):
                    x_ij = xi - self.fluid.x[j]
                    r = x_ij.norm()
                    if 0.0 < r < self.support:
                        V = self.fluid.mass[j] / self.fluid.rho[j]
                        g += V * (a + b.dot(self.fluid.x[j]) - fi) * x_ij / r * kernel_derivative(r, self.h)
            wi = self.wall_grid.cell_coords(xi)
            for off in range(self.wall_grid.columns):
                begin, end = self.wall_grid.column_range(wi, off)
                for k in range(begin, end):
                    x_ik = xi - self.walls.x[k]
                    r = x_ik.norm()
                    if 0.0 < r < self.support and self.walls.faces(k, xi):
                        V = self.walls.mass[k] / self.walls.rho[k]
                        g += V * (a + b.dot(self.walls.x[k]) - fi) * x_ik / r * kernel_derivative(r, self.h)
            out[i] = self.correction(i) @ g


    @ti.kernel
    def kinetic_energy(self) -> float:
        e = 0.0
        for i in range(self.fluid.n):
            e += 0.5 * self.fluid.mass[i] * self.fluid.v[i].norm_sqr()
        return e
