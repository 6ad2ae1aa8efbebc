"""First-order wave excitation of regular components on a body that moves and turns:
the compiled hot loop of the wave time domain.

For component ``j`` at relative heading ``beta_j - psi`` the excitation per unit
amplitude ``X_j`` (body axes) is interpolated linearly between the tabulated headings
(periodic), or, for an axisymmetric body tabulated at one heading ``h0``, turned from it
(the horizontal force and the roll-pitch moment rotate by ``beta_j - psi - h0``). The
force is ``Re(sum_j X_j a_j exp(i (phi_j + k_j (x cos beta_j + y sin beta_j) - omega_j t)))``
times the ramp (conventions in :mod:`moorsim.physics.waves`). The second-order drift:
the mean and Newman's slowly varying drift from the mean drift coefficients
(:func:`drift`), and the full difference-frequency QTF sum over pairs of components
(:func:`qtf_drift`).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from ..numerics.trig import sincos_into


@numba.njit(cache=True)
def _bracket(heading, rel: float):
    """Periodic linear interpolation on the ascending ``heading``: (i0, i1, weight)."""
    nh = heading.size
    two_pi = 2.0 * math.pi
    wr = (rel - heading[0]) % two_pi + heading[0]
    i0 = 0
    while i0 + 1 < nh and heading[i0 + 1] <= wr:
        i0 += 1
    i1 = (i0 + 1) % nh
    h1 = heading[i1] if i1 != 0 else heading[0] + two_pi
    return i0, i1, (wr - heading[i0]) / (h1 - heading[i0])


@numba.njit(cache=True)
def _weights(heading, rel: float, axisymmetric: bool):
    """(i0, i1, weight, cos turn, sin turn) for the relative heading ``rel``: the
    bracketing tabulated headings, or for an axisymmetric body the one heading and the
    turn onto ``rel`` (horizontal force and roll-pitch moment rotated)."""
    if axisymmetric or heading.size == 1:
        turn = rel - heading[0] if axisymmetric else 0.0
        return 0, 0, 0.0, math.cos(turn), math.sin(turn)
    i0, i1, w = _bracket(heading, rel)
    return i0, i1, w, 1.0, 0.0


@numba.njit(cache=True)
def _turn(v, c: float, s: float) -> None:
    """Rotate the horizontal force and the roll-pitch moment of ``v`` by (c, s)."""
    v[0], v[1] = c * v[0] - s * v[1], s * v[0] + c * v[1]
    v[3], v[4] = c * v[3] - s * v[4], s * v[3] + c * v[4]


@numba.njit(cache=True)
def _at_heading(table, j: int, heading, rel: float, axisymmetric: bool, v, brk) -> None:
    """Component ``j``'s 6 values at the relative heading ``rel`` into ``v``:
    interpolated between the tabulated headings, or, for an axisymmetric body, the one
    heading turned onto ``rel``. ``brk`` = (rel, i0, i1, weight, cos, sin) of the last
    bracket, reused while ``rel`` repeats (every component of a long-crested sea has the
    same heading)."""
    if rel != brk[0]:
        i0, i1, w, c, s = _weights(heading, rel, axisymmetric)
        brk[0], brk[1], brk[2], brk[3], brk[4], brk[5] = rel, i0, i1, w, c, s
    i0, i1, w = int(brk[1]), int(brk[2]), brk[3]
    for d in range(6):
        v[d] = (1.0 - w) * table[j, i0, d] + w * table[j, i1, d]
    if axisymmetric:
        _turn(v, brk[4], brk[5])


@numba.njit(cache=True)
def _phase(j: int, t: float, x: float, y: float, omega, k, beta, phase) -> float:
    """Phase of component ``j`` at time ``t`` at earth (x, y)."""
    return phase[j] + k[j] * (x * math.cos(beta[j]) + y * math.sin(beta[j])) - omega[j] * t


@numba.njit(cache=True)
def excitation(t: float, x: float, y: float, psi: float, omega, amp, k, beta, phase,
               table, heading, axisymmetric: bool, ramp: float) -> np.ndarray:
    """The wave force (6,) [N, N m] in body axes; ``table`` (n, n_heading, 6) complex is
    the excitation of each component at the tabulated ``heading`` values (ascending, in
    [-pi, pi)). The heading weights and the direction's cosines are computed once per
    distinct direction (once in a long-crested sea)."""
    out = np.zeros(6)
    turned = np.zeros(6)
    last = np.nan
    i0, i1, w, ct, st, cb, sb = 0, 0, 0.0, 1.0, 0.0, 1.0, 0.0
    for j in range(omega.size):
        if beta[j] != last:
            last = beta[j]
            i0, i1, w, ct, st = _weights(heading, beta[j] - psi, axisymmetric)
            cb, sb = math.cos(beta[j]), math.sin(beta[j])
        ph = phase[j] + k[j] * (x * cb + y * sb) - omega[j] * t
        ca, sa = amp[j] * math.cos(ph), amp[j] * math.sin(ph)
        target = turned if axisymmetric else out
        for d in range(6):
            z0, z1 = table[j, i0, d], table[j, i1, d]
            target[d] += (((1.0 - w) * z0.real + w * z1.real) * ca
                          - ((1.0 - w) * z0.imag + w * z1.imag) * sa)
        if axisymmetric:  # every component turned by its own heading
            _turn(turned, ct, st)
            for d in range(6):
                out[d] += turned[d]
                turned[d] = 0.0
    return out * ramp


@numba.njit(cache=True)
def drift(t: float, x: float, y: float, psi: float, omega, amp, k, beta, phase, table,
          heading, axisymmetric: bool, ramp: float, newman: bool) -> np.ndarray:
    """The wave drift force (6,) [N, N m] in body axes from the mean drift coefficients
    ``table`` (n, n_heading, 6) [N/m^2, N m/m^2] of each component at the tabulated
    headings: the mean ``sum_j a_j^2 T_j`` or, with ``newman``, Newman's slowly varying
    drift ``sign(T) |sum_j a_j sqrt|T_j| exp(i (phi_j + k_j . x - omega_j t))|^2`` per DOF
    (the difference-frequency terms of the full QTF with ``T_ij`` replaced by
    ``sqrt(T_i T_j)``; its mean is the mean drift), times the ramp squared."""
    out = np.zeros(6)
    re = np.zeros(6)
    im = np.zeros(6)
    mean = np.zeros(6)
    v = np.zeros(6, dtype=table.dtype)
    brk = np.array([np.nan, 0.0, 0.0, 0.0, 1.0, 0.0])
    for j in range(omega.size):
        _at_heading(table, j, heading, beta[j] - psi, axisymmetric, v, brk)
        a2 = amp[j] * amp[j]
        for d in range(6):
            mean[d] += a2 * v[d]
        if newman:
            ph = _phase(j, t, x, y, omega, k, beta, phase)
            c, s = amp[j] * math.cos(ph), amp[j] * math.sin(ph)
            for d in range(6):
                r = math.sqrt(abs(v[d]))
                re[d] += r * c
                im[d] += r * s
    for d in range(6):
        if newman:
            sign = 1.0 if mean[d] >= 0.0 else -1.0
            out[d] = sign * (re[d] * re[d] + im[d] * im[d])
        else:
            out[d] = mean[d]
    return out * ramp * ramp


# -- long-crested seas: every component at one heading ------------------------------------
@numba.njit(cache=True)
def phases_into(t: float, x: float, y: float, beta: float, omega, k, phase, ph, c, s) -> None:
    """Phases (into ``ph``) and their cosines and sines (``c``, ``s``) of components all
    travelling towards ``beta`` [rad], at time ``t`` [s] at earth (x, y) [m]."""
    xi = x * math.cos(beta) + y * math.sin(beta)
    for j in range(omega.size):
        ph[j] = phase[j] + k[j] * xi - omega[j] * t
    sincos_into(ph, c, s)


@numba.njit(cache=True, fastmath={"reassoc", "contract"})
def _heading_sum(re, im, i: int, c, s, out) -> None:
    """``out[d] = sum_j re[i, d, j] c_j - im[i, d, j] s_j`` (a vectorised reduction)."""
    for d in range(6):
        acc = 0.0
        for j in range(c.size):
            acc += re[i, d, j] * c[j] - im[i, d, j] * s[j]
        out[d] = acc


@numba.njit(cache=True)
def excitation_long_crested(rel: float, re, im, heading, axisymmetric: bool, c, s,
                            ramp: float) -> np.ndarray:
    """The first-order wave force (6,) [N, N m] of a long-crested sea at the relative
    heading ``rel`` [rad]: ``re``, ``im`` (n_heading, 6, n) the excitation times the
    amplitude of each component, ``c``, ``s`` the cosines and sines of the phases
    (:func:`phases_into`); the same sum as :func:`excitation`, in another order."""
    i0, i1, w, ct, st = _weights(heading, rel, axisymmetric)
    a = np.empty(6)
    b = np.empty(6)
    _heading_sum(re, im, i0, c, s, a)
    _heading_sum(re, im, i1, c, s, b)
    out = np.empty(6)
    for d in range(6):
        out[d] = ((1.0 - w) * a[d] + w * b[d]) * ramp
    if axisymmetric:
        _turn(out, ct, st)
    return out


@numba.njit(cache=True)
def _pair_heading(r1: float, r2: float) -> float:
    """The mean of two relative headings [rad] (along the shorter arc between them)."""
    if r1 == r2:
        return r1
    d = (r2 - r1 + math.pi) % (2.0 * math.pi) - math.pi
    return r1 + 0.5 * d


@numba.njit(cache=True)
def _pairs_at(table, h: int, zr, zi) -> np.ndarray:
    """``Re sum_i sum_j T_ij z_i conj(z_j)`` (6,) at the tabulated heading ``h``, over
    ``i <= j`` (Hermitian: the pairs ``j > i`` twice)."""
    out = np.zeros(6)
    n = zr.size
    for i in range(n):
        for j in range(i, n):
            pr = zr[i] * zr[j] + zi[i] * zi[j]  # z_i conj(z_j)
            pim = zi[i] * zr[j] - zr[i] * zi[j]
            w = 1.0 if i == j else 2.0
            for d in range(6):
                t = table[i, j, h, d]
                out[d] += w * (t.real * pr - t.imag * pim)
    return out


@numba.njit(cache=True)
def _pairs_by_heading(table, heading, rel, axisymmetric: bool, zr, zi) -> np.ndarray:
    """The same sum with each pair's ``T_ij`` at the mean of its two relative headings."""
    out = np.zeros(6)
    v = np.zeros(6, dtype=table.dtype)
    brk = np.array([np.nan, 0.0, 0.0, 0.0, 1.0, 0.0])
    n = zr.size
    for i in range(n):
        row = table[i]
        for j in range(i, n):
            _at_heading(row, j, heading, _pair_heading(rel[i], rel[j]), axisymmetric, v,
                        brk)
            pr = zr[i] * zr[j] + zi[i] * zi[j]
            pim = zi[i] * zr[j] - zr[i] * zi[j]
            w = 1.0 if i == j else 2.0
            for d in range(6):
                out[d] += w * (v[d].real * pr - v[d].imag * pim)
    return out


