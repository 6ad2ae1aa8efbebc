"""Each region of the FPSO chart confirmed by a simulation at a point inside it."""

from __future__ import annotations

import numpy as np
import pytest

from moorsim.analysis.regions import classify_point
from moorsim.analysis.verdict import _cycle_stats
from moorsim.system.garzarios1997 import fpso_case
from moorsim.system.turret import TurretSystem, simulate_turret

pytestmark = pytest.mark.slow


def _start(system, offset_y=5.0, heading=0.02):
    a = system.equilibrium([0.0, 0.0, 0.0, 0.0])
    return a, a + np.array([0.0, offset_y, heading, 0.0, 0.0, 0.0, 0.0, 0.0])


def test_region_I_returns_to_A():
    assert classify_point(400.0, 1.0, 0.40)[0] == "I"
    system = TurretSystem(fpso_case(400.0, 1.0, 0.40))
    a, y0 = _start(system)
    _, y = simulate_turret(system, y0, 150_000.0)
    assert abs(y[-1, 1] - a[1]) < 0.05 * abs(y0[1] - a[1])
    assert abs(y[-1, 2] - a[2]) < 0.05 * abs(y0[2] - a[2])


def test_region_II_settles_at_B_or_its_mirror():
    label, heading_b = classify_point(600.0, 1.0, 0.33)
    assert label == "II"
    system = TurretSystem(fpso_case(600.0, 1.0, 0.33))
    _, y0 = _start(system, offset_y=0.5, heading=0.002)
    _, y = simulate_turret(system, y0, 200_000.0)
    assert abs(abs(y[-1, 2]) - abs(heading_b)) < 0.05 * abs(heading_b)
    assert np.max(np.abs(y[-400:, 6])) < 1e-7  # at rest: no yaw rate left


def test_region_III_grows_into_a_limit_cycle_about_A():
    assert classify_point(1000.0, 1.0, 0.40)[0] == "III"
    system = TurretSystem(fpso_case(1000.0, 1.0, 0.40))
    a, y0 = _start(system, offset_y=0.5, heading=0.001)
    t, y = simulate_turret(system, y0, 400_000.0, n_out=8000)
    tail = t > 250_000.0
    stats = _cycle_stats(t[tail], {"y": y[tail, 1]}, "y")
    assert stats is not None
    _, periods, amps = stats
    assert np.ptp(periods[-3:]) / periods[-3:].mean() < 0.02  # steady period
    assert abs(amps[-1] / amps[-3] - 1.0) < 0.02  # steady amplitude
    assert amps[-1] > 10 * abs(y0[1] - a[1])  # grew from the small start
    assert abs(np.mean(y[tail, 1]) - a[1]) < 0.2 * amps[-1]  # centred on A (y symmetric)
