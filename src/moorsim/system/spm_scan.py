"""The SPM heading scan: every heading at which a vessel at rest on one hawser balances.

At an equilibrium the vessel is at rest over ground, so its relative velocities follow
from its heading and every load but the hawser's is a function of the heading alone. The
hawser then carries the resultant of those loads along its line, and its moment about the
CG must balance the rest: ``g(psi) = N - x_f Y + y_f X = 0`` (eq. 39 of Bernitsas &
Papoulias 1986, generalised to any loads). The roots of ``g`` on the whole circle are
bracketed on a fine grid (tangent roots by local minima of |g|) and refined by a
safeguarded Newton (Brent's method at extrema); :meth:`SPMSystem.equilibrium_guesses` maps
them back to full states, which the equilibria analysis polishes by Newton on the whole
residual.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq, minimize_scalar

from ..conventions import wrap_angle

GRID = 2880  # headings on the circle for bracketing (0.125 deg)


def _refine(system, a: np.ndarray, b: np.ndarray, ga: np.ndarray, gscale: float,
            p=None, iterations: int = 60) -> np.ndarray:
    """Safeguarded Newton on all brackets at once: complex-step derivative, bisection
    whenever a step leaves its bracket; stops at |g| <= 1e-14 of the scan's largest |g|
    or when steps reach rounding."""
    x = a - ga * (b - a) / (np.real(system.heading_residual(b, p)) - ga)
    for _ in range(iterations):
        z = system.heading_residual(x + 1e-30j, p)
        g, dg = np.real(z), np.imag(z) / 1e-30
        converged = np.abs(g) <= 1e-14 * gscale
        left = np.sign(g) == np.sign(ga)
        a, ga = np.where(left, x, a), np.where(left, g, ga)
        b = np.where(left, b, x)
        with np.errstate(divide="ignore", invalid="ignore"):
            new = x - g / dg
        lo, hi = np.minimum(a, b), np.maximum(a, b)
        bad = ~np.isfinite(new) | (new < lo) | (new > hi)
        new = np.where(bad, 0.5 * (a + b), new)
        tiny = np.abs(new - x) <= 4e-16 * (1.0 + np.abs(x))
        x = np.where(converged, x, new)
        if np.all(converged | tiny):
            break
    return x


def _roots_at_extrema(system, psi: np.ndarray, g: np.ndarray, scale: float,
                      p=None) -> list[float]:
    """Roots the sign scan cannot see: a tangent (double) root, or two roots inside one
    grid cell, both sitting at a local extremum of g that comes close to zero."""
    def f(a: float) -> float:
        return float(np.real(system.heading_residual(np.array(a), p)))

    absg = np.abs(g)
    near = (absg[1:-1] < absg[:-2]) & (absg[1:-1] < absg[2:]) & (absg[1:-1] < 1e-3 * scale)
    found: list[float] = []
    for i in np.flatnonzero(near) + 1:
        sgn = np.sign(g[i])
        if np.sign(g[i - 1]) != sgn or np.sign(g[i + 1]) != sgn:
            continue  # a sign change, bracketed by the scan
        ext = minimize_scalar(lambda a, s=sgn: s * f(a), bounds=(psi[i - 1], psi[i + 1]),
                              method="bounded", options={"xatol": 1e-13})
        if abs(ext.fun) <= 1e-10 * scale:
            found.append(float(ext.x))  # tangent root
        elif ext.fun < 0.0:  # g dips through zero and back inside the cell
            found += [brentq(f, psi[i - 1], ext.x, xtol=1e-15),
                      brentq(f, ext.x, psi[i + 1], xtol=1e-15)]
    return found


def heading_roots(system, p=None, grid: int = GRID) -> list[float]:
    psi = np.linspace(-np.pi, np.pi, grid + 1)
    g = np.real(system.heading_residual(psi, p))
    scale = float(np.max(np.abs(g))) or 1.0
    idx = np.flatnonzero(np.sign(g[:-1]) * np.sign(g[1:]) < 0)
    roots = list(_refine(system, psi[idx], psi[idx + 1], g[idx], scale, p)) if idx.size else []
    roots += [float(psi[i]) for i in np.flatnonzero(g[:-1] == 0.0)]
    roots += _roots_at_extrema(system, psi, g, scale, p)
    unique: list[float] = []
    for r in sorted(float(wrap_angle(r)) for r in roots):
        if not unique or abs(r - unique[-1]) > 1e-9:
            unique.append(r)
    return unique
