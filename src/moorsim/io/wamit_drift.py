"""WAMIT second-order output: mean drift (``.8`` momentum, ``.9`` pressure integration)
and quadratic transfer functions (``.12d`` difference, ``.12s`` sum frequency) into the
hydrodynamic database (:func:`add_second_order`, called by
:func:`moorsim.io.wamit.read_wamit` when the files lie beside the ``.1``/``.3``).

Conventions (WAMIT User Manual, chapter on the second-order module and its output files;
checked on the IEA-15 MW UMaine semi ``.12d``, ``tests/hydro/test_wamit_drift.py``):

* **Rows.** ``.8``/``.9``: ``PER BETA1 BETA2 I Mod Pha Re Im`` (older files
  ``PER BETA I Mod Pha Re Im``); ``.12d``/``.12s``: ``PER_i PER_j BETA_i BETA_j I Mod Pha
  Re Im``. The first column(s) as in the first-order files (period [s] or omega,
  :func:`moorsim.io.wamit._omega_of`). Only unidirectional rows (``BETA1 = BETA2``) are
  read: bidirectional ones are left out (logged). ``.8`` holds surge, sway and yaw only
  (the others are NaN in ``drift_force``).
* **Normalisation.** Per unit wave amplitude squared: ``F = Fbar rho g L`` for forces
  [N/m^2] and ``Fbar rho g L^2`` for moments [N m/m^2] (``L`` = ULEN).
* **Difference-frequency QTF.** WAMIT's force in the bichromatic sea
  ``eta = Re sum_j A_j exp(i (omega_j t - k_j . x))`` is
  ``F(t) = Re sum_i sum_j A_i conj(A_j) F-_ij exp(i (omega_i - omega_j) t)``. In moorsim's
  components (:mod:`moorsim.physics.waves`, ``eta = Re sum_j a_j exp(i theta_j)``,
  ``theta_j = phi_j + k_j . x - omega_j t``) ``A_j = a_j exp(-i (phi_j + k_j . x))``, so

      F(t) = Re sum_i sum_j a_i a_j qtf_ij exp(i (theta_i - theta_j)),  qtf = conj(F-)

  (the same conjugation as the first-order excitation). Hermitian:
  ``qtf(omega_j, omega_i) = conj(qtf(omega_i, omega_j))``; a file that gives one triangle
  (WAMIT writes ``omega_i >= omega_j``) is completed by it (``.12s``: symmetric). The
  diagonal ``qtf(omega, omega)`` is the mean drift per unit amplitude squared.
* **Database.** ``drift_force`` (omega, wave_direction, influenced_dof), real, on the
  first-order grid (NaN at frequencies and headings the file lacks), from the ``.9``,
  else the ``.8``, else the diagonal of the ``.12d``; ``qtf`` (and ``qtf_sum``) (omega1,
  omega2, qtf_direction, influenced_dof), complex, on the QTF's own frequencies (a
  frequency within the printed precision of a first-order one takes its value) and
  headings [rad].
"""

from __future__ import annotations

import logging
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import xarray as xr

from ..errors import ResultFileError
from ..hydro.database import DOFS
from .wamit import (
    NDOF,
    PeriodColumn,
    _column_of,
    _mode,
    _n_rot,
    _numeric_rows,
    _omega_of,
    _same_frequency,
)

LOG = logging.getLogger(__name__)

SECOND_ORDER_KINDS = ("8", "9", "12d", "12s")
MEAN_DRIFT_KINDS = ("9", "8")  # preference order: pressure (all six modes), momentum
QTF_NAMES = {"12d": "qtf", "12s": "qtf_sum"}
QTF_DIMS = ("omega1", "omega2", "qtf_direction", "influenced_dof")
HEADING_TOL = 1e-6  # rad: a file heading equals a database heading
CONVENTION = ("F(t) = Re sum_i sum_j a_i a_j qtf(omega_i, omega_j) exp(i (theta_i - "
              "theta_j)), theta_j = phi_j + k_j.x - omega_j t (moorsim, exp(-i omega t)); "
              "the conjugate of WAMIT's F-_ij; qtf(w2, w1) = conj(qtf(w1, w2)); the "
              "diagonal is the mean drift")


def drift_scale(rho: float, g: float, ulen: float) -> np.ndarray:
    """(6,) factors ``rho g L**(1 + n_rot)`` from WAMIT's second-order Fbar to
    [N/m^2, N m/m^2] per unit wave amplitude squared."""
    return np.array([rho * g * ulen ** (1 + _n_rot(i)) for i in range(1, NDOF + 1)])


def _frequency(values: dict, x: float, precision: float) -> None:
    """Keep the finest printed precision of a first-column value."""
    values[x] = min(values.get(x, np.inf), precision)


def _scaled_precision(x: float, ref: float, ref_precision: float) -> float:
    """The printed precision of ``x`` written with as many significant digits as ``ref``
    (an ``E`` format: the row gives the precision of its first column only)."""
    if x <= 0.0 or ref <= 0.0:
        return ref_precision
    return ref_precision * 10.0 ** (np.floor(np.log10(x)) - np.floor(np.log10(ref)))


