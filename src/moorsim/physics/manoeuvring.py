"""Hydrodynamic slow-motion forces: Taylor expansions in relative velocities (SI)."""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ..model.vessel import ForceExpansion, ManoeuvringModel
from .csafe import cabs


@lru_cache(maxsize=256)
def _compiled(exp: ForceExpansion) -> tuple[tuple[float, tuple[int, ...]], ...]:
    """Terms as (coefficient / Taylor factorial, powers), zero terms dropped."""
    return tuple((t.coefficient / t.factorial, t.powers) for t in exp.terms if t.coefficient)


def expansion(exp: ForceExpansion, u, v, r, d):
    """Value of an expansion at relative velocities u, v [m/s], r [rad/s], rudder d [rad].

    Broadcasts over array (and complex) arguments; returns force [N] or moment [N m].
    """
    plain = (u, v, r, d)
    out = 0.0 * (u + v + r + d)
    for coef, powers in _compiled(exp):
        value = coef
        for i, power in enumerate(powers):
            if power:
                factor = plain[i] if i < 4 else cabs(plain[i - 4])
                value = value * (factor if power == 1 else factor**power)
        out = out + value
    return out


def hydrodynamic_forces(model: ManoeuvringModel, u, v, r, d, propeller: bool = True):
    """Surge X [N], sway Y [N] and yaw N [N m] from the hull (and propeller) expansions.

    The rigid-body terms are not included (see :class:`ManoeuvringModel`).
    """
    fx = expansion(model.X, u, v, r, d)
    fy = expansion(model.Y, u, v, r, d)
    mz = expansion(model.N, u, v, r, d)
    if propeller:
        fx = fx + expansion(model.propeller_X, u, v, r, d)
        fy = fy + expansion(model.propeller_Y, u, v, r, d)
        mz = mz + expansion(model.propeller_N, u, v, r, d)
    return fx, fy, mz


def mass_matrix(model: ManoeuvringModel) -> np.ndarray:
    """3x3 generalised mass matrix of (u, v, r) including added masses [kg, kg m, kg m^2]."""
    return model.inertia.mass()
