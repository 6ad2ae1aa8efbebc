"""Compiled kernel of the elastic catenary (numba): one line at a time, no allocation.

Equations (Jonkman 2007, NREL/TP-500-41958, section 4; Irvine 1981): a line of
unstretched length ``L``, axial stiffness ``EA`` and weight per unstretched length ``w``
from its anchor A at the origin to its fairlead B at horizontal distance ``XF >= 0`` and
height ``ZF`` above A. Unknowns are the fairlead tension components ``HF``, ``VF``.

Profiles (codes as MoorPy's ``ProfileType`` where they exist):

* 1  fully suspended: anchor tension ``HA = HF``, ``VA = VF - w L`` (any sign of ``w``);
* 2  touchdown on the seabed at A, anchor tension > 0 (Coulomb friction ``CB`` optional);
* 3  touchdown with friction absorbing all tension before the anchor (``HA = 0``);
* 4  slack "L": the hanging part carries no horizontal tension, the rest lies on the seabed;
* 5  slack "U": both ends off the seabed, hanging straight down to a slack middle;
* 6  vertical line (``XF = 0``), taut, or folded when slack (stretch of a fold neglected);
* 10 "U": both ends above the seabed (``CB < 0``) with the middle lying on it;
* 11 massless straight spring (``w = 0``).

Every profile returns the fairlead stiffness ``K = d(HF, VF)/d(XF, ZF)``: the inverse of
the analytic compliance of the closure equations, except for the U profile, whose 1-D
solve is differentiated by central differences.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

TOL = 1e-13  # closure tolerance relative to the line's size
MAXIT = 100
OK, FAILED = 0, 1


@njit(cache=True, error_model="numpy")
def _dasinh(a, b):
    """asinh(a) - asinh(b) without cancellation when a and b are close."""
    if a * b > 0.0:
        sa, sb = math.sqrt(1.0 + a * a), math.sqrt(1.0 + b * b)
        return math.asinh((a - b) * (a + b) / (a * sb + b * sa))
    return math.asinh(a) - math.asinh(b)


@njit(cache=True, error_model="numpy")
def _dsqrt(a, b):
    """sqrt(1 + a^2) - sqrt(1 + b^2) without cancellation."""
    return (a - b) * (a + b) / (math.sqrt(1.0 + a * a) + math.sqrt(1.0 + b * b))


@njit(cache=True, error_model="numpy")
def suspended(hf, vf, L, ea, w, out):
    """Fully suspended closure: out = (XF, ZF, dXF/dHF, dXF/dVF, dZF/dHF, dZF/dVF)."""
    a = vf / hf
    b = (vf - w * L) / hf
    sa, sb = math.sqrt(1.0 + a * a), math.sqrt(1.0 + b * b)
    das = _dasinh(a, b)
    dsq = _dsqrt(a, b)
    drt = a / sa - b / sb
    out[0] = hf / w * das + hf * L / ea
    out[1] = hf / w * dsq + (vf * L - 0.5 * w * L * L) / ea
    out[2] = (das - drt) / w + L / ea
    out[3] = (1.0 / sa - 1.0 / sb) / w
    out[4] = (1.0 / sa - 1.0 / sb) / w
    out[5] = drt / w + L / ea


@njit(cache=True, error_model="numpy")
def touchdown(hf, vf, L, ea, w, cb, out):
    """Closure with the anchor end on the seabed (w > 0), friction coefficient cb."""
    a = vf / hf
    sa = math.sqrt(1.0 + a * a)
    lb = L - vf / w
    out[0] = lb + hf / w * math.asinh(a) + hf * L / ea
    out[1] = hf / w * (sa - 1.0) + vf * vf / (2.0 * ea * w)
    out[2] = (math.asinh(a) - a / sa) / w + L / ea
    out[3] = (-1.0 + 1.0 / sa) / w
    out[4] = (1.0 / sa - 1.0) / w
    out[5] = a / sa / w + vf / (ea * w)
    if cb > 0.0:
        m = lb - hf / (cb * w)
        if m > 0.0:
            out[0] += cb * w / (2.0 * ea) * (-lb * lb + m * m)
            out[2] += -m / ea
            out[3] += hf / (ea * w)
        else:
            out[0] += -cb * w / (2.0 * ea) * lb * lb
            out[3] += cb * lb / ea


@njit(cache=True, error_model="numpy")
def _residual(mode, hf, vf, xf, zf, L, ea, w, cb, out):
    if mode == 1:
        suspended(hf, vf, L, ea, w, out)
    else:
        touchdown(hf, vf, L, ea, w, cb, out)
    return out[0] - xf, out[1] - zf


@njit(cache=True, error_model="numpy")
def _newton(mode, hf, vf, xf, zf, L, ea, w, cb, scale, work):
    """Damped Newton on (HF, VF); returns (HF, VF, converged)."""
    rx, rz = _residual(mode, hf, vf, xf, zf, L, ea, w, cb, work)
    norm = abs(rx) + abs(rz)
    vmax = w * L if mode == 2 else 1e300
    for _ in range(MAXIT):
        if norm <= TOL * scale:
            return hf, vf, True
        j11, j12, j21, j22 = work[2], work[3], work[4], work[5]
        det = j11 * j22 - j12 * j21
        if det == 0.0 or not math.isfinite(det):
            return hf, vf, False
        dh = (j22 * rx - j12 * rz) / det
        dv = (-j21 * rx + j11 * rz) / det
        step = 1.0
        improved = False
        for _ in range(30):
            h_new = hf - step * dh
            v_new = vf - step * dv
            if h_new <= 0.0:
                h_new = hf * 0.1
            if mode == 2:
                v_new = min(max(v_new, 1e-300), vmax)
            rx2, rz2 = _residual(mode, h_new, v_new, xf, zf, L, ea, w, cb, work)
            n2 = abs(rx2) + abs(rz2)
            if math.isfinite(n2) and n2 < norm:
                hf, vf, rx, rz, norm = h_new, v_new, rx2, rz2, n2
                improved = True
                break
            step *= 0.5
        if not improved:
            _residual(mode, hf, vf, xf, zf, L, ea, w, cb, work)
            return hf, vf, norm <= 1e3 * TOL * scale
    _residual(mode, hf, vf, xf, zf, L, ea, w, cb, work)
    return hf, vf, norm <= 1e3 * TOL * scale


@njit(cache=True, error_model="numpy")
def _vf_for_zf(mode, hf, xf, zf, L, ea, w, cb, work):
    """Inner bracketed solve of the ZF equation for VF at fixed HF (increasing in VF)."""
    if mode == 2:
        lo, hi = 0.0, w * L
    else:
        span = abs(w) * L + hf + ea
        lo, hi = -span, span
        for _ in range(200):
            _residual(mode, hf, lo, xf, zf, L, ea, w, cb, work)
            if work[1] - zf < 0.0:
                break
            lo *= 2.0
        for _ in range(200):
            _residual(mode, hf, hi, xf, zf, L, ea, w, cb, work)
            if work[1] - zf > 0.0:
                break
            hi *= 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        _residual(mode, hf, mid, xf, zf, L, ea, w, cb, work)
        if work[1] - zf > 0.0:
            hi = mid
        else:
            lo = mid
        if hi - lo <= 1e-15 * max(abs(hi), abs(lo), 1e-300):
            break
    return 0.5 * (lo + hi)


@njit(cache=True, error_model="numpy")
def _bracketed(mode, xf, zf, L, ea, w, cb, work):
    """Fallback: bisection on log HF of XF(HF, VF(HF)) - XF, VF from the inner solve."""
    big = (abs(w) * L + ea) * 1e6
    lo, hi = math.log(1e-300 + 1e-12 * (abs(w) * L + 1e-300)), math.log(big)
    for _ in range(300):
        mid = 0.5 * (lo + hi)
        hf = math.exp(mid)
        vf = _vf_for_zf(mode, hf, xf, zf, L, ea, w, cb, work)
        _residual(mode, hf, vf, xf, zf, L, ea, w, cb, work)
        if work[0] - xf > 0.0:
            hi = mid
        else:
            lo = mid
        if hi - lo <= 1e-15:
            break
    hf = math.exp(0.5 * (lo + hi))
    return hf, _vf_for_zf(mode, hf, xf, zf, L, ea, w, cb, work)


@njit(cache=True, error_model="numpy")
def _guess(xf, zf, L, w):
    """Initial (HF, VF) of Peyrot & Goulois (1979) as used by Jonkman (2007)."""
    if xf == 0.0:
        lam = 1e6
    elif math.sqrt(xf * xf + zf * zf) >= L:
        lam = 0.2
    else:
        lam = math.sqrt(3.0 * ((L * L - zf * zf) / (xf * xf) - 1.0))
    hf = max(abs(w * xf / (2.0 * lam)), 1e-6 * abs(w) * L + 1e-12)
    vf = 0.5 * w * (zf / math.tanh(lam) + L)
    return hf, vf


@njit(cache=True, error_model="numpy")
def _stiffness(work, k):
    det = work[2] * work[5] - work[3] * work[4]
    k[0, 0] = work[5] / det
    k[0, 1] = -work[3] / det
    k[1, 0] = -work[4] / det
    k[1, 1] = work[2] / det


@njit(cache=True, error_model="numpy")
def _solve_mode(mode, xf, zf, L, ea, w, cb, work, hf0=0.0, vf0=0.0):
    """(HF, VF, converged) of the profile ``mode``: Newton from ``(hf0, vf0)`` when
    ``hf0 > 0`` (a warm start, e.g. the previous time step's solution), else or if that
    fails from the Peyrot-Goulois guess, then bracketing."""
    scale = max(L, xf, abs(zf))
    if hf0 > 0.0:
        vf = min(max(vf0, 1e-6 * w * L), w * L) if mode == 2 else vf0
        hf, vf, ok = _newton(mode, hf0, vf, xf, zf, L, ea, w, cb, scale, work)
        if ok:
            return hf, vf, ok
    hf, vf = _guess(xf, zf, L, w)
    if mode == 2:
        vf = min(max(vf, 1e-6 * w * L), w * L)
    hf, vf, ok = _newton(mode, hf, vf, xf, zf, L, ea, w, cb, scale, work)
    if not ok:
        hf, vf = _bracketed(mode, xf, zf, L, ea, w, cb, work)
        hf, vf, ok = _newton(mode, hf, vf, xf, zf, L, ea, w, cb, scale, work)
        if not ok:  # accept the bracketed root if it closes to 1e-10
            _residual(mode, hf, vf, xf, zf, L, ea, w, cb, work)
            ok = abs(work[0] - xf) + abs(work[1] - zf) <= 1e-10 * scale
    return hf, vf, ok


@njit(cache=True, error_model="numpy")
def _hanging(h, H, ea, w, d):
    """Suspended length s of a half-catenary with horizontal tension H rising h from its
    tangent point on the seabed, h = H/w (sqrt(1 + (w s/H)^2) - 1) + w s^2/(2 EA), and
    d = (s, ds/dH, ds/dh, x, dx/dH, dx/ds) with x = H/w asinh(w s/H) + H s/EA.
    An end at the seabed (h <= 0) hangs nothing: s = 0."""
    if h <= 0.0:
        d[0], d[1], d[2], d[3], d[4], d[5] = 0.0, 0.0, 0.0, 0.0, 0.0, 1.0 + H / ea
        return
    s = math.sqrt(h * h + 2.0 * h * H / w)
    for _ in range(60):
        q = w * s / H
        sq = math.sqrt(1.0 + q * q)
        f = H / w * (sq - 1.0) + w * s * s / (2.0 * ea) - h
        fs = q / sq + w * s / ea
        ds = f / fs
        s -= ds
        if abs(ds) <= 1e-15 * (s + h + 1e-300):
            break
    q = w * s / H
    sq = math.sqrt(1.0 + q * q)
    fs = q / sq + w * s / ea
    fh = (1.0 / sq - 1.0) / w
    d[0] = s
    d[1] = -fh / fs
    d[2] = 1.0 / fs
    d[3] = H / w * math.asinh(q) + H * s / ea
    d[5] = 1.0 / sq + H / ea
    d[4] = math.asinh(q) / w - q / (w * sq) + s / ea + d[5] * d[1]


@njit(cache=True, error_model="numpy")
def _u_residual(H, xf, h1, h2, L, ea, w, d1, d2):
    """g(H) = horizontal closure of the U profile and dg/dH (g = +1 when LB < 0)."""
    _hanging(h1, H, ea, w, d1)
    _hanging(h2, H, ea, w, d2)
    lb = L - d1[0] - d2[0]
    if lb < 0.0:
        return 1.0, 0.0, lb
    g = d1[3] + d2[3] + lb * (1.0 + H / ea) - xf
    dg = d1[4] + d2[4] - (d1[1] + d2[1]) * (1.0 + H / ea) + lb / ea
    return g, dg, lb


@njit(cache=True, error_model="numpy")
def _u_shape(xf, zf, L, ea, w, ha, h_guess, res, k):
    """Both ends above the seabed (anchor ha above it), middle on the seabed (no friction):
    safeguarded Newton on log H of the horizontal closure; res = (HF, VF, HA, VA, LBot),
    k the analytic fairlead stiffness (implicit differentiation of the closure)."""
    h1, h2 = ha, ha + zf
    d1, d2 = np.empty(6), np.empty(6)
    lo, hi = math.log(1e-12 * w * L + 1e-300), math.log(1e3 * (w * L + ea))
    y = math.log(h_guess)
    for _ in range(200):
        H = math.exp(y)
        g, dg, lb = _u_residual(H, xf, h1, h2, L, ea, w, d1, d2)
        if g > 0.0:
            hi = y
        else:
            lo = y
        if abs(g) <= TOL * max(L, xf):
            break
        step = g / (dg * H) if dg > 0.0 else 0.0
        y_new = y - step
        if not (lo < y_new < hi) or dg <= 0.0:
            y_new = 0.5 * (lo + hi)
        if abs(y_new - y) <= 1e-15:
            break
        y = y_new
    H = math.exp(y)
    g, dg, lb = _u_residual(H, xf, h1, h2, L, ea, w, d1, d2)
    res[0], res[1], res[2], res[3], res[4] = H, w * d2[0], H, -w * d1[0], lb
    gz = d2[5] * d2[2] - d2[2] * (1.0 + H / ea)  # dg/dh2 at fixed H
    k[0, 0] = 1.0 / dg
    k[0, 1] = -gz / dg
    k[1, 0] = w * d2[1] * k[0, 0]
    k[1, 1] = w * (d2[1] * k[0, 1] + d2[2])


@njit(cache=True, error_model="numpy")
def _vertical_hang(h, ea, w):
    """Length of line hanging vertically (zero tension at its foot) over a height h."""
    return 2.0 * h / (1.0 + math.sqrt(1.0 + 2.0 * w * h / ea))


@njit(cache=True, error_model="numpy")
def _vertical(zf, L, ea, w, cb, res, k):
    """XF = 0: taut vertical line, or a slack one folded (stretch of a fold neglected)."""
    vf = (zf - L) * ea / L + 0.5 * w * L
    va = vf - w * L
    if va >= 0.0 if w > 0.0 else vf >= 0.0:
        res[0], res[1], res[2], res[3], res[4] = 0.0, vf, 0.0, va, 0.0
        k[1, 1] = ea / L
        if vf > 0.0 and va > 0.0:  # limit XF -> 0 of the suspended compliance
            k[0, 0] = 1.0 / (math.log(vf / va) / w + L / ea)
        return 6
    if w > 0.0 and cb >= 0.0:
        return -1  # lies on the seabed: the slack L profile
    if w > 0.0:  # hangs below the anchor, folded, perhaps onto the seabed
        ha = -cb
        s1, s2 = 0.5 * (L - zf), 0.5 * (L + zf)
        lb = 0.0
        if s1 > ha:
            s1, s2, lb = ha, ha + zf, L - 2.0 * ha - zf
        res[0], res[1], res[2], res[3], res[4] = 0.0, w * s2, 0.0, -w * s1, lb
        k[1, 1] = 0.5 * w if lb == 0.0 else w
        return 6
    top = 0.5 * (L + zf)  # buoyant: folds above the fairlead
    res[0], res[1], res[2], res[3], res[4] = 0.0, w * (L - top), 0.0, -w * top, 0.0
    k[1, 1] = -0.5 * w
    return 6


@njit(cache=True, error_model="numpy")
def solve_line(xf, zf, L, ea, w, cb, res, k, work, hf0=0.0, vf0=0.0):
    """Solve one line; res = (HF, VF, HA, VA, LBot), k = 2x2 fairlead stiffness;
    ``(hf0, vf0)``: a warm start of the Newton solve (``hf0 <= 0``: none).

    Returns the profile code, or -2 when no method converged. A fairlead below the
    anchor (``zf < 0``) needs ``cb < 0`` (the anchor off the seabed).
    """
    k[0, 0] = k[0, 1] = k[1, 0] = k[1, 1] = 0.0
    if w == 0.0:  # massless straight spring
        d = math.sqrt(xf * xf + zf * zf)
        t = ea * (d - L) / L if d > L else 0.0
        nx, nz = xf / d, zf / d
        res[0], res[1], res[2], res[3], res[4] = t * nx, t * nz, t * nx, t * nz, 0.0
        if t > 0.0:
            kt, kn = t / d, ea / L
            k[0, 0] = kt * (1 - nx * nx) + kn * nx * nx
            k[0, 1] = k[1, 0] = (kn - kt) * nx * nz
            k[1, 1] = kt * (1 - nz * nz) + kn * nz * nz
        return 11
    on_seabed = w > 0.0 and cb >= 0.0
    if on_seabed:
        s = _vertical_hang(zf, ea, w)  # hanging length with no horizontal tension
        if L - s >= xf:
            res[0], res[1], res[2], res[3], res[4] = 0.0, w * s, 0.0, 0.0, L - s
            k[1, 1] = w / (1.0 + w * s / ea)
            return 4
    if w > 0.0 and cb < 0.0 and zf >= cb:
        s1, s2 = _vertical_hang(-cb, ea, w), _vertical_hang(-cb + zf, ea, w)
        if L - s1 - s2 >= xf:  # hangs down from both ends, the rest lies slack
            res[0], res[1], res[2], res[3], res[4] = 0.0, w * s2, 0.0, -w * s1, L - s1 - s2
            k[1, 1] = w / (1.0 + w * s2 / ea)
            return 5
    if xf == 0.0:
        code = _vertical(zf, L, ea, w, cb, res, k)
        if code >= 0:
            return code
    mode = 1
    if on_seabed:
        zs = zf - w * L * L / (2.0 * ea)
        if zs <= 0.0:
            mode = 2
        elif zs < L:
            hc = w * (L * L - zs * zs) / (2.0 * zs)  # HF at which the anchor just lifts
            xc = hc / w * math.asinh(w * L / hc) + hc * L / ea
            mode = 1 if xf >= xc else 2
    hf, vf, ok = _solve_mode(mode, xf, zf, L, ea, w, cb, work, hf0, vf0)
    if not ok:
        return -2
    _stiffness(work, k)
    if mode == 1:
        res[0], res[1], res[2], res[3], res[4] = hf, vf, hf, vf - w * L, 0.0
        if w > 0.0 and cb < 0.0 and vf - w * L < 0.0 < vf:  # lowest point inside
            va = vf - w * L
            rise = hf / w * (math.sqrt(1.0 + (va / hf) ** 2) - 1.0) + va * va / (2 * ea * w)
            if rise > -cb:  # the sag reaches the seabed: U profile
                _u_shape(xf, zf, L, ea, w, -cb, hf, res, k)
                return 10
        return 1
    lb = L - vf / w
    ha = max(hf - cb * w * lb, 0.0) if cb > 0.0 else hf
    res[0], res[1], res[2], res[3], res[4] = hf, vf, ha, 0.0, lb
    return 3 if cb > 0.0 and ha == 0.0 else 2


@njit(cache=True, error_model="numpy")
def oriented(xf, zf, L, ea, w, cb, r, kk, work, hf0=0.0, vf0=0.0):
    """Solve one line. The closure equations hold for fairleads below the anchor too;
    only a vertical line below its anchor is solved with the ends swapped (the fairlead
    becomes the lower end, ``cb`` its height) and mapped back (without a warm start)."""
    if zf >= 0.0 or xf > 0.0:
        return solve_line(xf, zf, L, ea, w, cb, r, kk, work, hf0, vf0)
    low = -(-cb + zf) if cb < 0.0 else cb
    code = solve_line(xf, -zf, L, ea, w, low, r, kk, work)
    r[0], r[1], r[2], r[3] = r[2], -r[3], r[0], -r[1]
    kk[0, 1] = -kk[0, 1]  # moving the fairlead by (dx, dz) moves the swapped fairlead
    kk[1, 0] = -kk[1, 0]  # relative to its anchor by (dx, -dz); VF = w L - VF'
    return code


@njit(cache=True, error_model="numpy")
def solve_many(xf, zf, L, ea, w, cb, res, k, code):
    """Solve n lines (arrays of equal size); res (n, 5), k (n, 2, 2), code (n,)."""
    work = np.empty(6)
    r = np.empty(5)
    kk = np.empty((2, 2))
    for i in range(xf.size):
        code[i] = oriented(xf[i], zf[i], L[i], ea[i], w[i], cb[i], r, kk, work)
        for j in range(5):
            res[i, j] = r[j]
        k[i] = kk