@numba.njit(cache=True)
def drift_long_crested(rel: float, mean_table, table, heading, axisymmetric: bool, amp, c,
                       s, ramp: float, newman: bool) -> np.ndarray:
    """The wave drift (6,) of a long-crested sea as :func:`drift`: ``mean_table``
    (n_heading, 6) holds ``sum_j a_j^2 T_j`` at each tabulated heading, ``table``
    (n_heading, 6, n) the coefficients ``T_j`` (Newman only), ``c``, ``s`` the phases'
    cosines and sines."""
    i0, i1, w, ct, st = _weights(heading, rel, axisymmetric)
    mean = np.empty(6)
    for d in range(6):
        mean[d] = (1.0 - w) * mean_table[i0, d] + w * mean_table[i1, d]
    if axisymmetric:
        _turn(mean, ct, st)
    if not newman:
        return mean * ramp * ramp
    re = np.zeros(6)
    im = np.zeros(6)
    v = np.empty(6)
    for j in range(amp.size):
        for d in range(6):
            v[d] = (1.0 - w) * table[i0, d, j] + w * table[i1, d, j]
        if axisymmetric:
            _turn(v, ct, st)
        for d in range(6):
            r = amp[j] * math.sqrt(abs(v[d]))
            re[d] += r * c[j]
            im[d] += r * s[j]
    out = np.empty(6)
    for d in range(6):
        sign = 1.0 if mean[d] >= 0.0 else -1.0
        out[d] = sign * (re[d] * re[d] + im[d] * im[d]) * ramp * ramp
    return out


