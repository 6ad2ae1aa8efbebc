"""Retardation functions, infinite-frequency added mass and the consistency of a database.

Cummins' (1962) time-domain radiation force is
``F(t) = -A_inf x''(t) - int_0^t K(t - tau) x'(tau) dtau``, and Ogilvie (1964) related its
kernel to the frequency-domain coefficients (van Oortmerssen 1976, thesis eqs. 3-4)::

    K(t)     = (2/pi) int_0^inf B(omega) cos(omega t) domega
    A(omega) = A_inf - (1/omega) int_0^inf K(t) sin(omega t) dt
    B(omega) =                   int_0^inf K(t) cos(omega t) dt

Methods used here
-----------------
*Body of the cosine transform.* ``B`` is taken piecewise linear between the given
frequencies and every segment is integrated *exactly* against ``cos(omega t)`` (Filon's
idea, Filon 1928, with linear instead of quadratic pieces). Unlike a trapezoidal or
Simpson sum this has no aliasing: a uniform trapezoidal sum is periodic in ``t`` with the
recurrence period ``2 pi / d omega``, the exact-segment rule is not, and its error is only
the interpolation error of ``B`` (uniform in ``t``). The same rule, with the roles of
``t`` and ``omega`` exchanged, integrates a sampled ``K(t)`` against ``sin``/``cos`` in
:func:`infinite_frequency_added_mass` and :func:`rebuild`.

*Low-frequency end.* The segment ``[0, omega_1]`` is added with ``B`` linear from
``B(0) = 0`` (``low_frequency="zero"``, default): at zero speed the radiation transfer
function ``K(j omega) = B(omega) + j omega (A(omega) - A_inf)`` vanishes at
``omega = 0`` for 3-D bodies (Perez & Fossen 2008, list of properties of ``K(s)``). A
finite ``omega = 0`` row of the data is used instead when present;
``low_frequency="hold"`` keeps ``B(omega_1)`` down to 0 (2-D or finite-depth sway data).

*High-frequency tail.* ``K(s)`` is strictly proper with relative degree 1
(``K(0+)`` finite; Perez & Fossen 2008). Integrating ``B = int K cos`` by parts gives the
asymptotic series ``B(omega) ~ -K'(0+)/omega^2 + K'''(0+)/omega^4 - ...`` of *even*
powers, for a ``K`` smooth on ``[0, inf)``. Beyond the last frequency ``omega_N`` the
default ``tail="asymptotic"`` uses the first two terms,
``B = B_N [(1 - eta) (omega_N/omega)^2 + eta (omega_N/omega)^4]``: continuous at
``omega_N``, ``eta`` fitted by least squares to the last ``tail_points`` samples and
clipped to ``[0, 1]`` so that the tail keeps the sign of ``B_N`` and decays at least like
``omega^-2`` (a faster decay, e.g. heave of wall-sided bodies, gives ``eta = 1``). Its
cosine transform is evaluated in closed form with the sine and cosine integrals.
``tail="none"`` truncates at ``omega_N`` (the classical practice; the jump
``B_N`` then rings as ``(2/pi) B_N sin(omega_N t)/t``).

*Resolution check* (:func:`check_resolution`, run by :func:`retardation_function`):
(1) the largest frequency step ``d omega`` resolves ``K`` only up to
``t = pi / d omega`` (half the recurrence period: features of ``B`` narrower than the
step are lost, which is a ``K`` that has not decayed by then), so a requested time range
beyond it is flagged; (2) a high-frequency tail holding more than ``tail_warn`` of
``int |B| d omega`` (``= pi/2 K(0)`` for a positive ``B``) means the grid stops before
``B`` has decayed; (3) likewise for the interpolated low-frequency segment. Each finding
is logged as a warning with the numbers, or raised (``on_unresolved="raise"``).

*Infinite-frequency added mass.* Ogilvie's relation gives one estimate of ``A_inf`` per
frequency; :func:`infinite_frequency_added_mass` returns all of them and their mean over a
trusted band (default: the upper half of the frequency range, where the truncation of
``K`` at ``t_max``, an error ``~ K(t_max)/omega^2``, matters least). Their spread is the
consistency of ``(A, B)``; a direct ``omega = inf`` panel solve is the cross-check.

*Consistency* (:func:`consistency`): ``A`` and ``B`` rebuilt from ``(A_inf, K)`` against
the panel-method values, per DOF pair, as van Oortmerssen (1976) did (he found 2 %).

Array conventions: ``omega`` [rad/s] 1-D ascending (``0`` and ``inf`` rows allowed),
``damping`` / ``added_mass`` of shape ``(n_omega, ...)``, ``t`` [s] 1-D ascending, ``K`` of
shape ``(n_t, ...)`` in the units of ``B`` per second (e.g. [N/m/s] for [kg/s]); every
function broadcasts over the trailing (DOF) dimensions.

References
----------
* W.E. Cummins (1962), The impulse response function and ship motions, Schiffstechnik 9.
* T.F. Ogilvie (1964), Recent progress toward the understanding and prediction of ship
  motions, 5th Symposium on Naval Hydrodynamics, Bergen.
* G. van Oortmerssen (1976), The motions of a moored ship in waves, PhD thesis / NSMB
  publ. 510, eqs. (2)-(4).
* L.N.G. Filon (1928), On a quadrature formula for trigonometric integrals,
  Proc. Roy. Soc. Edinburgh 49, 38-47.
* T. Perez & T.I. Fossen (2008), Time- vs. frequency-domain identification of parametric
  radiation force models for marine structures at zero speed, Modeling, Identification
  and Control 29(1), 1-19 (properties of ``K(s)``: strictly proper, relative degree 1,
  zero at ``s = 0``, passive).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import xarray as xr
from scipy.special import sici

from ..errors import MoorsimError
from .scales import NOISE, damping_integral_scale, mode_scales

LOG = logging.getLogger(__name__)

Tail = Literal["asymptotic", "none"]
LowFrequency = Literal["zero", "hold"]
OnUnresolved = Literal["warn", "raise", "ignore"]

NEGATIVE_TAIL_WARN = 1e-2  # a negative last damping beyond this share of the largest: warned
_CHUNK = 4_000_000  # elements of one weight block (memory bound of the transforms)


class HydroInputError(MoorsimError, ValueError):
    """Hydrodynamic arrays that cannot be used: names the array, the value and the rule."""


class ResolutionError(HydroInputError):
    """A frequency (or time) grid that cannot resolve the retardation functions."""


# --------------------------------------------------------------------------- kernels


def _g(x: np.ndarray) -> np.ndarray:
    """``(sin x - x cos x) / x^2``, by its series near 0 (no cancellation, no 0/0)."""
    small = np.abs(x) < 0.1
    xs = np.where(small, 1.0, x)
    direct = (np.sin(xs) - xs * np.cos(xs)) / xs**2
    x2 = x * x
    series = x * (1 / 3 - x2 * (1 / 30 - x2 * (1 / 840 - x2 / 45360)))
    return np.where(small, series, direct)


def _pl_transform(x: np.ndarray, f: np.ndarray, y: np.ndarray, kind: str) -> np.ndarray:
    """Exact ``int_{x_0}^{x_n} f(x) cos(x y) dx`` (or ``sin``) for piecewise-linear ``f``.

    ``x`` (n,) ascending, ``f`` (n, m), ``y`` (k,); returns (k, m). Per segment of width
    ``h`` and centre ``c``: ``mean * h * trig(c y) sinc(h y/2) -/+ diff * h/2 * trig'(c y)
    g(h y/2)``, all terms bounded for any ``y`` (no ``1/y^2`` cancellation).
    """
    h = np.diff(x)
    c = 0.5 * (x[1:] + x[:-1])
    mean = 0.5 * (f[1:] + f[:-1])
    diff = f[1:] - f[:-1]
    out = np.empty((y.size, f.shape[1]))
    step = max(1, _CHUNK // max(h.size, 1))
    for i0 in range(0, y.size, step):
        yy = y[i0:i0 + step, None]
        half = 0.5 * h * yy
        cy = c * yy
        sinc = np.sinc(half / np.pi)
        g = _g(half)
        if kind == "cos":
            wm, wd = h * np.cos(cy) * sinc, -0.5 * h * np.sin(cy) * g
        else:
            wm, wd = h * np.sin(cy) * sinc, 0.5 * h * np.cos(cy) * g
        out[i0:i0 + step] = wm @ mean + wd @ diff
    return out


def _tail_cos(w0: float, t: np.ndarray, power: int) -> np.ndarray:
    """``int_{w0}^inf (w0/w)^power cos(w t) dw`` for ``power`` 2 or 4, closed form.

    Equals ``w0 x^(m-1) C_m(x)`` with ``x = w0 t`` and ``C_m(x) = int_x^inf u^-m cos u du``,
    from ``Si``/``Ci`` (``C_1 = -Ci``, ``S_1 = pi/2 - Si``) by the recurrences
    ``C_{m+1} = (x^-m cos x - S_m)/m`` and ``S_{m+1} = (C_m + x^-m sin x)/m``.
    """
    out = np.full(t.shape, w0 / (power - 1))
    pos = t > 0
    x = w0 * t[pos]
    if x.size == 0:
        return out
    si, ci = sici(x)
    s1 = np.pi / 2 - si
    cx, sx = np.cos(x), np.sin(x)
    c2 = cx / x - s1
    if power == 2:
        out[pos] = w0 * x * c2
        return out
    s3 = 0.5 * (c2 + sx / x**2)
    c4 = (cx / x**3 - s3) / 3.0
    out[pos] = w0 * x**3 * c4
    return out


# --------------------------------------------------------------------------- inputs


def _as_grid(omega, values, name: str, low: LowFrequency):
    """Finite positive frequencies (ascending), values (n, m), the trailing shape and the
    ``omega = 0`` value (from the data if finite, else 0 or held)."""
    if low not in ("zero", "hold"):
        raise HydroInputError(f"low_frequency = {low!r}: expected 'zero' or 'hold'")
    w = np.asarray(omega, dtype=float)
    v = np.asarray(values, dtype=float)
    if w.ndim != 1 or v.shape[:1] != w.shape:
        raise HydroInputError(f"{name}: shape {v.shape} does not start with len(omega) "
                              f"= {w.size}")
    if np.any(np.isnan(w)) or np.any(w < 0):
        raise HydroInputError("omega: frequencies must be >= 0 and not NaN")
    trail = v.shape[1:]
    v2 = v.reshape(w.size, -1)
    zero = w == 0
    keep = np.isfinite(w) & ~zero
    wk, vk = w[keep], v2[keep]
    if wk.size < 2:
        raise HydroInputError(f"omega: {wk.size} finite positive frequencies, need >= 2")
    if np.any(np.diff(wk) <= 0):
        raise HydroInputError("omega: finite frequencies must be strictly ascending")
    if not np.all(np.isfinite(vk)):
        bad = float(wk[np.nonzero(~np.all(np.isfinite(vk), axis=1))[0][0]])
        raise HydroInputError(f"{name}: NaN or inf at omega = {bad:.4g} rad/s")
    v0 = np.zeros(vk.shape[1]) if low == "zero" else vk[0].copy()
    if np.any(zero):
        row = v2[np.nonzero(zero)[0][0]]
        v0 = np.where(np.isfinite(row), row, v0)
    return wk, vk, trail, v0


def _tail_eta(w: np.ndarray, b: np.ndarray, points: int) -> np.ndarray:
    """Least-squares share ``eta`` of the ``omega^-4`` term in the tail, clipped to [0, 1]."""
    n = int(min(max(points, 1), w.size))
    wn, bn = w[-1], b[-1]
    if n < 2:
        return np.zeros(b.shape[1])
    r = wn / w[-n:-1, None]
    p2, p4 = r**2, r**4
    basis = bn * (p4 - p2)
    resid = b[-n:-1] - bn * p2
    num = np.sum(basis * resid, axis=0)
    den = np.sum(basis * basis, axis=0)
    eta = np.divide(num, den, out=np.zeros_like(num), where=den > 0)
    return np.clip(eta, 0.0, 1.0)


# --------------------------------------------------------------------------- resolution


@dataclass(frozen=True)
class Resolution:
    """What a frequency grid resolves of the retardation functions (see module docstring).

    ``d_omega_max`` [rad/s] largest step of the data grid; ``t_resolved`` [s] =
    ``pi / d_omega_max``; ``t_max`` [s] requested; ``omega_min``/``omega_max`` [rad/s];
    ``tail_eta`` (...) share of the ``omega^-4`` term; ``tail_fraction`` and
    ``low_fraction`` (...) shares of ``int |B| d omega`` in the tail and in ``[0,
    omega_1]``; ``messages`` the findings (empty when resolved).
    """

    d_omega_max: float
    t_resolved: float
    t_max: float
    omega_min: float
    omega_max: float
    tail_eta: np.ndarray
    tail_fraction: np.ndarray
    low_fraction: np.ndarray
    messages: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        """True when no finding was made."""
        return not self.messages


def _significant(total: np.ndarray, trail: tuple[int, ...], scale=None,
                 noise: float = NOISE) -> np.ndarray:
    """Entries worth checking, from a magnitude per entry (e.g. ``int|B|``): for square
    (k, k) trailing dims the couplings with ``m_ij > 1e-3 sqrt(m_ii m_jj)``; otherwise
    every non-zero entry. With ``scale`` (the physical magnitude of each entry, trail
    shape; :mod:`moorsim.hydro.scales`) entries below ``noise * scale`` (rounding noise,
    e.g. the yaw of an axisymmetric body) are left out too."""
    if len(trail) >= 2 and trail[-1] == trail[-2]:
        t = total.reshape(trail)
        d = np.diagonal(t, axis1=-2, axis2=-1)
        pair = np.sqrt(np.abs(d[..., :, None] * d[..., None, :]))
        sig = (t > 1e-3 * pair).reshape(-1) & (total > 0)
    else:
        sig = total > 0
    if scale is not None:
        s = np.broadcast_to(np.asarray(scale, dtype=float), trail).reshape(-1)
        sig &= ~(s > 0) | (total > noise * s)
    return sig


def _entry(i: int, trail: tuple[int, ...], labels=None) -> str:
    """Entry ``i`` of the flattened trailing dims: indices, or the axis labels given."""
    if not trail:
        return "()"
    index = tuple(int(k) for k in np.unravel_index(i, trail))
    if labels is not None and len(labels) == len(trail):
        return "(" + ", ".join(str(labels[a][k]) for a, k in enumerate(index)) + ")"
    return str(index)


def _negative_tail(b: np.ndarray, trail: tuple[int, ...]) -> np.ndarray:
    """(m,) True for the diagonal entries of square trailing dims whose damping at the
    last frequency is negative: their tail is left out (a damping continued negative
    above ``omega_max`` would feed energy into the body)."""
    if len(trail) < 2 or trail[-1] != trail[-2]:
        return np.zeros(b.shape[1], bool)
    diag = np.zeros(trail, bool)
    idx = np.arange(trail[-1])
    diag[..., idx, idx] = True
    return diag.reshape(-1) & (b[-1] < 0)


def _ranked(frac: np.ndarray, bad: np.ndarray, trail, labels, weight=None,
            count: int = 3) -> str:
    """The ``count`` entries of ``bad`` as ``x % for E``, those with the largest
    ``weight`` (default ``frac``) first."""
    key = frac if weight is None else weight
    order = bad[np.argsort(-key[bad], kind="stable")][:count]
    return ", ".join(f"{100 * frac[k]:.3g} % for {_entry(int(k), trail, labels)}"
                     for k in order)


def check_resolution(omega, damping, t, tail: Tail = "asymptotic",
                     low_frequency: LowFrequency = "zero", tail_points: int = 5,
                     tail_warn: float = 0.05, low_warn: float = 0.05, scale=None,
                     labels=None) -> Resolution:
    """Diagnose whether ``omega`` resolves the retardation functions of ``damping`` on ``t``.

    ``omega`` [rad/s], ``damping`` (n_omega, ...), ``t`` [s]. ``tail_warn`` and
    ``low_warn`` are the tolerated shares of ``int |B| d omega`` in the high-frequency tail
    (fitted, or cut off with ``tail="none"``) and in the interpolated ``[0, omega_1]``.
    ``scale`` (trailing shape, optional) is the physical magnitude of each entry's
    ``int |B| d omega`` (:func:`moorsim.hydro.scales.damping_integral_scale`): entries
    below :data:`moorsim.hydro.scales.NOISE` of it are rounding noise and not judged.
    ``labels`` (one sequence of names per trailing axis) name the entries in messages,
    which list three entries of each finding: the largest shares, or with ``scale`` the
    entries where the share matters most against the physical scale (the part of
    ``int |B| d omega`` in the tail or low segment divided by ``scale``).
    """
    w, b, trail, b0 = _as_grid(omega, damping, "damping", low_frequency)
    t = np.asarray(t, dtype=float)
    dmax = float(np.max(np.diff(w)))
    t_res = float(np.pi / dmax)
    t_max = float(np.max(t)) if t.size else 0.0
    eta = _tail_eta(w, b, tail_points)
    body = np.trapezoid(np.abs(b), w, axis=0)
    low = 0.5 * w[0] * (np.abs(b0) + np.abs(b[0]))
    kept = ~_negative_tail(b, trail) if tail == "asymptotic" else np.ones(b.shape[1], bool)
    tail_int = np.where(kept, np.abs(b[-1]) * w[-1] * ((1 - eta) + eta / 3), 0.0)
    total = body + low + tail_int
    ok = total > 0
    tail_frac = np.divide(tail_int, total, out=np.zeros_like(total), where=ok)
    low_frac = np.divide(low, total, out=np.zeros_like(total), where=ok)
    sig = _significant(total, trail, scale)
    msgs: list[str] = []
    if t_max > t_res * (1 + 1e-9):
        msgs.append(f"frequency step up to d_omega = {dmax:.4g} rad/s resolves K(t) only to "
                    f"t = pi/d_omega = {t_res:.4g} s, but t extends to {t_max:.4g} s")
    phys = None if scale is None else \
        np.broadcast_to(np.asarray(scale, dtype=float), trail).reshape(-1)
    for frac, part, where, lim in ((tail_frac, tail_int, "tail", tail_warn),
                                   (low_frac, low, "low", low_warn)):
        bad = np.nonzero(sig & (frac > lim))[0]
        if not bad.size:
            continue
        weight = None if phys is None else \
            np.divide(part, phys, out=np.zeros_like(part), where=phys > 0)
        worst = _ranked(frac, bad, trail, labels, weight)
        count = f"{bad.size} entries above {100 * lim:.3g} %"
        if where == "tail":
            what = ("left above omega_max" if tail == "none" else
                    "in the fitted tail above omega_max")
            msgs.append(f"omega_max = {w[-1]:.4g} rad/s: the share of int|B|domega {what} "
                        f"is {worst} ({count})")
        else:
            msgs.append(f"omega_min = {w[0]:.4g} rad/s: the share of int|B|domega in the "
                        f"interpolated [0, omega_min] is {worst} ({count})")
    return Resolution(dmax, t_res, t_max, float(w[0]), float(w[-1]), eta.reshape(trail),
                      tail_frac.reshape(trail), low_frac.reshape(trail), msgs)


def _warn_negative_tail(w: np.ndarray, b: np.ndarray, trail, scale, labels) -> None:
    """Log the significant diagonal entries whose tail is left out (negative at the last
    frequency, :func:`_negative_tail`, by more than :data:`NEGATIVE_TAIL_WARN` of the
    entry's largest damping)."""
    total = np.trapezoid(np.abs(b), w, axis=0)
    large = b[-1] < -NEGATIVE_TAIL_WARN * np.max(np.abs(b), axis=0)
    neg = np.flatnonzero(_negative_tail(b, trail) & _significant(total, trail, scale)
                         & large)
    if neg.size:
        shown = ", ".join(f"{_entry(int(k), trail, labels)} B = {b[-1, k]:.4g}"
                          for k in neg[:4])
        LOG.warning("retardation_function: damping negative at omega_max = %.4g rad/s for "
                    "%s: the high-frequency tail of these entries is left out (B taken 0 "
                    "above omega_max), not continued negative", w[-1], shown)


def _report(res: Resolution, on_unresolved: OnUnresolved, what: str) -> None:
    if res.ok or on_unresolved == "ignore":
        return
    text = f"{what}: " + "; ".join(res.messages)
    if on_unresolved == "raise":
        raise ResolutionError(text)
    LOG.warning("%s", text)


# --------------------------------------------------------------------------- K(t)


def retardation_function(omega, damping, t, tail: Tail = "asymptotic",
                         low_frequency: LowFrequency = "zero", tail_points: int = 5,
                         on_unresolved: OnUnresolved = "warn", tail_warn: float = 0.05,
                         low_warn: float = 0.05, scale=None, labels=None) -> np.ndarray:
    """Retardation functions ``K(t) = (2/pi) int_0^inf B(omega) cos(omega t) d omega``.

    ``omega`` [rad/s] 1-D ascending (``0``: its value is used if finite; ``inf`` rows are
    dropped), ``damping`` ``B`` (n_omega, ...) [e.g. kg/s], ``t`` [s] 1-D. Returns ``K``
    (len(t), ...) [units of ``B`` per second]. Piecewise-linear ``B`` integrated exactly,
    low-frequency segment from ``B(0)``, high-frequency tail ``tail`` (module docstring).
    The grid is checked by :func:`check_resolution` (``scale`` and ``labels`` go to it);
    findings are logged (``on_unresolved="warn"``), raised as :class:`ResolutionError` or
    ignored. A diagonal entry (square trailing dims) negative at the last frequency gets
    no tail (a warning names it when it is significant).
    """
    if tail not in ("asymptotic", "none"):
        raise HydroInputError(f"tail = {tail!r}: expected 'asymptotic' or 'none'")
    w, b, trail, b0 = _as_grid(omega, damping, "damping", low_frequency)
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or np.any(t < 0) or np.any(~np.isfinite(t)):
        raise HydroInputError("t: need a 1-D array of finite times >= 0 [s]")
    res = check_resolution(omega, damping, t, tail, low_frequency, tail_points,
                           tail_warn, low_warn, scale, labels)
    _report(res, on_unresolved, "retardation_function")
    x = np.concatenate([[0.0], w])
    f = np.vstack([b0, b])
    k = _pl_transform(x, f, t, "cos")
    if tail == "asymptotic":
        if on_unresolved != "ignore":
            _warn_negative_tail(w, b, trail, scale, labels)
        eta = res.tail_eta.reshape(-1)
        bn = np.where(_negative_tail(b, trail), 0.0, b[-1])
        k += np.outer(_tail_cos(w[-1], t, 2), bn * (1 - eta))
        k += np.outer(_tail_cos(w[-1], t, 4), bn * eta)
    return (2.0 / np.pi * k).reshape((t.size, *trail))


# --------------------------------------------------------------------------- Ogilvie


def _time_grid(t, k, name: str = "K"):
    t = np.asarray(t, dtype=float)
    kk = np.asarray(k, dtype=float)
    if t.ndim != 1 or kk.shape[:1] != t.shape or t.size < 2:
        raise HydroInputError(f"{name}: shape {kk.shape} does not start with len(t) = "
                              f"{t.size} (need >= 2 times)")
    if np.any(np.diff(t) <= 0) or t[0] < 0:
        raise HydroInputError("t: times must be >= 0 and strictly ascending")
    if not np.all(np.isfinite(kk)):
        raise HydroInputError(f"{name}: NaN or inf values")
    return t, kk.reshape(t.size, -1), kk.shape[1:]


def _decay_check(t: np.ndarray, k2: np.ndarray, trail: tuple[int, ...], what: str,
                 limit: float = 0.05) -> None:
    """Log when a significant entry of ``K`` has not decayed to ``limit`` of its peak."""
    peak = np.max(np.abs(k2), axis=0)
    end = np.abs(k2[-1])
    frac = np.where(_significant(peak, trail),
                    np.divide(end, peak, out=np.zeros_like(end), where=peak > 0), 0.0)
    if np.max(frac, initial=0.0) > limit:
        k = int(np.argmax(frac))
        LOG.warning("%s: K(t) has not decayed at t_max = %.4g s: |K(t_max)| = %.3g %% of "
                    "max|K| for entry %s (truncation error ~ K(t_max)/omega^2 in A)", what,
                    t[-1], 100 * float(frac[k]), _entry(k, trail))


def _sin_cos_integrals(w: np.ndarray, t: np.ndarray, k2: np.ndarray):
    """``int K sin(w t) dt`` and ``int K cos(w t) dt`` over the sampled ``[t_0, t_max]``
    (K piecewise linear in t, taken as 0 beyond ``t_max``)."""
    return _pl_transform(t, k2, w, "sin"), _pl_transform(t, k2, w, "cos")


@dataclass(frozen=True)
class InfiniteFrequencyAddedMass:
    """Ogilvie's ``A_inf = A(omega) + (1/omega) int K sin(omega t) dt`` at every frequency.

    ``value`` (...) mean over ``band`` [rad/s]; ``per_frequency`` (n, ...) at ``omega``
    (the finite positive frequencies of the data); ``spread`` (...) max - min over the
    band, same units as the added mass [kg, kg m, kg m^2].
    """

    value: np.ndarray
    per_frequency: np.ndarray
    omega: np.ndarray
    band: tuple[float, float]
    spread: np.ndarray

    @property
    def relative_spread(self) -> np.ndarray:
        """``spread / |value|`` (0 where the value is 0)."""
        v = np.abs(self.value)
        return np.divide(self.spread, v, out=np.zeros_like(v), where=v > 0)


def _band_mask(w: np.ndarray, band) -> tuple[np.ndarray, tuple[float, float]]:
    if band is None:
        band = (float(w[0] + 0.5 * (w[-1] - w[0])), float(w[-1]))
    lo, hi = float(band[0]), float(band[1])
    mask = (w >= lo) & (w <= hi)
    if not np.any(mask):
        raise HydroInputError(f"band = ({lo:.4g}, {hi:.4g}) rad/s holds no frequency of "
                              f"the data ({w[0]:.4g} to {w[-1]:.4g} rad/s)")
    return mask, (lo, hi)


def infinite_frequency_added_mass(omega, added_mass, t, K,
                                  band: tuple[float, float] | None = None
                                  ) -> InfiniteFrequencyAddedMass:
    """Infinite-frequency added mass by Ogilvie's relation, per frequency and band mean.

    ``omega`` [rad/s] (0 and inf rows are skipped), ``added_mass`` (n_omega, ...) [kg,
    kg m, kg m^2], ``t`` [s] and ``K`` (n_t, ...) e.g. from :func:`retardation_function`.
    ``band`` (lo, hi) [rad/s] of trusted frequencies (default: upper half of the range).
    """
    w = np.asarray(omega, dtype=float)
    a = np.asarray(added_mass, dtype=float)
    keep = np.isfinite(w) & (w > 0)
    wk, ak = w[keep], a[keep].reshape(int(keep.sum()), -1)
    if not np.all(np.isfinite(ak)):
        raise HydroInputError("added_mass: NaN or inf at a finite frequency")
    t, k2, trail = _time_grid(t, K)
    _decay_check(t, k2, trail, "infinite_frequency_added_mass")
    s, _ = _sin_cos_integrals(wk, t, k2)
    per = ak + s / wk[:, None]
    mask, band = _band_mask(wk, band)
    value = per[mask].mean(axis=0)
    spread = per[mask].max(axis=0) - per[mask].min(axis=0)
    return InfiniteFrequencyAddedMass(value.reshape(trail), per.reshape((wk.size, *trail)),
                                      wk, band, spread.reshape(trail))


def rebuild(omega, a_inf, t, K) -> tuple[np.ndarray, np.ndarray]:
    """Added mass and damping rebuilt from ``(A_inf, K)``.

    ``A(omega) = A_inf - (1/omega) int K sin(omega t) dt``, ``B(omega) = int K cos(omega t)
    dt`` (K piecewise linear, 0 beyond ``t_max``); at ``omega = 0`` the limits ``A_inf -
    int t K dt`` and ``int K dt``, at ``omega = inf`` ``A_inf`` and 0. Returns ``(A, B)``
    of shape (n_omega, ...) [kg.., kg/s..].
    """
    w = np.asarray(omega, dtype=float)
    t, k2, trail = _time_grid(t, K)
    ainf = np.broadcast_to(np.asarray(a_inf, dtype=float), trail).reshape(-1)
    a_out = np.tile(ainf, (w.size, 1))
    b_out = np.zeros((w.size, k2.shape[1]))
    pos = np.isfinite(w) & (w > 0)
    s, c = _sin_cos_integrals(w[pos], t, k2)
    a_out[pos] -= s / w[pos, None]
    b_out[pos] = c
    zero = w == 0
    if np.any(zero):
        tk = t[:, None] * k2
        a_out[zero] = ainf - np.trapezoid(tk, t, axis=0)
        b_out[zero] = _pl_transform(t, k2, np.zeros(1), "cos")[0]
    return a_out.reshape((w.size, *trail)), b_out.reshape((w.size, *trail))


@dataclass(frozen=True)
class Consistency:
    """Rebuilt against given coefficients, per DOF pair (arrays of the trailing shape).

    ``damping_error`` = max|B_rebuilt - B| / max|B|; ``added_mass_error`` = max|A_rebuilt -
    A| / max|A|; ``added_mass_error_dynamic`` = max|A_rebuilt - A| / max|A - A_inf| (the
    stricter, frequency-dependent part); ``damping_rms`` and ``added_mass_rms_dynamic`` the
    same with the RMS over frequency in the numerator; NaN where a denominator is 0.
    ``a_inf`` used, ``omega`` [rad/s] compared.
    """

    damping_error: np.ndarray
    added_mass_error: np.ndarray
    added_mass_error_dynamic: np.ndarray
    damping_rms: np.ndarray
    added_mass_rms_dynamic: np.ndarray
    a_inf: np.ndarray
    omega: np.ndarray


def _ratio(num: np.ndarray, den: np.ndarray) -> np.ndarray:
    out = np.full(num.shape, np.nan)
    np.divide(num, den, out=out, where=den > 0)
    return out


def consistency(omega, added_mass, damping, t, K, a_inf=None,
                band: tuple[float, float] | None = None) -> Consistency:
    """Compare ``A``/``B`` rebuilt from ``(A_inf, K)`` with the given ones, per DOF pair.

    ``a_inf`` defaults to Ogilvie's estimate (:func:`infinite_frequency_added_mass`);
    ``band`` (lo, hi) [rad/s] limits the compared frequencies (default: all finite
    positive ones). With ``K`` from :func:`retardation_function`, the ``B`` error measures
    the truncation of ``K`` at ``t_max`` (it vanishes as ``t_max`` grows) and the ``A``
    error the causality (Kramers-Kronig) consistency of the database.
    """
    w = np.asarray(omega, dtype=float)
    a = np.asarray(added_mass, dtype=float)
    b = np.asarray(damping, dtype=float)
    if a_inf is None:
        a_inf = infinite_frequency_added_mass(w, a, t, K).value
    keep = np.isfinite(w) & (w > 0)
    if band is not None:
        keep &= (w >= band[0]) & (w <= band[1])
    trail = a.shape[1:]
    ar, br = rebuild(w[keep], a_inf, t, K)
    n = int(keep.sum())
    a2, b2 = a[keep].reshape(n, -1), b[keep].reshape(n, -1)
    ea, eb = ar.reshape(n, -1) - a2, br.reshape(n, -1) - b2
    ainf = np.broadcast_to(np.asarray(a_inf, float), trail).reshape(-1)
    bmax = np.max(np.abs(b2), axis=0)
    dyn = np.max(np.abs(a2 - ainf), axis=0)

    def rms(e):
        return np.sqrt(np.mean(e * e, axis=0))

    return Consistency(_ratio(np.max(np.abs(eb), axis=0), bmax).reshape(trail),
                       _ratio(np.max(np.abs(ea), axis=0),
                              np.max(np.abs(a2), axis=0)).reshape(trail),
                       _ratio(np.max(np.abs(ea), axis=0), dyn).reshape(trail),
                       _ratio(rms(eb), bmax).reshape(trail),
                       _ratio(rms(ea), dyn).reshape(trail),
                       ainf.reshape(trail), w[keep])


# --------------------------------------------------------------------------- database


def _entry_scales(ds: xr.Dataset, added_mass: np.ndarray, omega: np.ndarray,
                  names: list[str]) -> np.ndarray:
    """Physical scale (k, k) of each entry's ``int |B| d omega``
    (:mod:`moorsim.hydro.scales`), from the added mass and ``rho`` of the database."""
    finite = omega[np.isfinite(omega) & (omega > 0)]
    rho = float(ds.attrs.get("rho", 1025.0))
    modes = mode_scales(added_mass, omega, rho, names)
    return damping_integral_scale(modes, float(finite.max()) if finite.size else 0.0)


def add_retardation(ds: xr.Dataset, t, band: tuple[float, float] | None = None,
                    **options) -> xr.Dataset:
    """A copy of a hydrodynamic database with retardation functions and ``A_inf`` added.

    Adds ``retardation`` (time, influenced_dof, radiating_dof) [N/m, N/rad, N m/m, N m/rad
    per second], ``added_mass_inf_ogilvie`` (influenced_dof, radiating_dof) and
    ``added_mass_inf`` (the direct ``omega = inf`` solve when the database has that row,
    else Ogilvie's value) [kg, kg m, kg m^2]; ``options`` go to
    :func:`retardation_function`, ``band`` to :func:`infinite_frequency_added_mass`. When
    both exist, ``added_mass_inf_check`` holds ``|A_og - A_direct| / sqrt(|A_ii A_jj|)``
    (direct solve) per DOF pair.
    """
    dims = ("omega", "influenced_dof", "radiating_dof")
    b = ds["radiation_damping"].transpose(*dims)
    a = ds["added_mass"].transpose(*dims)
    w = ds["omega"].values.astype(float)
    t = np.asarray(t, dtype=float)
    names = [str(n) for n in ds["influenced_dof"].values], \
        [str(n) for n in ds["radiating_dof"].values]
    options.setdefault("labels", names)
    if "scale" not in options and names[0] == names[1]:
        options["scale"] = _entry_scales(ds, a.values, w, names[0])
    k = retardation_function(w, b.values, t, **options)
    og = infinite_frequency_added_mass(w, a.values, t, k, band=band)
    out = ds.copy()
    mat = ("influenced_dof", "radiating_dof")
    out = out.assign_coords(time=("time", t, {"units": "s"}))
    out["retardation"] = (("time", *mat), k, {
        "long_name": "radiation retardation function K(t)",
        "method": f"piecewise-linear exact cosine transform, tail="
                  f"{options.get('tail', 'asymptotic')}"})
    out["added_mass_inf_ogilvie"] = (mat, og.value, {
        "long_name": "infinite-frequency added mass, Ogilvie's relation",
        "band_rad_s": list(og.band)})
    inf_rows = np.isinf(w)
    if np.any(inf_rows) and np.all(np.isfinite(a.values[inf_rows][0])):
        direct = a.values[inf_rows][0]
        d = np.abs(np.diagonal(direct))
        scale = np.sqrt(np.outer(d, d))
        out["added_mass_inf"] = (mat, direct, {"source": "direct omega = inf solve"})
        out["added_mass_inf_check"] = (mat, _ratio(np.abs(og.value - direct), scale), {
            "long_name": "|A_inf Ogilvie - A_inf direct| / sqrt(|A_ii A_jj|)"})
    else:
        out["added_mass_inf"] = (mat, og.value, {"source": "Ogilvie's relation"})
    return out
