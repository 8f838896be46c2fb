"""The tank frame: where the solver works, walls and grid at rest (METHOD.md section 6).

With the rotation centre O, pitch angle theta(t) and surge S(t), a particle at r from O
moving at v relative to the tank feels, besides the SPH forces,

    a_rel = R(-theta) (g - S'' e_x) - theta'' z x r - 2 theta' z x v + theta'^2 r.

`Frame` carries the step's values of the uniform part (`gravity`) and of theta', theta''
inside the kernels; at the kernel boundary they travel as four floats (`frame_at`), which
costs a tenth of building the struct in Python.
"""
import math

import taichi as ti

from ..settings import Harmonic, HarmonicSum
from .kernel import DIM
from .structs import struct, vector

Frame = struct(gravity=vector(DIM), angular_velocity=float, angular_acceleration=float)


def frame_at(case, t: float) -> tuple[float, float, float, float]:
    """(g_x, g_y, theta', theta'') of `case` at time t: the arguments of `make_frame`."""
    from ..kinematics import frame_gravity, kinematics
    k = kinematics(case, t)
    gx, gy = frame_gravity(case, k)
    return gx, gy, k.angular_velocity, k.angular_acceleration


@ti.func
def make_frame(gx, gy, angular_velocity, angular_acceleration):
    return Frame(gravity=ti.Vector([gx, gy]), angular_velocity=angular_velocity,
                 angular_acceleration=angular_acceleration)


@ti.func
def cross_z(w, r):
    """(w z) x r in 2D."""
    return ti.Vector([-w * r[1], w * r[0]])


@ti.func
def rotating_frame_acceleration(x, v, centre, frame):
    """The whole a_rel above for a particle at x moving at v."""
    r = x - centre
    w = frame.angular_velocity
    return (frame.gravity - cross_z(frame.angular_acceleration, r) - 2.0 * cross_z(w, v) + w * w * r)


def harmonics(axis):
    """One axis of the motion as ((amplitude, omega, phase), ...): () for none, None for a
    measured record (its spline stays on the host)."""
    if axis is None:
        return ()
    parts = axis.harmonics if isinstance(axis, HarmonicSum) else [axis] if isinstance(axis, Harmonic) else None
    if parts is None:
        return None
    return tuple((float(h.amplitude), 2.0 * math.pi / float(h.period), float(h.phase)) for h in parts)


@ti.data_oriented
class DeviceMotion:
    """The tank frame of a harmonic motion, computed in the kernel (kinematics.py's formulas),
    so that a launch can take several steps. `available` is False for a measured record."""

    def __init__(self, case):
        self.surge = harmonics(case.motion.surge)
        self.pitch = harmonics(case.motion.pitch)
        self.available = self.surge is not None and self.pitch is not None
        self.gravity = float(case.fluid.gravity)

    @ti.func
    def frame_at(self, t: ti.f64):
        """(g_x, g_y, theta', theta'') at t, as an f64 vector."""
        surge_acceleration = ti.f64(0.0)
        for k in ti.static(range(len(self.surge or ()))):
            amplitude, w, phase = ti.static(self.surge[k])
            surge_acceleration += -amplitude * w * w * ti.sin(w * t + phase)
        angle, angular_velocity, angular_acceleration = ti.f64(0.0), ti.f64(0.0), ti.f64(0.0)
        for k in ti.static(range(len(self.pitch or ()))):
            amplitude, w, phase = ti.static(self.pitch[k])
            angle += amplitude * ti.sin(w * t + phase)
            angular_velocity += amplitude * w * ti.cos(w * t + phase)
            angular_acceleration += -amplitude * w * w * ti.sin(w * t + phase)
        gx, gy = -surge_acceleration, ti.f64(-self.gravity)
        c, s = ti.cos(angle), ti.sin(angle)
        return ti.Vector([c * gx + s * gy, -s * gx + c * gy, angular_velocity, angular_acceleration], dt=ti.f64)
