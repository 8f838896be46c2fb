"""Rigid tank kinematics (numpy only, no Taichi): the solver's body force and the outputs'
lab-frame drawing both read them from here.

The tank turns by theta(t) (counter-clockwise) about the centre O and surges by S(t) along
the lab's horizontal; the frames coincide at t = 0 with S = theta = 0 (METHOD.md section 6).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .settings import Case, Harmonic, HarmonicSum, MotionTable


@dataclass(frozen=True)
class Kinematics:
    surge: float = 0.0                  # S, m
    surge_acceleration: float = 0.0     # S'', m/s^2
    angle: float = 0.0                  # theta, rad
    angular_velocity: float = 0.0       # theta', rad/s
    angular_acceleration: float = 0.0   # theta'', rad/s^2


def _harmonic(h: Harmonic, t: float) -> tuple[float, float, float]:
    """value, first and second derivative of amplitude sin(2 pi t / period + phase)."""
    w = 2.0 * math.pi / h.period
    phase = w * t + h.phase
    return (h.amplitude * math.sin(phase), h.amplitude * w * math.cos(phase),
            -h.amplitude * w * w * math.sin(phase))


def axis_motion(m, t: float) -> tuple[float, float, float]:
    """value, first and second derivative at t of one axis of [motion]: none, a harmonic,
    a sum of harmonics, or a measured record (its spline's own derivatives)."""
    if m is None:
        return 0.0, 0.0, 0.0
    if isinstance(m, HarmonicSum):
        parts = [_harmonic(h, t) for h in m.harmonics]
        return tuple(math.fsum(p[k] for p in parts) for k in range(3))
    if isinstance(m, MotionTable):
        from .motion_table import spline_of
        spline = spline_of(m)
        return spline(t), spline(t, 1), spline(t, 2)
    return _harmonic(m, t)


def kinematics(case: Case, t: float) -> Kinematics:
    s, _, sdd = axis_motion(case.motion.surge, t)
    a, ad, add = axis_motion(case.motion.pitch, t)
    return Kinematics(s, sdd, a, ad, add)


def frame_gravity(case: Case, k: Kinematics) -> tuple[float, float]:
    """R(-theta) (g - S'' e_x): the uniform part of the tank-frame body force."""
    gx, gy = -k.surge_acceleration, -case.fluid.gravity
    c, s = math.cos(k.angle), math.sin(k.angle)
    return c * gx + s * gy, -s * gx + c * gy


def tank_to_lab(case: Case, points: np.ndarray, t: float) -> np.ndarray:
    """Lab-frame positions of tank-frame points."""
    k = kinematics(case, t)
    centre = np.asarray(case.motion.centre, float)
    c, s = math.cos(k.angle), math.sin(k.angle)
    rot = np.array([[c, -s], [s, c]])
    return centre + (np.asarray(points) - centre) @ rot.T + np.array([k.surge, 0.0])
