"""Small helpers that keep force functions differentiable by the complex step.

A function evaluated at ``x + i h`` must return ``f(x) + i h f'(x)`` to first order; these
helpers do that for moduli, interpolation and branch choices, so that one implementation
of a force serves real evaluation, complex-step Jacobians and vectorised scans.
"""

from __future__ import annotations

import numpy as np


def cabs(z):
    """Modulus of a real value, extended analytically: ``z sign(Re z)``."""
    z = np.asarray(z)
    if np.iscomplexobj(z):
        return np.where(z.real >= 0.0, z, -z)
    return np.abs(z)


def lift(f, df, z):
    """Evaluate ``f`` at ``Re z`` and add ``i Im z f'(Re z)`` (first-order complex step)."""
    z = np.asarray(z)
    if np.iscomplexobj(z):
        return f(z.real) + 1j * z.imag * df(z.real)
    return f(z)


def periodic_interp(x, xp, fp, period: float = 2.0 * np.pi):
    """Periodic linear interpolation of a table, complex-step safe."""
    xp = np.asarray(xp, dtype=float)
    fp = np.asarray(fp, dtype=float)
    order = np.argsort(xp)
    xs, fs = xp[order], fp[order]
    xs = np.concatenate([xs - period, xs, xs + period])
    fs = np.concatenate([fs, fs, fs])
    slope = np.diff(fs) / np.diff(xs)

    def f(t):
        return np.interp(np.mod(t, period), xs, fs)

    def df(t):
        idx = np.clip(np.searchsorted(xs, np.mod(t, period), side="right") - 1, 0, slope.size - 1)
        return slope[idx]

    return lift(f, df, x)


def catan2(y, x):
    """``arctan2`` extended to the complex step (derivative through the real parts)."""
    y = np.asarray(y)
    x = np.asarray(x)
    if not (np.iscomplexobj(y) or np.iscomplexobj(x)):
        return np.arctan2(y, x)
    yr, xr = np.real(y), np.real(x)
    yi, xi = np.imag(y), np.imag(x)
    r2 = xr * xr + yr * yr
    safe = np.where(r2 > 0.0, r2, 1.0)
    return np.arctan2(yr, xr) + 1j * np.where(r2 > 0.0, (xr * yi - yr * xi) / safe, 0.0)
