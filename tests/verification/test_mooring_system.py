"""Spread and turret moorings: analytic stiffness, equilibria, physical checks."""

from __future__ import annotations

import numpy as np
import pytest

from moorsim import CaseError
from moorsim.lines.linetypes import line_type
from moorsim.lines.system import MooringLine, MooringSystem, line_loads, solve_statics
from moorsim.model.lines import Turret

CHAIN = line_type("chain", 0.12)


def _spread(n=3, radius=800.0, offset=(40.0, 15.0)):
    lines = []
    for i in range(n):
        a = 2 * np.pi * i / n
        lines.append(MooringLine(f"S{i + 1}", CHAIN, 850.0, (radius * np.cos(a),
                                 radius * np.sin(a), -200.0),
                                 (offset[0] * np.cos(a), offset[1] * np.sin(a), -10.0)))
    return MooringSystem(200.0, tuple(lines))


def _turret(locked):
    lines = []
    for i, deg in enumerate((45.0, 135.0, 225.0, 315.0)):
        a = np.radians(deg)
        lines.append(MooringLine(f"T{i + 1}", CHAIN, 850.0, (100 + 800 * np.cos(a),
                                 800 * np.sin(a), -200.0), (7 * np.cos(a), 7 * np.sin(a), -10.0)))
    return MooringSystem(200.0, tuple(lines), Turret((100.0, 0.0), locked=locked))


@pytest.mark.parametrize("ms", [_spread(), _turret(True), _turret(False)],
                         ids=["spread", "locked turret", "free turret"])
def test_analytic_jacobian_matches_finite_differences(ms):
    n = ms.n_dof
    q = np.array([3.0, -2.0, 0.07, -0.05][:n])
    fd = np.zeros((n, n))
    for k in range(n):
        h = np.zeros(n)
        h[k] = 1e-6
        fd[:, k] = (line_loads(ms, q + h).total - line_loads(ms, q - h).total) / 2e-6
    jac = line_loads(ms, q).jacobian
    assert np.allclose(jac, fd, rtol=1e-6, atol=1e-7 * np.abs(fd).max())


def test_loads_are_the_sum_of_catenary_forces_and_moments():
    ms = _turret(True)
    q = np.array([3.0, -2.0, 0.3])
    loads = line_loads(ms, q)
    arms = loads.fairleads[:, :2] - q[:2]  # a locked turret is rigid with the hull
    moment = np.sum(arms[:, 0] * loads.forces[:, 1] - arms[:, 1] * loads.forces[:, 0])
    assert loads.total[2] == pytest.approx(moment, rel=1e-12)
    assert loads.total[0] == pytest.approx(loads.forces[:, 0].sum(), rel=1e-12)


def test_symmetric_spread_stays_centred_and_has_symmetric_stiffness():
    ms = _spread(n=4, offset=(30.0, 30.0))
    res = solve_statics(ms)
    assert np.abs(res.q).max() < 1e-9
    k = res.stiffness
    assert k[0, 0] == pytest.approx(k[1, 1], rel=1e-10)
    assert np.allclose(k, k.T, rtol=1e-8, atol=1e-6 * np.abs(k).max())
    assert np.all(np.linalg.eigvalsh(0.5 * (k + k.T)) > 0)


def test_spread_equilibrium_balances_the_load():
    ms = _spread()
    load = (2e5, 3e4, 1e6)
    res = solve_statics(ms, load)
    assert np.allclose(res.loads.total + np.array(load), 0.0, atol=1e-3)
    round_ms = _spread(offset=(20.0, 20.0))  # symmetric hull, no moment: drifts with load
    drift = solve_statics(round_ms, (2e5, 3e4, 0.0))
    assert drift.q[0] > 0 and drift.q[1] > 0 and abs(drift.q[2]) < 1e-3


def test_free_turret_weathervanes_into_the_load():
    ms = _turret(False)
    load = (2e5, 3e4, 0.0)
    res = solve_statics(ms, load)  # starts weathervaned
    assert np.abs(res.loads.total + np.r_[load, 0.0]).max() < 1e-2
    heading_of_turret = res.q[2]  # the turret (ahead of the CG) points into the load
    into = np.arctan2(-load[1], -load[0])
    assert np.angle(np.exp(1j * (heading_of_turret - into))) == pytest.approx(0.0, abs=1e-9)
    assert np.all(np.linalg.eigvals(res.stiffness).real > -1e-6)  # stable


def test_bad_mooring_input():
    with pytest.raises(CaseError, match="line 'bad': length = -3"):
        MooringSystem(200.0, (MooringLine("bad", CHAIN, -3.0, (0, 0, -200), (0, 0, 0)),))
    with pytest.raises(CaseError, match="anchor z = -250.0 m is below the seabed"):
        MooringSystem(200.0, (MooringLine("deep", CHAIN, 300.0, (0, 0, -250), (0, 0, 0)),))
    with pytest.raises(CaseError, match=r"line 'short': too short: the anchor is 500.00 m"):
        MooringSystem(200.0, (MooringLine("short", CHAIN, 450.0, (500, 0, -200), (0, 0, -200)),))
    with pytest.raises(CaseError, match="depth = 0.0 m must be > 0"):
        MooringSystem(0.0, ())


def test_line_types_from_diameter():
    # DNV-OS-E302 R4 studless chain MBL 0.0274 d^2 (44 - 0.08 d) kN, d in mm
    c = line_type("chain", 0.12, grade="R4")
    assert c.mbl == pytest.approx(0.0274 * 120**2 * (44 - 0.08 * 120) * 1e3)
    assert c.mass_per_m == pytest.approx(19.9e3 * 0.12**2)
    assert c.d_vol == pytest.approx(0.216)
    # in water a steel chain keeps 87 % of its weight (1 - 1025/7850)
    assert c.weight_in_water(1025.0) / (c.mass_per_m * 9.80665) == pytest.approx(
        1 - 1025 / 7850, rel=1e-3)
    nylon = line_type("nylon", 0.2)
    assert 0 < nylon.weight_in_water() < 0.2 * nylon.mass_per_m * 9.81  # barely sinks
    assert line_type("polypropylene", 0.1).weight_in_water() < 0  # floats
    with pytest.raises(CaseError, match="material 'steelish' unknown"):
        line_type("steelish", 0.1)
    with pytest.raises(CaseError, match="chain grade 'R9' unknown"):
        line_type("chain", 0.1, grade="R9")
