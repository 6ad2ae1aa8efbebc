"""Quasi-static line drag: closed form for a straight line, scaling and direction."""

from __future__ import annotations

import numpy as np
import pytest

from moorsim.lines.drag import line_drag


def test_straight_line_moving_sideways_matches_closed_form():
    # a straight line from (0,0,0) to (0,0,L) moving sideways: v(s) = V s/L, normal drag
    # rho/2 d Cd (V s/L)^2 integrates to rho/2 d Cd V^2 L/3
    L, V, d, cd = 100.0, 1.5, 0.2, 1.2
    pts = np.column_stack([np.zeros(2001), np.zeros(2001), np.linspace(0, L, 2001)])
    f = line_drag(pts, 0.0, (V, 0.0, 0.0), d, cd)
    assert f[0] == pytest.approx(-0.5 * 1025 * d * cd * V**2 * L / 3, rel=1e-6)
    assert abs(f[1]) < 1e-9 and abs(f[2]) < 1e-9


def test_tangential_drag_and_seabed_part():
    L, V, d = 100.0, 2.0, 0.1
    pts = np.column_stack([np.linspace(0, L, 1001), np.zeros(1001), np.zeros(1001)])
    axial = line_drag(pts, 0.0, (V, 0.0, 0.0), d, 1.2, cd_t=0.05)
    assert axial[0] == pytest.approx(-0.5 * 1025 * d * np.pi * 0.05 * V**2 * L / 3, rel=1e-5)
    # only the last 40 m hang: the same velocity profile over 40 m
    part = line_drag(pts, 60.0, (V, 0.0, 0.0), d, 1.2, cd_t=0.05)
    assert part[0] == pytest.approx(axial[0] * 0.4, rel=1e-3)


def test_drag_opposes_motion_and_scales_with_velocity_squared():
    pts = np.column_stack([np.linspace(0, 300, 301), np.zeros(301),
                           -200 + 200 * (np.linspace(0, 1, 301) ** 2)])
    f1 = line_drag(pts, 50.0, (0.0, 1.0, 0.0), 0.15, 1.3, 0.05)
    f2 = line_drag(pts, 50.0, (0.0, 2.0, 0.0), 0.15, 1.3, 0.05)
    assert f1[1] < 0 and np.allclose(f2, 4 * f1)
    assert np.allclose(line_drag(pts, 50.0, (0.0, 0.0, 0.0), 0.15, 1.3), 0.0)


def test_system_drag_damps_vessel_motion():
    from moorsim import api
    from moorsim.lines.drag import system_drag
    from moorsim.lines.system import line_loads

    mooring = api.load("spread3-chain-200m").case
    q = np.zeros(3)
    loads = line_loads(mooring.mooring, q)
    surge = system_drag(mooring.mooring, loads, q, (1.0, 0.0, 0.0))
    assert surge[0] < 0  # opposes the motion
    assert np.allclose(system_drag(mooring.mooring, loads, q, (2.0, 0.0, 0.0)), 4 * surge)
    yaw = system_drag(mooring.mooring, loads, q, (0.0, 0.0, 0.01))
    assert yaw[2] < 0
    # moving with the current: no relative velocity, no drag
    assert np.allclose(system_drag(mooring.mooring, loads, q, (0.5, 0.2, 0.0), (0.5, 0.2)), 0)


def test_six_dof_line_drag_dissipates_and_agrees_with_the_planar_model():
    # the IEA-15 semi's three catenary lines: in pure surge (no rotation) every fairlead
    # moves with the body, as in the planar model of system_drag, so the two agree
    # (measured 2e-16 relative; not exactly 0 through the shape's sampling); a
    # rotation adds each fairlead's own velocity, and the drag always takes power out
    from moorsim import api
    from moorsim.lines.drag import line_drag6

    ms = api.load("iea15-semi-decay").system.case.mooring
    q = np.zeros(6)
    surge = line_drag6(ms, q, np.array([1.0, 0, 0, 0, 0, 0]))
    assert surge[0] < 0 and abs(surge[1]) < 1e-6 * abs(surge[0])
    assert np.allclose(line_drag6(ms, q, np.array([2.0, 0, 0, 0, 0, 0])), 4 * surge)
    rng = np.random.default_rng(3)
    for _ in range(20):  # F . v + M . omega < 0 for any motion (earth axes, psi = 0)
        nu = rng.normal(size=6) * np.array([1, 1, 0.3, 0.02, 0.02, 0.02])
        f = line_drag6(ms, q, nu)
        assert f[:3] @ nu[:3] + f[3:] @ nu[3:] < 0
    assert np.allclose(line_drag6(ms, q, np.zeros(6)), 0.0)


def test_line_drag_damps_the_semi_in_the_time_domain():
    # the decay from 8 m of surge: the lines' drag adds damping to the slow surge (the
    # reference right-hand side, about 15 s); measured the largest |x| over 200-300 s
    # 8.294 m without, 7.886 m with (x 0.951)
    from moorsim import api
    from moorsim.analysis.simulate import simulate

    system = api.load("iea15-semi-decay", ["simulation.t_end_s=300"]).system
    start = api.parse_initial("from_equilibrium=1,dx_m=8")
    plain = simulate(system, initial=start)
    dragged = simulate(system.with_line_drag(), initial=start)
    late = plain.time.values >= 200.0
    a_plain = np.abs(plain.x.values[late]).max()
    a_drag = np.abs(dragged.x.values[late]).max()
    assert a_drag / a_plain == pytest.approx(0.951, abs=0.02)