@numba.njit(cache=True)
def _long_crested(table, heading, rel: float, axisymmetric: bool, zr, zi) -> np.ndarray:
    """The sum for one relative heading ``rel`` of every component: linear in ``T``, so
    the heading interpolation (or an axisymmetric body's turn) is applied to the sums."""
    if axisymmetric or heading.size == 1:
        out = _pairs_at(table, 0, zr, zi)
        if axisymmetric:
            turn = rel - heading[0]
            c, s = math.cos(turn), math.sin(turn)
            out[0], out[1] = c * out[0] - s * out[1], s * out[0] + c * out[1]
            out[3], out[4] = c * out[3] - s * out[4], s * out[3] + c * out[4]
        return out
    i0, i1, w = _bracket(heading, rel)
    out = _pairs_at(table, i0, zr, zi) * (1.0 - w)
    if w > 0.0:
        out += _pairs_at(table, i1, zr, zi) * w
    return out


@numba.njit(cache=True)
def qtf_drift(t: float, x: float, y: float, psi: float, omega, amp, k, beta, phase, table,
              heading, axisymmetric: bool, ramp: float) -> np.ndarray:
    """The slowly varying wave drift (6,) [N, N m] in body axes from the full
    difference-frequency QTF ``table`` (n, n, n_heading, 6) complex [N/m^2, N m/m^2] at
    every pair of the components (Hermitian, moorsim's convention):
    ``F = Re sum_i sum_j a_i a_j T_ij exp(i (theta_i - theta_j))``, ``theta_j`` the
    component's phase at the body (``phi_j + k_j . x - omega_j t``), times the ramp
    squared. ``T_ij`` is taken at the mean of the two relative headings ``beta - psi``
    (exact for a long-crested sea; short-crested: the unidirectional QTF at the mean
    direction of the pair) and interpolated between the tabulated headings as the
    first-order excitation. The Hermitian symmetry halves the double sum: O(n^2 / 2)
    per call."""
    n = omega.size
    zr = np.empty(n)
    zi = np.empty(n)
    rel = np.empty(n)
    same = True
    for j in range(n):
        ph = _phase(j, t, x, y, omega, k, beta, phase)
        zr[j] = amp[j] * math.cos(ph)
        zi[j] = amp[j] * math.sin(ph)
        rel[j] = beta[j] - psi
        same = same and rel[j] == rel[0]
    if n == 0:
        return np.zeros(6)
    if same:
        out = _long_crested(table, heading, rel[0], axisymmetric, zr, zi)
    else:
        out = _pairs_by_heading(table, heading, rel, axisymmetric, zr, zi)
    return out * ramp * ramp


