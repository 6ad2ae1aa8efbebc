"""Statistics of a time-domain channel (analysis/statistics.py) on records whose answers
are known in closed form."""

from __future__ import annotations

import math

import numpy as np
import pytest

from moorsim.analysis import statistics as st


def test_significant_double_amplitude_of_a_sine_and_of_a_clipped_sine():
    t = np.arange(0.0, 1000.0, 0.05)
    sine = 3.0 * np.sin(2 * math.pi * t / 10.0)
    assert st.h13(sine) == pytest.approx(6.0, rel=1e-3)  # every cycle 2a high
    assert 4 * np.std(sine) == pytest.approx(4 * 3.0 / math.sqrt(2), rel=1e-3)  # 4 sigma
    # a fender-like record (compression only) is not Gaussian: its F1/3 is the cycles'
    # height, a = 3.0, while 4 sigma of the half-wave rectified sine is 4 a
    # sqrt(1/4 - 1/pi^2) = 2.33 (the two differ by 29 %)
    clipped = np.maximum(sine, 0.0)
    assert st.h13(clipped) == pytest.approx(3.0, rel=1e-3)
    assert 4 * np.std(clipped) == pytest.approx(4 * 3.0 * math.sqrt(1 / 4 - 1 / math.pi**2),
                                                rel=1e-3)


def test_h13_of_a_narrow_band_gaussian_record_is_about_four_sigma():
    rng = np.random.default_rng(4)
    w = np.linspace(0.95, 1.05, 60)  # narrow band: Rayleigh heights, H1/3 = 4.0 sigma
    amp = np.full(w.size, 0.1)
    t = np.arange(0.0, 40000.0, 0.25)
    x = np.cos(np.outer(t, w) + rng.uniform(0, 2 * math.pi, w.size)) @ amp
    ratio = st.h13(x) / np.std(x)
    assert ratio == pytest.approx(4.0, rel=0.03)  # measured 3.98
    assert math.isnan(st.h13(np.array([0.0, 1.0, 0.0])))


def test_weibull_fit_is_the_maximum_likelihood_of_scipys_search():
    """The root of the profile equation against scipy's simplex fit (floc 0) on Weibull
    samples of shape 0.8-3.5: the same optimum to 1e-4 (scipy's search stops at about
    1e-5), its likelihood never lower (measured: higher by 1e-10 to 1e-7 relative)."""
    from scipy import stats

    from moorsim.analysis.statistics import weibull_fit

    rng = np.random.default_rng(1)
    for k0 in (0.8, 1.5, 2.0, 3.5):
        x = stats.weibull_min.rvs(k0, scale=3.0, size=800, random_state=rng)
        ks, _, ss = stats.weibull_min.fit(x, floc=0.0)
        k, s = weibull_fit(x)
        assert k == pytest.approx(ks, rel=1e-4) and s == pytest.approx(ss, rel=1e-4)
        assert stats.weibull_min.logpdf(x, k, 0, s).sum() >= \
            stats.weibull_min.logpdf(x, ks, 0, ss).sum()
        assert abs(k - k0) < 0.2 * k0  # and near the true shape
