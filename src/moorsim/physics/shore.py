"""Loads of jetty and quay lines and of fenders on a vessel (SI units; pure functions,
compiled with numba: the reference :meth:`moorsim.system.vessel.VesselSystem.forces`
and the compiled sweep of :mod:`moorsim.system.terms` call the same ones).

Curves live in a *bank* (:func:`moorsim.model.shore.shore_arrays`): ``ckind`` (0
polynomial, 1 table), ``cx``/``ct`` the table's elongation [m] and tension [N] (``cn``
points), ``cc`` the polynomial's coefficients [N/m^k]. Positions: ``pos`` = (x, y, z,
roll, pitch, yaw) of the body's reference point [m, rad]; loads are force [N] and moment
about the reference point [N m] in earth axes, like the catenaries'
(:func:`moorsim.lines.loads6_kernel.loads6`).
"""

from __future__ import annotations

import math

import numba
import numpy as np
from scipy.optimize import brentq

from .kinematics import rotation as rotation  # re-exported: the one rotation
from .kinematics import rotation_into, turn_into

SERIES_TOL = 1e-15  # relative width of the series solve's bracket on the elongation


@numba.njit(cache=True, inline="always")  # inlined: a call passing five arrays cost
def curve_tension(x: float, k: int, ckind, cx, ct, cn, cc) -> float:
    """Tension [N] of bank curve ``k`` at elongation ``x`` [m]: 0 for x <= 0 (slack),
    the polynomial, or the table linearly interpolated (its last segment extended)."""
    if x <= 0.0:
        return 0.0
    if ckind[k] == 0:
        acc = 0.0
        for d in range(cc.shape[1] - 1, -1, -1):  # Horner, no row view
            acc = (acc + cc[k, d]) * x
        return acc
    n = cn[k]
    i = 1
    while i < n - 1 and x > cx[k, i]:
        i += 1
    x0, x1, t0, t1 = cx[k, i - 1], cx[k, i], ct[k, i - 1], ct[k, i]
    return t0 + (t1 - t0) * (x - x0) / (x1 - x0)


@numba.njit(cache=True, inline="always")
def curve_both(x: float, k: int, ckind, cx, ct, cn, cc) -> tuple[float, float]:
    """(tension [N], dT/dx [N/m]) of bank curve ``k`` at ``x`` [m] in one pass: the
    tension of :func:`curve_tension` and its slope (0 for x <= 0; a table's segment
    slope, its last segment extended)."""
    if x <= 0.0:
        return 0.0, 0.0
    if ckind[k] == 0:
        t, dt = 0.0, 0.0
        for d in range(cc.shape[1] - 1, -1, -1):  # Horner for sum c_d x^(d+1) and its slope
            dt = dt * x + (d + 1) * cc[k, d]
            t = (t + cc[k, d]) * x
        return t, dt
    n = cn[k]
    i = 1
    while i < n - 1 and x > cx[k, i]:
        i += 1
    x0, x1, t0, t1 = cx[k, i - 1], cx[k, i], ct[k, i - 1], ct[k, i]
    slope = (t1 - t0) / (x1 - x0)
    return t0 + slope * (x - x0), slope


@numba.njit(cache=True, inline="always")
def _degree(k: int, ckind, cc) -> int:
    """The degree of bank curve ``k`` if a polynomial (its last nonzero coefficient),
    else 0 (a table)."""
    if ckind[k] != 0:
        return 0
    d = cc.shape[1]
    while d > 0 and cc[k, d - 1] == 0.0:
        d -= 1
    return d


