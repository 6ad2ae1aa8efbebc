"""Compiled solve of a multi-segment line (numba): the equilibrium of its connectors.

The same problem as :mod:`moorsim.lines.multiseg` (which assembles the result and names
errors): unknowns ``u`` are the connector positions (s, z) in the vertical plane through
anchor and fairlead (s horizontal from the anchor, z earth); each segment is an elastic
catenary (:func:`moorsim.physics.catenary_kernel.oriented`) between its end points, with
the seabed below its lower end (friction ``friction`` on it; a segment whose lower end is
above the seabed may touch down at ``-h`` below it). The residual of connector j is its
force balance, horizontal ``-HF_below s_below + HA_above s_above`` and vertical ``-VF_below
+ VA_above - W_j`` (``W_j`` the connector's net weight, negative for a buoy; ``s`` the
sign of the segment's span), scaled by the line's total weight. Newton with a
central-difference Jacobian (one-sided upwards at the seabed) and a halving line search;
a connector on the seabed (its z held at ``-depth``) carries its vertical balance there.
The active set of grounded connectors is updated until it settles.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..physics.catenary_kernel import oriented

DOMAIN, FAILED = -1, -2  # a trial point outside the catenaries' domain; no convergence


@njit(cache=True, error_model="numpy")
def _segments(u, ends, L, ea, w, depth, friction, seg, work, r, kk) -> int:
    """End forces of every segment at connector positions ``u`` (2 n): ``seg`` (n + 1, 5)
    rows HF, VF, HA, VA [N] and the span's sign. Returns 0, or DOMAIN / FAILED."""
    n_seg = L.size
    for k in range(n_seg):
        if k == 0:
            sa, za = ends[0], ends[1]
        else:
            sa, za = u[2 * k - 2], u[2 * k - 1]
        if k == n_seg - 1:
            sb, zb = ends[2], ends[3]
        else:
            sb, zb = u[2 * k], u[2 * k + 1]
        h = za + depth
        cb = friction if h <= 1e-9 else -h
        dx, dz = sb - sa, zb - za
        if not (math.isfinite(dx) and math.isfinite(dz)) or dz < min(cb, 0.0):
            return DOMAIN
        code = oriented(abs(dx), dz, L[k], ea[k], w[k], cb, r, kk, work)
        if code < 0:
            return FAILED
        for j in range(4):
            if not math.isfinite(r[j]):
                return FAILED
            seg[k, j] = r[j]
        seg[k, 4] = 1.0 if dx >= 0.0 else -1.0
    return 0


@njit(cache=True, error_model="numpy")
def _residual(u, grounded, ends, L, ea, w, weights, depth, friction, scale, out,
              seg, work, r, kk) -> int:
    """The connectors' scaled force balance ``out`` (2 n); returns :func:`_segments`'s
    code."""
    code = _segments(u, ends, L, ea, w, depth, friction, seg, work, r, kk)
    if code < 0:
        return code
    for j in range(weights.size):
        out[2 * j] = (-seg[j, 0] * seg[j, 4] + seg[j + 1, 2] * seg[j + 1, 4]) / scale
        out[2 * j + 1] = 0.0 if grounded[j] else (
            -seg[j, 1] + seg[j + 1, 3] - weights[j]) / scale
    return 0


@njit(cache=True, error_model="numpy")
def _newton(u, grounded, ends, L, ea, w, weights, depth, friction, scale, seg, work, r,
            kk, tol, max_iter) -> bool:
    """Newton with line search from ``u`` (updated in place); True when converged."""
    n = u.size
    res = np.empty(n)
    rp, rm, trial, rt = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    jac = np.empty((n, n))
    if _residual(u, grounded, ends, L, ea, w, weights, depth, friction, scale, res, seg,
                 work, r, kk) < 0:
        return False
    h = 1e-7 * max(ends[2], 1.0)
    for _ in range(max_iter):
        norm = np.max(np.abs(res))
        if norm <= tol:
            return True
        for k in range(n):
            up = u.copy()
            up[k] += h
            if _residual(up, grounded, ends, L, ea, w, weights, depth, friction, scale, rp,
                         seg, work, r, kk) < 0:
                return False
            down = u.copy()
            one_sided = k % 2 == 1 and u[k] - h < -depth  # at the seabed: upwards
            if not one_sided:
                down[k] -= h
                if _residual(down, grounded, ends, L, ea, w, weights, depth, friction,
                             scale, rm, seg, work, r, kk) < 0:
                    one_sided = True
            for i in range(n):
                jac[i, k] = ((rp[i] - res[i]) / h if one_sided
                             else (rp[i] - rm[i]) / (2.0 * h))
        for j in range(weights.size):  # a grounded connector keeps z at the seabed
            if grounded[j]:
                jac[2 * j + 1, :] = 0.0
                jac[2 * j + 1, 2 * j + 1] = 1.0
        step = np.linalg.lstsq(jac, -res, 1e-14)[0]
        lam = 1.0
        moved = False
        while lam > 1e-6:
            for i in range(n):
                trial[i] = u[i] + lam * step[i]
            for j in range(weights.size):
                trial[2 * j + 1] = max(trial[2 * j + 1], -depth)
            code = _residual(trial, grounded, ends, L, ea, w, weights, depth, friction,
                             scale, rt, seg, work, r, kk)
            if code == 0 and np.max(np.abs(rt)) < norm:
                u[:] = trial
                res[:] = rt
                moved = True
                break
            lam *= 0.5
        if not moved:
            return np.max(np.abs(res)) <= 1e3 * tol
    return np.max(np.abs(res)) <= 1e3 * tol


@njit(cache=True, error_model="numpy")
def solve(u, ends, L, ea, w, weights, depth, friction, scale, grounded, seg,
          tol=1e-12, max_iter=80) -> int:
    """Solve the line from connector positions ``u`` (2 n, updated in place); ``ends`` =
    (s, z) of the anchor and of the fairlead [m]; per segment ``L``, ``ea``, ``w``
    (unstretched length [m], EA [N], weight in water per length [N/m]); per connector its
    net weight [N]; ``grounded`` (n,) the connectors on the seabed (out); ``seg`` (n + 1,
    5) the segments' end forces at the solution (out). Returns 0, or FAILED."""
    work, r, kk = np.empty(6), np.empty(5), np.empty((2, 2))
    n_nodes = weights.size
    grounded[:] = False
    probe = np.zeros(n_nodes, np.bool_)
    for _ in range(2 * n_nodes + 2):
        ok = _newton(u, grounded, ends, L, ea, w, weights, depth, friction, scale, seg,
                     work, r, kk, tol, max_iter)
        if _segments(u, ends, L, ea, w, depth, friction, seg, work, r, kk) < 0:
            return FAILED
        changed = False
        for j in range(n_nodes):
            on_seabed = u[2 * j + 1] <= -depth + 1e-9
            reaction = seg[j, 1] - seg[j + 1, 3] + weights[j]
            new = on_seabed and (reaction > 0.0 or not ok)
            changed = changed or new != grounded[j]
            probe[j] = new
        if ok and not changed:
            return 0
        if not ok and not changed:
            return FAILED
        grounded[:] = probe
    return 0  # the active set still moving after 2 n + 2 rounds: the last solve stands
