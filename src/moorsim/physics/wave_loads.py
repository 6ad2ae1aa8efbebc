"""First-order wave excitation of regular components on a body that moves and turns:
the compiled hot loop of the wave time domain.

For component ``j`` at relative heading ``beta_j - psi`` the excitation per unit
amplitude ``X_j`` (body axes) is interpolated linearly between the tabulated headings
(periodic), or, for an axisymmetric body tabulated at one heading ``h0``, turned from it
(the horizontal force and the roll-pitch moment rotate by ``beta_j - psi - h0``). The
force is ``Re(sum_j X_j a_j exp(i (phi_j + k_j (x cos beta_j + y sin beta_j) - omega_j t)))``
times the ramp (conventions in :mod:`moorsim.physics.waves`).
"""

from __future__ import annotations

import math

import numba
import numpy as np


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
def _at_heading(table, j: int, heading, rel: float, axisymmetric: bool, v, brk) -> None:
    """Component ``j``'s 6 values at the relative heading ``rel`` into ``v``:
    interpolated between the tabulated headings, or, for an axisymmetric body, the one
    heading turned onto ``rel`` (horizontal force and roll-pitch moment rotated).
    ``brk`` = (rel, i0, i1, weight) of the last bracket, reused while ``rel`` repeats
    (every component of a long-crested sea has the same heading)."""
    if axisymmetric or heading.size == 1:
        for d in range(6):
            v[d] = table[j, 0, d]
        if axisymmetric:
            turn = rel - heading[0]
            c, s = math.cos(turn), math.sin(turn)
            v[0], v[1] = c * v[0] - s * v[1], s * v[0] + c * v[1]
            v[3], v[4] = c * v[3] - s * v[4], s * v[3] + c * v[4]
        return
    if rel != brk[0]:
        i0, i1, w = _bracket(heading, rel)
        brk[0], brk[1], brk[2], brk[3] = rel, i0, i1, w
    i0, i1, w = int(brk[1]), int(brk[2]), brk[3]
    for d in range(6):
        v[d] = (1.0 - w) * table[j, i0, d] + w * table[j, i1, d]


@numba.njit(cache=True)
def _phase(j: int, t: float, x: float, y: float, omega, k, beta, phase) -> float:
    """Phase of component ``j`` at time ``t`` at earth (x, y)."""
    return phase[j] + k[j] * (x * math.cos(beta[j]) + y * math.sin(beta[j])) - omega[j] * t


@numba.njit(cache=True)
def excitation(t: float, x: float, y: float, psi: float, omega, amp, k, beta, phase,
               table, heading, axisymmetric: bool, ramp: float) -> np.ndarray:
    """The wave force (6,) [N, N m] in body axes; ``table`` (n, n_heading, 6) complex is
    the excitation of each component at the tabulated ``heading`` values (ascending, in
    [-pi, pi))."""
    out = np.zeros(6)
    z = np.zeros(6, dtype=table.dtype)
    brk = np.array([np.nan, 0.0, 0.0, 0.0])
    for j in range(omega.size):
        _at_heading(table, j, heading, beta[j] - psi, axisymmetric, z, brk)
        ph = _phase(j, t, x, y, omega, k, beta, phase)
        ca, sa = amp[j] * math.cos(ph), amp[j] * math.sin(ph)
        for d in range(6):
            out[d] += z[d].real * ca - z[d].imag * sa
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
    brk = np.array([np.nan, 0.0, 0.0, 0.0])
    for j in range(omega.size):
        _at_heading(table, j, heading, beta[j] - psi, axisymmetric, v, brk)
        a2 = amp[j] * amp[j]
        ph = _phase(j, t, x, y, omega, k, beta, phase)
        for d in range(6):
            mean[d] += a2 * v[d]
            if newman:
                r = amp[j] * math.sqrt(abs(v[d]))
                re[d] += r * math.cos(ph)
                im[d] += r * math.sin(ph)
    for d in range(6):
        if newman:
            sign = 1.0 if mean[d] >= 0.0 else -1.0
            out[d] = sign * (re[d] * re[d] + im[d] * im[d])
        else:
            out[d] = mean[d]
    return out * ramp * ramp
