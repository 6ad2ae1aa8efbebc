"""Ocean waves: the dispersion relation, wave spectra, directional spreading, their
discretisation into regular components, and the elevation those components make.

Conventions: a component ``j`` has angular frequency ``omega_j`` [rad/s], amplitude
``a_j`` [m], wavenumber ``k_j`` [1/m], direction ``beta_j`` [rad] (the direction it
travels towards, counter-clockwise from earth x, as every direction in moorsim) and phase
``phi_j`` [rad]; its complex amplitude at the earth origin is ``a_j exp(i phi_j)`` and

    eta(t, x, y) = sum_j Re( a_j exp(i phi_j) exp(i (k_j (x cos beta_j + y sin beta_j)
                                                    - omega_j t)) )

which is Capytaine's time dependence ``exp(-i omega t)``: the database's excitation
``X`` (per unit amplitude at the body origin) then gives the force
``Re(X a_j exp(i phi_j) exp(i k_j . x_body) exp(-i omega_j t))``.

Spectra are one-sided, in angular frequency, ``S(omega)`` [m^2 s/rad], with
``Hs = 4 sqrt(m0)``. Forms and constants follow DNV-RP-C205 (2021), section 3.5:
Pierson-Moskowitz (3.5.5.1), JONSWAP with the normalising factor ``1 - 0.287 ln(gamma)``
and the peak-shape rule for ``gamma`` when none is given (3.5.5.5), the Ochi-Hubble
two-peak spectrum (3.5.6) and the cos-2s directional spreading (3.5.8.4, normalised on
``[-pi, pi]``). The library ``wavespectra`` was looked at (its JONSWAP is scaled
numerically to ``Hs`` on the given grid and it is built around spectral datasets of
hindcast models); these closed forms are a few lines each (tests/unit/test_waves.py
checks them against the properties DNV-RP-C205 states).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from scipy.special import gamma as gamma_fn

from ..errors import CaseError
from ..model.waves import WaveComponents

G = 9.80665


# -- dispersion ---------------------------------------------------------------------------
def wavenumber(omega, depth: float = math.inf, g: float = G) -> np.ndarray:
    """Wavenumber ``k`` [1/m] of ``omega`` [rad/s] in water of ``depth`` [m]:
    ``omega^2 = g k tanh(k h)`` (deep water ``k = omega^2 / g``), solved by Newton from
    Eckart's approximation to 1e-14 relative."""
    w = np.asarray(omega, float)
    k0 = w * w / g
    if not math.isfinite(depth):
        return k0
    k = k0 / np.sqrt(np.tanh(np.maximum(k0 * depth, 1e-300)))  # Eckart (1952)
    k = np.where(k0 * depth > 20.0, k0, k)
    for _ in range(50):
        th = np.tanh(k * depth)
        f = g * k * th - w * w
        df = g * th + g * k * depth * (1.0 - th * th)
        step = np.where(df > 0, f / np.where(df > 0, df, 1.0), 0.0)
        k = k - step
        if np.all(np.abs(step) <= 1e-14 * np.maximum(k, 1e-300)):
            break
    return np.where(w == 0.0, 0.0, k)


# -- spectra ------------------------------------------------------------------------------
def pierson_moskowitz(omega, hs: float, tp: float) -> np.ndarray:
    """Pierson-Moskowitz spectrum [m^2 s/rad] of significant height ``hs`` [m] and peak
    period ``tp`` [s] (DNV-RP-C205 3.5.5.1)."""
    w = np.asarray(omega, float)
    wp = 2.0 * math.pi / tp
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        s = 5.0 / 16.0 * hs**2 * wp**4 * w**-5 * np.exp(-1.25 * (w / wp) ** -4)
    return np.where(w > 0, s, 0.0)


def dnv_gamma(hs: float, tp: float) -> float:
    """JONSWAP peak enhancement from DNV-RP-C205 3.5.5.5: 5 for ``Tp/sqrt(Hs) <= 3.6``,
    1 for ``>= 5``, ``exp(5.75 - 1.15 Tp/sqrt(Hs))`` between."""
    phi = tp / math.sqrt(hs)
    if phi <= 3.6:
        return 5.0
    if phi >= 5.0:
        return 1.0
    return math.exp(5.75 - 1.15 * phi)


