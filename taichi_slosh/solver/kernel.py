"""Cubic spline kernel (Monaghan 1985), support 2h, in two dimensions: the terms, walls
and probes are written for 2D."""
import math

import numpy as np
import taichi as ti

DIM = 2
SIGMA = 10.0 / (7.0 * math.pi)
SOFTENING = 0.01   # eta^2 / h^2 of the softened 1 / (r^2 + eta^2) of the Laplacian-type pair terms


@ti.func
def kernel_value(r, h):
    """W(r, h)."""
    q = r / h
    w = 0.0
    if q < 1.0:
        w = 1.0 - 1.5 * q * q + 0.75 * q * q * q
    elif q < 2.0:
        w = 0.25 * (2.0 - q) ** 3
    return SIGMA / h**DIM * w


@ti.func
def kernel_derivative(r, h):
    """dW/dr; grad_i W_ij = x_ij / r_ij * dW/dr."""
    q = r / h
    dw = 0.0
    if q < 1.0:
        dw = -3.0 * q + 2.25 * q * q
    elif q < 2.0:
        dw = -0.75 * (2.0 - q) ** 2
    return SIGMA / h ** (DIM + 1) * dw


@ti.func
def softened_square(r2, h):
    """r^2 + 0.01 h^2: the diffusion's, the viscosities' and the Laplacian's r^2, kept
    above zero at r = 0."""
    return r2 + SOFTENING * h * h


@ti.func
def softened_inverse_square(r2, h):
    """1 / softened_square(r2, h)."""
    return 1.0 / softened_square(r2, h)


@ti.func
def gradient_factor_and_softened(r2, h):
    """dW/dr / r and softened_inverse_square(r2, h) of a pair from one division,
    1 / (r (r^2 + eta^2)): a division costs as much as the rest of a pair's kernel."""
    r = ti.sqrt(r2)
    softened_r2 = softened_square(r2, h)
    d = 1.0 / (r * softened_r2)
    return kernel_derivative(r, h) * softened_r2 * d, r * d


@ti.func
def kernel_gradient(x_ij, r, h):
    """grad_i W_ij for a pair at distance r > 0."""
    return x_ij / r * kernel_derivative(r, h)


def kernel_value_np(r, h):
    """numpy twin of kernel_value, for tests and set-up."""
    q = np.asarray(r, dtype=float) / h
    w = np.where(q < 1, 1 - 1.5 * q**2 + 0.75 * q**3, np.where(q < 2, 0.25 * (2 - q) ** 3, 0.0))
    return SIGMA / h**DIM * w
