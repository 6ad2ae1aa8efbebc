"""Wave loads: first-order excitation, the wave drift (mean, Newman's slowly varying,
the full difference-frequency QTF) and the wave drift damping, each at the body's
instantaneous heading and horizontal position (:mod:`moorsim.physics.wave_loads`).

The excitation scales with the parameter ``wave_scale`` (0: calm water, for the
equilibria); the drift does not: in calm-water residuals the mean drift sets the mean
position. Long-crested seas (every component one way) take the precomputed sums while
the phases stay in the exact range of the vector sine.
"""

from __future__ import annotations

import logging
import math
from typing import NamedTuple

import numba
import numpy as np

from ...errors import CaseError
from ...hydro.transfer import drift_derivatives, drift_table, excitation_table, qtf_table
from ...numerics.trig import LIMIT
from ...physics.wave_loads import (
    drift,
    drift_damping,
    drift_long_crested,
    excitation,
    excitation_long_crested,
    phases_into,
    qtf_drift,
)
from .base import Term, c128, f64

LOG = logging.getLogger(__name__)
DRIFT_MODES = {"none": 0, "mean": 1, "newman": 2, "qtf": 3}


@numba.njit(cache=True, inline="always")
def ramp_at(t: float, ramp_s: float) -> float:
    """Half-cosine ramp (1 after ``ramp_s``), as :meth:`WaveComponents.ramp`."""
    if ramp_s <= 0.0 or t >= ramp_s:
        return 1.0
    return 0.5 * (1.0 - math.cos(math.pi * max(t, 0.0) / ramp_s))


def _ramp(waves, t: float) -> float:
    return 1.0 if t >= waves.ramp_s else float(waves.ramp(t))


class Sea(NamedTuple):
    """The components as the kernels read them."""

    omega: np.ndarray      # (n,) [rad/s]
    amp: np.ndarray        # (n,) [m]
    wavenumber: np.ndarray  # (n,) [1/m]
    direction: np.ndarray  # (n,) [rad]
    phase: np.ndarray      # (n,) [rad]
    ramp_s: float
    omega_max: float
    long_crested: bool
    ph: np.ndarray         # (n,) scratch: phases
    cw: np.ndarray         # (n,) scratch: cosines
    sw: np.ndarray         # (n,) scratch: sines


def _sea(w) -> Sea:
    n = 0 if w is None else w.omega.size
    if not n:
        z = np.zeros(0)
        return Sea(z, z, z, z, z, 0.0, 0.0, False, z, z, z)
    lc = bool(np.all(w.direction == w.direction[0]))
    return Sea(f64(w.omega), f64(w.amplitude), f64(w.wavenumber), f64(w.direction),
               f64(w.phase), float(w.ramp_s), float(np.max(w.omega)), lc, np.zeros(n),
               np.zeros(n), np.zeros(n))


@numba.njit(cache=True, inline="always")
def _exact(s: Sea, t: float) -> bool:
    return s.long_crested and s.omega_max * abs(t) < 0.5 * LIMIT


class ExcitationData(NamedTuple):
    sea: Sea
    table: np.ndarray      # (n, nh, 6) complex excitation per unit amplitude
    heading: np.ndarray    # (nh,) [rad]
    axisymmetric: bool
    wave_scale: float
    xre: np.ndarray        # (nh, 6, n) Re of amplitude x excitation (long-crested)
    xim: np.ndarray        # (nh, 6, n) Im


@numba.njit(cache=True, inline="always")
def excitation_kernel(t, y, dy, d, f) -> int:
    """``wave_scale`` times the first-order excitation, added to ``f``."""
    s = d.sea
    if s.omega.size == 0 or d.wave_scale == 0.0:
        return 1
    ramp = ramp_at(t, s.ramp_s)
    if _exact(s, t):
        phases_into(t, y[0], y[1], s.direction[0], s.omega, s.wavenumber, s.phase, s.ph,
                    s.cw, s.sw)
        wf = excitation_long_crested(s.direction[0] - y[5], d.xre, d.xim, d.heading,
                                     d.axisymmetric, s.cw, s.sw, ramp)
    else:
        wf = excitation(t, y[0], y[1], y[5], s.omega, s.amp, s.wavenumber, s.direction,
                        s.phase, d.table, d.heading, d.axisymmetric, ramp)
    for a in range(6):
        f[a] += d.wave_scale * wf[a]
    return 1