def jonswap(omega, hs: float, tp: float, gamma: float | None = None,
            sigma_a: float = 0.07, sigma_b: float = 0.09) -> np.ndarray:
    """JONSWAP spectrum [m^2 s/rad] (DNV-RP-C205 3.5.5.5): the Pierson-Moskowitz
    spectrum times ``(1 - 0.287 ln gamma) gamma^exp(-(omega - wp)^2 / (2 sigma^2 wp^2))``;
    ``gamma`` from :func:`dnv_gamma` when None."""
    g_ = dnv_gamma(hs, tp) if gamma is None else float(gamma)
    w = np.asarray(omega, float)
    wp = 2.0 * math.pi / tp
    sigma = np.where(w <= wp, sigma_a, sigma_b)
    peak = g_ ** np.exp(-((w - wp) ** 2) / (2.0 * sigma**2 * wp**2))
    return (1.0 - 0.287 * math.log(g_)) * pierson_moskowitz(w, hs, tp) * peak


def ochi_hubble(omega, hs1: float, tp1: float, shape1: float, hs2: float, tp2: float,
                shape2: float) -> np.ndarray:
    """Ochi-Hubble two-peak spectrum [m^2 s/rad] (DNV-RP-C205 3.5.6): the sum of two
    generalised gamma spectra, each with its significant height, peak period and shape
    ``lambda`` (1 gives a Pierson-Moskowitz-like peak)."""
    w = np.asarray(omega, float)
    out = np.zeros_like(w)
    pos = w > 0
    for hs, tp, lam in ((hs1, tp1, shape1), (hs2, tp2, shape2)):
        wp = 2.0 * math.pi / tp
        c = (4.0 * lam + 1.0) / 4.0
        with np.errstate(over="ignore"):
            out[pos] += (0.25 * (c * wp**4) ** lam / gamma_fn(lam) * hs**2
                         / w[pos] ** (4.0 * lam + 1.0) * np.exp(-c * (wp / w[pos]) ** 4))
    return out


def table_spectrum(omega_table, s_table) -> Callable[[np.ndarray], np.ndarray]:
    """A user's spectrum from a table of ``omega`` [rad/s] (increasing) and ``S``
    [m^2 s/rad] (non-negative): linear between the points, zero outside."""
    w = np.asarray(omega_table, float)
    s = np.asarray(s_table, float)
    if w.ndim != 1 or w.size < 2 or w.shape != s.shape:
        raise CaseError("waves.table: give at least two (omega, S) rows of equal length")
    if np.any(np.diff(w) <= 0) or np.any(s < 0) or not np.all(np.isfinite(s)):
        raise CaseError("waves.table: omega must increase and S be finite and >= 0")
    return lambda x: np.interp(np.asarray(x, float), w, s, left=0.0, right=0.0)


def spreading(theta, mean: float, s: float) -> np.ndarray:
    """cos-2s directional spreading [1/rad] about ``mean`` [rad] (DNV-RP-C205 3.5.8.4):
    ``Gamma(s+1) / (2 sqrt(pi) Gamma(s+1/2)) cos^(2s)((theta - mean) / 2)``, integrating
    to one over a full circle."""
    d = np.asarray(theta, float) - mean
    c = gamma_fn(s + 1.0) / (2.0 * math.sqrt(math.pi) * gamma_fn(s + 0.5))
    return c * np.abs(np.cos(0.5 * d)) ** (2.0 * s)


def moment(omega, s, n: int = 0) -> float:
    """Spectral moment ``m_n = int omega^n S d omega`` (trapezoid on the given grid)."""
    w = np.asarray(omega, float)
    return float(np.trapezoid(w**n * np.asarray(s, float), w))


# -- components ---------------------------------------------------------------------------
def regular(height: float, period: float, direction: float = 0.0, phase: float = 0.0,
            depth: float = math.inf, g: float = G, ramp_s: float = 0.0) -> WaveComponents:
    """One regular wave of height ``height`` [m] (twice the amplitude) and ``period``
    [s]."""
    w = np.array([2.0 * math.pi / period])
    return WaveComponents(w, np.array([0.5 * height]), wavenumber(w, depth, g),
                          np.array([float(direction)]), np.array([float(phase)]),
                          float(ramp_s))


