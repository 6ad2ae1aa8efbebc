"""The compiled 6-DOF line loads of a vessel in waves against the reference
:func:`moorsim.lines.statics6.mooring_load6` (the IEA-15 semi's three catenaries)."""

from __future__ import annotations

import numpy as np
import pytest

from moorsim import api
from moorsim.errors import CaseError
from moorsim.lines.statics6 import mooring_load6


@pytest.fixture(scope="module")
def semi():
    return api.load("iea15-semi-decay").system


def test_compiled_loads_equal_the_reference(semi):
    # 200 random states: offsets to 30 m, heave to 2 m, roll/pitch to 0.1 rad, any
    # heading. Measured: 5.3e-13 relative (to the larger of |F| and 1 kN).
    rng = np.random.default_rng(0)
    for _ in range(200):
        q = np.array([rng.uniform(-30, 30), rng.uniform(-30, 30), rng.uniform(-2, 2),
                      rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-3, 3)])
        got, ref = semi._lines6(q), mooring_load6(semi.case.mooring, q)
        assert np.all(np.abs(got - ref) <= 1e-10 * np.maximum(np.abs(ref), 1e3))


def test_a_fairlead_below_the_seabed_is_named_by_the_reference(semi):
    with pytest.raises(CaseError, match="below the seabed"):
        semi._lines6(np.array([0.0, 0.0, -300.0, 0.0, 0.0, 0.0]))
