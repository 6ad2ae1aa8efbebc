"""A turret case's sea state to its slow-motion mean wave drift
(:class:`moorsim.model.wave_drift.SlowDrift`): the hull's drift table from the case's
hydrodynamic database, integrated over the spectrum at unit ``Hs`` at every tabulated
heading (:mod:`moorsim.physics.slow_drift`) and interpolated in heading by Fourier
series."""

from __future__ import annotations

import logging
import math
from functools import lru_cache
from pathlib import Path

import numpy as np

from ..errors import CaseError
from ..hydro.database import read_database
from ..hydro.transfer import drift_derivatives, drift_table
from ..model.wave_drift import SlowDrift
from ..physics import slow_drift as sd
from ..physics import waves as wv
from .vessel_case import base_dir

LOG = logging.getLogger(__name__)
DOFS = (0, 1, 5)  # surge, sway, yaw of the 6-DOF drift table


@lru_cache(maxsize=8)
def _table(path: str, mtime: float):
    """The full-circle drift table of the database at ``path`` (cached by its mtime)."""
    ds = read_database(path)
    table = drift_table(ds)
    if table is None:
        raise CaseError(f"hydro.database: {path!r} has no mean drift coefficients "
                        "(drift_force); solve its hydro case with 'inertia:' (far-field "
                        "drift) or give WAMIT .8/.9 files")
    if table.heading.size < 3 or table.arcs():
        raise CaseError(f"hydro.database: {path!r} gives drift at "
                        f"{table.heading.size} headings that leave arcs uncovered; the "
                        "turret weathervanes: give headings round the circle (0-180 deg "
                        "for a hull symmetric about its centreline)")
    return table, float(ds.attrs.get("g", wv.G))


def database_path(spec, source: str) -> Path:
    """The case's database file (relative to the case file or the bundled cases)."""
    path = base_dir(source) / spec.hydro.database
    if not path.is_file():
        raise CaseError(f"hydro.database: {str(path)!r} not found")
    return path


def spectrum_shape(w, omega) -> np.ndarray:
    """The case's spectrum at unit Hs [m^2 s/rad per m^2] at ``omega`` [rad/s]."""
    return _unit_spectrum(w.spectrum, w.tp_s, w.gamma, omega)


def _unit_spectrum(spectrum: str, tp_s: float, gamma: float, omega) -> np.ndarray:
    if spectrum == "pierson-moskowitz":
        return wv.pierson_moskowitz(omega, 1.0, tp_s)
    return wv.jonswap(omega, 1.0, tp_s, gamma)


def slow_drift_of(spec, source: str) -> SlowDrift | None:
    """The turret case's mean wave drift per unit Hs^2, or None without ``waves``."""
    w = spec.waves
    if w is None:
        return None
    path = database_path(spec, source)
    force, damping, outside, (lo, hi) = _per_unit_hs(
        str(path), path.stat().st_mtime, w.spectrum, w.tp_s, w.gamma, w.quadrature_points,
        w.drift_damping)
    if outside > 0.02 and w.hs_m > 0.0:  # calm water (Hs 0) has no drift to miss
        LOG.warning("waves: %.1f %% of the spectrum's variance lies outside the drift "
                    "table's %.3g-%.3g rad/s and gives no drift", 100 * outside, lo, hi)
    return SlowDrift(force, damping, w.hs_m, math.radians(w.direction_deg), w.tp_s, outside)


@lru_cache(maxsize=16)
def _per_unit_hs(path: str, mtime: float, spectrum: str, tp_s: float, gamma: float,
                 points: int, drift_damping: bool):
    """The Fourier coefficients of the drift (and its damping) per unit Hs^2, the share of
    variance outside the table and the table's frequency range. Cached: they depend on
    the spectrum's shape and the database only, and a chart or continuation in another
    case field (depth, a leg, the hull) rebuilds the case at every point."""
    table, g = _table(path, mtime)
    omega, weights = sd.quadrature(table.omega[0], table.omega[-1], points)
    s = _unit_spectrum(spectrum, tp_s, gamma, omega)
    at = table.at_frequencies(omega)
    force = sd.heading_drift(omega, weights, s, at, table.heading)[:, DOFS]
    damping = None
    if drift_damping:
        dw, db = drift_derivatives(table)
        tabs = (at, dw.at_frequencies(omega), db.at_frequencies(omega))
        damping = sd.heading_damping(omega, weights, s, tabs, table.heading, g)[:, DOFS]
        damping = sd.fourier_fit(table.heading, damping.reshape(table.heading.size, 6))
        damping = damping.reshape(3, 2, -1)
        damping.setflags(write=False)  # shared by every case built from the cache
    force = sd.fourier_fit(table.heading, force)
    force.setflags(write=False)
    inside = float(np.sum(s * weights)) * 16.0  # Hs^2 = 16 m0 at unit Hs
    return force, damping, max(0.0, 1.0 - inside), (table.omega[0], table.omega[-1])
