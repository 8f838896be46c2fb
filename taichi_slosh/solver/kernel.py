"""The smoothing kernels, support 2h, in two dimensions (the terms, walls and probes are
written for 2D):
- `wendland_c2` (Wendland 1995): W = 7 / (4 pi h^2) (1 - q/2)^4 (2q + 1), the default's, at
  h = 1.4 dx (settings.KERNEL_H_FACTOR). Its Fourier transform is positive, so it resists the
  pairing and clumping that the cubic spline allows (Dehnen & Aly 2012): the lattice stays
  nearer its order, where the reverse KGC's zero-order error is small (docs/benchmarks.md,
  "Eleventh round"). At 1.5 dx a row of the square start slid off under pressure ("Fourteenth round").
- `cubic_spline` (Monaghan 1985), at h = 1.3 dx: the paper's, and the other presets'.
On a square lattice, sum_j W_ij dx^2 is 1.0067 for the Wendland kernel at 1.4 dx and 0.99995 for
the cubic spline at 1.3 dx (`lattice_sum`); the corrections and Shepard sums normalise it away."""
import math

import numpy as np
import taichi as ti

from ..settings import KERNELS

DIM = 2
SOFTENING = 0.01   # eta^2 / h^2 of the softened 1 / (r^2 + eta^2) of the Laplacian-type pair terms
_SIGMA = {"wendland_c2": 7.0 / (4.0 * math.pi), "cubic_spline": 10.0 / (7.0 * math.pi)}


