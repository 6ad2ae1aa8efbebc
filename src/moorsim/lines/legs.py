"""Catenary legs spread from a turret, each anchored where its as-moored horizontal
tension equals a given pretension P_H (Garza-Rios & Bernitsas 1997 set their legs so)."""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
from scipy.optimize import brentq

from ..errors import CaseError
from ..model.lines import LineType, MooringLine, MooringSystem, Turret
from ..physics import catenary_kernel as kernel
from ..physics.catenary import catenary


def _hf(xf: float, zf: float, length: float, ea: float, w: float) -> float:
    """Fairlead horizontal tension [N] straight from the compiled kernel (inputs checked
    once by the caller)."""
    res, k, code = np.empty((1, 5)), np.empty((1, 2, 2)), np.empty(1, dtype=np.int64)
    args = (np.array([v], float) for v in (xf, zf, length, ea, w, 0.0))
    kernel.solve_many(*args, res, k, code)
    if code[0] < 0 or not np.isfinite(res[0, 0]):
        return float(catenary(xf, zf, length, ea, w).HF)  # raises with the reason
    return float(res[0, 0])


@lru_cache(maxsize=256)
def anchor_distance(depth_m: float, fair_z_m: float, length_m: float, line: LineType,
                    pretension_N: float, rho: float = 1025.0, g: float = 9.80665) -> float:
    """Horizontal fairlead-anchor distance [m] at which the leg's HF equals P_H [N]."""
    zf = depth_m + fair_z_m
    w = line.weight_in_water(rho, g)
    lo, hi = max(length_m - zf, 0.0) + 1e-6, math.hypot(length_m, 0.0) * 1.02
    catenary([lo, hi], zf, length_m, line.ea, w)  # validates the leg once

    def excess(xf: float) -> float:
        return _hf(xf, zf, length_m, line.ea, w) - pretension_N

    if excess(lo) > 0:
        raise CaseError(f"legs.pretension: {pretension_N:.6g} N is below the slack leg's "
                        f"horizontal tension {excess(lo) + pretension_N:.6g} N")
    if excess(hi) < 0:
        raise CaseError(f"legs.pretension: {pretension_N:.6g} N needs the leg stretched "
                        f"beyond 2 % strain; allowed up to {excess(hi) + pretension_N:.6g} N")
    return brentq(excess, lo, hi, xtol=1e-9)


def spread_legs(depth_m: float, angles_rad, length_m: float, line: LineType,
                pretension_N: float, turret_x_m: float, radius_m: float, fair_z_m: float,
                rho: float = 1025.0, g: float = 9.80665, turret_inertia_kgm2=None,
                turret_damping_Nmsprad: float = 0.0) -> MooringSystem:
    """Legs at bearings ``angles_rad`` (from the bow, counter-clockwise) from a free turret
    at ``turret_x_m`` ahead of the CG, fairleads on a circle of ``radius_m`` at
    ``fair_z_m``, for the vessel at the origin heading +x."""
    xf = anchor_distance(depth_m, fair_z_m, length_m, line, pretension_N, rho, g)
    lines = []
    for i, a in enumerate(angles_rad):
        c, s = math.cos(a), math.sin(a)
        fair = (radius_m * c, radius_m * s, fair_z_m)
        anchor = (turret_x_m + (radius_m + xf) * c, (radius_m + xf) * s, -depth_m)
        lines.append(MooringLine(f"leg{i + 1}", line, length_m, anchor, fair))
    turret = Turret((turret_x_m, 0.0), False, turret_inertia_kgm2, turret_damping_Nmsprad)
    return MooringSystem(depth_m, tuple(lines), turret, rho, g)
