"""Unit checks of the force laws: hawser, monomials, complex-step helpers."""

from __future__ import annotations

import numpy as np
import pytest

from moorsim.errors import CaseError
from moorsim.model import Monomial, PowerLawHawser, TabulatedHawser, parse_key
from moorsim.physics import hawser as law
from moorsim.physics.csafe import cabs, catan2, periodic_interp


def test_power_law_and_slack():
    h = PowerLawHawser(50.0, 1e6, 9.78, 1.93)
    assert law.tension(h, 49.0) == 0.0
    assert law.tension(h, 50.0) == 0.0
    assert law.tension(h, 51.0) == pytest.approx(1e6 * 9.78 * 0.02**1.93)
    t = np.array([1e3, 5e4, 2e5])
    eps = law.strain_at_tension(h, t)
    assert np.allclose(law.tension(h, 50.0 * (1 + eps)), t, rtol=1e-12)


def test_table_law_interpolates_and_inverts():
    h = TabulatedHawser(100.0, (0.0, 0.05, 0.1, 0.2), (0.0, 1e5, 3e5, 8e5), 1e6)
    assert law.tension(h, 95.0) == 0.0
    assert law.tension(h, 110.0) == pytest.approx(3e5)
    assert law.tension(h, 130.0) > 8e5  # continues with its end slope
    eps = law.strain_at_tension(h, 2e5)
    assert law.tension(h, 100 * (1 + eps)) == pytest.approx(2e5, rel=1e-3)
    # complex step gives the slope of the curve
    z = law.tension(h, 112.0 + 1e-30j)
    fd = (law.tension(h, 112.001) - law.tension(h, 111.999)) / 0.002
    assert z.imag / 1e-30 == pytest.approx(fd, rel=1e-5)


@pytest.mark.parametrize("key,powers,factorial", [
    ("vvr", (0, 2, 1, 0, 0, 0, 0), 2.0), ("vvv", (0, 3, 0, 0, 0, 0, 0), 6.0),
    ("u|u|", (1, 0, 0, 0, 1, 0, 0), 1.0), ("0", (0,) * 7, 1.0), ("vrd", (0, 1, 1, 1, 0, 0, 0), 1.0),
])
def test_monomial_keys(key, powers, factorial):
    assert parse_key(key, "f") == powers
    assert Monomial(powers, 1.0).factorial == factorial
    assert Monomial(powers, 1.0).key == (key if key != "0" else "0")


def test_bad_monomial_key():
    with pytest.raises(CaseError, match="monomial key 'vx' is not valid"):
        parse_key("vx", "hull.Y")


def test_complex_step_helpers():
    h = 1e-30
    assert cabs(-2.0 + 1j * h).imag / h == -1.0
    z = catan2(1.0 + 1j * h, 2.0)
    assert z.imag / h == pytest.approx(2.0 / 5.0)
    table = ([0.0, np.pi], [1.0, 3.0])
    v = periodic_interp(np.pi / 2 + 1j * h, *table)
    assert v.real == pytest.approx(2.0) and v.imag / h == pytest.approx(2 / np.pi)
    assert periodic_interp(3 * np.pi / 2, *table) == pytest.approx(2.0)  # wraps around
