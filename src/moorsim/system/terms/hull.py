"""The hull's own loads: hydrostatic restoring, viscous damping, the horizontal
rigid-body terms, the current on the relative velocity and the wind with its gusts.

All in body axes at the database's reference point; ``nu = y[6:12]`` is the velocity
relative to the water.
"""

from __future__ import annotations

from typing import NamedTuple

import numba
import numpy as np

from ...physics.hull_kernels import (
    CurrentData,
    WindData,
    current_data,
    current_loads,
    gust_at,
    wind_data,
    wind_loads,
)
from .base import Term, f64


class HydrostaticsData(NamedTuple):
    c: np.ndarray  # (6, 6) [N/m, N, N m/rad]


@numba.njit(cache=True, inline="always")
def hydrostatics_kernel(t, y, dy, d, f) -> int:
    """``-C eta`` with ``eta = (0, 0, z, roll, pitch, 0)`` added to ``f``."""
    for a in range(d.c.shape[0]):
        acc = 0.0
        for b in range(2, 5):
            acc -= d.c[a, b] * y[b]
        f[a] += acc
    return 1


class Hydrostatics(Term):
    """Linear hydrostatic restoring ``-C (0, 0, z, roll, pitch, 0)``; the horizontal
    motions have none. ``c`` (6, 6) [N/m, N, N m/rad] about the reference point."""

    name = "hydrostatics"
    kernel = hydrostatics_kernel

    def __init__(self, c: np.ndarray) -> None:
        self.c = f64(c, 2)

    def force(self, t, y, pv, mu):
        eta = np.array([0.0, 0.0, y[2], y[3], y[4], 0.0])
        return -self.c @ eta

    def data(self, pv) -> HydrostaticsData:
        return HydrostaticsData(self.c)

    @classmethod
    def empty(cls) -> HydrostaticsData:
        return HydrostaticsData(np.zeros((0, 6)))


class ViscousData(NamedTuple):
    linear: np.ndarray     # (6, 6) [N s/m ...]
    quadratic: np.ndarray  # (6,) [N s^2/m^2 ...]


@numba.njit(cache=True, inline="always")
def viscous_kernel(t, y, dy, d, f) -> int:
    """``-B_lin nu - B_q |nu| nu`` added to ``f``."""
    for a in range(d.quadratic.size):
        acc = -d.quadratic[a] * abs(y[6 + a]) * y[6 + a]
        for b in range(6):
            acc -= d.linear[a, b] * y[6 + b]
        f[a] += acc
    return 1


class ViscousDamping(Term):
    """Linear (6, 6) and quadratic (6,) viscous damping per DOF on the velocity
    relative to the water, beside the radiation damping."""

    name = "viscous damping"
    kernel = viscous_kernel

    def __init__(self, linear: np.ndarray, quadratic: np.ndarray) -> None:
        self.linear, self.quadratic = f64(linear, 2), f64(quadratic)

    def force(self, t, y, pv, mu):
        nu = y[6:12]
        return -self.linear @ nu - self.quadratic * np.abs(nu) * nu

    def data(self, pv) -> ViscousData:
        return ViscousData(self.linear, self.quadratic)

    @classmethod
    def empty(cls) -> ViscousData:
        return ViscousData(np.zeros((0, 6)), np.zeros(0))


class RigidBodyData(NamedTuple):
    mass: float  # [kg]


@numba.njit(cache=True, inline="always")
def rigid_body_kernel(t, y, dy, d, f) -> int:
    """``m v r`` in surge and ``-m u r`` in sway added to ``f``."""
    f[0] += d.mass * y[7] * y[11]
    f[1] -= d.mass * y[6] * y[11]
    return 1


class RigidBody(Term):
    """The horizontal rigid-body (Coriolis) terms ``m v r`` and ``-m u r`` of a turning
    body (the slow-motion models' terms; the rest of the small-angle coupling is
    neglected); ``mass`` [kg]."""

    name = "rigid-body coupling"
    kernel = rigid_body_kernel

    def __init__(self, mass: float) -> None:
        self.mass = float(mass)

    def force(self, t, y, pv, mu):
        out = np.zeros(6)
        out[0] = self.mass * y[7] * y[11]
        out[1] = -self.mass * y[6] * y[11]
        return out

    def data(self, pv) -> RigidBodyData:
        return RigidBodyData(self.mass)

    @classmethod
    def empty(cls) -> RigidBodyData:
        return RigidBodyData(0.0)


