"""Periodic orbits by shooting: Hopf normal form (closed form) and the SPM 6 limit cycle."""

from __future__ import annotations

import numpy as np
import pytest

from moorsim import api
from moorsim.analysis.periodic import shoot
from moorsim.analysis.simulate import simulate


@pytest.mark.parametrize("mu", [0.01, 0.04, 0.09])
def test_hopf_normal_form_orbit(mu):
    # x' = mu x - y - x r^2, y' = x + mu y - y r^2: circle r = sqrt(mu), period 2 pi,
    # nontrivial Floquet multiplier exp(-4 pi mu)
    def rhs(t, x):
        r2 = x[0] ** 2 + x[1] ** 2
        return np.array([mu * x[0] - x[1] - x[0] * r2, x[0] + mu * x[1] - x[1] * r2])

    def jac(x):
        r2 = x[0] ** 2 + x[1] ** 2
        return np.array([[mu - r2 - 2 * x[0] ** 2, -1 - 2 * x[0] * x[1]],
                         [1 - 2 * x[0] * x[1], mu - r2 - 2 * x[1] ** 2]])

    orbit = shoot(rhs, jac, np.array([1.2 * np.sqrt(mu), 0.0]), 6.0, section=1)
    assert orbit.period == pytest.approx(2 * np.pi, rel=1e-8)
    assert np.hypot(*orbit.y0) == pytest.approx(np.sqrt(mu), rel=1e-8)
    mult = sorted(np.abs(orbit.multipliers))
    assert mult[0] == pytest.approx(np.exp(-4 * np.pi * mu), rel=1e-6)
    assert mult[1] == pytest.approx(1.0, abs=1e-7) and orbit.stable


@pytest.mark.slow
def test_spm6_limit_cycle_by_shooting_matches_the_long_simulation():
    loaded = api.load("bernitsas1986-spm6")
    system = loaded.system
    ds = simulate(system)
    assert ds.attrs["verdict"] == "limit cycle"
    start = np.array([float(ds[k][-1]) for k in system.state_names])
    orbit = shoot(system.rhs, system.jacobian, start, ds.attrs["limit_cycle_period_s"],
                  section=1, scales=system.state_scales())
    # measured: 3958.833 s by shooting, 3958.831 s from the simulation's last cycles
    assert orbit.period == pytest.approx(ds.attrs["limit_cycle_period_s"], rel=1e-4)
    assert orbit.amplitude(1) == pytest.approx(ds.attrs["limit_cycle_amplitude_y"], rel=1e-3)
    assert orbit.stable  # the paper: all trajectories converge to this cycle
    assert np.min(np.abs(orbit.multipliers - 1.0)) < 1e-6


def test_shoot_refuses_a_nan_derivative_instead_of_hanging():
    from moorsim.errors import ConvergenceError

    def rhs(t, y):
        return np.array([np.nan, y[0]])

    def jac(y):
        return np.zeros((2, 2))

    with pytest.raises(ConvergenceError, match="f\\(y0\\) finite"):
        shoot(rhs, jac, np.array([1.0, 0.0]), 6.0, section=1)
    with pytest.raises(ConvergenceError, match="period -1 must be > 0"):
        shoot(lambda t, y: -y, jac, np.array([1.0, 0.0]), -1.0, section=1)
