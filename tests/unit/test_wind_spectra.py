"""Wind gust spectra (moorsim.physics.wind) against their published forms and the gust
series against its spectrum."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate

from moorsim.errors import CaseError
from moorsim.physics import wind


def test_api_spectrum_integrates_to_the_turbulence_intensity():
    # API RP 2A: int S df = sigma^2 = (0.15 U (z/zs)^-0.125)^2 below zs, analytically
    # (int_0^inf x/(1+1.5x)^(5/3) dx/x diverges only as a slow tail: integrate the
    # printed form to 1e5 fp and compare with the closed form of the same range)
    u, z = 20.0, 10.0
    fp = 0.025 * u / z
    val, _ = integrate.quad(lambda f: wind.api(f, u, z), 1e-9, 1e5 * fp, limit=400)
    # closed form: sigma^2 * int_0^X dx/(1+1.5x)^(5/3) = sigma^2 * (1 - (1+1.5X)^(-2/3))
    sigma2 = (0.15 * u * (z / 20.0) ** -0.125) ** 2
    assert val == pytest.approx(sigma2 * (1 - (1 + 1.5e5) ** (-2 / 3)), rel=1e-6)


def test_npd_and_davenport_published_values():
    # DNV-RP-C205 (2.3.3): at f -> 0 the NPD spectrum tends to 320 (U0/10)^2 (z/10)^0.45
    assert wind.npd(1e-16, 20.0, 10.0) == pytest.approx(320.0 * 4.0, rel=1e-5)
    assert wind.npd(1e-16, 10.0, 40.0) == pytest.approx(320.0 * 4.0**0.45, rel=1e-5)
    # Davenport: f S / (kappa U^2) = 4 x^2 / (1 + x^2)^(4/3) peaks at x = sqrt(3)
    x = np.linspace(0.1, 10.0, 100001)
    f = x * 20.0 / 1200.0
    peak = x[np.argmax(f * wind.davenport(f, 20.0))]
    assert peak == pytest.approx(math.sqrt(3.0), rel=1e-3)


def test_gusts_have_the_spectrum_variance_and_a_seed():
    u = 20.0
    g = wind.gusts("npd", u, 2000, 0.0005, 0.5, seed=4)
    var, _ = integrate.quad(lambda f: wind.npd(f, u), 0.0005, 0.5, limit=400)
    assert g.std() ** 2 == pytest.approx(var, rel=0.02)
    again = wind.gusts("npd", u, 2000, 0.0005, 0.5, seed=4)
    assert np.array_equal(g.phase, again.phase) and g.at(12.3) == again.at(12.3)
    with pytest.raises(CaseError, match="wind.spectrum"):
        wind.gusts("kaimal", u, 10, 0.001, 0.5, seed=1)


@pytest.mark.parametrize("spectrum", ["api", "npd", "davenport"])
def test_no_mean_wind_no_gusts(spectrum):
    # a case with wind.speed_mps 0 and a gust spectrum (a load case without wind) once
    # gave NaN gusts (the API peak frequency beta u / z is 0)
    from moorsim.physics.wind import gusts

    g = gusts(spectrum, 0.0, 50, 0.001, 0.5, seed=1)
    assert all(g.at(t) == 0.0 for t in np.linspace(0, 100, 11)) and g.std() == 0.0
