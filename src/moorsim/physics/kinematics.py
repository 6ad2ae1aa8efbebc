"""Rigid-body kinematics of the vessel: the one body-to-earth rotation and the turn of
an earth-axis load into body axes by the heading.

Euler angles z-y-x (yaw, then pitch, then roll): a body-axis vector ``p`` is
``R p`` in earth axes with ``R = Rz(yaw) Ry(pitch) Rx(roll)``. Loads (force [N], moment
[N m], 6-vectors) are turned between earth and the vessel's body axes by the heading
alone (the small-angle kinematics of :class:`moorsim.system.vessel.VesselSystem`):
horizontal force and roll/pitch moments turn, heave force and yaw moment do not.

:func:`rotation` and :func:`to_body` are numpy (vectorised, for the references);
:func:`rotation_into`, :func:`turn_into` and :func:`turn_to_body` are compiled and
allocate nothing (the kernels').
"""

from __future__ import annotations

import math

import numba
import numpy as np


def rotation(roll, pitch, yaw) -> np.ndarray:
    """Body-to-earth rotation R = Rz(yaw) Ry(pitch) Rx(roll): (3, 3) for scalars, (3, 3,
    ...) for arrays of angles (the broadcast shape last)."""
    cr, sr, cp, sp, cy, sy = (np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch),
                              np.cos(yaw), np.sin(yaw))
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


@numba.njit(cache=True, inline="always")
def rotation_into(roll: float, pitch: float, yaw: float, out: np.ndarray) -> None:
    """:func:`rotation` of one attitude [rad] into ``out`` (3, 3)."""
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    out[0, 0] = cy * cp
    out[0, 1] = cy * sp * sr - sy * cr
    out[0, 2] = cy * sp * cr + sy * sr
    out[1, 0] = sy * cp
    out[1, 1] = sy * sp * sr + cy * cr
    out[1, 2] = sy * sp * cr - cy * sr
    out[2, 0] = -sp
    out[2, 1] = cp * sr
    out[2, 2] = cp * cr


@numba.njit(cache=True, inline="always")
def turn_into(rot: np.ndarray, p: np.ndarray, out: np.ndarray) -> None:
    """``out = rot @ p`` for a (3, 3) ``rot`` and (3,) ``p``, written out (numba's ``@``
    calls BLAS and allocates: microseconds on a 3-vector)."""
    for a in range(3):
        out[a] = rot[a, 0] * p[0] + rot[a, 1] * p[1] + rot[a, 2] * p[2]


@numba.njit(cache=True, inline="always")
def turn_to_body(e: np.ndarray, psi: float, f: np.ndarray) -> None:
    """The earth-axis load ``e`` (6,) turned into body axes by the heading ``psi``
    [rad], ADDED to ``f`` (6,)."""
    c, s = math.cos(psi), math.sin(psi)
    f[0] += c * e[0] + s * e[1]
    f[1] += -s * e[0] + c * e[1]
    f[2] += e[2]
    f[3] += c * e[3] + s * e[4]
    f[4] += -s * e[3] + c * e[4]
    f[5] += e[5]


def to_body(f, psi: float) -> np.ndarray:
    """An earth-axis load (6,) [N, N m] turned into body axes by the heading ``psi``
    [rad] (horizontal force and the roll/pitch moments; heave and yaw unchanged): a
    new array."""
    c, s = np.cos(psi), np.sin(psi)
    out = np.array(f, float)
    out[0], out[1] = c * f[0] + s * f[1], -s * f[0] + c * f[1]
    out[3], out[4] = c * f[3] + s * f[4], -s * f[3] + c * f[4]
    return out
