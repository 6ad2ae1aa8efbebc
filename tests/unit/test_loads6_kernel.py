"""The compiled 6-DOF line loads of a vessel in waves against the reference
:func:`moorsim.lines.statics6.mooring_load6` (the IEA-15 semi's three catenaries)."""

from __future__ import annotations

import numpy as np
import pytest

from moorsim import api
from moorsim.errors import CaseError
from moorsim.lines.statics6 import _mooring_load6_reference, mooring_load6
from moorsim.system.terms.moorings import CatenaryLines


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
        got = semi.terms.find(CatenaryLines).earth(q)  # the compiled load6 first
        ref = _mooring_load6_reference(semi.case.mooring, q)
        assert np.all(np.abs(got - ref) <= 1e-10 * np.maximum(np.abs(ref), 1e3))


def test_a_fairlead_below_the_seabed_is_named_by_the_reference(semi):
    with pytest.raises(CaseError, match="below the seabed"):
        semi.terms.find(CatenaryLines).earth(np.array([0.0, 0.0, -300.0, 0.0, 0.0, 0.0]))


def test_fairlead_tensions_are_the_lines_pull(semi):
    # the tensions of fairlead_tensions6 at many states at once: each line's tension is
    # the magnitude of the force it puts on the body, so the lines' forces, rebuilt from
    # the tensions along each line's direction at the fairlead, sum to mooring_load6's
    # force -- checked through the vertical: sum_i VF_i = -Fz, VF_i = sqrt(T_i^2 - HF_i^2),
    # HF_i from the horizontal balance of each line alone. Measured 1e-12 relative.
    from moorsim.lines.statics6 import fairlead_tensions6, rotation
    from moorsim.physics.catenary import catenary

    ms = semi.case.mooring
    a = ms.arrays()
    rng = np.random.default_rng(1)
    qs = np.stack([rng.uniform(-20, 20, 25), rng.uniform(-20, 20, 25),
                   rng.uniform(-1, 1, 25), rng.uniform(-0.05, 0.05, 25),
                   rng.uniform(-0.05, 0.05, 25), rng.uniform(-3, 3, 25)])
    ten = fairlead_tensions6(ms, qs)
    assert ten.shape == (len(ms.lines), 25)
    for k in range(25):
        pos = qs[:3, k] + a["fair"] @ rotation(*qs[3:, k]).T
        xf = np.hypot(*(pos[:, :2] - a["anchor"][:, :2]).T)
        cat = catenary(xf, pos[:, 2] - a["anchor"][:, 2], a["L"], a["ea"], a["w"], a["cb"])
        vf = np.sqrt(ten[:, k] ** 2 - cat.HF ** 2)
        fz = mooring_load6(ms, qs[:, k])[2]
        assert vf.sum() == pytest.approx(-fz, rel=1e-9)


def test_a_vessel_run_on_lines_writes_their_tensions():
    from moorsim.analysis.simulate import simulate

    system = api.load("iea15-semi-jonswap").system
    ds = simulate(system, t_end_s=120.0, output_step_s=0.5)
    assert ds.fairlead_tension.dims == ("line", "time")
    assert list(ds.line.values) == ["L1", "L2", "L3"]
    assert np.allclose(ds.tension.values, ds.fairlead_tension.values.max(axis=0))
    assert "tension_L1" in ds.statistics.channel.values


def test_compiled_tensions_equal_the_vectorised_reference(semi):
    # the warm-started compiled tensions along a path of 200 states against the
    # vectorised catenary: measured 3e-13 relative
    from moorsim.lines.statics6 import _tensions_reference, fairlead_tensions6

    rng = np.random.default_rng(2)
    path = np.cumsum(rng.normal(0, 0.3, (6, 200)) * np.array([[1, 1, 0.1, 0.002, 0.002,
                                                                 0.01]]).T, axis=1)
    got = fairlead_tensions6(semi.case.mooring, path)
    ref = _tensions_reference(semi.case.mooring, path)
    assert np.allclose(got, ref, rtol=1e-9, atol=0.0)