@numba.njit(cache=True)
def series_split(e: float, wire: int, tail: int, ckind, cx, ct, cn, cc):
    """(tension [N], wire elongation [m]) of one branch at total elongation ``e`` [m]:
    the wire alone (``tail`` < 0) or wire and tail in series, the split ``e = e_w + e_t``
    with equal tensions: ``g(e_w) = T_w(e_w) - T_t(e - e_w)`` is nondecreasing (one
    root), solved by Newton from the secant estimate ``e T_t(e) / (T_w(e) + T_t(e))``
    within a bracket kept by the signs (a step leaving it, or a flat slope, bisects)
    until a step or the bracket is below :data:`SERIES_TOL` e; the tension is that of
    the last evaluated split (one step of at most SERIES_TOL e from the root). A linear
    wire with a linear or quadratic tail (non-negative coefficients; the jetty case's
    wire and convex nylon tail) has the split in closed form and skips the iteration
    (a general pair took 2-3 Newton steps, bisection about fifty)."""
    if e <= 0.0:
        return 0.0, e
    if tail < 0:
        return curve_tension(e, wire, ckind, cx, ct, cn, cc), e
    if _degree(wire, ckind, cc) == 1 and 1 <= _degree(tail, ckind, cc) <= 2:
        k, a, b = cc[wire, 0], cc[tail, 0], cc[tail, 1] if cc.shape[1] > 1 else 0.0
        if k > 0.0 and a >= 0.0 and b >= 0.0 and a + b > 0.0:
            # a linear wire k e_w and a tail a e_t + b e_t^2: with k (e - e_t) = a e_t +
            # b e_t^2, e_t is the positive root of b e_t^2 + (a + k) e_t - k e = 0,
            # written without cancellation
            et = 2.0 * k * e / ((a + k) + math.sqrt((a + k) ** 2 + 4.0 * b * k * e))
            return k * (e - et), e - et
    lo, hi = 0.0, e
    tw, tt = curve_tension(e, wire, ckind, cx, ct, cn, cc), curve_tension(
        e, tail, ckind, cx, ct, cn, cc)
    mid = e * tt / (tw + tt) if tw + tt > 0.0 else 0.5 * e
    for _ in range(100):
        tw, sw = curve_both(mid, wire, ckind, cx, ct, cn, cc)
        tt, st = curve_both(e - mid, tail, ckind, cx, ct, cn, cc)
        g = tw - tt
        if g > 0.0:
            hi = mid
        elif g < 0.0:
            lo = mid
        else:
            break
        slope = sw + st
        nxt = mid - g / slope if slope > 0.0 else 0.5 * (lo + hi)
        if not lo < nxt < hi:
            nxt = 0.5 * (lo + hi)
        if abs(nxt - mid) <= SERIES_TOL * e or hi - lo <= SERIES_TOL * e:
            break
        mid = nxt
    return 0.5 * (tw + tt), mid


@numba.njit(cache=True)
def add_force_at(out: np.ndarray, arm: np.ndarray, f0: float, f1: float, f2: float) -> None:
    """Force (f0, f1, f2) at ``arm`` from the reference point, added to ``out`` (6,)."""
    out[0] += f0
    out[1] += f1
    out[2] += f2
    out[3] += arm[1] * f2 - arm[2] * f1
    out[4] += arm[2] * f0 - arm[0] * f2
    out[5] += arm[0] * f1 - arm[1] * f0


@numba.njit(cache=True)
def jetty_loads(pos, rot, chock, bollard, length, n_par, wire, tail, ckind, cx, ct, cn,
                cc, out, tension) -> None:
    """Every jetty line's pull on the body at its chock (moving with the body's
    rotation ``rot``) along the chock-bollard line, added to ``out`` (6,) earth; each
    line's tension [N] (n branches) into ``tension``."""
    arm = np.empty(3)
    for i in range(length.size):
        turn_into(rot, chock[i], arm)
        d0 = bollard[i, 0] - pos[0] - arm[0]
        d1 = bollard[i, 1] - pos[1] - arm[1]
        d2 = bollard[i, 2] - pos[2] - arm[2]
        dist = math.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
        t = n_par[i] * series_split(dist - length[i], wire[i], tail[i], ckind, cx, ct, cn,
                                    cc)[0]
        tension[i] = t
        if dist > 0.0 and t > 0.0:
            add_force_at(out, arm, t * d0 / dist, t * d1 / dist, t * d2 / dist)


