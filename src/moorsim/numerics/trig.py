"""Cosine and sine of many angles at once in a loop the compiler can vectorise (numba
has no vector sin/cos without Intel's SVML): Cody-Waite reduction by pi/2 in three
33-bit parts (exact products for |x| < 2^20 pi/2, about 1.6e6 rad) and the minimax
polynomials of fdlibm's ``__kernel_sin`` / ``__kernel_cos`` on [-pi/4, pi/4].

Accuracy: within 2 ulp of ``math.cos`` / ``math.sin`` plus the reduction's 1e-26 rad
relative, for |x| < 1.6e6 rad (a wave phase ``omega t`` stays below that for records
of days); beyond it the last reduction part is no longer exact: use ``math``.
"""

from __future__ import annotations

import numba
import numpy as np

TWO_OVER_PI = 6.36619772367581382433e-01
PIO2_1 = 1.57079632673412561417e00  # first 33 bits of pi/2
PIO2_2 = 6.07710050630396597660e-11  # next 33 bits
PIO2_3 = 2.02226624871116645580e-21  # next 33 bits
S1, S2, S3 = -1.66666666666666324348e-01, 8.33333333332248946124e-03, -1.98412698298579493134e-04
S4, S5, S6 = 2.75573137070700676789e-06, -2.50507602534068634195e-08, 1.58969099521155010221e-10
C1, C2, C3 = 4.16666666666666019037e-02, -1.38888888888741095749e-03, 2.48015872894767294178e-05
C4, C5, C6 = -2.75573143513906633035e-07, 2.08757232129817482790e-09, -1.13596475577881948265e-11
LIMIT = 1.6e6  # |x| [rad] below which the reduction is exact


@numba.njit(cache=True)
def sincos_into(x: np.ndarray, c: np.ndarray, s: np.ndarray) -> None:
    """``c[i] = cos(x[i])``, ``s[i] = sin(x[i])`` for |x| < :data:`LIMIT` [rad]."""
    for i in range(x.size):
        n = np.floor(x[i] * TWO_OVER_PI + 0.5)
        r = ((x[i] - n * PIO2_1) - n * PIO2_2) - n * PIO2_3
        z = r * r
        sr = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))))
        cr = 1.0 - 0.5 * z + z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))))
        q = np.int64(n) & 3
        cv = cr if (q & 1) == 0 else sr
        sv = sr if (q & 1) == 0 else cr
        c[i] = cv if (q == 0 or q == 3) else -cv
        s[i] = sv if q < 2 else -sv


@numba.njit(cache=True)
def cosine_sum_along(t, x, y, omega, amp, k, beta, phase, out) -> None:
    """``out[i] = sum_j a_j cos(phi_j + k_j (x_i cos beta_j + y_i sin beta_j) -
    omega_j t_i)`` (a sum of travelling waves at moving points, e.g. the wave elevation
    [m] with t [s], x, y [m]; |phases| < :data:`LIMIT`)."""
    n = omega.size
    cb, sb = np.cos(beta), np.sin(beta)
    ph, c, s = np.empty(n), np.empty(n), np.empty(n)
    for i in range(t.size):
        for j in range(n):
            ph[j] = phase[j] + k[j] * (x[i] * cb[j] + y[i] * sb[j]) - omega[j] * t[i]
        sincos_into(ph, c, s)
        acc = 0.0
        for j in range(n):
            acc += amp[j] * c[j]
        out[i] = acc