class CurrentTermData(NamedTuple):
    model: CurrentData
    out: np.ndarray  # (3,) scratch


@numba.njit(cache=True, inline="always")
def current_kernel(t, y, dy, d, f) -> int:
    """The current model's surge, sway and yaw load on the relative velocity."""
    current_loads(d.model, -y[6], -y[7], y[11], d.out)
    f[0] += d.out[0]
    f[1] += d.out[1]
    f[5] += d.out[2]
    return 1


class CurrentLoads(Term):
    """A large-drift current model (:mod:`moorsim.physics.current_loads`,
    :mod:`moorsim.physics.current_models`, :mod:`moorsim.physics.hull_damping`) on the
    water's velocity relative to the hull ``(-u, -v)`` and the yaw rate: surge, sway
    and yaw [N, N m]."""

    name = "current loads"
    kernel = current_kernel

    def __init__(self, model) -> None:
        self.model = model

    def force(self, t, y, pv, mu):
        out = np.zeros(6)
        out[[0, 1, 5]] = np.asarray(self.model.loads(-y[6], -y[7], y[11]), float)
        return out

    def data(self, pv) -> CurrentTermData:
        return CurrentTermData(current_data(self.model), np.zeros(3))

    @classmethod
    def empty(cls) -> CurrentTermData:
        return CurrentTermData(current_data(None), np.zeros(3))


class WindTermData(NamedTuple):
    model: WindData
    speed: float           # [m/s] mean
    direction: float       # [rad] towards, earth
    gusts: bool            # the gusts added (a run in waves)
    gust_omega: np.ndarray  # (n,) [rad/s]
    gust_amp: np.ndarray    # (n,) [m/s]
    gust_phase: np.ndarray  # (n,) [rad]
    out: np.ndarray         # (3,) scratch


@numba.njit(cache=True, inline="always")
def wind_kernel(t, y, dy, d, f) -> int:
    """The wind's surge, sway and yaw load at the heading ``y[5]``."""
    speed = d.speed
    if d.gusts:
        speed += gust_at(t, d.gust_omega, d.gust_amp, d.gust_phase)
    if speed == 0.0:
        return 1
    wind_loads(d.model, speed, d.direction, y[5], d.out)
    f[0] += d.out[0]
    f[1] += d.out[1]
    f[5] += d.out[2]
    return 1


class Wind(Term):
    """Wind loads of a coefficient model (:mod:`moorsim.physics.wind_coefficients`) at
    the relative wind angle, the speed the mean (``wind_speed``) plus the gusts
    (:class:`moorsim.physics.wind.Gusts`) in a run in waves (``wave_scale`` != 0)."""

    name = "wind"
    kernel = wind_kernel

    def __init__(self, model, gusts=None) -> None:
        self.model, self.gusts = model, gusts

    def _speed(self, t: float, pv) -> float:
        speed = pv["wind_speed"]
        if self.gusts is not None and pv["wave_scale"] != 0.0:
            speed = speed + self.gusts.at(t)
        return speed

    def force(self, t, y, pv, mu):
        out = np.zeros(6)
        speed = self._speed(t, pv)
        if speed != 0.0:
            out[[0, 1, 5]] = np.asarray(self.model.loads(speed, pv["wind_direction"],
                                                         y[5]), float)
        return out

    def data(self, pv) -> WindTermData:
        g = self.gusts
        return WindTermData(wind_data(self.model), float(pv["wind_speed"]),
                            float(pv["wind_direction"]),
                            bool(g is not None and pv["wave_scale"] != 0.0),
                            f64(None if g is None else g.omega),
                            f64(None if g is None else g.amplitude),
                            f64(None if g is None else g.phase), np.zeros(3))

    @classmethod
    def empty(cls) -> WindTermData:
        return WindTermData(wind_data(None), 0.0, 0.0, False, np.zeros(0), np.zeros(0),
                            np.zeros(0), np.zeros(3))