class WaveExcitation(Term):
    """First-order wave excitation of the components at the instantaneous heading and
    position, times the ramp and ``wave_scale``. ``table``: the database's excitation
    over headings (:func:`moorsim.hydro.transfer.excitation_table`)."""

    name = "wave excitation"
    kernel = excitation_kernel

    def __init__(self, waves, table, axisymmetric: bool) -> None:
        self.waves, self.table, self.axisymmetric = waves, table, bool(axisymmetric)
        self.xc = c128(table.at_frequencies(waves.omega), 3)  # (n, n_heading, 6)

    def force(self, t, y, pv, mu):
        if pv["wave_scale"] == 0.0:
            return np.zeros(6)
        w = self.waves
        return pv["wave_scale"] * excitation(
            float(t), float(y[0]), float(y[1]), float(y[5]), w.omega, w.amplitude,
            w.wavenumber, w.direction, w.phase, self.xc, self.table.heading,
            self.axisymmetric, _ramp(w, t))

    def data(self, pv) -> ExcitationData:
        sea = _sea(self.waves)
        if sea.long_crested:
            x = np.transpose(self.xc * sea.amp[:, None, None], (1, 2, 0))
            re, im = f64(x.real, 3), f64(x.imag, 3)
        else:
            re = im = np.zeros((1, 6, 0))
        return ExcitationData(sea, self.xc, f64(self.table.heading), self.axisymmetric,
                              float(pv["wave_scale"]), re, im)

    @classmethod
    def empty(cls) -> ExcitationData:
        return ExcitationData(_sea(None), np.zeros((0, 1, 6), complex), np.zeros(1), False,
                              0.0, np.zeros((1, 6, 0)), np.zeros((1, 6, 0)))


class DriftData(NamedTuple):
    sea: Sea
    mode: int              # 1 mean, 2 Newman, 3 full QTF
    table: np.ndarray      # (n, nhd, 6) mean drift per component [N/m^2 ...]
    heading: np.ndarray    # (nhd,)
    qtab: np.ndarray       # (n, n, nhd, 6) complex QTF at the component pairs
    axisymmetric: bool
    wave_scale: float
    dmean: np.ndarray      # (nhd, 6) sum_j a_j^2 T_j (long-crested)
    dtab_t: np.ndarray     # (nhd, 6, n) T_j (Newman, long-crested)


@numba.njit(cache=True, inline="always")
def drift_kernel(t, y, dy, d, f) -> int:
    """The wave drift (the mean drift at the heading in calm water) added to ``f``."""
    s = d.sea
    if s.omega.size == 0 or d.mode == 0:
        return 1
    if d.wave_scale == 0.0:
        df = drift(0.0, y[0], y[1], y[5], s.omega, s.amp, s.wavenumber, s.direction,
                   s.phase, d.table, d.heading, d.axisymmetric, 1.0, False)
    elif d.mode == 3:
        df = qtf_drift(t, y[0], y[1], y[5], s.omega, s.amp, s.wavenumber, s.direction,
                       s.phase, d.qtab, d.heading, d.axisymmetric, ramp_at(t, s.ramp_s))
    elif _exact(s, t):
        phases_into(t, y[0], y[1], s.direction[0], s.omega, s.wavenumber, s.phase, s.ph,
                    s.cw, s.sw)
        df = drift_long_crested(s.direction[0] - y[5], d.dmean, d.dtab_t, d.heading,
                                d.axisymmetric, s.amp, s.cw, s.sw, ramp_at(t, s.ramp_s),
                                d.mode == 2)
    else:
        df = drift(t, y[0], y[1], y[5], s.omega, s.amp, s.wavenumber, s.direction,
                   s.phase, d.table, d.heading, d.axisymmetric, ramp_at(t, s.ramp_s),
                   d.mode == 2)
    for a in range(6):
        f[a] += df[a]
    return 1


