"""Frequency-domain screening: the linear response of one moored vessel to many sea
states at once (run thousands, simulate the worst in the time domain).

The System is linearised once, its admittance ``H(omega)`` computed once and the RAO once
per wave heading; each sea state then costs one spectrum and two integrals per DOF, so
thousands of long-crested JONSWAP sea states take milliseconds. Quadratic viscous
damping depends on the sea state: where the body has it, each sea state's equivalent
linear damping is found as :func:`moorsim.analysis.frequency.response` finds it (the
same stochastic linearisation), and the cost is then that of one ``response`` per sea
state.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..conventions import DOF6
from ..physics.waves import jonswap
from ..results.provenance import provenance
from .frequency import excitation_at, linearised, transfer

BATCH = 500  # sea states per batch of the quadratic linearisation (bounded memory)


def _grid(system, omega) -> np.ndarray:
    """The frequencies [rad/s]: given, or 400 over the database's finite range."""
    if omega is not None:
        return np.asarray(omega, float)
    w = system.case.body.database.omega.values.astype(float)
    w = w[np.isfinite(w) & (w > 0)]
    return np.linspace(w.min(), w.max(), 400)


def _spectra(w: np.ndarray, hs, tp, gamma) -> np.ndarray:
    """JONSWAP spectra (n_sea, n_omega) [m^2 s/rad] (DNV gamma where ``gamma`` is NaN)."""
    return np.stack([jonswap(w, h, t, None if np.isnan(g) else g)
                     for h, t, g in zip(hs, tp, gamma, strict=True)])


def _trapezoid_weights(w: np.ndarray) -> np.ndarray:
    """Weights of the trapezoidal rule on the grid ``w``."""
    d = np.diff(w)
    return 0.5 * (np.concatenate([d, [0.0]]) + np.concatenate([[0.0], d]))


