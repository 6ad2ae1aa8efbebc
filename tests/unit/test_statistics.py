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