@numba.njit(cache=True)
def fender_loads(pos, rot, vel, omega, contact, panel, normal, fcurve, mu, veps, ckind,
                 cx, ct, cn, cc, out, force, power) -> None:
    """Every fender's push on the body at its contact point: the normal force of the
    deflection ``(panel - p) . n`` (0 when separated: it never pulls) along the outward
    normal, and regularised Coulomb friction ``-mu F_n tanh(|v_t| / v_eps) v_t / |v_t|``
    on the contact's velocity in the panel plane (``vel`` the reference point's, ``omega``
    the body's angular velocity, earth axes); added to ``out`` (6,) earth. The normal
    force [N] into ``force``, the friction's dissipated power [W] (>= 0) into ``power``."""
    arm, v, vt = np.empty(3), np.empty(3), np.empty(3)
    for i in range(fcurve.size):
        turn_into(rot, contact[i], arm)
        n = normal[i]
        delta = 0.0
        for a in range(3):
            delta += (panel[i, a] - pos[a] - arm[a]) * n[a]
        fn = curve_tension(delta, fcurve[i], ckind, cx, ct, cn, cc)
        v[0] = vel[0] + omega[1] * arm[2] - omega[2] * arm[1]
        v[1] = vel[1] + omega[2] * arm[0] - omega[0] * arm[2]
        v[2] = vel[2] + omega[0] * arm[1] - omega[1] * arm[0]
        vn = v[0] * n[0] + v[1] * n[1] + v[2] * n[2]
        for a in range(3):
            vt[a] = v[a] - vn * n[a]
        s = math.sqrt(vt[0] ** 2 + vt[1] ** 2 + vt[2] ** 2)
        ratio = s / veps[i]
        factor = math.tanh(ratio) / s if ratio > 1e-8 else 1.0 / veps[i]
        c = mu[i] * fn * factor  # [N s/m]: the friction is -c v_t
        force[i] = fn
        power[i] = c * s * s
        if fn > 0.0:
            add_force_at(out, arm, fn * n[0] - c * vt[0], fn * n[1] - c * vt[1],
                 fn * n[2] - c * vt[2])


@numba.njit(cache=True)
def ground_velocity(y, current_speed: float, current_direction: float):
    """(linear velocity (3,) of the reference point, angular velocity (3,)) in earth
    axes from the state ``y`` (body-axis velocities relative to the water plus the
    current; the small-angle kinematics of the vessel state: omega = Rz(psi) (p, q, r))."""
    psi = y[5]
    c, s = math.cos(psi), math.sin(psi)
    rel = current_direction - psi
    u = y[6] + current_speed * math.cos(rel)
    v = y[7] + current_speed * math.sin(rel)
    vel = np.array([c * u - s * v, s * u + c * v, y[8]])
    omega = np.array([c * y[9] - s * y[10], s * y[9] + c * y[10], y[11]])
    return vel, omega


@numba.njit(cache=True)
def shore_loads(y, current_speed, current_direction, chock, bollard, length, n_par,
                wire, tail, contact, panel, normal, fcurve, mu, veps, ckind, cx, ct, cn,
                cc, out, tension, force, power) -> None:
    """Jetty lines and fenders at state ``y`` (positions, velocities): the load (6,)
    earth into ``out`` (overwritten), tensions, fender forces and friction power."""
    for a in range(6):
        out[a] = 0.0
    rot = np.empty((3, 3))
    rotation_into(y[3], y[4], y[5], rot)
    jetty_loads(y, rot, chock, bollard, length, n_par, wire, tail, ckind, cx, ct, cn, cc,
                out, tension)
    if fcurve.size:
        vel, omega = ground_velocity(y, current_speed, current_direction)
        fender_loads(y, rot, vel, omega, contact, panel, normal, fcurve, mu, veps, ckind,
                     cx, ct, cn, cc, out, force, power)