class WaveDrift(Term):
    """Wave drift of the components (``mode`` mean, newman or qtf) at the instantaneous
    heading and position; in calm water (``wave_scale`` 0) the mean drift at the
    heading. ``table`` (n, nhd, 6) the mean drift coefficients at the components and
    ``heading`` (nhd,) theirs; ``qtab`` the QTF at the component pairs (mode qtf)."""

    name = "wave drift"
    kernel = drift_kernel

    def __init__(self, waves, mode: str, table, heading, axisymmetric: bool,
                 qtab=None) -> None:
        self.waves, self.mode, self.axisymmetric = waves, mode, bool(axisymmetric)
        self.table, self.heading = f64(table, 3), f64(heading)
        self.qtab = None if qtab is None else c128(qtab, 4)

    def mean(self, pos) -> np.ndarray:
        """The mean drift (6,) [N, N m] at the heading of ``pos`` (the equilibrium's
        steady load)."""
        w = self.waves
        return drift(0.0, float(pos[0]), float(pos[1]), float(pos[5]), w.omega,
                     w.amplitude, w.wavenumber, w.direction, w.phase, self.table,
                     self.heading, self.axisymmetric, 1.0, False)

    def at(self, t: float, x: float, y: float, psi: float) -> np.ndarray:
        """The drift (6,) [N, N m] body axes at time ``t`` [s] on the body at earth
        (x, y) heading ``psi``."""
        w = self.waves
        ramp = _ramp(w, t)
        if self.mode == "qtf":
            return qtf_drift(float(t), float(x), float(y), float(psi), w.omega,
                             w.amplitude, w.wavenumber, w.direction, w.phase, self.qtab,
                             self.heading, self.axisymmetric, ramp)
        return drift(float(t), float(x), float(y), float(psi), w.omega, w.amplitude,
                     w.wavenumber, w.direction, w.phase, self.table, self.heading,
                     self.axisymmetric, ramp, self.mode == "newman")

    def force(self, t, y, pv, mu):
        if pv["wave_scale"] == 0.0:
            return self.mean(y[:6])
        return self.at(t, y[0], y[1], y[5])

    def data(self, pv) -> DriftData:
        sea = _sea(self.waves)
        if sea.long_crested:
            dt = np.transpose(self.table, (1, 2, 0))
            dmean, dtab_t = f64(dt @ sea.amp**2, 2), f64(dt, 3)
        else:
            dmean, dtab_t = np.zeros((1, 6)), np.zeros((1, 6, 0))
        qtab = self.qtab if self.qtab is not None else np.zeros((0, 0, 1, 6), complex)
        return DriftData(sea, DRIFT_MODES[self.mode], self.table, self.heading, qtab,
                         self.axisymmetric, float(pv["wave_scale"]), dmean, dtab_t)

    @classmethod
    def empty(cls) -> DriftData:
        return DriftData(_sea(None), 0, np.zeros((0, 1, 6)), np.zeros(1),
                         np.zeros((0, 0, 1, 6), complex), False, 0.0, np.zeros((1, 6)),
                         np.zeros((1, 6, 0)))


class DriftDampingData(NamedTuple):
    sea: Sea
    table: np.ndarray      # (n, nhd, 6) mean drift
    d_omega: np.ndarray    # (n, nhd, 6) its frequency derivative
    d_beta: np.ndarray     # (n, nhd, 6) its heading derivative
    heading: np.ndarray    # (nhd,)
    axisymmetric: bool
    g: float               # [m/s^2]
    b: np.ndarray          # (6, 2) scratch: the damping


@numba.njit(cache=True, inline="always")
def drift_damping_kernel(t, y, dy, d, f) -> int:
    """``-B(psi) @ (u, v)`` added to ``f``."""
    s = d.sea
    if s.omega.size == 0:
        return 1
    drift_damping(y[5], s.omega, s.amp, s.direction, d.table, d.d_omega, d.d_beta,
                  d.heading, d.axisymmetric, d.g, d.b)
    for a in range(6):
        f[a] -= d.b[a, 0] * y[6] + d.b[a, 1] * y[7]
    return 1


class DriftDamping(Term):
    """Wave drift damping (Aranha 1994, deep water) from the mean drift coefficients
    and their derivatives, on the horizontal velocity relative to the water (also in
    calm-water residuals)."""

    name = "wave drift damping"
    kernel = drift_damping_kernel

    def __init__(self, waves, table, d_omega, d_beta, heading, axisymmetric: bool,
                 g: float) -> None:
        self.waves, self.axisymmetric, self.g = waves, bool(axisymmetric), float(g)
        self.table, self.d_omega, self.d_beta = f64(table, 3), f64(d_omega, 3), \
            f64(d_beta, 3)
        self.heading = f64(heading)

    def matrix(self, psi: float) -> np.ndarray:
        """The damping (6, 2) [N s/m, N m s/m] at heading ``psi`` [rad]: load
        ``-B @ (u, v)``."""
        out = np.zeros((6, 2))
        w = self.waves
        drift_damping(float(psi), w.omega, w.amplitude, w.direction, self.table,
                      self.d_omega, self.d_beta, self.heading, self.axisymmetric, self.g,
                      out)
        return out

    def force(self, t, y, pv, mu):
        return -self.matrix(y[5]) @ y[6:8]

    def data(self, pv) -> DriftDampingData:
        return DriftDampingData(_sea(self.waves), self.table, self.d_omega, self.d_beta,
                                self.heading, self.axisymmetric, self.g, np.zeros((6, 2)))

    @classmethod
    def empty(cls) -> DriftDampingData:
        z = np.zeros((0, 1, 6))
        return DriftDampingData(_sea(None), z, z, z, np.zeros(1), False, 9.80665,
                                np.zeros((6, 2)))


