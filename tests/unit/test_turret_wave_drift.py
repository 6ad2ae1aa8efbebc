"""Mean wave drift and wave drift damping among the slow-motion loads of a turret case
(``waves:`` and ``hydro:`` of ``garzarios1997-fpso``, :mod:`moorsim.physics.slow_drift`):
the force against a direct numerical integral of the drift table, its symmetries, its
Hs^2 scaling, the calm-water case unchanged, the exact Jacobian with the drift, and bad
input."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest
from scipy.integrate import quad

from moorsim import api
from moorsim.analysis.stability import stability
from moorsim.errors import CaseError
from moorsim.hydro.database import read_database
from moorsim.hydro.transfer import drift_table
from moorsim.io import casefile
from moorsim.io.turret_waves import database_path
from moorsim.physics.waves import jonswap

CASE = "garzarios1997-fpso"
SEA = {"waves.hs_m": 3.0, "waves.tp_s": 9.0, "waves.direction_deg": 150.0}


@pytest.fixture(scope="module")
def calm():
    return api.load(CASE)


@pytest.fixture(scope="module")
def table(calm):
    return drift_table(read_database(database_path(calm.spec, CASE)))


def _direct(table, hs, tp, b):
    """2 int S(omega) D(omega, b) domega by adaptive quadrature, D linear in frequency
    (as tabulated) at a tabulated heading b [rad]; (X, Y, N)."""
    j = int(np.argmin(np.abs((table.heading - b + np.pi) % (2 * np.pi) - np.pi)))
    out = []
    for d in (0, 1, 5):
        def f(w, d=d):
            return 2.0 * jonswap(w, hs, tp, 3.3) * np.interp(w, table.omega,
                                                           table.values[:, j, d])

        out.append(quad(f, table.omega[0], table.omega[-1], points=table.omega[1:-1],
                        limit=400, epsabs=0.0, epsrel=1e-10)[0])
    return np.array(out)


@pytest.mark.parametrize("rel_deg", [180.0, 150.0, -120.0, 90.0, 30.0])
def test_drift_at_a_tabulated_heading_is_the_integral_of_the_table(calm, table, rel_deg):
    # predicted (no fit): the 400-node trapezoid sum against scipy's adaptive quad of the
    # same piecewise-linear table; measured within 2e-5 of the largest component
    system = calm.system.with_params(SEA)
    pv = system.params()
    psi = math.radians(150.0 - rel_deg)
    got = np.array(system._wave_drift(psi, 0.0, 0.0, pv))
    want = _direct(table, 3.0, 9.0, math.radians(rel_deg))
    scale = np.array([1.0, 1.0, 1.0 / calm.case.length_m])
    assert np.allclose(got * scale, want * scale, rtol=0, atol=1e-4 * np.abs(want * scale).max())


def test_head_and_following_seas_give_no_sway_or_yaw_on_the_symmetric_hull(calm):
    system = calm.system.with_params(SEA)
    pv, length = system.params(), calm.case.length_m
    for psi in (math.radians(150.0 - 180.0), math.radians(150.0)):  # b = 180 and 0 deg
        fx, fy, mz = system._wave_drift(psi, 0.0, 0.0, pv)
        # the panel solve's asymmetric noise only (measured |Y| < 5e-4 |X|)
        assert abs(fy) < 1e-3 * abs(fx) and abs(mz) < 1e-3 * abs(fx) * length
    # mirror symmetry of the table (mirrored by the loader): X even, Y and N odd in b,
    # but for the solve's small Y and N at 0 and 180 deg, which the Fourier series carries
    # (measured 3e-6 relative off odd)
    a = np.array(system._wave_drift(math.radians(150.0 - 40.0), 0.0, 0.0, pv))
    b = np.array(system._wave_drift(math.radians(150.0 + 40.0), 0.0, 0.0, pv))
    assert np.allclose(a * [1, -1, -1], b, rtol=2e-5, atol=0)


def test_head_seas_push_the_fpso_aft_and_the_equilibrium_stays_aligned(calm):
    st = stability(calm.system.with_params({"waves.hs_m": 3.0}))
    st0 = stability(calm.system)
    assert st.x.values[0] < st0.x.values[0] - 1.0  # the drift adds to the current's pull
    # nearly aligned: the panel solve's small head-sea sway drift and yaw moment turn it
    # a little (measured y 0.15 m, psi 3e-4 rad; x -14.5 m calm, -65.6 m at Hs 3 m)
    assert abs(st.y.values[0]) < 0.5 and abs(st.psi.values[0]) < 1e-3


def test_drift_scales_with_hs_squared(calm):
    s1 = calm.system.with_params({**SEA, "waves.hs_m": 1.0})
    s2 = calm.system.with_params({**SEA, "waves.hs_m": 2.0})
    f1 = np.array(s1._wave_drift(0.3, 0.0, 0.0, s1.params()))
    f2 = np.array(s2._wave_drift(0.3, 0.0, 0.0, s2.params()))
    assert np.allclose(f2, 4.0 * f1, rtol=1e-14, atol=0)


def test_hs_zero_is_the_calm_water_case_exactly(calm):
    raw = copy.deepcopy(casefile.read_raw(CASE))
    raw.pop("waves"), raw.pop("hydro")
    bare = api.load(CASE, raw=raw).system
    assert "wave_hs" not in bare.param_names and calm.system.params()["wave_hs"] == 0.0
    a, b = stability(calm.system), stability(bare)
    for name in ("x", "y", "psi", "eigenvalue_real", "eigenvalue_imag"):
        assert np.array_equal(a[name].values, b[name].values), name
    assert a.attrs["region"] == b.attrs["region"] == "III"


def test_exact_jacobian_with_drift_and_drift_damping(calm):
    system = api.load(CASE, ["waves.drift_damping=true"]).system.with_params(SEA)
    x = stability(system).isel(equilibrium=0)
    state = np.array([float(x[n]) for n in system.state_names])
    exact = system.jacobian(state)
    central = system.jacobian(state, method="central")
    assert np.allclose(exact, central, rtol=1e-5, atol=1e-7 * np.abs(exact).max())


def test_drift_damping_resists_the_motion_through_the_water(calm):
    # head seas (b = 180 deg): the surge drift damping is positive (Aranha: the drift
    # grows when the ship moves into the waves), the coupling to sway nil by symmetry
    system = api.load(CASE, ["waves.drift_damping=true"]).system.with_params(
        {"waves.hs_m": 3.0})
    pv = system.params()
    f0 = np.array(system._wave_drift(0.0, 0.0, 0.0, pv))
    fu = np.array(system._wave_drift(0.0, 0.1, 0.0, pv))
    assert fu[0] - f0[0] < 0.0
    assert abs(fu[1] - f0[1]) < 1e-3 * abs(fu[0] - f0[0])


@pytest.mark.parametrize(("override", "needle"), [
    (["waves.hs_m=-1"], "waves.hs_m"),
    (["waves.tp_s=0.5"], "waves.tp_s"),
    (["waves.spectrum=regular"], "waves.spectrum"),
    (["hydro.database=data/none.nc"], "hydro.database"),
])
def test_bad_sea_state_is_one_line_naming_the_field(override, needle):
    with pytest.raises(CaseError) as err:
        api.load(CASE, override)
    msg = str(err.value)
    assert needle in msg and "\n" not in msg


def test_waves_without_a_database_are_refused():
    raw = copy.deepcopy(casefile.read_raw(CASE))
    raw.pop("hydro")
    with pytest.raises(CaseError, match="hydro.database"):
        api.load(CASE, raw=raw)


def test_cases_fields_show_the_sea_state_with_units(monkeypatch, capsys):
    from moorsim import cli

    monkeypatch.setattr("sys.argv", ["moorsim", "cases", "--fields", "--kind", "turret"])
    try:
        cli.main()
    except SystemExit as done:
        assert done.code in (0, None)
    out = capsys.readouterr().out
    for field, unit in (("waves.hs_m", "[m]"), ("waves.tp_s", "[s]"),
                        ("waves.direction_deg", "[deg]"), ("hydro.database", "path")):
        line = next(ln for ln in out.splitlines() if field in ln)
        assert unit in line, (field, line)