@numba.njit(cache=True)
def shore_samples(states, current_speed, current_direction, chock, bollard, length, n_par,
                  wire, tail, contact, panel, normal, fcurve, mu, veps, ckind, cx, ct, cn,
                  cc, tension, force, power) -> None:
    """:func:`shore_loads` at each column of ``states`` (n, m): tensions (nj, m), fender
    forces and friction power (nf, m) into the arrays given."""
    out = np.empty(6)
    t, f, p = np.empty(length.size), np.empty(fcurve.size), np.empty(fcurve.size)
    for k in range(states.shape[1]):
        shore_loads(np.ascontiguousarray(states[:, k]), current_speed, current_direction,
                    chock, bollard, length, n_par, wire, tail, contact, panel, normal,
                    fcurve, mu, veps, ckind, cx, ct, cn, cc, out, t, f, p)
        tension[:, k] = t
        force[:, k] = f
        power[:, k] = p


GEOMETRY = ("chock", "bollard", "length", "n_par", "wire", "tail", "contact", "panel",
            "normal", "fcurve", "mu", "veps", "ckind", "cx", "ct", "cn", "cc")


def geometry(a: dict) -> tuple:
    """The arrays of :func:`shore_loads` in its argument order from ``a``
    (:func:`moorsim.model.shore.shore_arrays`)."""
    return tuple(a[k] for k in GEOMETRY)


def branch_tension(curves: dict, wire: int, tail: int, e: float) -> tuple[float, float]:
    """(tension, wire elongation) of one branch at elongation ``e`` [m] (Python call of
    :func:`series_split` on a bank ``curves``)."""
    return series_split(float(e), int(wire), int(tail), curves["ckind"], curves["cx"],
                        curves["ct"], curves["cn"], curves["cc"])


def unstretched_length(distance_m: float, pretension_N: float, tension_at,
                       lo: float) -> float:
    """The unstretched branch length [m] that gives the line ``pretension_N`` [N] at
    chock-bollard distance ``distance_m`` [m]; ``tension_at(length)`` is the line's
    tension there (decreasing in the length), searched between ``lo`` [m] and the
    distance. Raises ValueError (with the largest tension reachable) when none does."""
    top = tension_at(lo)
    if not top > pretension_N:
        raise ValueError(f"{pretension_N:.4g} N is beyond what the line reaches at a "
                         f"chock-bollard distance of {distance_m:.4g} m "
                         f"(at most {top:.4g} N)")
    return float(brentq(lambda length: tension_at(length) - pretension_N, lo, distance_m,
                        xtol=1e-12 * distance_m, rtol=1e-14))


@numba.njit(cache=True)
def _per_contact(inc: np.ndarray, contact: np.ndarray, out: np.ndarray) -> None:
    """Running sums of ``inc`` (nf, n-1) over each contact of ``contact`` (nf, n) into
    ``out`` (nf, n): the interval that ends a contact is its last (the sample after it
    holds the impact's total), zero after."""
    for i in range(contact.shape[0]):
        acc = 0.0
        out[i, 0] = 0.0
        for k in range(1, contact.shape[1]):
            if contact[i, k] or contact[i, k - 1]:
                acc = (acc if contact[i, k - 1] else 0.0) + inc[i, k - 1]
            else:
                acc = 0.0
            out[i, k] = acc


def friction_energy(t: np.ndarray, power: np.ndarray,
                    contact: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Friction energy [J] from the dissipated power ``power`` (nf, n) [W] at times
    ``t`` (n,) [s] by trapezoids: (since the start, within each contact: ``contact``
    (nf, n) bool, the fender loaded), both (nf, n) and >= 0 for power >= 0."""
    inc = 0.5 * (power[:, 1:] + power[:, :-1]) * np.diff(t)
    total = np.concatenate([np.zeros((power.shape[0], 1)), np.cumsum(inc, axis=1)], axis=1)
    per = np.empty_like(power)
    _per_contact(np.ascontiguousarray(inc), np.ascontiguousarray(contact), per)
    return total, per
