"""Steady environment: uniform current, steady wind, mean wave drift (frozen, SI).

Directions are where the flow or force goes *towards*, counter-clockwise from earth x [rad].
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Current:
    """Uniform current of ``speed_mps`` [m/s] towards ``direction_rad``."""

    speed_mps: float
    direction_rad: float


@dataclass(frozen=True)
class Wind:
    """Steady wind load by eqs. (18)-(20) of Bernitsas & Papoulias (1986).

    ``F_X = rho_a/2 C_X A_T V^2``, ``F_Y = rho_a/2 C_Y A_L V^2``,
    ``M_Z = rho_a/2 C_Z A_L L V^2`` with ``V`` the wind speed relative to the moving vessel.
    The coefficients are tabulated against the angle of attack ``attack_rad``: the
    direction the relative wind comes *from*, counter-clockwise from the bow
    (0 head wind, pi/2 from port), interpolated linearly and periodically.
    """

    speed_mps: float
    direction_rad: float
    transverse_area_m2: float
    lateral_area_m2: float
    attack_rad: tuple[float, ...]
    cx: tuple[float, ...]
    cy: tuple[float, ...]
    cz: tuple[float, ...]
    air_density_kgpm3: float = 1.225


@dataclass(frozen=True)
class Drift:
    """Steady mean drift force ``force_N`` towards ``direction_rad`` (earth frame), plus a
    constant yaw moment ``moment_Nm`` about the CG."""

    force_N: float
    direction_rad: float
    moment_Nm: float = 0.0
