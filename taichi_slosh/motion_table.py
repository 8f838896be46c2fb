"""Measured tank motion: a time series from a CSV file, as a cubic smoothing spline.

The file has a header row naming its columns, then one row per sample, e.g.

    t,surge,pitch
    0.00,0.0000,0.00
    0.05,0.0012,0.31

time in s, surge in m, pitch in degrees ('#' starts a comment line). The spline is the
natural cubic smoothing spline of Reinsch (1967): it minimises
sum (y_i - g(t_i))^2 + lam * integral g''^2, so velocities and accelerations are the
spline's own derivatives, not finite differences of noisy samples. With
smoothing_period = 0 it interpolates the samples; otherwise lam is set so that a motion of
that period is halved and one of period T keeps 1 / (1 + (smoothing_period / T)^4) of its
amplitude (evenly spaced samples). Numpy only; nothing here imports Taichi.
"""
from __future__ import annotations

import csv
import math
import os
from functools import lru_cache

import numpy as np

from .settings import CaseError


def read_columns(path: str, where: str) -> dict[str, np.ndarray]:
    """The named columns of a CSV file as float arrays; CaseError naming `where` otherwise."""
    if not os.path.isfile(path):
        raise CaseError(f"{where}.file: no such file {path!r}")
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].lstrip().startswith("#")]
    if len(rows) < 5:
        raise CaseError(f"{where}.file: {path} needs a header row and at least 4 samples, has {len(rows)} rows")
    names = [n.strip() for n in rows[0]]
    data = np.full((len(rows) - 1, len(names)), np.nan)
    for k, row in enumerate(rows[1:]):
        if len(row) != len(names):
            raise CaseError(f"{where}.file: {path} row {k + 2} has {len(row)} values, the header {len(names)}")
        for c, text in enumerate(row):
            try:
                data[k, c] = float(text)
            except ValueError:
                raise CaseError(f"{where}.file: {path} row {k + 2}, column {names[c]!r}: not a number ({text.strip()!r})")
    return {n: data[:, c] for c, n in enumerate(names)}


class SmoothingSpline:
    """Natural cubic smoothing spline through (t, y); value and derivatives at any t."""

    def __init__(self, t, y, smoothing_period: float = 0.0):
        t, y = np.asarray(t, float), np.asarray(y, float)
        # the end cubic: through the last 4 samples, or fitted over one smoothing period
        window = max(4, int(np.count_nonzero(t - t[0] <= smoothing_period)))
        t, y = _padded(t, y, window=window)
        h = np.diff(t)
        n = len(t)
        # R (tridiagonal) and Q (n x (n-2)) of Green & Silverman (1994), section 2.1
        r_diag = (h[:-1] + h[1:]) / 3.0
        r_off = h[1:-1] / 6.0
        q_lo, q_mid, q_hi = 1.0 / h[:-1], -1.0 / h[:-1] - 1.0 / h[1:], 1.0 / h[1:]
        lam = 0.0
        if smoothing_period > 0:
            lam = 1.0 / (np.mean(h) * (2.0 * math.pi / smoothing_period) ** 4)
        # A = R + lam Q^T Q: symmetric with two bands above the diagonal
        m = n - 2
        bands = np.zeros((3, m))
        bands[0] = r_diag + lam * (q_lo**2 + q_mid**2 + q_hi**2)
        # Q^T Q couples column j with j+1 through rows j+1, j+2 and with j+2 through row j+2
        bands[1, :-1] = r_off + lam * (q_mid[:-1] * q_lo[1:] + q_hi[:-1] * q_mid[1:])
        bands[2, :-2] = lam * q_hi[:-2] * q_lo[2:]
        qty = q_lo * y[:-2] + q_mid * y[1:-1] + q_hi * y[2:]
        gamma = _solve_banded_symmetric(bands, qty)
        # g = y - lam Q gamma: the smoothed values at the knots
        q_gamma = np.zeros(n)
        q_gamma[:-2] += q_lo * gamma
        q_gamma[1:-1] += q_mid * gamma
        q_gamma[2:] += q_hi * gamma
        self.t = t
        self.g = y - lam * q_gamma
        self.m = np.concatenate([[0.0], gamma, [0.0]])   # g'' at the knots, natural ends

    def __call__(self, t, derivative: int = 0):
        """g (derivative 0), g' (1) or g'' (2) at t (a number or an array)."""
        t = np.asarray(t, float)
        i = np.clip(np.searchsorted(self.t, t, side="right") - 1, 0, len(self.t) - 2)
        t0, t1 = self.t[i], self.t[i + 1]
        h = t1 - t0
        a, b = t - t0, t1 - t
        m0, m1 = self.m[i], self.m[i + 1]
        c0 = self.g[i] / h - m0 * h / 6.0
        c1 = self.g[i + 1] / h - m1 * h / 6.0
        if derivative == 0:
            out = (m0 * b**3 + m1 * a**3) / (6.0 * h) + c0 * b + c1 * a
        elif derivative == 1:
            out = (m1 * a**2 - m0 * b**2) / (2.0 * h) - c0 + c1
        elif derivative == 2:
            out = (m0 * b + m1 * a) / h
        else:
            raise ValueError("derivative: 0, 1 or 2")
        return float(out) if out.ndim == 0 else out

    def peaks(self) -> tuple[float, float, float]:
        """Largest |g|, |g'|, |g''| over the record (g'' is linear between knots; the
        others are sampled finely)."""
        s = np.linspace(self.t[0], self.t[-1], 8 * len(self.t))
        s = np.concatenate([s, self.t])
        return (float(np.abs(self(s)).max()), float(np.abs(self(s, 1)).max()),
                float(np.abs(self.m).max()))


