"""Six-DOF statics with hydrostatic stiffness."""

from __future__ import annotations

import numpy as np
import pytest

from moorsim import CaseError, api
from moorsim.lines.statics6 import mooring_load6, rotation, solve_statics6
from moorsim.lines.system import solve_statics


@pytest.fixture(scope="module")
def spread():
    mooring = api.load("spread3-chain-200m").case
    return mooring


def test_rotation_is_proper():
    r = rotation(0.1, -0.2, 0.7)
    assert np.allclose(r @ r.T, np.eye(3)) and np.linalg.det(r) == pytest.approx(1.0)
    assert np.allclose(rotation(0, 0, 0.3)[:2, :2], [[np.cos(0.3), -np.sin(0.3)],
                                                      [np.sin(0.3), np.cos(0.3)]])


def test_equilibrium_balances_loads_and_sinks_by_the_vertical_pull(spread):
    c = np.diag([0.0, 0.0, 1025 * 9.80665 * 5000, 2e9, 5e10, 0.0])
    fx, fy, mz = spread.steady_load
    ext = np.array([fx, fy, 0.0, 0.0, 0.0, mz])
    res = solve_statics6(spread.mooring, c, ext)
    total = res.mooring_load + ext - c @ res.q
    assert np.abs(total[:3]).max() < 1e-3 and np.abs(total[3:]).max() < 1.0
    assert res.q[2] == pytest.approx(res.mooring_load[2] / c[2, 2], rel=1e-9)
    assert res.q[2] < 0  # the lines pull the hull down


def test_stiff_hydrostatics_recover_the_horizontal_solution(spread):
    c = np.diag([0.0, 0.0, 1e16, 1e18, 1e18, 0.0])
    fx, fy, mz = spread.steady_load
    ext = np.array([fx, fy, 0.0, 0.0, 0.0, mz])
    six = solve_statics6(spread.mooring, c, ext)
    three = solve_statics(spread.mooring, spread.steady_load)
    assert np.allclose(six.q[[0, 1, 5]], three.q, atol=1e-7)
    assert np.abs(six.q[2:5]).max() < 1e-9


def test_6dof_load_is_the_3dof_load_when_level(spread):
    from moorsim.lines.system import line_loads

    q = np.array([1.0, -2.0, 0.0, 0.0, 0.0, 0.05])
    six = mooring_load6(spread.mooring, q)
    three = line_loads(spread.mooring, q[[0, 1, 5]]).total
    assert np.allclose(six[[0, 1, 5]], three, rtol=1e-12, atol=1e-6)


def test_bad_hydrostatics(spread):
    with pytest.raises(CaseError, match="must be 6x6"):
        solve_statics6(spread.mooring, np.eye(3))
    with pytest.raises(CaseError, match="C33, C44 and C55 must be > 0"):
        solve_statics6(spread.mooring, np.zeros((6, 6)))


def test_multisegment_line_equilibrium():
    # The buoyed two-segment line of Wang et al. (2007) on a 289 m tanker: plausible
    # hydrostatics (A_wp 12500 m^2, V 2e5 m^3, GM_T 5 m, GM_L 400 m). Newton converges;
    # the vertical pull of the line sinks and trims the hull a little, so the surge offset
    # is near the 3-DOF one (5.62 m) but not equal to it; with stiff hydrostatics it is.
    mooring = api.load("wang2007-spm-buoy-line").case
    rg = 1025 * 9.80665
    c = np.diag([0.0, 0.0, rg * 12500, rg * 2e5 * 5, rg * 2e5 * 400, 0.0])
    fx, fy, mz = mooring.steady_load
    ext = np.array([fx, fy, 0.0, 0.0, 0.0, mz])
    res = solve_statics6(mooring.mooring, c, ext)
    total = res.mooring_load + ext - c @ res.q
    assert np.abs(total[:3]).max() < 1e-3 and np.abs(total[3:]).max() < 1.0
    three = solve_statics(mooring.mooring, mooring.steady_load)
    assert res.q[2] < 0 and res.q[0] == pytest.approx(three.q[0], abs=0.05)
    stiff = solve_statics6(mooring.mooring, np.diag([0.0, 0.0, 1e16, 1e18, 1e18, 0.0]), ext)
    assert np.allclose(stiff.q[[0, 1, 5]], three.q, atol=1e-7)
