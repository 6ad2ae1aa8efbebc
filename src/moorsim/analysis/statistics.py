"""Statistics of time-domain channels (motions, tensions, wave elevation): mean, standard
deviation, significant double amplitude, extremes, mean zero-up-crossing period, the
Welch spectrum, and the most probable maximum for the duration (Rayleigh, and a Weibull
fitted to the peaks).

Peaks are the largest excursion above the mean between successive up-crossings of the
mean. The most probable maximum of ``N`` peaks (``N`` = duration / Tz) is the mode of the
largest of ``N`` independent draws: for a narrow-band Gaussian process (Rayleigh peaks)
``mean + sigma sqrt(2 ln N)``; for the fitted two-parameter Weibull of the peak
excursions ``F(x) = 1 - exp(-(x / a)^b)``, ``mean + a (ln N)^(1/b)`` (the asymptotic mode
``F^-1(1 - 1/N)``). ``pyextremes`` was looked at: it fits block maxima or
peaks-over-threshold of long records for return values, which a single storm simulation
does not give; the Weibull fit here is ``scipy.stats.weibull_min`` on the peaks.
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr
from scipy import optimize, signal

STATISTICS = ("mean", "std", "sda", "max", "min", "tz", "n_peaks", "mpm_rayleigh",
              "mpm_weibull", "weibull_shape", "h13")
LONG_NAMES = {"mean": "mean", "std": "standard deviation",
              "sda": "significant double amplitude (4 sigma)", "max": "maximum",
              "min": "minimum", "tz": "mean zero-up-crossing period [s]",
              "n_peaks": "number of peaks (cycles about the mean)",
              "mpm_rayleigh": "most probable maximum for the duration (Rayleigh)",
              "mpm_weibull": "most probable maximum for the duration (Weibull fit)",
              "weibull_shape": "shape of the Weibull fitted to the peaks",
              "h13": "significant double amplitude of the record: the mean of the "
                     "highest third of the cycles' crest-to-trough heights (zero "
                     "up-crossings of the mean)"}


def _cycles(x: np.ndarray) -> list[np.ndarray]:
    """The record between successive up-crossings of zero."""
    up = np.flatnonzero((x[:-1] < 0) & (x[1:] >= 0))
    return [x[a:b] for a, b in zip(up[:-1], up[1:], strict=True)]


def h13(x: np.ndarray) -> float:
    """Significant double amplitude of a record [its unit]: the mean of the highest third
    of its cycles' crest-to-trough heights, cycles between zero up-crossings of its mean
    (the thesis's F1/3 of seeds 003/004; 4 sigma only for a narrow-band Gaussian record).
    NaN with fewer than 3 cycles."""
    x = np.asarray(x, float)
    return _h13(_cycles(x - x.mean()))


def _h13(cycles: list[np.ndarray]) -> float:
    """:func:`h13` of the cycles of a record about its mean."""
    heights = np.sort([c.max() - c.min() for c in cycles])[::-1]
    return float(np.mean(heights[: heights.size // 3])) if heights.size >= 3 else math.nan


def channel(t: np.ndarray, x: np.ndarray) -> dict[str, float]:
    """The statistics of one channel sampled at times ``t`` [s] (:data:`STATISTICS`)."""
    x = np.asarray(x, float)
    mean, std = float(np.mean(x)), float(np.std(x))
    out = {"mean": mean, "std": std, "sda": 4.0 * std, "max": float(x.max()),
           "min": float(x.min())}
    cycles = _cycles(x - mean) if std > 0 else []
    peaks = np.array([c.max() for c in cycles])  # largest excursion above the mean
    duration = float(t[-1] - t[0])
    n = peaks.size
    out.update(tz=duration / n if n else math.nan, n_peaks=float(n))
    out["mpm_rayleigh"] = (mean + std * math.sqrt(2.0 * math.log(n)) if n > 1 else math.nan)
    out["mpm_weibull"], out["weibull_shape"] = _weibull(peaks, mean)
    out["h13"] = _h13(cycles)
    return out


def _weibull(peaks: np.ndarray, mean: float) -> tuple[float, float]:
    """Most probable maximum of the peaks' fitted Weibull and its shape (NaN with fewer
    than 10 peaks): the two-parameter (location 0) maximum-likelihood fit, the shape the
    root of its profile equation (:func:`weibull_fit`)."""
    good = peaks[peaks > 0]
    if good.size < 10:
        return math.nan, math.nan
    shape, scale = weibull_fit(good)
    n = peaks.size
    return mean + scale * math.log(n) ** (1.0 / shape), float(shape)


def weibull_fit(x: np.ndarray) -> tuple[float, float]:
    """Maximum-likelihood shape ``k`` and scale of a two-parameter Weibull of the
    positive samples ``x``: ``k`` solves ``sum x^k ln x / sum x^k - 1/k - mean(ln x) = 0``
    (increasing in ``k``: one root, by Brent's method to 1e-12; for samples so nearly
    equal that it has none below 1e4, ``k`` = 1e4, a spike), the scale is
    ``mean(x^k)^(1/k)``. The same optimum as ``scipy.stats.weibull_min.fit(x, floc=0)``,
    without its simplex search (the time of a long record's statistics)."""
    lx = np.log(np.asarray(x, float))
    lx = lx - lx.max()  # x / max(x): the shape equation is scale-free, x^k stays <= 1
    mean_l = float(lx.mean())

    def profile(k: float) -> float:
        w = np.exp(k * lx)
        return float(np.dot(w, lx) / w.sum()) - 1.0 / k - mean_l

    lo, hi = 0.05, 1.0
    while profile(hi) < 0.0 and hi < 1e4:
        hi *= 2.0
    while profile(lo) > 0.0 and lo > 1e-6:
        lo *= 0.5
    if profile(hi) < 0.0:  # nearly equal samples: the shape runs off (a spike)
        k = hi
    elif profile(lo) > 0.0:
        k = lo
    else:
        k = optimize.brentq(profile, lo, hi, xtol=1e-14, rtol=1e-12)
    scale = math.exp(math.log(float(np.mean(np.exp(k * lx)))) / k) * float(np.max(x))
    return float(k), scale


def welch(t: np.ndarray, x: np.ndarray, segments: int = 8) -> tuple[np.ndarray, np.ndarray]:
    """One-sided spectrum in angular frequency: ``omega`` [rad/s] and ``S`` [unit^2
    s/rad] (Welch, Hann windows, ``segments`` half-overlapping segments, mean removed)."""
    dt = float(t[1] - t[0])
    n = max(16, int(2 * t.size / (segments + 1)))
    f, s = signal.welch(np.asarray(x, float) - np.mean(x), fs=1.0 / dt, nperseg=min(n, t.size))
    return 2.0 * np.pi * f, s / (2.0 * np.pi)


def dataset(t: np.ndarray, channels: dict[str, np.ndarray], skip_s: float = 0.0,
            segments: int = 8) -> xr.Dataset:
    """Statistics (channel, statistic) and Welch spectra (channel, omega) of the
    channels after the first ``skip_s`` seconds (the start-up transient)."""
    keep = t >= t[0] + skip_s
    tt = t[keep]
    names = list(channels)
    rows = [channel(tt, channels[c][keep]) for c in names]
    table = np.array([[row[s] for s in STATISTICS] for row in rows]).reshape(
        len(names), len(STATISTICS))
    spectra = [welch(tt, channels[c][keep], segments) for c in names]
    omega = spectra[0][0] if spectra else np.zeros(0)
    ds = xr.Dataset(
        {"statistics": (("channel", "statistic"), table, {
            "long_name": "channel statistics after the start-up transient"}),
         "spectrum": (("channel", "omega_welch"), np.array([s for _, s in spectra]).reshape(
             len(names), omega.size), {"units": "unit^2 s/rad",
                                       "long_name": "Welch spectrum of the channel"})},
        coords={"channel": names, "statistic": list(STATISTICS),
                "omega_welch": ("omega_welch", omega, {"units": "rad/s"})})
    ds.attrs["statistics_skip_s"] = float(skip_s)
    return ds