def read_mean_drift(path: Path, column: PeriodColumn, rho: float, g: float, ulen: float):
    """A ``.8``/``.9`` file: omega [rad/s] (n,) ascending, the first-column precision (n,),
    headings [deg] (m,) and the mean drift (n, m, 6) [N/m^2, N m/m^2] (NaN: modes the
    file lacks). Raises :class:`ResultFileError` for bad rows or a repeated entry."""
    table: dict[tuple[float, float], dict[int, float]] = {}
    xs: dict[float, float] = {}
    skipped = 0
    for row in _numeric_rows(path, (7, 8)):
        v = row.values
        b1, b2 = (v[1], v[1]) if len(v) == 7 else (v[1], v[2])
        if abs(b1 - b2) > 1e-9:
            skipped += 1
            continue
        i = _mode(v[-5], path, row.line)
        modes = table.setdefault((v[0], b1), {})
        if i in modes:
            raise ResultFileError(f"{path}:{row.line}: mode {i} repeated at first column "
                                  f"{v[0]:g}, heading {b1:g} deg")
        modes[i] = v[-2]
        _frequency(xs, v[0], row.precision)
    if skipped:
        LOG.info("%s: %d bidirectional rows (BETA1 != BETA2) left out", path.name, skipped)
    if not table:
        raise ResultFileError(f"{path}: no unidirectional rows (BETA1 = BETA2)")
    order = sorted(xs, key=lambda x: _omega_of(x, column))
    betas = sorted({b for _, b in table})
    out = np.full((len(order), len(betas), NDOF), np.nan)
    for (x, b), modes in table.items():
        for i, value in modes.items():
            out[order.index(x), betas.index(b), i - 1] = value
    omega = np.array([_omega_of(x, column) for x in order])
    return (omega, np.array([xs[x] for x in order]), np.array(betas),
            out * drift_scale(rho, g, ulen))


def _qtf_rows(path: Path):
    """Unidirectional ``.12d``/``.12s`` rows: {(x_i, x_j, beta): {mode: complex}} with the
    first-column precisions."""
    table: dict[tuple[float, float, float], dict[int, complex]] = {}
    xs: dict[float, float] = {}
    second: dict[float, float] = {}  # precisions of values met only in the 2nd column
    skipped = 0
    for row in _numeric_rows(path, (9,)):
        v = row.values
        if abs(v[2] - v[3]) > 1e-9:
            skipped += 1
            continue
        i = _mode(v[4], path, row.line)
        modes = table.setdefault((v[0], v[1], v[2]), {})
        if i in modes:
            raise ResultFileError(f"{path}:{row.line}: mode {i} repeated at ({v[0]:g}, "
                                  f"{v[1]:g}), heading {v[2]:g} deg")
        modes[i] = complex(v[7], v[8])
        _frequency(xs, v[0], row.precision)
        _frequency(second, v[1], _scaled_precision(v[1], v[0], row.precision))
    xs.update({x: p for x, p in second.items() if x not in xs})
    if skipped:
        LOG.info("%s: %d bidirectional rows (BETA_i != BETA_j) left out", path.name, skipped)
    if not table:
        raise ResultFileError(f"{path}: no unidirectional rows (BETA_i = BETA_j)")
    return table, xs


def read_qtf(path: Path, column: PeriodColumn, rho: float, g: float, ulen: float,
             kind: str = "12d"):
    """A ``.12d`` (difference) or ``.12s`` (sum) file: omega [rad/s] (n,) ascending, the
    first-column precision (n,), headings [deg] (m,) and the QTF (n, n, m, 6) [N/m^2,
    N m/m^2] in moorsim's convention (the conjugate of WAMIT's; module docstring),
    completed from the other triangle (conjugate for ``.12d``, equal for ``.12s``).
    Modes the file never gives are 0. Raises :class:`ResultFileError` for a pair that
    neither triangle gives."""
    table, xs = _qtf_rows(path)
    order = sorted(xs, key=lambda x: _omega_of(x, column))
    betas = sorted({key[2] for key in table})
    n, m = len(order), len(betas)
    out = np.zeros((n, n, m, NDOF), complex)
    given = np.zeros((n, n, m), bool)
    index = {x: k for k, x in enumerate(order)}
    for (xi, xj, b), modes in table.items():
        p, q, h = index[xi], index[xj], betas.index(b)
        given[p, q, h] = True
        for i, value in modes.items():
            out[p, q, h, i - 1] = np.conj(value)
    other = np.swapaxes(out, 0, 1)
    fill = ~given & np.swapaxes(given, 0, 1)
    out[fill] = (np.conj(other) if kind == "12d" else other)[fill]
    missing = np.argwhere(~(given | fill))
    if missing.size:
        p, q, h = missing[0]
        raise ResultFileError(f"{path}: no row for the frequency pair ({order[p]:g}, "
                              f"{order[q]:g}) at heading {betas[h]:g} deg, nor for its "
                              f"transpose ({missing.shape[0]} pairs missing)")
    omega = np.array([_omega_of(x, column) for x in order])
    return (omega, np.array([xs[x] for x in order]), np.array(betas),
            out * drift_scale(rho, g, ulen))


