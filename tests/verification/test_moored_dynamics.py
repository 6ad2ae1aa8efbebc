"""Moored-vessel time simulation: linear period, energy, and the line-drag switch."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.signal import find_peaks

from moorsim import Unsupported, api
from moorsim.lines.dynamics import HullInertia, moored_rhs, simulate_moored
from moorsim.lines.system import solve_statics

HULL = HullInertia(5.125e6, 5e9, 5e5, 3e6, 1e9)


@pytest.fixture(scope="module")
def spread():
    mooring, _ = api.load_mooring("spread3-chain-200m")
    return mooring, solve_statics(mooring.system, mooring.load)


def test_small_surge_oscillation_has_the_linear_period(spread):
    mooring, eq = spread
    y0 = np.concatenate([eq.q + [0.2, 0.0, 0.0], np.zeros(3)])
    t, y = simulate_moored(mooring.system, HULL, mooring.load, y0, 2000.0, 0.5)
    peaks, _ = find_peaks(y[:, 0])
    period = np.diff(t[peaks]).mean()
    linear = 2 * np.pi * np.sqrt(HULL.mass()[0, 0] / eq.stiffness[0, 0])  # 103.3 s
    assert period == pytest.approx(linear, rel=3e-3)


def test_no_damping_keeps_the_amplitude_and_drag_removes_it(spread):
    mooring, eq = spread
    y0 = np.concatenate([eq.q + [5.0, 0.0, 0.0], np.zeros(3)])
    _, free = simulate_moored(mooring.system, HULL, mooring.load, y0, 1200.0, 2.0)
    _, dragged = simulate_moored(mooring.system, HULL, mooring.load, y0, 1200.0, 2.0, drag=True)
    late = slice(-100, None)
    assert np.abs(free[late, 0] - eq.q[0]).max() == pytest.approx(5.0, rel=0.01)
    assert np.abs(dragged[late, 0] - eq.q[0]).max() < 0.6 * 5.0  # measured: 2.47 m


def test_equilibrium_is_at_rest(spread):
    mooring, eq = spread
    f = moored_rhs(mooring.system, HULL, mooring.load, drag=True)
    assert np.abs(f(0.0, np.concatenate([eq.q, np.zeros(3)]))).max() < 1e-9


def test_free_turret_is_not_simulated():
    mooring, _ = api.load_mooring("turret4-chain-200m")
    with pytest.raises(Unsupported, match="free turret"):
        moored_rhs(mooring.system, HULL, mooring.load, drag=False)
