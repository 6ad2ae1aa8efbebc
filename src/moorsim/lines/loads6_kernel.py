"""Compiled 6-DOF fairlead loads: the hot path of a vessel in waves on its moorings
(the same algebra as :func:`moorsim.lines.statics6.mooring_load6`, whose reference stays
the fallback that names a line that cannot be solved).

:func:`load6` and :func:`line_tensions6` take every line of a mooring, single- and
multi-segment, packed in one :class:`Lines6` (built by :func:`moorsim.lines.lines6.lines6`);
:func:`loads6`, :func:`loads6_warm` and :func:`tensions6` take the arrays of single-segment
lines only.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from ..physics.catenary_kernel import oriented
from ..physics.kinematics import rotation_into
from ..physics.shore import add_force_at
from .multiseg_kernel import solve as solve_multisegment

SINGLE, MULTI, INVALID = 0, 1, -1  # Lines6.kind: a catenary, segments and connectors, neither


class Lines6(NamedTuple):
    """Every line of a mooring system as C-contiguous float64 / int64 arrays (``n``
    lines; the same numba type for every system: empty arrays where unused).

    Per line: ``kind`` (n,) :data:`SINGLE`, :data:`MULTI` or :data:`INVALID` (input the
    compiled path does not take: the reference names it); ``fair`` (n, 3) fairlead in
    body axes [m] (on the turret: turret axes), ``anchor`` (n, 3) earth [m]; the
    catenary of a single-segment line ``L`` [m], ``ea`` [N], ``w`` [N/m], ``cb`` (friction
    coefficient, or minus the anchor's height above the seabed [m]); ``friction`` the
    seabed friction coefficient and ``scale`` [N] the force scale of a multi-segment
    line's balance; drag: ``d_vol`` [m], ``cd_normal``, ``cd_axial`` (its first
    segment's type for a multi-segment line).
    Multi-segment lines: line i's segments are rows ``seg0[i]:seg0[i + 1]`` of
    ``seg_L``, ``seg_ea``, ``seg_w`` (unstretched length [m], EA [N], weight in water
    [N/m], anchor to fairlead), its connectors rows ``con0[i]:con0[i + 1]`` of ``con_w``
    (net weight [N], negative for a buoy); ``seg0``, ``con0`` (n + 1,) int64.
    System: ``offset`` (3,) the turret position on the hull (x, y, 0) [m] (zeros
    without one), ``depth`` (1,) [m], ``rho`` (1,) water density [kg/m^3]."""

    kind: np.ndarray
    fair: np.ndarray
    anchor: np.ndarray
    L: np.ndarray
    ea: np.ndarray
    w: np.ndarray
    cb: np.ndarray
    friction: np.ndarray
    scale: np.ndarray
    d_vol: np.ndarray
    cd_normal: np.ndarray
    cd_axial: np.ndarray
    seg0: np.ndarray
    seg_L: np.ndarray
    seg_ea: np.ndarray
    seg_w: np.ndarray
    con0: np.ndarray
    con_w: np.ndarray
    offset: np.ndarray
    depth: np.ndarray
    rho: np.ndarray


@njit(cache=True)
def guess6(d: Lines6) -> np.ndarray:
    """An empty (cold) warm-start array for :func:`load6`: (n, max(8, 1 + 2 m)), m the
    most connectors on a line. A single-segment line's row is :func:`loads6_warm`'s (HF,
    VF, XF, ZF, stiffness; HF <= 0: none), a multi-segment line's (flag, s_1, z_1, ...,
    s_m, z_m): its connector positions in the line's plane [m] when the flag is > 0."""
    width = 8
    for i in range(d.kind.size):
        width = max(width, 1 + 2 * (d.con0[i + 1] - d.con0[i]))
    return np.zeros((d.kind.size, width))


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
    rot = np.empty((3, 3))
    rotation_into(q[3], q[4], q[5], rot)
    for m in range(6):
        out[m] = 0.0
    r = np.empty(5)
    kk = np.empty((2, 2))
    work = np.empty(6)
    worst = 1
    for i in range(L.size):
        arm = rot @ fair[i]  # BLAS, as before: trajectories repeat to the last bit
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
    rot = np.empty((3, 3))
    for k in range(q.shape[1]):
        qk = q[:, k]
        rotation_into(qk[3], qk[4], qk[5], rot)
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


