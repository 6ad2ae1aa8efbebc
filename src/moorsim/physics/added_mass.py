"""Empirical hull added masses for slow horizontal motions."""

from __future__ import annotations

import math


def clarke_added_masses(length: float, beam: float, draft: float, cb: float,
                        rho: float = 1025.0) -> tuple[float, float]:
    """Sway added mass [kg] and yaw added inertia [kg m^2] of Clarke et al. (1983)."""
    half = 0.5 * rho
    t_l, b_t, b_l = draft / length, beam / draft, beam / length
    yv = math.pi * t_l**2 * (1 + 0.16 * cb * b_t - 5.1 * b_l**2)
    nr = math.pi * t_l**2 * (1 / 12 + 0.017 * cb * b_t - 0.33 * b_l)
    return yv * half * length**3, nr * half * length**5
