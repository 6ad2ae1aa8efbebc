"""Tension of an elastic hawser as a function of its stretched length (SI)."""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from scipy.interpolate import PchipInterpolator

from ..model.hawser import Hawser, PowerLawHawser, TabulatedHawser
from .csafe import lift


@lru_cache(maxsize=64)
def _table_curve(table: TabulatedHawser) -> PchipInterpolator:
    return PchipInterpolator(np.asarray(table.strain), np.asarray(table.tension_N),
                             extrapolate=True)


def _table_tension(table: TabulatedHawser, eps):
    curve = _table_curve(table)
    deriv = curve.derivative()
    e_end = table.strain[-1]
    t_end, k_end = float(curve(e_end)), float(deriv(e_end))

    def f(e):
        e = np.asarray(e, dtype=float)
        inner = curve(np.clip(e, 0.0, e_end))
        return np.where(e <= 0.0, 0.0, np.where(e > e_end, t_end + k_end * (e - e_end), inner))

    def df(e):
        e = np.asarray(e, dtype=float)
        inner = deriv(np.clip(e, 0.0, e_end))
        return np.where(e <= 0.0, 0.0, np.where(e > e_end, k_end, inner))

    return lift(f, df, eps)


def strain(hawser: Hawser, length_m, working_length_m: float | None = None):
    """Strain ``(l - lw)/lw`` of the working length at stretched length ``length_m`` [m]."""
    lw = hawser.working_length_m if working_length_m is None else working_length_m
    return (np.asarray(length_m) - lw) / lw


def tension(hawser: Hawser, length_m, working_length_m: float | None = None):
    """Tension [N] at stretched length [m]; zero when slack. Complex-step safe."""
    eps = strain(hawser, length_m, working_length_m)
    if isinstance(hawser, PowerLawHawser):
        taut = np.real(eps) > 0.0
        safe = np.where(taut, eps, 1.0)
        return np.where(taut, hawser.breaking_strength_N * hawser.p * safe**hawser.q, 0.0)
    return _table_tension(hawser, eps)


def strain_at_tension(hawser: Hawser, tension_N):
    """Inverse law: strain [-] at which the hawser carries ``tension_N`` [N] (>= 0)."""
    t = np.asarray(tension_N, dtype=float)
    if isinstance(hawser, PowerLawHawser):
        return (t / (hawser.breaking_strength_N * hawser.p)) ** (1.0 / hawser.q)
    grid = np.linspace(0.0, hawser.strain[-1] * 4.0, 4001)
    values = np.real(_table_tension(hawser, grid))
    return np.interp(t, values, grid)


def breaking_strength(hawser: Hawser) -> float | None:
    """Breaking strength [N] where known."""
    return hawser.breaking_strength_N