# -- wave drift damping ---------------------------------------------------------------------
@numba.njit(cache=True)
def drift_damping(psi: float, omega, amp, beta, table, d_omega, d_beta, heading,
                  axisymmetric: bool, g: float, out) -> None:
    """Wave drift damping (Aranha 1994, deep water) into ``out`` (6, 2): the drift
    force's change per body velocity ``(u, v)`` relative to the water (body axes), so that
    the load is ``-out @ (u, v)``. Per component at the relative heading ``b``,
    ``B_u = a^2 (omega/g) [4 cos b T + omega cos b dT/domega - 2 sin b dT/db]`` and
    ``B_v = a^2 (omega/g) [4 sin b T + omega sin b dT/domega + 2 cos b dT/db]`` (the
    same with the velocity's direction turned a quarter), ``T`` the mean drift
    coefficients (``table``) and their derivatives (``d_omega``, ``d_beta``), all
    (n, n_heading, 6) at the components."""
    for a in range(6):
        out[a, 0] = 0.0
        out[a, 1] = 0.0
    t = np.zeros(6)
    tw = np.zeros(6)
    tb = np.zeros(6)
    brk = np.array([np.nan, 0.0, 0.0, 0.0, 1.0, 0.0])
    for j in range(omega.size):
        rel = beta[j] - psi
        _at_heading(table, j, heading, rel, axisymmetric, t, brk)
        _at_heading(d_omega, j, heading, rel, axisymmetric, tw, brk)
        _at_heading(d_beta, j, heading, rel, axisymmetric, tb, brk)
        c, s = math.cos(rel), math.sin(rel)
        f = amp[j] * amp[j] * omega[j] / g
        for a in range(6):
            out[a, 0] += f * (4.0 * c * t[a] + omega[j] * c * tw[a] - 2.0 * s * tb[a])
            out[a, 1] += f * (4.0 * s * t[a] + omega[j] * s * tw[a] + 2.0 * c * tb[a])