def _moments(w: np.ndarray, s: np.ndarray, table: np.ndarray, which: np.ndarray,
             per_state: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Zeroth and second moments (n_sea, 6) of the response spectra ``|RAO|^2 S``:
    ``table`` (k, n_omega, 6) the squared RAOs, ``which`` (n_sea,) the row of each sea
    state (one matrix product per row: no (n_sea, n_omega, 6) array); ``per_state``:
    ``table`` holds one row per sea state."""
    ws = s * _trapezoid_weights(w)
    if per_state:
        return (np.einsum("nw,nwd->nd", ws, table),
                np.einsum("nw,nwd->nd", ws * w**2, table))
    m0, m2 = np.empty((s.shape[0], 6)), np.empty((s.shape[0], 6))
    for k in range(table.shape[0]):
        idx = which == k
        m0[idx] = ws[idx] @ table[k]
        m2[idx] = (ws[idx] * w**2) @ table[k]
    return m0, m2


def _linearised_quadratic(w, s, r0, h, q, bq, tol: float = 1e-6, max_iter: int = 200
                          ) -> np.ndarray:
    """RAOs (n_sea, nw, 6) with each sea state's equivalent damping ``B_eq = sqrt(8/pi)
    sigma_v B_q`` on the DOFs ``q`` (the iteration of
    :func:`moorsim.analysis.frequency.equivalent_damping`, all sea states at once). The
    damping only changes ``q``'s diagonal: by the push-through identity
    ``(Z + P D P^T)^-1 X = r0 - H P D (I + G D)^-1 r0[q]``, ``G = P^T H P``, one small
    solve per frequency, not a 6x6 inverse."""
    hp, g = h[:, :, q], h[:, q][:, :, q]  # (nw, 6, nq), (nw, nq, nq)
    eye = np.eye(q.size)
    ws2 = s * _trapezoid_weights(w) * w**2  # (n, nw)
    beq = np.zeros((s.shape[0], q.size))

    def solved(b):
        """``D`` and ``y = (I + G D)^-1 r0[q]`` (n, nw, nq) at the damping ``b``."""
        d = -1j * w[None, :, None] * b[:, None, :]  # (n, nw, nq): D's diagonal
        if q.size == 1:  # one damped DOF: a division
            return d, r0[:, :, q] / (1.0 + g[None, :, 0, :] * d)
        return d, np.linalg.solve(eye + g[None] * d[:, :, None, :], r0[:, :, q, None])[..., 0]

    done = np.zeros(s.shape[0], bool)
    for _ in range(max_iter):
        d, y = solved(beq)
        rq = r0[:, :, q] - np.einsum("wpq,nwq->nwp", g, d * y)  # the damped DOFs only
        new = np.sqrt(8.0 / np.pi) * np.sqrt(np.einsum("nw,nwq->nq", ws2,
                                                       np.abs(rq) ** 2)) * bq
        now = ~done & np.all(np.abs(new - beq) <= tol * np.maximum(np.abs(new), 1e-300),
                             axis=1)
        beq = np.where(done[:, None], beq, np.where(now[:, None], new, 0.5 * (beq + new)))
        done |= now  # a converged sea state keeps its B_eq, as the one-sea-state path
        if done.all():
            break
    d, y = solved(beq)
    return r0 - np.einsum("wiq,nwq->nwi", hp, d * y)


def screen(system, hs, tp, heading=0.0, gamma=None, omega=None) -> xr.Dataset:
    """Significant double amplitude (4 sigma), standard deviation and mean zero-crossing
    period of the six DOFs in each long-crested JONSWAP sea state ``(hs [m], tp [s],
    heading [rad] relative to the vessel, gamma [-], NaN or None: DNV's rule)``
    (arrays broadcast to one length); ``omega`` [rad/s] the integration grid."""
    hs, tp, heading, gamma = np.broadcast_arrays(
        *(np.atleast_1d(np.asarray(v, float)) for v in
          (hs, tp, heading, np.nan if gamma is None else gamma)))
    w = _grid(system, omega)
    s = _spectra(w, hs, tp, gamma)  # (n, nw)
    lin = linearised(system)
    h = transfer(system, w, lin=lin)
    heads, which = np.unique(heading, return_inverse=True)
    r0 = np.stack([np.einsum("nij,nj->ni", h, excitation_at(system, w, b))
                   for b in heads])  # (n_heading, nw, 6) RAOs without quadratic damping
    bq = np.asarray(system.case.body.quadratic_damping, float)
    q = np.intersect1d(np.flatnonzero(bq > 0), system.case.body.free)
    if q.size:  # each sea state's own linearisation, batched
        m0, m2 = np.empty((hs.size, 6)), np.empty((hs.size, 6))
        for i in range(0, hs.size, BATCH):
            sl = slice(i, i + BATCH)
            r = _linearised_quadratic(w, s[sl], r0[which[sl]], h, q, bq[q])
            m0[sl], m2[sl] = _moments(w, s[sl], np.abs(r) ** 2, np.arange(r.shape[0]),
                                      per_state=True)
    else:
        m0, m2 = _moments(w, s, np.abs(r0) ** 2, which)
    with np.errstate(divide="ignore", invalid="ignore"):
        tz = np.where(m2 > 0, 2 * np.pi * np.sqrt(m0 / np.where(m2 > 0, m2, 1.0)), np.nan)
    ds = xr.Dataset(
        {"significant": (("sea_state", "dof"), 4.0 * np.sqrt(m0), {
            "long_name": "significant double amplitude 4 sigma", "units": "m or rad"}),
         "std": (("sea_state", "dof"), np.sqrt(m0), {"long_name": "standard deviation",
                                                     "units": "m or rad"}),
         "zero_crossing_period": (("sea_state", "dof"), tz, {"units": "s"})},
        coords={"sea_state": np.arange(hs.size), "dof": list(DOF6),
                "hs": ("sea_state", hs, {"units": "m"}),
                "tp": ("sea_state", tp, {"units": "s"}),
                "heading": ("sea_state", heading, {"units": "rad",
                                                   "long_name": "relative wave heading"}),
                "gamma": ("sea_state", gamma, {"long_name": "JONSWAP gamma (NaN: DNV)"})})
    ds.attrs.update(provenance("screen", system.name, "", n_omega=int(w.size)))
    return ds