def _padded(t, y, window: int, pad: int = 12):
    """The record extended at each end by `pad` samples of the cubic fitted to its end's
    `window` samples: the natural spline's g'' = 0 then falls outside the record, which
    keeps the acceleration at t = 0 (the run's start) right."""
    w = min(window, len(t))
    parts_t, parts_y = [t], [y]
    for sl, sign in ((slice(0, w), -1.0), (slice(len(t) - w, len(t)), 1.0)):
        ts, ys = t[sl], y[sl]
        end = ts[0] if sign < 0 else ts[-1]
        step = (ts[-1] - ts[0]) / (w - 1)
        coeff = np.polyfit(ts - end, ys, min(3, w - 1))
        extra = sign * step * np.arange(1, pad + 1)
        extra = extra[::-1] if sign < 0 else extra
        (parts_t.insert(0, end + extra), parts_y.insert(0, np.polyval(coeff, extra))) if sign < 0 else \
            (parts_t.append(end + extra), parts_y.append(np.polyval(coeff, extra)))
    return np.concatenate(parts_t), np.concatenate(parts_y)


def _solve_banded_symmetric(bands, b):
    """Solve A x = b for a symmetric positive definite A with A[i, i + k] = bands[k, i]
    (k = 0, 1, 2): an LDL^T factorisation, O(n)."""
    n = len(b)
    d = np.zeros(n)
    l1 = np.zeros(n)   # L[i + 1, i]
    l2 = np.zeros(n)   # L[i + 2, i]
    a0, a1, a2 = (list(map(float, row)) for row in bands)
    for i in range(n):
        di = a0[i]
        if i >= 1:
            di -= l1[i - 1] ** 2 * d[i - 1]
        if i >= 2:
            di -= l2[i - 2] ** 2 * d[i - 2]
        d[i] = di
        if i + 1 < n:
            v = a1[i]
            if i >= 1:
                v -= l1[i - 1] * l2[i - 1] * d[i - 1]
            l1[i] = v / di
        if i + 2 < n:
            l2[i] = a2[i] / di
    z = np.zeros(n)
    for i in range(n):
        v = b[i]
        if i >= 1:
            v -= l1[i - 1] * z[i - 1]
        if i >= 2:
            v -= l2[i - 2] * z[i - 2]
        z[i] = v
    x = z / d
    for i in range(n - 1, -1, -1):
        if i + 1 < n:
            x[i] -= l1[i] * x[i + 1]
        if i + 2 < n:
            x[i] -= l2[i] * x[i + 2]
    return x


@lru_cache(maxsize=16)
def _spline(path: str, mtime: float, column: str, time: str, smoothing_period: float, scale: float):
    cols = read_columns(path, "motion")
    return SmoothingSpline(cols[time], cols[column] * scale, smoothing_period)


def spline_of(table) -> SmoothingSpline:
    """The spline of a settings.MotionTable (cached while the file is unchanged)."""
    scale = math.pi / 180.0 if table.angle else 1.0
    return _spline(table.file, os.path.getmtime(table.file), table.column, table.time,
                   float(table.smoothing_period), scale)


def check_table(table, where: str, t_end: float) -> None:
    """CaseError naming `where` unless the table's file holds its columns with finite
    values, strictly increasing time and a record covering 0 to t_end."""
    cols = read_columns(table.file, where)
    for key, name in (("time", table.time), ("column", table.column)):
        if name not in cols:
            raise CaseError(f"{where}.{key}: no column {name!r} in {table.file} (columns: {', '.join(cols)})")
    t, y = cols[table.time], cols[table.column]
    for name, v in ((table.time, t), (table.column, y)):
        bad = np.nonzero(~np.isfinite(v))[0]
        if len(bad):
            raise CaseError(f"{where}.file: {table.file} column {name!r} row {bad[0] + 2}: not finite ({v[bad[0]]})")
    back = np.nonzero(np.diff(t) <= 0)[0]
    if len(back):
        k = back[0]
        raise CaseError(f"{where}.file: {table.file} time must increase, row {k + 3} has t = {t[k + 1]:g} "
                        f"after {t[k]:g}")
    if t[0] > 0.0 or t[-1] < t_end:
        raise CaseError(f"{where}.file: {table.file} covers t = {t[0]:g} to {t[-1]:g} s; it must cover "
                        f"0 to numerics.t_end = {t_end:g} s")
    if not (isinstance(table.smoothing_period, (int, float)) and 0.0 <= table.smoothing_period < math.inf):
        raise CaseError(f"{where}.smoothing_period: must be a number of s >= 0, got {table.smoothing_period!r}")