def _snap(omega: np.ndarray, precision: np.ndarray, grid: np.ndarray,
          column: PeriodColumn) -> np.ndarray:
    """``omega`` with each value replaced by the grid's where the printed first columns
    agree within the file's precision (WAMIT prints second-order periods with fewer
    digits than the ``.1``)."""
    out = omega.copy()
    finite = np.isfinite(grid) & (grid > 0)
    gx = np.array([_column_of(w, column) for w in grid[finite]])
    for k, w in enumerate(omega):
        x = _column_of(w, column)
        hits = _same_frequency(x, precision[k], gx, np.zeros_like(gx))
        if hits.size == 1:
            out[k] = grid[finite][hits[0]]
    return out


def _on_grid(ds: xr.Dataset, omega: np.ndarray, betas_deg: np.ndarray,
             values: np.ndarray, path: Path) -> np.ndarray:
    """Mean drift (n, m, 6) on the database's (omega, wave_direction) grid: linear in
    omega inside the file's range (exact at shared frequencies), NaN outside it and at
    headings the file lacks; file headings the database lacks are left out (logged)."""
    grid_w = ds.omega.values.astype(float)
    grid_b = ds.wave_direction.values.astype(float)
    out = np.full((grid_w.size, grid_b.size, NDOF), np.nan)
    inside = np.isfinite(grid_w) & (grid_w >= omega[0]) & (grid_w <= omega[-1])
    for h, beta in enumerate(np.deg2rad(betas_deg)):
        at = np.flatnonzero(np.abs(np.angle(np.exp(1j * (grid_b - beta)))) < HEADING_TOL)
        if at.size == 0:
            LOG.warning("%s: heading %g deg is not one of the database's wave directions: "
                        "its mean drift is left out", path.name, betas_deg[h])
            continue
        for d in range(NDOF):
            out[inside, at[0], d] = np.interp(grid_w[inside], omega, values[:, h, d])
    return out


def _drift_variable(ds: xr.Dataset, values: np.ndarray, source: str) -> xr.DataArray:
    return xr.DataArray(
        values, dims=("omega", "wave_direction", "influenced_dof"),
        coords={"omega": ds.omega, "wave_direction": ds.wave_direction,
                "influenced_dof": list(DOFS)},
        attrs={"units": "N/m^2, N m/m^2 (per unit wave amplitude squared)",
               "description": f"mean wave drift force from {source}; NaN where the "
                              "file gives none"})


def _qtf_variable(omega: np.ndarray, betas_deg: np.ndarray, values: np.ndarray,
                  source: str) -> xr.DataArray:
    return xr.DataArray(
        values, dims=QTF_DIMS,
        coords={"omega1": omega, "omega2": omega, "qtf_direction": np.deg2rad(betas_deg),
                "influenced_dof": list(DOFS)},
        attrs={"units": "N/m^2, N m/m^2 (per unit wave amplitude squared)",
               "description": f"second-order quadratic transfer function from {source} "
                              "(unidirectional: qtf_direction is both headings)",
               "convention": CONVENTION})


def add_second_order(ds: xr.Dataset, files: Mapping[str, Path], column: PeriodColumn,
                     rho: float, g: float, ulen: float) -> xr.Dataset:
    """``ds`` with ``drift_force``, ``qtf`` and ``qtf_sum`` from the WAMIT second-order
    files among ``files`` (kind -> path; see the module docstring)."""
    grid = ds.omega.values.astype(float)
    for kind, name in QTF_NAMES.items():
        if kind in files:
            w, prec, betas, q = read_qtf(files[kind], column, rho, g, ulen, kind)
            w = _snap(w, prec, grid, column)
            ds[name] = _qtf_variable(w, betas, q, files[kind].name)
    source = next((k for k in MEAN_DRIFT_KINDS if k in files), None)
    if source is not None:
        w, prec, betas, d = read_mean_drift(files[source], column, rho, g, ulen)
        w = _snap(w, prec, grid, column)
    elif "12d" in files:
        w, betas = ds.qtf.omega1.values, np.rad2deg(ds.qtf.qtf_direction.values)
        d = np.real(np.einsum("iihd->ihd", ds.qtf.values))
        source = "12d"
    else:
        return ds
    ds["drift_force"] = _drift_variable(
        ds, _on_grid(ds, w, betas, d, files[source]),
        f"WAMIT {files[source].name}" + (" (diagonal of the QTF)" if source == "12d" else ""))
    ds.attrs["drift_method"] = f"WAMIT .{source}"
    return ds
