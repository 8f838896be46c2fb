"""Rigid tank kinematics and the tank-frame body force (METHOD.md section 6).

The solver works in the tank's frame, where the walls stand still. With the rotation centre
O, pitch angle theta(t) (counter-clockwise) and surge S(t) (lab horizontal):

    a_rel = R(-theta) (g - S'' e_x) - theta'' z x r - 2 theta' z x v_rel + theta'^2 r

with r measured from O. A still tank compiles none of this and sees plain gravity.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import taichi as ti

from ..settings import Case, Harmonic


@dataclass
class Kinematics:
    surge: float = 0.0           # S, m
    surge_velocity: float = 0.0
    surge_acceleration: float = 0.0
    angle: float = 0.0           # theta, rad
    angular_velocity: float = 0.0
    angular_acceleration: float = 0.0


def _harmonic(h: Harmonic | None, t: float) -> tuple[float, float, float]:
    if h is None:
        return 0.0, 0.0, 0.0
    w = 2.0 * math.pi / h.period
    phase = w * t + h.phase
    return (h.amplitude * math.sin(phase), h.amplitude * w * math.cos(phase),
            -h.amplitude * w * w * math.sin(phase))


def kinematics(case: Case, t: float) -> Kinematics:
    s, sd, sdd = _harmonic(case.motion.surge, t)
    a, ad, add = _harmonic(case.motion.pitch, t)
    return Kinematics(s, sd, sdd, a, ad, add)


def frame_gravity(case: Case, k: Kinematics) -> tuple[float, float]:
    """R(-theta) (g - S'' e_x): the uniform part of the tank-frame body force."""
    gx, gy = -k.surge_acceleration, -case.fluid.gravity
    c, s = math.cos(k.angle), math.sin(k.angle)
    return c * gx + s * gy, -s * gx + c * gy


def tank_to_lab(case: Case, points: np.ndarray, t: float) -> np.ndarray:
    """Lab-frame positions of tank-frame points; the frames coincide at t = 0 with S = theta = 0."""
    k = kinematics(case, t)
    centre = np.asarray(case.motion.centre, float)
    c, s = math.cos(k.angle), math.sin(k.angle)
    rot = np.array([[c, -s], [s, c]])
    return centre + (np.asarray(points) - centre) @ rot.T + np.array([k.surge, 0.0])


@ti.func
def cross_z(w, r):
    """(w z) x r in 2D."""
    return ti.Vector([-w * r[1], w * r[0]])


@ti.func
def frame_acceleration(x, v, centre, gravity, angular_velocity, angular_acceleration):
    """Body force per unit mass in the tank frame, without the SPH forces."""
    r = x - centre
    return (gravity - cross_z(angular_acceleration, r) - 2.0 * cross_z(angular_velocity, v)
            + angular_velocity * angular_velocity * r)