@njit(cache=True, error_model="numpy")
def _multisegment(d: Lines6, i, xf, z_fair, g, r) -> int:
    """Line ``i`` of ``d`` (multi-segment) with its fairlead ``xf`` [m] from the anchor
    horizontally at earth height ``z_fair`` [m]: (HF, VF) into ``r[:2]``. Solved from the
    connector positions held in ``g`` (flag > 0), else (or if that fails) from the
    straight chord, as :func:`moorsim.lines.multiseg.solve_multisegment`; ``g`` updated
    on success. Returns 0, or < 0."""
    s0, s1, c0, c1 = d.seg0[i], d.seg0[i + 1], d.con0[i], d.con0[i + 1]
    n = c1 - c0
    L, ea, w, weights = d.seg_L[s0:s1], d.seg_ea[s0:s1], d.seg_w[s0:s1], d.con_w[c0:c1]
    ends = np.empty(4)
    ends[0], ends[1], ends[2], ends[3] = 0.0, d.anchor[i, 2], xf, z_fair
    u = np.empty(2 * n)
    grounded = np.zeros(n, np.bool_)
    seg = np.empty((n + 1, 5))
    code = -1
    if g[0] > 0.0:
        for k in range(2 * n):
            u[k] = g[1 + k]
        code = solve_multisegment(u, ends, L, ea, w, weights, d.depth[0], d.friction[i],
                                  d.scale[i], grounded, seg)
    if code != 0:  # the straight chord, split in proportion to the lengths
        total = 0.0
        for k in range(n + 1):
            total += L[k]
        acc = 0.0
        for k in range(n):
            acc += L[k]
            frac = acc / total
            u[2 * k] = frac * xf
            u[2 * k + 1] = ends[1] + frac * (z_fair - ends[1])
        code = solve_multisegment(u, ends, L, ea, w, weights, d.depth[0], d.friction[i],
                                  d.scale[i], grounded, seg)
    if code != 0 or not (math.isfinite(seg[n, 0]) and math.isfinite(seg[n, 1])):
        return -1
    g[0] = 1.0
    for k in range(2 * n):
        g[1 + k] = u[k]
    r[0], r[1] = seg[n, 0], seg[n, 1]
    return 0


@njit(cache=True, error_model="numpy")
def _line(d: Lines6, i, q, rot, local, arm, r, kk, work, g):
    """Line ``i`` of ``d`` at state ``q`` (body rotation ``rot``): its fairlead's arm
    from the reference point (earth axes) into ``arm``, (HF, VF) [N] into ``r[:2]``.
    Returns (code, ux, uy): the solver's code (< 0: not solved; the fairlead below the
    seabed or not finite, invalid input) and the horizontal unit vector anchor ->
    fairlead (0 when vertical, as the reference)."""
    kind = d.kind[i]
    if kind == INVALID:
        return -1, 0.0, 0.0
    for a in range(3):
        local[a] = d.fair[i, a] + d.offset[a]
    arm[:] = rot @ local  # BLAS, as loads6_warm: a spread mooring's loads to the last bit
    dx = q[0] + arm[0] - d.anchor[i, 0]
    dy = q[1] + arm[1] - d.anchor[i, 1]
    pz = q[2] + arm[2]
    xf = math.hypot(dx, dy)
    zf = pz - d.anchor[i, 2]
    if not (math.isfinite(xf) and math.isfinite(zf)):
        return -1, 0.0, 0.0
    if kind == SINGLE:
        if zf < min(d.cb[i], 0.0):
            return -1, 0.0, 0.0
        code = _solve_warm(xf, zf, d.L[i], d.ea[i], d.w[i], d.cb[i], r, kk, work, g)
        if code < 0 or not (math.isfinite(r[0]) and math.isfinite(r[1])):
            return -1, 0.0, 0.0
    else:
        code = _multisegment(d, i, xf, pz, g, r)
        if code < 0:
            return -1, 0.0, 0.0
        code = 1
    if xf > 0.0:
        return code, dx / xf, dy / xf
    return code, 0.0, 0.0


@njit(cache=True, error_model="numpy")
def load6(q, d: Lines6, out, guess) -> int:
    """Force [N] and moment [N m] of every line of ``d`` on the body about its reference
    point, earth axes, into ``out`` (6,), at state ``q`` = (x, y, z, roll, pitch, yaw)
    [m, rad]: :func:`moorsim.lines.statics6.mooring_load6` compiled. ``guess``
    (:func:`guess6`) holds each line's last solution and is updated: single-segment
    lines start from it as :func:`loads6_warm` does, multi-segment lines from their
    last connector positions (else the straight chord). Returns >= 0, or < 0 when a line
    cannot be solved (``out`` then incomplete: call the reference, which names it)."""
    rot = np.empty((3, 3))
    rotation_into(q[3], q[4], q[5], rot)
    for m in range(6):
        out[m] = 0.0
    r, kk, work = np.empty(5), np.empty((2, 2)), np.empty(6)
    local, arm = np.empty(3), np.empty(3)
    worst = 1
    for i in range(d.kind.size):
        code, ux, uy = _line(d, i, q, rot, local, arm, r, kk, work, guess[i])
        if code < 0:
            return -1
        worst = min(worst, code)
        add_force_at(out, arm, -r[0] * ux, -r[0] * uy, -r[1])
    return worst


@njit(cache=True, error_model="numpy")
def line_tensions6(q, d: Lines6, out) -> int:
    """Fairlead tension [N] of every line of ``d`` at every state, into ``out``
    (n_lines, n): ``q`` (6, n) states as :func:`load6` takes them, each line started
    from its solution at the previous state. Returns the first state index a line could
    not be solved at (the reference must take it and the rest), or n."""
    guess = guess6(d)
    rot = np.empty((3, 3))
    r, kk, work = np.empty(5), np.empty((2, 2)), np.empty(6)
    local, arm, qk = np.empty(3), np.empty(3), np.empty(6)
    for k in range(q.shape[1]):
        for a in range(6):
            qk[a] = q[a, k]
        rotation_into(qk[3], qk[4], qk[5], rot)
        for i in range(d.kind.size):
            if _line(d, i, qk, rot, local, arm, r, kk, work, guess[i])[0] < 0:
                return k
            out[i, k] = math.hypot(r[0], r[1])
    return q.shape[1]
