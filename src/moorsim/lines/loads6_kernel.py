"""Compiled 6-DOF fairlead loads of single-segment lines: the hot path of a vessel in
waves on catenary moorings (the same algebra as :func:`moorsim.lines.statics6.mooring_load6`,
which stays the reference, names a line that cannot be solved and handles multi-segment
lines)."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..physics.catenary_kernel import oriented
from ..physics.shore import add_force_at


@njit(cache=True, error_model="numpy")
def _rotation(q) -> np.ndarray:
    """Body-to-earth rotation Rz(yaw) Ry(pitch) Rx(roll) of state ``q`` (rad in q[3:6])."""
    cr, sr = math.cos(q[3]), math.sin(q[3])
    cp, sp = math.cos(q[4]), math.sin(q[4])
    cy, sy = math.cos(q[5]), math.sin(q[5])
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


@njit(cache=True, error_model="numpy")
def _solve_warm(xf, zf, L, ea, w, cb, r, kk, work, g) -> int:
    """One line solved from its last solution ``g`` (8,) moved along its stiffness (a
    first-order predictor; ``g[0] <= 0``: cold), ``g`` updated on success."""
    h0, v0 = 0.0, 0.0
    if g[0] > 0.0:
        h0 = g[0] + g[4] * (xf - g[2]) + g[5] * (zf - g[3])
        v0 = g[1] + g[6] * (xf - g[2]) + g[7] * (zf - g[3])
    code = oriented(xf, zf, L, ea, w, cb, r, kk, work, h0, v0)
    if code >= 0:
        g[0], g[1], g[2], g[3] = r[0], r[1], xf, zf
        g[4], g[5], g[6], g[7] = kk[0, 0], kk[0, 1], kk[1, 0], kk[1, 1]
    return code


@njit(cache=True, error_model="numpy")
def loads6(q, fair, anchor, L, ea, w, cb, out) -> int:
    """Force [N] and moment [N m] of all lines on the body about its reference point,
    earth axes, into ``out`` (6,), at state ``q`` = (x, y, z, roll, pitch, yaw) [m, rad];
    ``fair`` (n, 3) in body axes, ``anchor`` (n, 3) earth. Returns the smallest solver
    code (< 0: a line failed or its fairlead is below the seabed: use the reference)."""
    return loads6_warm(q, fair, anchor, L, ea, w, cb, out, np.zeros((L.size, 8)))


@njit(cache=True, error_model="numpy")
def loads6_warm(q, fair, anchor, L, ea, w, cb, out, guess) -> int:
    """:func:`loads6` with a warm start: ``guess`` (n, 8) holds each line's last solution
    (HF, VF [N], XF, ZF [m], the fairlead stiffness d(HF, VF)/d(XF, ZF) row by row
    [N/m]; HF <= 0: none) and is updated; the start is the last solution moved along
    its stiffness (a first-order predictor: Newton then needs about one step)."""
    rot = _rotation(q)
    for m in range(6):
        out[m] = 0.0
    r = np.empty(5)
    kk = np.empty((2, 2))
    work = np.empty(6)
    worst = 1
    for i in range(L.size):
        arm = rot @ fair[i]
        px, py, pz = q[0] + arm[0], q[1] + arm[1], q[2] + arm[2]
        dx, dy = px - anchor[i, 0], py - anchor[i, 1]
        xf = math.hypot(dx, dy)
        zf = pz - anchor[i, 2]
        if zf < min(cb[i], 0.0) or not (math.isfinite(xf) and math.isfinite(zf)):
            return -1
        code = _solve_warm(xf, zf, L[i], ea[i], w[i], cb[i], r, kk, work, guess[i])
        if code < 0 or not (math.isfinite(r[0]) and math.isfinite(r[1])):
            return -1
        worst = min(worst, code)
        ux, uy = (dx / xf, dy / xf) if xf > 0 else (1.0, 0.0)
        add_force_at(out, arm, -r[0] * ux, -r[0] * uy, -r[1])
    return worst


@njit(cache=True, error_model="numpy")
def tensions6(q, fair, anchor, L, ea, w, cb, out) -> int:
    """Fairlead tension [N] of every line at every state, into ``out`` (n_lines, n):
    ``q`` (6, n) states as :func:`loads6` takes them, each line warm-started from its
    solution at the previous state. Returns the first state index a line could not be
    solved at (the reference must take it and the rest), or n."""
    guess = np.zeros((L.size, 8))
    r = np.empty(5)
    kk = np.empty((2, 2))
    work = np.empty(6)
    for k in range(q.shape[1]):
        qk = q[:, k]
        rot = _rotation(qk)
        for i in range(L.size):
            arm = rot @ fair[i]
            dx = qk[0] + arm[0] - anchor[i, 0]
            dy = qk[1] + arm[1] - anchor[i, 1]
            xf = math.hypot(dx, dy)
            zf = qk[2] + arm[2] - anchor[i, 2]
            if zf < min(cb[i], 0.0) or _solve_warm(xf, zf, L[i], ea[i], w[i], cb[i], r, kk,
                                                   work, guess[i]) < 0:
                return k
            out[i, k] = math.hypot(r[0], r[1])
    return q.shape[1]
