"""All equilibria of a single point mooring, found without user guesses.

At an equilibrium the vessel is at rest over ground, so its relative velocities follow
from its heading and every load but the hawser's is a function of the heading alone. The
hawser then carries the resultant of those loads along its line, and its moment about the
CG must balance the rest: ``g(psi) = N - x_f Y + y_f X = 0`` (eq. 39 of Bernitsas &
Papoulias 1986, generalised to any loads). The roots of ``g`` on the whole circle are
bracketed on a fine grid (tangent roots by local minima of |g|), refined by Brent's
method, mapped back to full states and polished by Newton on the 6-state residual.
Roots where the hawser would lead through the hull are discarded.
"""

from __future__ import annotations

import logging

import numpy as np
import xarray as xr
from scipy.optimize import brentq, minimize_scalar

from ..conventions import wrap_angle
from ..errors import ConvergenceError
from ..results.names import variable
from ..results.provenance import provenance
from ..system.spm import SPMSystem

LOG = logging.getLogger(__name__)
GRID = 2880  # headings on the circle for bracketing (0.125 deg)


def _refine(system: SPMSystem, a: np.ndarray, b: np.ndarray, ga: np.ndarray, gscale: float,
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


def _roots_at_extrema(system: SPMSystem, psi: np.ndarray, g: np.ndarray, scale: float,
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


def _heading_roots(system: SPMSystem, p=None, grid: int = GRID) -> list[float]:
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


def _polish(system: SPMSystem, x: np.ndarray, p=None) -> np.ndarray:
    scales = system.state_scales()
    for _ in range(20):
        res = np.real(system.residual(x, p))
        if np.all(np.abs(res) * system.length_m / scales <= 1e-12 * scales.max()):
            break
        step = np.linalg.solve(system.jacobian(x, p), -res)
        x = x + step
        if np.all(np.abs(step) <= 1e-13 * scales):
            break
    res = np.real(system.residual(x, p))
    if not np.all(np.isfinite(res)) or np.max(np.abs(res) / (scales / scales[0])) > 1e-6:
        raise ConvergenceError(f"Newton polish of the equilibrium at psi = {x[2]:.6f} rad left "
                               f"residual {res}; tried 20 Newton steps from the heading root")
    return x


def _order(system: SPMSystem, states: list[np.ndarray], p=None) -> list[np.ndarray]:
    """Order as the paper: by distance of the heading from head-to-current, + before -."""
    align = system.params(p)["current_direction"] + np.pi
    def key(x: np.ndarray) -> tuple[float, float]:
        d = float(wrap_angle(x[2] - align))
        return (round(abs(d), 9), -d)
    return sorted(states, key=key)


def find_equilibria(system: SPMSystem, p=None) -> tuple[list[np.ndarray], int]:
    """Equilibrium states (ordered) and the number of discarded through-hull roots."""
    states, rejected = [], 0
    for psi in _heading_roots(system, p):
        x, outward = system.state_at_heading(psi, p)
        if not outward:
            rejected += 1
            continue
        states.append(_polish(system, x, p))
    return _order(system, states, p), rejected


def equilibrium_variables(system: SPMSystem, states: list[np.ndarray], p=None) -> dict:
    """Dataset variables (name -> (dims, values, attrs)) of a list of equilibrium states."""
    pv = system.params(p)
    arr = np.array(states).reshape(-1, 6)
    line = system.line(arr.T, p)
    big_l = system.length_m
    tscale = 0.5 * system.case.water_density_kgpm3 * big_l**2 * pv["current_speed"] ** 2
    values = {name: arr[:, i] for i, name in enumerate(system.state_names)}
    values.update(line_length=line.length_m, tension=line.tension_N,
                  line_angle=line.gamma_rad, line_angle_body=line.omega_rad,
                  strain=line.length_m / pv["working_length"] - 1.0, x_L=arr[:, 0] / big_l,
                  y_L=arr[:, 1] / big_l, line_length_L=line.length_m / big_l,
                  tension_nd=line.tension_N / tscale)
    return {k: variable(k, ("equilibrium",), v) for k, v in values.items()}


def equilibrium_attrs(system: SPMSystem, p, rejected: int) -> dict:
    """Scales of the nondimensional results and the count of through-hull roots."""
    pv = system.params(p)
    return {"length_m": system.length_m, "current_speed_mps": pv["current_speed"],
            "time_scale_s": system.length_m / pv["current_speed"],
            "rejected_through_hull": rejected}


def warn_utilisation(system: SPMSystem, states: list[np.ndarray], p=None) -> None:
    """Log a warning for each equilibrium whose tension exceeds the breaking strength."""
    sb = system.case.hawser.breaking_strength_N
    if sb is None:
        return
    for k, x in enumerate(states, start=1):
        ten = float(np.real(system.line(x, p).tension_N))
        if ten > sb:
            LOG.warning("equilibrium %d: hawser tension %.4g N exceeds the breaking strength "
                        "%.4g N (utilisation %.2f)", k, ten, sb, ten / sb)


def equilibria(system: SPMSystem, p=None, case_hash: str | None = None) -> xr.Dataset:
    """Dataset of every equilibrium: states, line length, tension, line angles, and the
    nondimensional values of the seed paper (lengths / L, tension / (rho/2 L^2 Uc^2))."""
    states, rejected = find_equilibria(system, p)
    warn_utilisation(system, states, p)
    attrs = provenance("equilibria", system.case.name, case_hash, grid=GRID)
    attrs.update(equilibrium_attrs(system, p, rejected))
    return xr.Dataset(equilibrium_variables(system, states, p),
                      coords={"equilibrium": np.arange(1, len(states) + 1)}, attrs=attrs)