def _bins(spectrum: Callable, n: int, w_min: float, w_max: float, method: str,
          rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies and bin widths of ``n`` components: ``equal-area`` (bins of equal
    energy, each component at its bin's energy centroid), ``random`` (equal-width bins,
    each component at a uniformly random frequency within its bin) or ``equal-width``
    (equal-width bins, each component at its bin's centre: van Oortmerssen's
    constant-width bands; the record repeats after 2 pi / dw)."""
    fine = np.linspace(w_min, w_max, max(20 * n, 4001))
    s = spectrum(fine)
    if not np.all(np.isfinite(s)) or np.any(s < 0):
        raise CaseError("waves: the spectrum is not finite and non-negative on "
                        f"[{w_min:g}, {w_max:g}] rad/s")
    if method in ("random", "equal-width"):
        edges = np.linspace(w_min, w_max, n + 1)
        share = rng.uniform(size=n) if method == "random" else np.full(n, 0.5)
        return edges[:-1] + share * np.diff(edges), np.diff(edges)
    if method != "equal-area":
        raise CaseError(f"waves.discretisation: {method!r} is not allowed; allowed: "
                        "equal-area, random, equal-width")
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (s[1:] + s[:-1]) * np.diff(fine))])
    if cum[-1] <= 0:
        raise CaseError("waves: the spectrum has no energy in the frequency range")
    edges = np.interp(np.linspace(0.0, cum[-1], n + 1), cum, fine)
    first = np.concatenate([[0.0], np.cumsum(0.5 * (fine[1:] * s[1:] + fine[:-1] * s[:-1])
                                             * np.diff(fine))])
    centroid = np.diff(np.interp(edges, fine, first)) / np.diff(np.interp(edges, fine, cum))
    return centroid, np.diff(edges)


def irregular(spectrum: Callable, n: int, w_min: float, w_max: float, seed: int,
              direction: float = 0.0, spreading_s: float | None = None,
              n_directions: int = 1, method: str = "equal-area", depth: float = math.inf,
              g: float = G, ramp_s: float = 0.0) -> WaveComponents:
    """Components of an irregular sea: ``n`` frequencies between ``w_min`` and ``w_max``
    [rad/s] by ``method`` (:func:`_bins`), amplitudes ``sqrt(2 S dw)`` of the bin energy,
    and, with ``spreading_s``, ``n_directions`` directions per frequency of equal
    probability under the cos-2s spreading about ``direction`` (each at its probability
    centroid), else long-crested. Phases uniform on [0, 2 pi) from
    ``numpy.random.default_rng(seed)``: the same seed gives the same sea wherever it
    runs."""
    if n < 1 or not (0.0 < w_min < w_max):
        raise CaseError(f"waves: need n >= 1 components and 0 < omega_min < omega_max "
                        f"(got n={n}, {w_min:g}-{w_max:g} rad/s)")
    rng = np.random.default_rng(seed)
    w, dw = _bins(spectrum, n, w_min, w_max, method, rng)
    if method == "equal-area":  # the bin energy, exactly the same for every bin
        fine = np.linspace(w_min, w_max, max(20 * n, 4001))
        energy = np.full(n, np.trapezoid(spectrum(fine), fine) / n)
    else:
        energy = spectrum(w) * dw
    dirs, weights = _directions(direction, spreading_s, n_directions)
    omega = np.repeat(w, dirs.size)
    amp = np.sqrt(2.0 * np.outer(energy, weights).ravel())
    beta = np.tile(dirs, n)
    phase = rng.uniform(0.0, 2.0 * math.pi, size=omega.size)
    return WaveComponents(omega, amp, wavenumber(omega, depth, g), beta, phase,
                          float(ramp_s))


def _directions(mean: float, s: float | None, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Directions [rad] and their probabilities: one (the mean) when long-crested, else
    ``n`` bins of equal probability of the cos-2s spreading, each at its centroid."""
    if s is None or n <= 1:
        return np.array([float(mean)]), np.array([1.0])
    th = np.linspace(-math.pi, math.pi, 20001)
    d = spreading(th + mean, mean, s)
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (d[1:] + d[:-1]) * np.diff(th))])
    cum /= cum[-1]
    edges = np.interp(np.linspace(0.0, 1.0, n + 1), cum, th)
    first = np.concatenate([[0.0], np.cumsum(0.5 * (th[1:] * d[1:] + th[:-1] * d[:-1])
                                             * np.diff(th))]) / np.trapezoid(d, th)
    centroid = np.diff(np.interp(edges, th, first)) * n
    return mean + centroid, np.full(n, 1.0 / n)
