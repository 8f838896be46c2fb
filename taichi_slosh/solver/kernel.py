"""The smoothing kernels, support 2h, in two dimensions (the terms, walls and probes are
written for 2D):
- `wendland_c2` (Wendland 1995): W = 7 / (4 pi h^2) (1 - q/2)^4 (2q + 1), the default's, at
  h = 1.5 dx. Its Fourier transform is positive, so it resists the pairing and clumping that the
  cubic spline allows (Dehnen & Aly 2012): the lattice stays nearer its order, where the reverse
  KGC's zero-order error is small (docs/benchmarks.md, "Eleventh round").
- `cubic_spline` (Monaghan 1985), at h = 1.3 dx: the paper's, and the other presets'.
On a square lattice, sum_j W_ij dx^2 is 1.0051 for the Wendland kernel at 1.5 dx and 0.99995 for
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
    def gradient(self, x_ij, r):
        """grad_i W_ij for a pair at distance r > 0."""
        return x_ij / r * self.derivative(r)

    @ti.func
    def gradient_factor_and_softened(self, r2):
        """dW/dr / r and softened_inverse_square(r2, h) of a pair from one division,
        1 / (r (r^2 + eta^2)): a division costs as much as the rest of a pair's kernel."""
        r = ti.sqrt(r2)
        softened_r2 = softened_square(r2, self.h)
        d = 1.0 / (r * softened_r2)
        return self.derivative(r) * softened_r2 * d, r * d

    def value_np(self, r):
        """numpy twin of value, for tests, set-up and diagnostics."""
        q = np.asarray(r, dtype=float) / self.h
        if self.wendland:
            w = np.where(q < 2, (1 - 0.5 * q) ** 4 * (2 * q + 1), 0.0)
        else:
            w = np.where(q < 1, 1 - 1.5 * q**2 + 0.75 * q**3, np.where(q < 2, 0.25 * (2 - q) ** 3, 0.0))
        return self.value_scale * w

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