# -- building the terms from a case -------------------------------------------------------
def wave_terms(case) -> tuple[object | None, list[Term]]:
    """(the excitation table, the wave terms) of a vessel case: excitation, drift and
    drift damping as the case asks, validated against its database (one line naming the
    field for what it does not cover)."""
    w = case.waves
    if w is None or w.size == 0:
        return None, []
    body = case.body
    table = excitation_table(body.database, body.axisymmetric)
    if table.heading.size == 1 and not body.axisymmetric and case.hull_loads is not None:
        raise CaseError(f"case {case.name!r}: the database has one wave heading and "
                        "the vessel turns (a current model); set hydro.axisymmetric: "
                        "true for a body whose loads do not depend on the heading, or "
                        "give a database of headings")
    table.check(w.direction - case.simulation.initial.dpsi_rad,
                f"case {case.name!r}: waves.direction_deg")  # at the start heading
    lo, hi = table.omega[0], table.omega[-1]
    out = (w.omega < lo) | (w.omega > hi)
    if out.any():
        raise CaseError(f"case {case.name!r}: {int(out.sum())} wave components lie "
                        f"outside the database's frequencies {lo:.4g}-{hi:.4g} rad/s; "
                        "narrow waves.omega_range_radps")
    terms: list[Term] = [WaveExcitation(w, table, body.axisymmetric)]
    terms += _drift_terms(case)
    return table, terms


def _drift_terms(case) -> list[Term]:
    """The drift and drift damping terms (none with ``drift: none`` or no table)."""
    w, body = case.waves, case.body
    if case.drift == "qtf":
        return [_qtf_term(case)] + _no_damping(case)
    dt = drift_table(body.database, body.axisymmetric) if case.drift != "none" else None
    if dt is None and case.drift == "newman":
        raise CaseError(f"case {case.name!r}: waves.drift newman needs the mean "
                        "drift coefficients in the database (drift_force: a hydro "
                        "case with body inertia, or WAMIT .8/.9/.12d files)")
    if dt is None:
        return _no_damping(case)
    _one_heading(case, dt.heading, "mean drift coefficients")
    table = dt.at_frequencies(w.omega)
    out: list[Term] = [WaveDrift(w, case.drift, table, dt.heading, body.axisymmetric)]
    if case.drift_damping:
        dw, db = drift_derivatives(dt)
        out.append(DriftDamping(w, table, dw.at_frequencies(w.omega),
                                db.at_frequencies(w.omega), dt.heading, body.axisymmetric,
                                float(body.database.attrs.get("g", 9.80665))))
    return out


def _no_damping(case) -> list[Term]:
    if case.drift_damping:
        raise CaseError(f"case {case.name!r}: waves.drift_damping needs the mean drift "
                        "coefficients (drift_force) and waves.drift mean or newman")
    return []


def _qtf_term(case) -> WaveDrift:
    """The full-QTF drift at every pair of components (n, n, n_heading, 6); its
    diagonal is the mean drift (the calm-water equilibrium's steady load)."""
    w, body = case.waves, case.body
    qt = qtf_table(body.database, body.axisymmetric)
    if qt is None:
        raise CaseError(f"case {case.name!r}: waves.drift qtf needs the database's "
                        "difference-frequency QTF (qtf: a WAMIT .12d file beside the "
                        ".1/.3)")
    _one_heading(case, qt.heading, "QTF")
    out = (w.omega < qt.omega[0]) | (w.omega > qt.omega[-1])
    if out.any():
        share = float(np.sum(w.amplitude[out] ** 2) / np.sum(w.amplitude ** 2))
        LOG.warning("case %r: %d wave components (%.2g %% of the variance) lie outside "
                    "the QTF's frequencies %.4g-%.4g rad/s: no drift from them",
                    case.name, int(out.sum()), 100 * share, qt.omega[0], qt.omega[-1])
    qc = qt.at_components(w.omega)
    return WaveDrift(w, "qtf", np.real(np.einsum("iihd->ihd", qc)), qt.heading,
                     body.axisymmetric, qc)


def _one_heading(case, heading: np.ndarray, what: str) -> None:
    """Drift data at one heading serve only waves from it (or an axisymmetric body);
    the yaw's change of the relative heading is then not followed."""
    if heading.size != 1 or case.body.axisymmetric:
        return
    off = np.abs(np.angle(np.exp(1j * (case.waves.direction - heading[0]))))
    if np.any(off > 1e-6):
        raise CaseError(f"case {case.name!r}: the database's {what} are given at one "
                        f"heading ({np.degrees(heading[0]):g} deg) only and the waves "
                        "come from others: set waves.drift: none, or give them at "
                        "more headings")
