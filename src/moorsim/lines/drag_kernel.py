"""Compiled quasi-static drag of mooring lines in 6 DOF (numba): the same model and
algebra as :func:`moorsim.lines.drag.line_drag6` (which stays the reference) on a
:class:`moorsim.lines.loads6_kernel.Lines6`. Single-segment lines take the shape of
their solved catenary (:func:`shape_into`, :func:`moorsim.physics.catenary_shape.shape`
compiled), multi-segment lines the straight chord."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..physics.catenary_kernel import oriented
from ..physics.kinematics import rotation_into, turn_into
from ..physics.shore import add_force_at
from .loads6_kernel import INVALID, SINGLE, Lines6

N_SHAPE, N_CHORD = 60, 30  # points along a catenary, along a straight chord


@njit(cache=True, error_model="numpy", inline="always")
def _hanging(H, v0, s, ea, w):
    """(span, rise) of a suspended stretch of length ``s`` starting with vertical
    tension ``v0`` (:func:`moorsim.physics.catenary_shape._hanging` of one point)."""
    if H == 0.0:
        return 0.0 * s, s + (v0 * s + 0.5 * w * s * s) / ea
    a0, a1 = v0 / H, (v0 + w * s) / H
    x = H / w * (math.asinh(a1) - math.asinh(a0)) + H * s / ea
    z = H / w * (math.sqrt(1 + a1 * a1) - math.sqrt(1 + a0 * a0)) + (
        v0 * s + 0.5 * w * s * s) / ea
    return x, z


@njit(cache=True, error_model="numpy")
def linspace_into(start, stop, out) -> None:
    """``out[:] = numpy.linspace(start, stop, out.size)``, numpy's arithmetic."""
    n = out.size
    if n == 0:
        return
    div = n - 1
    delta = stop - start
    if div > 0:
        step = delta / div
        for k in range(n):
            out[k] = (k / div * delta if step == 0.0 else k * step) + start
        out[n - 1] = stop
    else:
        out[0] = 0.0 * delta + start


@njit(cache=True, error_model="numpy")
def shape_into(profile, hf, vf, ha, va, lbot, L, ea, w, cb, xf, zf, x, z) -> None:
    """(x, z) [m] of ``x.size`` points from anchor to fairlead of one solved line, in its
    vertical plane (horizontal distance from the anchor, height above it):
    :func:`moorsim.physics.catenary_shape.shape` with the spans ``xf``, ``zf`` given."""
    n = x.size
    linspace_into(0.0, L, x)  # x holds s until each point is written
    if profile == 1 or profile == 6:
        if w == 0 or (profile == 6 and hf == 0):
            for k in range(n):
                s = x[k]
                x[k], z[k] = 0.0 * s, s / L * zf
            return
        for k in range(n):
            x[k], z[k] = _hanging(hf, va, x[k], ea, w)
        return
    if profile == 2 or profile == 3 or profile == 4:  # seabed, then hanging from touchdown
        if profile != 4:
            seabed = lbot * (1 + ha / ea)
        else:
            seabed = xf if xf != 0.0 else lbot
        for k in range(n):
            s = x[k]
            if s <= lbot:
                x[k], z[k] = s, 0.0
            else:
                if hf > 0:
                    hx, hz = _hanging(hf, 0.0, s - lbot, ea, w)
                else:
                    hx, hz = 0.0 * (s - lbot), s - lbot
                x[k], z[k] = seabed + hx, hz
        return
    if profile == 5 or profile == 10:  # down from the anchor, along the seabed, up
        s1 = -va / w
        ha_height = -cb
        x0 = _hanging(hf, 0.0, s1, ea, w)[0]
        for k in range(n):
            s = x[k]
            if s <= s1:
                dx, dz = _hanging(hf, 0.0, s1 - s, ea, w)
                x[k], z[k] = -dx + x0, dz - ha_height
            elif s <= s1 + lbot:
                x[k], z[k] = x0 + (s - s1) * (1 + hf / ea), -ha_height
            else:
                ux, uz = _hanging(hf, 0.0, s - s1 - lbot, ea, w)
                x[k], z[k] = x0 + lbot * (1 + hf / ea) + ux, uz - ha_height
            if profile == 5:
                x[k] = min(x[k], xf)
        return
    t = math.hypot(hf, vf)  # straight
    dd = L * (1 + t / ea)
    cx = hf / t if t else 1.0
    cz = vf / t if t else 0.0
    for k in range(n):
        s = x[k]
        x[k], z[k] = s / L * dd * cx, s / L * dd * cz


@njit(cache=True, error_model="numpy", inline="always")
def _chord(anchor, e0, e1, sh, zh, k):
    """Element k of the line through ``anchor + (sh e0, sh e1, zh)``: its components
    and length [m] (the points as :func:`moorsim.lines.drag._drag_of_line` forms them)."""
    g0 = (anchor[0] + sh[k + 1] * e0) - (anchor[0] + sh[k] * e0)
    g1 = (anchor[1] + sh[k + 1] * e1) - (anchor[1] + sh[k] * e1)
    g2 = (anchor[2] + zh[k + 1]) - (anchor[2] + zh[k])
    return g0, g1, g2, math.sqrt(g0 * g0 + g1 * g1 + g2 * g2)