@ti.data_oriented
class SmoothingKernel:
    """W(r) and dW/dr of one kernel at one smoothing length h."""

    def __init__(self, kind: str, h: float):
        if kind not in KERNELS:
            raise ValueError(f"kernel: must be one of {', '.join(KERNELS)}, got {kind!r}")
        self.kind, self.h = kind, h
        self.wendland = kind == "wendland_c2"
        self.value_scale = _SIGMA[kind] / h**DIM            # sigma / h^2
        self.derivative_scale = _SIGMA[kind] / h ** (DIM + 1)   # sigma / h^3

    @classmethod
    def for_case(cls, case) -> "SmoothingKernel":
        return cls(case.features.kernel, case.h_factor * case.numerics.dx)

    @ti.func
    def value(self, r):
        """W(r, h)."""
        q = r / self.h
        w = 0.0
        if ti.static(self.wendland):
            if q < 2.0:
                w = (1.0 - 0.5 * q) ** 4 * (2.0 * q + 1.0)
        else:
            if q < 1.0:
                w = 1.0 - 1.5 * q * q + 0.75 * q * q * q
            elif q < 2.0:
                w = 0.25 * (2.0 - q) ** 3
        return self.value_scale * w

    @ti.func
    def derivative(self, r):
        """dW/dr; grad_i W_ij = x_ij / r_ij * dW/dr."""
        q = r / self.h
        dw = 0.0
        if ti.static(self.wendland):
            if q < 2.0:
                dw = -5.0 * q * (1.0 - 0.5 * q) ** 3
        else:
            if q < 1.0:
                dw = -3.0 * q + 2.25 * q * q
            elif q < 2.0:
                dw = -0.75 * (2.0 - q) ** 2
        return self.derivative_scale * dw

    @ti.func
    def hessian_form(self, x_ij, r2, u):
        """u . (grad grad W_ij) u = f |u|^2 + (df/dr / r) (u . x_ij)^2, f = dW/dr / r: the
        second-order change of W_ij as x_ij moves along u (rates.midpoint_continuity)."""
        r = ti.max(ti.sqrt(r2), 1e-9 * self.h)   # a pair on top of itself: u . x_ij = 0
        q = r / self.h
        f, g = 0.0, 0.0
        if ti.static(self.wendland):
            t = ti.max(1.0 - 0.5 * q, 0.0)
            f = ti.static(-5.0 * self.derivative_scale / self.h) * t * t * t
            g = ti.static(7.5 * self.derivative_scale / self.h**2) * t * t / r
        else:
            d2w = 0.0
            if q < 1.0:
                d2w = -3.0 + 4.5 * q
            elif q < 2.0:
                d2w = 1.5 * (2.0 - q)
            f = self.derivative(r) / r
            g = (ti.static(self.derivative_scale / self.h) * d2w - f) / (r * r)
        ux = u.dot(x_ij)
        return f * u.norm_sqr() + g * ux * ux

    @ti.func
    def gradient(self, x_ij, r):
        """grad_i W_ij for a pair at distance r > 0."""
        return x_ij / r * self.derivative(r)

    @ti.func
    def gradient_factor_and_softened(self, r2):
        """dW/dr / r and softened_inverse_square(r2, h) of a pair at r2 < (2h)^2. The Wendland
        kernel's dW/dr / r = -5 sigma / h^4 (1 - q/2)^3 needs no division by r, so its root and
        the softened division run side by side; the cubic spline's takes both from one division,
        1 / (r (r^2 + eta^2)), after the root."""
        r = ti.sqrt(r2)
        factor, softened = 0.0, 0.0
        if ti.static(self.wendland):
            factor = ti.static(-5.0 * self.derivative_scale / self.h) * \
                ti.max(1.0 - ti.static(0.5 / self.h) * r, 0.0) ** 3
            softened = softened_inverse_square(r2, self.h)
        else:
            softened_r2 = softened_square(r2, self.h)
            d = 1.0 / (r * softened_r2)
            factor, softened = self.derivative(r) * softened_r2 * d, r * d
        return factor, softened

    def value_np(self, r):
        """numpy twin of value, for tests, set-up and diagnostics."""
        q = np.asarray(r, dtype=float) / self.h
        if self.wendland:
            w = np.where(q < 2, (1 - 0.5 * q) ** 4 * (2 * q + 1), 0.0)
        else:
            w = np.where(q < 1, 1 - 1.5 * q**2 + 0.75 * q**3, np.where(q < 2, 0.25 * (2 - q) ** 3, 0.0))
        return self.value_scale * w

    def derivative_np(self, r):
        """numpy twin of derivative."""
        q = np.asarray(r, dtype=float) / self.h
        if self.wendland:
            dw = np.where(q < 2, -5 * q * (1 - 0.5 * q) ** 3, 0.0)
        else:
            dw = np.where(q < 1, -3 * q + 2.25 * q**2, np.where(q < 2, -0.75 * (2 - q) ** 2, 0.0))
        return self.derivative_scale * dw

    def row_sliding_stiffness(self, dx: float, row: int = 0, depth_rows: int = 40, wall_rows: int = 4) -> float:
        """How the square start holds one fluid row (0 = the bottom one) sliding sideways as a
        whole over the others, under the hydrostatic pressure of a fill depth_rows deep, with
        wall_rows virtual rows below it that carry the same pressure: d a_x / d delta at
        delta = 0, in units of g / dx, of the pressure pair -m_j (p_i + p_j) / rho^2 grad W.
        It is a lattice sum of d2W/dx2, whose sign changes with h / dx. Negative: the row is held.
        Positive: it slides off, as exp(sqrt(K g / dx) t) (docs/benchmarks.md, "Fourteenth round")."""
        reach = math.ceil(2 * self.h / dx) + 2   # columns beyond the support on either side
        columns = np.arange(-reach, reach + 1) * dx
        heights = np.concatenate([(np.arange(depth_rows) + 0.5) * dx, -(np.arange(wall_rows) + 0.5) * dx])
        y_i = (row + 0.5) * dx
        depth = depth_rows * dx
        def acceleration(delta):
            a = 0.0
            for y_j in heights:
                if y_j == y_i:
                    continue
                x_ij, y_ij = delta - columns, y_i - y_j
                r = np.hypot(x_ij, y_ij)
                # p / rho = g (depth - y), m_j / rho = dx^2
                a -= np.sum((2 * depth - y_i - y_j) * dx**2 * self.derivative_np(r) * x_ij / r)
            return a
        step = 1e-4 * dx
        return (acceleration(step) - acceleration(-step)) / (2 * step) * dx

    def lattice_sum(self, dx: float) -> float:
        """sum_j W_ij dx^2 over a full square lattice of spacing dx (1 for an exact partition of unity)."""
        k = math.ceil(2.0 * self.h / dx) + 1
        i, j = np.meshgrid(np.arange(-k, k + 1), np.arange(-k, k + 1))
        return float(self.value_np(np.hypot(i, j) * dx).sum() * dx**2)


@ti.func
def softened_square(r2, h):
    """r^2 + 0.01 h^2: the diffusion's, the viscosities' and the Laplacian's r^2, kept
    above zero at r = 0."""
    return r2 + SOFTENING * h * h


@ti.func
def softened_inverse_square(r2, h):
    """1 / softened_square(r2, h)."""
    return 1.0 / softened_square(r2, h)
