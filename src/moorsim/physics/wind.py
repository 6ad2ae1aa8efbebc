"""Wind gust spectra and their discretisation into a gust time series at the reference
height, for wind loads on a vessel (the coefficient models of
:mod:`moorsim.physics.wind_coefficients` at the relative wind angle).

Spectra are one-sided in frequency ``f`` [Hz], ``S(f)`` [m^2/s^2 per Hz]:

* **API** (API RP 2A-WSD 2.3.2c, the form of Wang et al. 2007, seed 001):
  ``S(f) = sigma^2 / f * F / (1 + 1.5 F)^(5/3)``, ``F = f / fp``, ``fp = beta U(z) / z``
  with ``0.01 <= beta <= 0.1`` (0.025 in the seed), ``sigma = I(z) U(z)``,
  ``I = 0.15 (z / zs)^-0.125`` below ``zs = 20 m`` and ``0.15 (z / zs)^-0.275`` above.
* **NPD / Froya** (ISO 19901-1 and DNV-RP-C205 2.3.3): ``S(f) = 320 (U0 / 10)^2
  (z / 10)^0.45 / (1 + x^n)^(5 / (3 n))``, ``x = 172 f (z / 10)^(2/3) (U0 / 10)^-0.75``,
  ``n = 0.468``, ``U0`` the 1-hour mean at 10 m.
* **Davenport** (1961): ``S(f) = 4 kappa U10^2 x^2 / (f (1 + x^2)^(4/3))``,
  ``x = 1200 f / U10``, surface drag coefficient ``kappa`` (0.005 default).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import CaseError

SPECTRA = ("api", "npd", "davenport")


def api(f, u: float, z: float = 10.0, beta: float = 0.025, zs: float = 20.0) -> np.ndarray:
    """API RP 2A wind spectrum [m^2/s] at height ``z`` [m] for mean speed ``u`` [m/s]
    at that height."""
    f = np.asarray(f, float)
    intensity = 0.15 * (z / zs) ** (-0.125 if z <= zs else -0.275)
    sigma2 = (intensity * u) ** 2
    fp = beta * u / z
    x = f / fp
    with np.errstate(divide="ignore", invalid="ignore"):
        s = sigma2 / f * x / (1.0 + 1.5 * x) ** (5.0 / 3.0)
    return np.where(f > 0, s, 0.0)


def npd(f, u10: float, z: float = 10.0) -> np.ndarray:
    """NPD (Froya) wind spectrum [m^2/s] at height ``z`` [m] for the 1-hour mean
    ``u10`` [m/s] at 10 m."""
    f = np.asarray(f, float)
    n = 0.468
    x = 172.0 * f * (z / 10.0) ** (2.0 / 3.0) * (u10 / 10.0) ** -0.75
    return 320.0 * (u10 / 10.0) ** 2 * (z / 10.0) ** 0.45 / (1.0 + x**n) ** (5.0 / (3.0 * n))


def davenport(f, u10: float, kappa: float = 0.005) -> np.ndarray:
    """Davenport wind spectrum [m^2/s] for the mean ``u10`` [m/s] at 10 m."""
    f = np.asarray(f, float)
    x = 1200.0 * f / u10
    with np.errstate(divide="ignore", invalid="ignore"):
        s = 4.0 * kappa * u10**2 * x**2 / (f * (1.0 + x**2) ** (4.0 / 3.0))
    return np.where(f > 0, s, 0.0)


@dataclass(frozen=True)
class Gusts:
    """A gust time series as components: ``omega`` [rad/s], ``amplitude`` [m/s],
    ``phase`` [rad]; the speed is the mean plus ``sum a cos(omega t + phase)``."""

    omega: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray

    def at(self, t: float) -> float:
        """The gust [m/s] at time ``t`` [s]."""
        return float(np.sum(self.amplitude * np.cos(self.omega * t + self.phase)))

    def std(self) -> float:
        """Standard deviation of the gusts [m/s]."""
        return math.sqrt(0.5 * float(np.sum(self.amplitude**2)))


def gusts(spectrum: str, u: float, n: int, f_min: float, f_max: float, seed: int,
          z: float = 10.0) -> Gusts:
    """``n`` gust components of ``spectrum`` (:data:`SPECTRA`) for mean speed ``u``
    [m/s], at random frequencies in ``n`` equal bins of [f_min, f_max] Hz (so the record
    does not repeat), amplitudes ``sqrt(2 S df)`` and phases from
    ``numpy.random.default_rng(seed)``."""
    if spectrum not in SPECTRA:
        raise CaseError(f"wind.spectrum: {spectrum!r} is not allowed; allowed: "
                        f"{', '.join(SPECTRA)}")
    if n < 1 or not 0 < f_min < f_max:
        raise CaseError(f"wind: need n >= 1 and 0 < f_min < f_max (got {n}, {f_min:g}, "
                        f"{f_max:g} Hz)")
    rng = np.random.default_rng(seed)
    edges = np.linspace(f_min, f_max, n + 1)
    f = edges[:-1] + rng.uniform(size=n) * np.diff(edges)
    s = ({"api": lambda x: api(x, u, z), "npd": lambda x: npd(x, u, z),
          "davenport": lambda x: davenport(x, u)}[spectrum](f) if u > 0 else np.zeros(n))
    amp = np.sqrt(2.0 * s * np.diff(edges))  # no mean wind, no gusts
    return Gusts(2.0 * math.pi * f, amp, rng.uniform(0.0, 2.0 * math.pi, size=n))
