"""Moored-vessel time simulation: linear period, energy, and the line-drag switch."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.signal import find_peaks

from moorsim import CaseError, api
from moorsim.lines.system import solve_statics
from moorsim.model.hull import HullInertia
from moorsim.model.moored import MooredCase
from moorsim.numerics.integrate import integrate
from moorsim.physics.hull_damping import LinearDamping
from moorsim.system.moored import MooredSystem

HULL = HullInertia(5.125e6, 5e9, 5e5, 3e6, 1e9)


def _system(mooring, drag: bool = False) -> MooredSystem:
    """The moored vessel: HULL on the case's lines under its steady load, linear damping."""
    damping = LinearDamping(HULL.damping_surge_Nspm, HULL.damping_sway_Nspm,
                            HULL.damping_yaw_Nmsprad)
    return MooredSystem(MooredCase(mooring.name, HULL, mooring.mooring, damping,
                                   steady_load=mooring.steady_load, line_drag=drag))


def _simulate(system: MooredSystem, y0, t_end: float, dt: float, rtol: float = 1e-8):
    """(times, states (n, 6)) on the grid 0, dt, ..., t_end [s]; state (x, y, psi, u, v, r)
    with body-axis velocities (still water: through the water = over ground)."""
    grid = np.arange(0.0, t_end + 0.5 * dt, dt)
    grid = grid[grid <= t_end]
    sol = integrate(system.rhs, (0.0, grid[-1]), y0, "DOP853", t_eval=grid, rtol=rtol,
                    atol=rtol * system.state_scales())
    assert sol.status == 0 and sol.finite, sol.message
    return sol.t, sol.y


@pytest.fixture(scope="module")
def spread():
    mooring = api.load("spread3-chain-200m").case
    return mooring, solve_statics(mooring.mooring, mooring.steady_load)


def test_small_surge_oscillation_has_the_linear_period(spread):
    mooring, eq = spread
    y0 = np.concatenate([eq.q + [0.2, 0.0, 0.0], np.zeros(3)])  # at rest: no conversion
    t, y = _simulate(_system(mooring), y0, 2000.0, 0.5)
    peaks, _ = find_peaks(y[:, 0])
    period = np.diff(t[peaks]).mean()
    linear = 2 * np.pi * np.sqrt(HULL.mass()[0, 0] / eq.stiffness[0, 0])  # 103.3 s
    assert period == pytest.approx(linear, rel=3e-3)


def test_no_damping_keeps_the_amplitude_and_drag_removes_it(spread):
    mooring, eq = spread
    y0 = np.concatenate([eq.q + [5.0, 0.0, 0.0], np.zeros(3)])
    _, free = _simulate(_system(mooring), y0, 1200.0, 2.0)
    _, dragged = _simulate(_system(mooring, drag=True), y0, 1200.0, 2.0)
    late = slice(-100, None)
    assert np.abs(free[late, 0] - eq.q[0]).max() == pytest.approx(5.0, rel=0.01)
    assert np.abs(dragged[late, 0] - eq.q[0]).max() < 0.6 * 5.0  # measured: 2.47 m


def test_equilibrium_is_at_rest(spread):
    mooring, eq = spread
    f = _system(mooring, drag=True).rhs
    assert np.abs(f(0.0, np.concatenate([eq.q, np.zeros(3)]))).max() < 1e-9


def test_free_turret_is_not_simulated():
    # a free turret has its own dynamics, but only with turret.inertia_kgm2: without it
    # a system with a hull is refused
    from moorsim.io import casefile

    raw = casefile.read_raw("turret4-chain-200m")
    del raw["turret"]["inertia_kgm2"]
    with pytest.raises(CaseError, match="free turret needs turret.inertia_kgm2"):
        api.load("turret4-chain-200m", raw=raw)