@njit(cache=True, error_model="numpy")
def line_drag_into(anchor, e0, e1, sh, zh, suspended_from, vel, d, cd_n, cd_t, rho, f):
    """:func:`moorsim.lines.drag.line_drag` [N] into ``f`` (3,) of the line through the
    points ``anchor + (sh e0, sh e1, zh)`` (anchor to fairlead), its part from arc length
    ``suspended_from`` [m] on moving with the fairlead's ``vel`` [m/s] in proportion."""
    n = sh.size
    total = 0.0  # the arc length, as the second pass sums it
    for k in range(n - 1):
        total += _chord(anchor, e0, e1, sh, zh, k)[3]
    span = max(total - suspended_from, 1e-12)
    f[0] = f[1] = f[2] = 0.0
    s = 0.0
    c = -0.5 * rho * d
    for k in range(n - 1):
        g0, g1, g2, ds = _chord(anchor, e0, e1, sh, zh, k)
        mid = 0.5 * (s + (s + ds))
        s += ds
        weight = min(max((mid - suspended_from) / span, 0.0), 1.0)
        div = ds if ds > 0 else 1.0
        t0, t1, t2 = g0 / div, g1 / div, g2 / div
        v0, v1, v2 = weight * vel[0], weight * vel[1], weight * vel[2]
        along = v0 * t0 + v1 * t1 + v2 * t2
        a0, a1, a2 = along * t0, along * t1, along * t2
        n0, n1, n2 = v0 - a0, v1 - a1, v2 - a2
        vn = math.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
        vt = math.sqrt(a0 * a0 + a1 * a1 + a2 * a2)
        f[0] += c * (cd_n * vn * n0 + np.pi * cd_t * vt * a0) * ds
        f[1] += c * (cd_n * vn * n1 + np.pi * cd_t * vt * a1) * ds
        f[2] += c * (cd_n * vn * n2 + np.pi * cd_t * vt * a2) * ds


@njit(cache=True, error_model="numpy")
def drag6(q, nu, d: Lines6, out) -> int:
    """Drag of every line of ``d`` on the vessel, earth force [N] and moment [N m] about
    the reference point into ``out`` (6,): :func:`moorsim.lines.drag.line_drag6`
    compiled (``share`` 1). ``q`` (6,) earth position and attitude [m, rad], ``nu``
    (6,) body-axis velocities relative to the water [m/s, rad/s]. Returns >= 0, or < 0
    when a line's catenary cannot be solved (call the reference, which names it)."""
    rot = np.empty((3, 3))
    rotation_into(q[3], q[4], q[5], rot)
    c, s = math.cos(q[5]), math.sin(q[5])
    lin = (c * nu[0] - s * nu[1], s * nu[0] + c * nu[1], nu[2])
    om = (c * nu[3] - s * nu[4], s * nu[3] + c * nu[4], nu[5])
    for m in range(6):
        out[m] = 0.0
    r, kk, work = np.empty(5), np.empty((2, 2)), np.empty(6)
    arm, vel, f = np.empty(3), np.empty(3), np.empty(3)
    sh, zh = np.empty(N_SHAPE), np.empty(N_SHAPE)
    ch, cz = np.empty(N_CHORD), np.empty(N_CHORD)
    for i in range(d.kind.size):
        kind = d.kind[i]
        if kind == INVALID:
            return -1
        turn_into(rot, d.fair[i], arm)  # as line_drag6: the fairlead without the turret
        vel[0] = lin[0] + (om[1] * arm[2] - om[2] * arm[1])
        vel[1] = lin[1] + (om[2] * arm[0] - om[0] * arm[2])
        vel[2] = lin[2] + (om[0] * arm[1] - om[1] * arm[0])
        dx = q[0] + arm[0] - d.anchor[i, 0]
        dy = q[1] + arm[1] - d.anchor[i, 1]
        xf = math.hypot(dx, dy)
        zf = q[2] + arm[2] - d.anchor[i, 2]
        if not (math.isfinite(xf) and math.isfinite(zf)):
            return -1
        e0, e1 = (dx / xf, dy / xf) if xf > 0 else (1.0, 0.0)
        if kind == SINGLE:
            if zf < min(d.cb[i], 0.0):
                return -1
            code = oriented(xf, zf, d.L[i], d.ea[i], d.w[i], d.cb[i], r, kk, work)
            if code < 0:
                return -1
            for j in range(5):
                if not math.isfinite(r[j]):
                    return -1
            shape_into(code, r[0], r[1], r[2], r[3], r[4], d.L[i], d.ea[i], d.w[i],
                       d.cb[i], xf, zf, sh, zh)
            line_drag_into(d.anchor[i], e0, e1, sh, zh, r[4], vel, d.d_vol[i],
                           d.cd_normal[i], d.cd_axial[i], d.rho[0], f)
        else:
            linspace_into(0.0, xf, ch)
            linspace_into(0.0, zf, cz)
            line_drag_into(d.anchor[i], e0, e1, ch, cz, 0.0, vel, d.d_vol[i],
                           d.cd_normal[i], d.cd_axial[i], d.rho[0], f)
        add_force_at(out, arm, f[0], f[1], f[2])
    return 1
