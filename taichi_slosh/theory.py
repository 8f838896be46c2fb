"""Linear sloshing theory for a rectangular tank (VALIDATION.md section 2): the reference
curves of tests, benchmarks and figures.

Positions `x` are in the tank frame, from the left wall; the formulas use x_c = x - L/2.
"""
from __future__ import annotations

import math

import numpy as np

from .settings import Case, Harmonic, block_x_max

MODES = 99  # odd modes 1, 3, ..., MODES


def natural_frequency(length: float, depth: float, n: int = 1, g: float = 9.81) -> float:
    """omega_n = sqrt(g k_n tanh(k_n h)), k_n = n pi / L."""
    k = n * math.pi / length
    return math.sqrt(g * k * math.tanh(k * depth))


def _modes(length, depth, g):
    n = np.arange(1, MODES + 1, 2)
    k = n * np.pi / length
    omega = np.sqrt(g * k * np.tanh(k * depth))
    c = 4 * length * (-1.0) ** ((n - 1) // 2) / (n**2 * np.pi**2)  # x_c = sum c_n sin(k_n x_c)
    return k, omega, c


def surge_elevation(length, depth, amplitude, period, phase, x, t, g=9.81):
    """Transient linear elevation for S = A sin(Omega t + phase), fluid at rest at t = 0.

    Solves a_n'' + w_n^2 a_n = -c_n S''' with a_n(0) = 0, a_n'(0) = -c_n S''(0) in closed
    form; eta = -(S'' x_c + sum a_n' sin(k_n x_c)) / g.
    """
    t = np.asarray(t, float)
    xc = np.asarray(x, float) - length / 2
    k, _, da = _surge_modes_at(length, depth, amplitude, period, phase, t, g)
    W = 2 * math.pi / period
    s_dd = -amplitude * W**2 * np.sin(W * t + phase)
    return -(s_dd * xc + (da * np.sin(k * xc)).sum(axis=-1)) / g


def _surge_modes_at(length, depth, amplitude, period, phase, t, g):
    """Linear surge: each odd mode's potential a_n(t) and a_n'(t) (phi = sum a_n sin(k_n x_c)
    cosh(k_n (z + h)) / cosh(k_n h)), the closed form of surge_elevation's oscillators
    (its docstring). Returns k_n and a_n, a_n' of shape t + (modes,)."""
    k, w, c = _modes(length, depth, g)
    W, A = 2 * math.pi / period, amplitude
    den = w**2 - W**2
    B = -c * A * W**3 * math.cos(phase) / den
    C = c * A * W**2 * w * math.sin(phase) / den
    t = np.asarray(t, float)[..., None]
    a = c * A * W**3 * np.cos(W * t + phase) / den + B * np.cos(w * t) + C * np.sin(w * t)
    da = -c * A * W**4 * np.sin(W * t + phase) / den - B * w * np.sin(w * t) + C * w * np.cos(w * t)
    return k, a, da


def surge_elevation_second_order(length, depth, amplitude, period, phase, x, t, g=9.81, modes=80, points=800,
                                 dt=2e-3):
    """The second-order part eta_2 of the surge elevation from rest (Stokes expansion about
    surge_elevation's eta_1; it grows as amplitude^2). In the tank frame the free surface keeps
    phi_t + |grad phi|^2 / 2 + g eta + S'' x = 0 and eta_t = phi_z - phi_x eta_x at z = eta;
    taken to second order at z = 0,
        phi_2t + g eta_2 = -Q,  Q = |grad phi_1|^2 / 2 + eta_1 phi_1tz
        eta_2t - phi_2z = K,    K = -phi_1x eta_1x + eta_1 phi_1zz,
    from phi_2 = eta_2 = 0 (rest). phi_2 and eta_2 are expanded in the tank's modes cos(m pi x / L),
    m = 1..modes (the mean stays 0: the integral of K over the tank is 0), Q and K projected on
    them over `points` midpoints, and the modes' pairs of equations integrated by RK4 in steps
    of dt; eta_2 between the steps is interpolated. Returns eta_2 at x over t."""
    t = np.asarray(t, float)
    L, h = length, depth
    xg = (np.arange(points) + 0.5) * L / points
    xc = xg - L / 2
    m = np.arange(1, modes + 1)
    km = m * math.pi / L
    gain_z = km * np.tanh(km * h)                     # phi_2z = gain_z p_m at z = 0
    basis = np.cos(np.outer(km, xg))                  # (modes, points)
    project = 2.0 / points * basis                    # (2 / L) integral over the tank
    k = _modes(L, h, g)[0]
    sin_k, cos_k = np.sin(np.outer(xc, k)), np.cos(np.outer(xc, k))
    tanh_k = np.tanh(k * h)
    W, A = 2 * math.pi / period, amplitude

    def rates(time, p, e):
        _, a, da = _surge_modes_at(L, h, A, period, phase, time, g)
        s_dd = -A * W**2 * math.sin(W * time + phase)
        phi_x, phi_z = cos_k @ (a * k), sin_k @ (a * k * tanh_k)
        phi_zz, phi_tz = sin_k @ (a * k**2), sin_k @ (da * k * tanh_k)
        eta = -(s_dd * xc + sin_k @ da) / g
        eta_x = -(s_dd + cos_k @ (da * k)) / g
        Q = 0.5 * (phi_x**2 + phi_z**2) + eta * phi_tz
        K = -phi_x * eta_x + eta * phi_zz
        return -g * e - project @ Q, gain_z * p + project @ K

    steps = int(math.ceil(max(t.max(initial=0.0), 0.0) / dt))
    times = np.arange(steps + 1) * dt
    p, e = np.zeros(modes), np.zeros(modes)
    history = np.zeros((steps + 1, modes))
    for n in range(steps):
        t0 = times[n]
        k1 = rates(t0, p, e)
        k2 = rates(t0 + dt / 2, p + dt / 2 * k1[0], e + dt / 2 * k1[1])
        k3 = rates(t0 + dt / 2, p + dt / 2 * k2[0], e + dt / 2 * k2[1])
        k4 = rates(t0 + dt, p + dt * k3[0], e + dt * k3[1])
        p = p + dt / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        e = e + dt / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        history[n + 1] = e
    at_x = history @ np.cos(km * np.asarray(x, float))
    return np.interp(t, times, at_x)


def _pitch_modes(length, depth, period, centre_height, g):
    """Each mode's amplitude a_n (eta = -sum c_n a_n sin(k_n x_c)) is the tilt plus a dynamic
    part, a_n = theta + b_n, with b_n'' + w_n^2 b_n = K_n theta'', K_n = 1 + w_n^2 Q_n / g:
    the one oscillator whose steady response is VALIDATION.md's. Returns k, w, c and the
    steady gain a_n / theta at the forcing frequency."""
    k, w, c = _modes(length, depth, g)
    W = 2 * math.pi / period
    Q = centre_height - 2 / (k * np.sinh(k * depth))
    gain = (g * w**2 - 2 * g * W**2 - W**2 * w**2 * Q) / (g * (w**2 - W**2))
    return k, w, c, gain


def _pitch_free_amplitudes(w, gain, amplitude, period, phase, t):
    """The free modes a start from rest adds (w, gain from _pitch_modes): the fluid level and
    at rest in the tank at t = 0, so a_n(0) = a_n'(0) = 0, and the free part cancels the steady
    part's gain (theta(0), theta'(0)). Returns a_n(t) of the free part, shape t + (modes,)."""
    W = 2 * math.pi / period
    theta_0, rate_0 = amplitude * math.sin(phase), amplitude * W * math.cos(phase)
    t = np.asarray(t, float)[..., None]
    return -gain * (theta_0 * np.cos(w * t) + rate_0 / w * np.sin(w * t))


def pitch_elevation(length, depth, amplitude, period, phase, centre_height, x, t, g=9.81, from_rest=False):
    """Linear elevation for theta = theta0 sin(omega t + phase) about the mid-length point at
    height `centre_height` above the still surface: the steady response, and with
    `from_rest` the free modes that a start from rest (level, at rest in the tank) adds."""
    t = np.asarray(t, float)
    xc = np.asarray(x, float) - length / 2
    k, w, c, gain = _pitch_modes(length, depth, period, centre_height, g)
    shape = c * np.sin(k * xc)
    W = 2 * math.pi / period
    eta = -amplitude * np.sin(W * t + phase) * float((shape * gain).sum())
    if from_rest:
        eta = eta - (shape * _pitch_free_amplitudes(w, gain, amplitude, period, phase, t)).sum(axis=-1)
    return eta


def pitch_start_pressure(length, depth, amplitude, period, phase, centre_height, x, y, t, g=9.81, rho=1000.0):
    """The pressure at (x, y) (y from the bottom) of the free modes a start from rest adds to
    the steady pitch response: rho g eta_n cosh(k_n y) / cosh(k_n h) for each mode's
    free elevation eta_n, as for a standing wave. At 4 degrees in the 0.92 m tank it is 38 Pa at
    P1 and 44 Pa at P2, at the first mode's frequency: 12-14% of the steady swing."""
    xc = np.asarray(x, float) - length / 2
    k, w, c, gain = _pitch_modes(length, depth, period, centre_height, g)
    free = _pitch_free_amplitudes(w, gain, amplitude, period, phase, t)
    return rho * g * (-c * np.sin(k * xc) * free * np.cosh(k * y) / np.cosh(k * depth)).sum(axis=-1)


def wave_elevation(case: Case, x: float, t) -> np.ndarray | None:
    """Linear-theory elevation at x over times t for the cases it applies to, else None:
    a single full-length still fill without baffles, either at rest (a standing wave of its
    initial mode, or zero), under surge or pitched about mid-length (both from rest)."""
    if len(case.fluid_blocks) != 1 or case.baffles:
        return None
    b = case.fluid_blocks[0]
    L, h, g = case.tank.length, b.height, case.fluid.gravity
    if b.x_min != 0.0 or abs(block_x_max(b, case.tank) - L) > 1e-12:
        return None
    t = np.asarray(t, float)
    m = case.motion
    if not m.moving:
        if b.wave_amplitude == 0.0:
            return np.zeros_like(t)
        n = b.wave_mode
        w = natural_frequency(L, h, n, g)
        return b.wave_amplitude * math.cos(n * math.pi * x / L) * np.cos(w * t)
    if b.wave_amplitude != 0.0:
        return None
    if not all(isinstance(h, (Harmonic, type(None))) for h in (m.surge, m.pitch)):
        return None   # a sum of harmonics or a measured motion: no closed form here
    if m.surge is not None and m.pitch is None:
        s = m.surge
        return surge_elevation(L, h, s.amplitude, s.period, s.phase, x, t, g)
    if m.pitch is not None and m.surge is None and abs(m.centre[0] - L / 2) < 1e-9:
        p = m.pitch
        return pitch_elevation(L, h, p.amplitude, p.period, p.phase, m.centre[1] - h, x, t, g, from_rest=True)
    return None


def fitted_wave(t, eta, guess):
    """(period, decay rate) of the best least-squares fit exp(-g t) (a cos(w t) + b sin(w t)) + c,
    with w scanned within 30% of the guess and g from -1/s (a growing wave) to 2/s, then refined
    around the best pair: robust to the particle noise riding on the gauge and to the wave's
    damping."""
    t = np.asarray(t, float)
    eta = np.asarray(eta, float)

    def residual(g, w):
        decay = np.exp(-g * t)
        A = np.column_stack([decay * np.cos(w * t), decay * np.sin(w * t), np.ones_like(t)])
        res = np.linalg.lstsq(A, eta, rcond=None)[1]
        return float(res[0]) if len(res) else np.inf

    w0 = 2 * np.pi / guess
    best = min((residual(g, w), g, w) for g in np.linspace(-1.0, 2.0, 31)
               for w in np.linspace(0.7, 1.3, 601) * w0)
    for span in (0.1, 0.01):   # refine both on finer grids: the scan's w step is 0.1% of w0
        _, g, w = best
        best = min((residual(gg, ww), gg, ww) for gg in np.linspace(g - span, g + span, 21)
                   for ww in w * np.linspace(1 - span / 50, 1 + span / 50, 21))
    return 2 * np.pi / best[2], best[1]


def fitted_period(t, eta, guess):
    """Period of the damped-sinusoid fit of `fitted_wave`."""
    return fitted_wave(t, eta, guess)[0]


def numerical_viscosity(decay_rate, L, mode=1):
    """Effective viscosity of a standing wave whose amplitude decays as exp(-decay_rate t):
    energy decays as exp(-4 nu k^2 t) (VALIDATION.md 3), so nu = decay_rate / (2 k^2)."""
    k = mode * math.pi / L
    return decay_rate / (2 * k * k)


def acoustic_frequency(depth: float, sound_speed: float) -> float:
    """Hz of the weakly compressible fill's first acoustic mode: a quarter wave over the depth
    (rigid bottom, free surface). With the artificial c of Eq. (9), c / (4 depth) is tens of Hz,
    and what it adds to a wall pressure is the model's, not the liquid's (water's would be near
    1 kHz and far weaker)."""
    return sound_speed / (4.0 * depth)


def split_bands(t, values, cutoff_hz):
    """values (sampled evenly at t) as the part below cutoff_hz and the part above it, by
    zeroing Fourier bins: e.g. a wall pressure's hydrodynamic load and its acoustic ringing."""
    values = np.asarray(values, dtype=float)
    spectrum = np.fft.rfft(values)
    frequencies = np.fft.rfftfreq(len(values), float(t[1] - t[0]))
    low = np.fft.irfft(np.where(frequencies < cutoff_hz, spectrum, 0.0), len(values))
    return low, values - low
