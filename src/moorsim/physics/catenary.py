"""``moorsim.catenary``: the elastic catenary between an anchor and a fairlead, vectorised.

Conventions as MoorPy's/MAP's ``catenary`` (Jonkman 2007): ``xf >= 0`` horizontal and
``zf`` vertical (up) distance from the anchor (end A) to the fairlead (end B) [m];
``length`` unstretched [m]; ``ea`` axial stiffness [N]; ``w`` weight in water per unit
unstretched length [N/m] (negative: buoyant); ``cb >= 0``: Coulomb friction coefficient of
the seabed with the anchor on it; ``cb < 0``: the anchor is ``-cb`` metres above the seabed.
Results are tension components (positive): ``HF``, ``VF`` at the fairlead (the line pulls
the fairlead towards the anchor side and down for ``VF > 0``), ``HA``, ``VA`` at the anchor
(``VA > 0``: the line pulls the anchor up), ``LBot`` the length on the seabed, the profile
code and the fairlead stiffness ``K = d(HF, VF)/d(xf, zf)`` [N/m].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import CaseError, ConvergenceError
from . import catenary_kernel as kernel

PROFILES = {1: "suspended", 2: "touchdown", 3: "touchdown, friction holds all", 4: "slack L",
            5: "slack U", 6: "vertical", 10: "U", 11: "straight (massless)"}


@dataclass(frozen=True)
class CatenaryResult:
    """Solved lines (arrays of the broadcast input shape)."""

    HF: np.ndarray
    VF: np.ndarray
    HA: np.ndarray
    VA: np.ndarray
    LBot: np.ndarray
    profile: np.ndarray
    stiffness: np.ndarray  # shape (..., 2, 2): [[dHF/dxf, dHF/dzf], [dVF/dxf, dVF/dzf]]

    @property
    def fairlead_tension(self) -> np.ndarray:
        """Total tension at the fairlead [N]."""
        return np.hypot(self.HF, self.VF)

    @property
    def anchor_tension(self) -> np.ndarray:
        """Total tension at the anchor [N]."""
        return np.hypot(self.HA, self.VA)


def _check(name: str, bad: np.ndarray, values: np.ndarray, allowed: str, names) -> None:
    if np.any(bad):
        i = int(np.flatnonzero(bad)[0])
        label = str(names[i]) if names is not None else f"line {i}"
        raise CaseError(f"{label}: {name} = {float(values[i])!r} is not allowed; {allowed} "
                        f"({int(bad.sum())} line(s) affected)")


def validate(xf, zf, length, ea, w, cb, names=None) -> None:
    """One clear error for the first invalid line (1-D arrays); ``names`` labels lines.
    Valid input passes one combined check (:func:`_valid`); the checks one by one run
    only to name what is wrong."""
    if _valid(xf, zf, length, ea, w, cb):
        return
    for name, arr in (("xf", xf), ("zf", zf), ("length", length), ("ea", ea), ("w", w),
                      ("cb", cb)):
        _check(name, ~np.isfinite(arr), arr, "give a finite number", names)
    _check("length", length <= 0, length, "the unstretched length must be > 0 m", names)
    _check("ea", ea <= 0, ea, "the axial stiffness EA must be > 0 N", names)
    _check("xf", xf < 0, xf, "the horizontal span must be >= 0 m", names)
    seabed = zf < np.where(cb < 0, cb, 0.0)
    _check("zf", seabed, zf, "the fairlead is below the seabed (zf must be >= 0 with the "
           "anchor on the seabed, >= cb when cb < 0)", names)


def _valid(xf, zf, length, ea, w, cb) -> bool:
    """Every input finite and in range (what :func:`validate` checks), in one pass."""
    finite = np.isfinite(xf + zf + length + ea + w + cb).all()
    return bool(finite and (length > 0).all() and (ea > 0).all() and (xf >= 0).all()
                and (zf >= np.minimum(cb, 0.0)).all())


def catenary(xf, zf, length, ea, w, cb=0.0, names=None) -> CatenaryResult:
    """Solve elastic catenaries for broadcast arrays of inputs; see the module docstring.

    Raises :class:`CaseError` for invalid input (naming the line) and
    :class:`ConvergenceError` if a line cannot be solved (never returns NaN).
    """
    arrays = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in
                                   (xf, zf, length, ea, w, cb)))
    shape = arrays[0].shape
    flat = [np.ascontiguousarray(a).ravel() for a in arrays]
    validate(*flat, names=None if names is None else np.ravel(np.broadcast_to(
        np.asarray(names), shape)))
    n = flat[0].size
    res = np.empty((n, 5))
    k = np.empty((n, 2, 2))
    code = np.empty(n, dtype=np.int64)
    kernel.solve_many(*flat, res, k, code)
    failed = (code < 0) | ~np.all(np.isfinite(res), axis=1)
    if np.any(failed):
        i = int(np.flatnonzero(failed)[0])
        raise ConvergenceError(
            f"catenary of line {i} (xf={flat[0][i]!r}, zf={flat[1][i]!r}, "
            f"L={flat[2][i]!r}, EA={flat[3][i]!r}, w={flat[4][i]!r}, cb={flat[5][i]!r}) "
            f"did not close; tried Newton, bracketed bisection and Newton again "
            f"({int(failed.sum())} line(s) failed)")
    out = [res[:, j].reshape(shape) for j in range(5)]
    return CatenaryResult(*out, code.reshape(shape), k.reshape(shape + (2, 2)))


def _hang_height(s, H, ea, w):
    """Height risen by a hanging length s from its tangent point (H = 0: vertical)."""
    if H == 0.0:
        return s + w * s * s / (2.0 * ea)
    q = w * s / H
    return H / w * (np.sqrt(1.0 + q * q) - 1.0) + w * s * s / (2.0 * ea)


def _hang_span(s, H, ea, w):
    return 0.0 if H == 0.0 else H / w * np.arcsinh(w * s / H) + H * s / ea


def closure(result: CatenaryResult, length, ea, w, cb=0.0) -> tuple[np.ndarray, np.ndarray]:
    """Spans (xf, zf) [m] recovered from the solved tensions through the closure equations
    of each line's profile. A slack profile (L or U) does not fix its horizontal span: there
    the returned xf is the largest span it allows (the length lying on the seabed plus any
    horizontal extent of the hanging parts), which must be >= the given xf."""
    arrays = np.broadcast_arrays(*(np.atleast_1d(np.asarray(a, float)) for a in (
        result.HF, result.VF, result.VA, result.LBot, length, ea, w, cb)),
        np.atleast_1d(result.profile))
    hf, vf, va, lbot, L, ea, w, cb, prof = (np.ravel(a) for a in arrays)
    xs, zs = np.full(hf.size, np.nan), np.full(hf.size, np.nan)
    work = np.empty(6)
    for i in range(hf.size):
        p, H = prof[i], hf[i]
        if p == 1:
            kernel.suspended(H, vf[i], L[i], ea[i], w[i], work)
            xs[i], zs[i] = work[0], work[1]
        elif p in (2, 3):
            kernel.touchdown(H, vf[i], L[i], ea[i], w[i], cb[i], work)
            xs[i], zs[i] = work[0], work[1]
        elif p in (4, 5, 10):
            s1, s2 = -va[i] / w[i], vf[i] / w[i]
            zs[i] = _hang_height(s2, H, ea[i], w[i]) - _hang_height(s1, H, ea[i], w[i])
            xs[i] = (_hang_span(s1, H, ea[i], w[i]) + _hang_span(s2, H, ea[i], w[i])
                     + lbot[i] * (1.0 + H / ea[i]))
        elif p == 6 and H == 0.0 and va[i] * vf[i] > 0:
            xs[i], zs[i] = 0.0, L[i] + (vf[i] * L[i] - 0.5 * w[i] * L[i] ** 2) / ea[i]
        elif p == 11:
            t = np.hypot(H, vf[i])
            d = L[i] * (1.0 + t / ea[i])
            xs[i], zs[i] = (d * H / t, d * vf[i] / t) if t > 0 else (np.nan, np.nan)
    return xs.reshape(hf.shape), zs.reshape(hf.shape)
