"""Steady environmental loads in body axes: wind (eqs. 18-20) and mean drift (SI)."""

from __future__ import annotations

import numpy as np

from ..model.environment import Drift, Wind
from .csafe import catan2, periodic_interp


def wind_load(wind: Wind, length_m: float, psi, ground_u, ground_v):
    """Wind force X, Y [N] and moment N [N m] in body axes.

    ``ground_u``, ``ground_v`` [m/s] are the vessel's velocity over ground in body axes;
    the relative wind is the wind velocity minus that velocity.
    """
    rel = wind.direction_rad - psi
    wu = wind.speed_mps * np.cos(rel) - ground_u
    wv = wind.speed_mps * np.sin(rel) - ground_v
    v2 = wu * wu + wv * wv
    attack = catan2(-wv, -wu)  # direction the relative wind comes from, from the bow
    q = 0.5 * wind.air_density_kgpm3 * v2
    cx = periodic_interp(attack, wind.attack_rad, wind.cx)
    cy = periodic_interp(attack, wind.attack_rad, wind.cy)
    cz = periodic_interp(attack, wind.attack_rad, wind.cz)
    return (q * cx * wind.transverse_area_m2, q * cy * wind.lateral_area_m2,
            q * cz * wind.lateral_area_m2 * length_m)


def drift_load(drift: Drift, psi):
    """Mean drift force X, Y [N] in body axes and yaw moment [N m]."""
    rel = drift.direction_rad - psi
    fx = drift.force_N * np.cos(rel)
    fy = drift.force_N * np.sin(rel)
    return fx, fy, drift.moment_Nm + 0.0 * fx
