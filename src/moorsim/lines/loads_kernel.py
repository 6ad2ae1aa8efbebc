"""Compiled evaluation of a moored vessel's horizontal line loads and their Jacobian."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..physics.catenary_kernel import oriented


@njit(cache=True, error_model="numpy")
def loads(q, mode, tpos, anchor, fair, L, ea, w, cb, out_total, out_jac, out_pos, out_cat,
          out_k, out_code):
    """Loads on the vessel at q = (x, y, psi[, theta]).

    mode 0: spread (fairleads in body axes); 1: locked turret at body ``tpos``; 2: free
    turret (fairleads in turret axes, turret angle q[3]). Fills total (n,), jac (n, n),
    fairlead positions (m, 3), catenary results (m, 5) and stiffness (m, 2, 2). Returns
    the smallest profile code (negative: a line failed).
    """
    n = out_total.size
    x, y, psi = q[0], q[1], q[2]
    c, s = math.cos(psi), math.sin(psi)
    theta = q[3] if mode == 2 else psi
    ct, st = math.cos(theta), math.sin(theta)
    cx = c * tpos[0] - s * tpos[1] if mode > 0 else 0.0
    cy = s * tpos[0] + c * tpos[1] if mode > 0 else 0.0
    for i in range(n):
        out_total[i] = 0.0
        for j in range(n):
            out_jac[i, j] = 0.0
    r = np.empty(5)
    kk = np.empty((2, 2))
    work = np.empty(6)
    worst = 100
    dp = np.zeros((2, 4))
    for i in range(L.size):
        if mode == 0:
            lx = c * fair[i, 0] - s * fair[i, 1]
            ly = s * fair[i, 0] + c * fair[i, 1]
            ax, ay = lx, ly  # moment arm about the CG
            ox, oy = 0.0, 0.0
        else:
            ox = ct * fair[i, 0] - st * fair[i, 1]  # turret centre to fairlead
            oy = st * fair[i, 0] + ct * fair[i, 1]
            lx, ly = cx + ox, cy + oy
            # a free turret's bearing passes the force only; a locked one is rigid
            ax, ay = (cx, cy) if mode == 2 else (lx, ly)
        px, py, pz = x + lx, y + ly, fair[i, 2]
        dx, dy = px - anchor[i, 0], py - anchor[i, 1]
        xf = math.hypot(dx, dy)
        ux, uy = (dx / xf, dy / xf) if xf > 0.0 else (1.0, 0.0)
        code = oriented(xf, pz - anchor[i, 2], L[i], ea[i], w[i], cb[i], r, kk, work)
        worst = min(worst, code)
        out_code[i] = code
        for j in range(5):
            out_cat[i, j] = r[j]
        out_k[i] = kk
        out_pos[i, 0], out_pos[i, 1], out_pos[i, 2] = px, py, pz
        hf = r[0]
        fx, fy = -hf * ux, -hf * uy
        lat = hf / xf if xf > 0.0 else 0.0
        k11 = kk[0, 0] * ux * ux + lat * (1.0 - ux * ux)
        k12 = (kk[0, 0] - lat) * ux * uy
        k22 = kk[0, 0] * uy * uy + lat * (1.0 - uy * uy)
        # d fairlead / d q: columns x, y, psi (, theta)
        dp[0, 0], dp[1, 0] = 1.0, 0.0
        dp[0, 1], dp[1, 1] = 0.0, 1.0
        if mode == 2:
            dp[0, 2], dp[1, 2] = -ay, ax
            dp[0, 3], dp[1, 3] = -oy, ox
        else:
            dp[0, 2], dp[1, 2] = -ly, lx
        out_total[0] += fx
        out_total[1] += fy
        out_total[2] += ax * fy - ay * fx
        if mode == 2:
            out_total[3] += ox * fy - oy * fx
        for k in range(n):
            dfx = -(k11 * dp[0, k] + k12 * dp[1, k])
            dfy = -(k12 * dp[0, k] + k22 * dp[1, k])
            out_jac[0, k] += dfx
            out_jac[1, k] += dfy
            dax, day = (-ay, ax) if k == 2 else (0.0, 0.0)
            out_jac[2, k] += dax * fy - day * fx + ax * dfy - ay * dfx
            if mode == 2:
                dox, doy = (-oy, ox) if k == 3 else (0.0, 0.0)
                out_jac[3, k] += dox * fy - doy * fx + ox * dfy - oy * dfx
    return worst
