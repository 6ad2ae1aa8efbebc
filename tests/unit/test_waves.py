"""Wave spectra, dispersion and components (moorsim.physics.waves) against the
properties DNV-RP-C205 (2021) section 3.5 states for them, and the seed's determinism."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

from moorsim.errors import CaseError
from moorsim.physics import waves as wv

W = np.linspace(0.01, 8.0, 400001)


@pytest.mark.parametrize("gamma", [1.0, 2.2, 3.3, 5.0, 7.0])
def test_jonswap_peak_and_significant_height(gamma):
    # DNV-RP-C205 3.5.5.5: the peak at wp; the normalising factor 1 - 0.287 ln(gamma)
    # keeps Hs within about 1 % for 1 <= gamma <= 7 (measured: 0.12 % at gamma 3.3, 0.88 %
    # at gamma 7; the tolerance is the 1 % DNV states)
    s = wv.jonswap(W, 5.2, 10.0, gamma)
    assert W[np.argmax(s)] == pytest.approx(2 * math.pi / 10.0, abs=2e-4)
    assert 4 * math.sqrt(wv.moment(W, s)) == pytest.approx(5.2, rel=0.01)
    if gamma == 1.0:  # gamma = 1 is Pierson-Moskowitz
        assert np.allclose(s, wv.pierson_moskowitz(W, 5.2, 10.0))


def test_pierson_moskowitz_and_ochi_hubble_integrate_to_their_hs():
    assert 4 * math.sqrt(wv.moment(W, wv.pierson_moskowitz(W, 3.0, 8.0))) == pytest.approx(
        3.0, rel=1e-4)
    s = wv.ochi_hubble(W, 3.0, 14.0, 3.0, 4.0, 8.0, 1.5)
    assert 4 * math.sqrt(wv.moment(W, s)) == pytest.approx(5.0, rel=1e-4)  # sqrt(3^2+4^2)


def test_dnv_gamma_rule():
    # 5 for Tp/sqrt(Hs) <= 3.6, 1 for >= 5, exp(5.75 - 1.15 Tp/sqrt(Hs)) between
    assert wv.dnv_gamma(4.0, 7.0) == 5.0
    assert wv.dnv_gamma(4.0, 10.0) == 1.0
    assert wv.dnv_gamma(4.0, 8.6) == pytest.approx(math.exp(5.75 - 1.15 * 4.3))


def test_dispersion_relation_and_spreading():
    k = wv.wavenumber(np.array([0.3, 0.8, 2.0]), 50.0, 9.81)
    assert np.allclose(0.0 + np.array([0.3, 0.8, 2.0]) ** 2, 9.81 * k * np.tanh(k * 50.0),
                       rtol=1e-12)
    assert np.allclose(wv.wavenumber(np.array([1.0]), math.inf, 9.81), 1.0 / 9.81)
    th = np.linspace(-math.pi, math.pi, 200001)
    for s in (1.0, 4.0, 15.0):
        assert np.trapezoid(wv.spreading(th, 0.4, s), th) == pytest.approx(1.0, rel=1e-6)


def test_components_carry_the_spectrum_and_repeat_nowhere():
    spec = lambda x: wv.jonswap(x, 2.0, 8.0)  # noqa: E731
    for method in ("equal-area", "random"):
        c = wv.irregular(spec, 300, 0.2, 3.0, seed=7, method=method)
        fine = np.linspace(0.2, 3.0, 20001)
        assert c.hs() == pytest.approx(4 * math.sqrt(wv.moment(fine, spec(fine))), rel=0.02)
        assert np.unique(np.round(np.diff(np.sort(c.omega)), 9)).size > 250  # not a comb
    spread = wv.irregular(spec, 50, 0.2, 3.0, seed=7, direction=0.3, spreading_s=4.0,
                          n_directions=5)
    assert spread.size == 250 and np.mean(spread.direction) == pytest.approx(0.3, abs=1e-9)
    with pytest.raises(CaseError, match="discretisation"):
        wv.irregular(spec, 10, 0.2, 3.0, seed=1, method="comb")


def test_the_same_seed_gives_the_same_sea_in_another_process():
    code = ("import numpy as np; from moorsim.physics import waves as wv; "
            "c = wv.irregular(lambda x: wv.jonswap(x, 2.0, 8.0), 100, 0.2, 3.0, seed=11); "
            "print(repr(float(c.elevation(123.4, 5.0, -3.0)[0])))")
    here = wv.irregular(lambda x: wv.jonswap(x, 2.0, 8.0), 100, 0.2, 3.0, seed=11)
    there = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                           check=True).stdout.strip()
    assert float(there) == float(here.elevation(123.4, 5.0, -3.0)[0])
    other = wv.irregular(lambda x: wv.jonswap(x, 2.0, 8.0), 100, 0.2, 3.0, seed=12)
    assert not np.allclose(other.phase, here.phase)


def test_the_elevation_along_a_path_is_the_sum_of_its_components():
    # the compiled sum (vector cosines) against numpy's, a short-crested sea at moving
    # points over 3 hours: measured 4e-15 m
    from moorsim.physics.waves import irregular, jonswap

    w = irregular(lambda x: jonswap(x, 5.0, 9.0), 60, 0.3, 2.5, seed=3, direction=0.4,
                  spreading_s=5.0, n_directions=3, depth=80.0)
    rng = np.random.default_rng(0)
    t = np.sort(rng.uniform(0.0, 10800.0, 500))
    x, y = rng.uniform(-300, 300, 500), rng.uniform(-300, 300, 500)
    ref = np.array([np.cos(w.phase + w.wavenumber * (a * np.cos(w.direction)
                                                     + b * np.sin(w.direction))
                           - w.omega * s) @ w.amplitude
                    for s, a, b in zip(t, x, y, strict=True)])
    assert np.allclose(w.elevation_along(t, x, y), ref * w.ramp(t), rtol=0, atol=1e-11)


def test_equal_width_bands_are_van_oortmerssens_comb():
    # seed 003/004: 15 components in constant-width bands, 0.425-1.125 rad/s; the bands
    # [0.4, 1.15] have centres 0.425, 0.475, ..., 1.125 = 0.05 (8.5 + i): after
    # 2 pi / 0.05 = 125.66 s every component has turned by an odd multiple of pi (the
    # record changes sign), after 251.3 s it repeats
    spec = lambda x: wv.pierson_moskowitz(x, 2.6, 8.9 / 0.7718)  # noqa: E731
    c = wv.irregular(spec, 15, 0.4, 1.15, seed=3, method="equal-width")
    assert np.allclose(c.omega, 0.425 + 0.05 * np.arange(15), rtol=0, atol=1e-12)
    assert np.allclose(c.amplitude, np.sqrt(2 * spec(c.omega) * 0.05), rtol=1e-12)
    t, period = np.array([17.0]), 2 * math.pi / 0.05
    here = c.elevation(t, 0.0, 0.0)[0]
    assert abs(here) > 0.05  # measured 0.0848 m
    assert c.elevation(t + period, 0.0, 0.0)[0] == pytest.approx(-here, abs=1e-9)
    assert c.elevation(t + 2 * period, 0.0, 0.0)[0] == pytest.approx(here, abs=1e-9)
