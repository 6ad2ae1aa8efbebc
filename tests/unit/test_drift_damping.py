"""Wave drift damping (Aranha 1994, "A formula for 'wave damping' in the drift of a
floating body", J. Fluid Mech. 275, deep water) from the mean drift coefficients:
the formula evaluated on an analytic drift table, its sign on the IEA-15 semi's real
WAMIT drift, and the load it puts on a body moving through the water. The formula
itself is implemented, not validated against published damping values (none are in
the project's data)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from moorsim import api
from moorsim.errors import CaseError
from moorsim.io.wamit_drift import add_second_order
from moorsim.physics.waves import irregular, jonswap, regular
from moorsim.system.vessel import VesselSystem

A, AMP, G = 2.0e3, 1.5, 9.80665


@pytest.fixture(scope="module")
def semi():
    return api.load("iea15-semi-jonswap").case


def _analytic(case):
    """A drift table T_x = A w^2 cos b, T_y = A w^2 sin b [N/m^2] on the database grid."""
    db = case.body.database
    w = db.omega.values
    b = db.wave_direction.values
    t = np.zeros((w.size, b.size, 6))
    with np.errstate(invalid="ignore"):
        t[:, :, 0] = A * (w**2)[:, None] * np.cos(b)[None, :]
        t[:, :, 1] = A * (w**2)[:, None] * np.sin(b)[None, :]
    drift = (("omega", "wave_direction", "influenced_dof"), t)
    body = dataclasses.replace(case.body, database=db.assign(drift_force=drift))
    return dataclasses.replace(case, body=body, mooring=None)


@pytest.mark.parametrize("beta_deg", [0.0, 35.0, 90.0, 160.0])
def test_the_formula_on_an_analytic_drift_table(semi, beta_deg):
    # one regular wave of 1.5 m amplitude, omega 0.8 rad/s, towards beta (body at psi 0):
    # T = A w^2 cos b, dT/dw = 2 A w cos b, dT/db = -A w^2 sin b give
    # B_u(surge) = a^2 A w^3 / g (4 cos^2 b + 2), B_v(sway) = a^2 A w^3 / g (4 sin^2 b + 2),
    # B_v(surge) = B_u(sway) = a^2 A w^3 / g 4 sin b cos b. Central differences on the
    # database's 10 deg headings: error ~ (10 deg)^2 / 6 = 0.5 %; measured <= 0.5 %.
    beta = np.radians(beta_deg)
    case = _analytic(dataclasses.replace(semi, drift_damping=True))
    waves = regular(2 * AMP, 2 * np.pi / 0.8, direction=beta, depth=200.0, g=G)
    system = VesselSystem(dataclasses.replace(case, waves=waves))
    b = system.drift_damping(0.0)
    k = AMP**2 * A * 0.8**3 / G
    expect = k * np.array([[4 * np.cos(beta) ** 2 + 2, 4 * np.sin(beta) * np.cos(beta)],
                           [4 * np.sin(beta) * np.cos(beta), 4 * np.sin(beta) ** 2 + 2]])
    assert np.allclose(b[:2, :2], expect, rtol=0.01, atol=0.01 * k)


def test_a_body_moving_into_the_waves_feels_more_drift(semi):
    # the load is -B (u, v): moving at 0.5 m/s into waves from ahead (travelling -x) the
    # surge drift (negative) grows in magnitude; a current of 0.5 m/s towards +x does
    # the same at rest (the body moves at -0.5 m/s relative to the water... and the drift
    # then shrinks): Aranha's wave-current correction of the mean drift, F0 + B U.
    case = _analytic(dataclasses.replace(semi, drift_damping=True))
    waves = regular(2 * AMP, 2 * np.pi / 0.8, direction=np.pi, depth=200.0, g=G)
    system = VesselSystem(dataclasses.replace(case, waves=waves))
    y = np.zeros(len(system.state_names))
    pv = {**system.params(), "wave_scale": 0.0}
    still = system.forces(0.0, y, pv, np.zeros(6))[0]
    y[6] = 0.5
    moving = system.forces(0.0, y, pv, np.zeros(6))[0]
    assert still < 0 and moving < still
    assert moving - still == pytest.approx(-0.5 * system.drift_damping(0.0)[0, 0])


def test_the_semis_surge_damping_in_a_jonswap_sea_is_positive(semi):
    # the IEA-15 semi's own mean drift (the diagonal of its WAMIT .12d, 0 deg only):
    # regular waves towards +x, 0.5-0.8 rad/s where the drift grows with frequency,
    # positive surge damping (measured 1.4e3 to 4.5e4 N s/m for 1 m amplitude); per
    # frequency it changes sign where the tabulated drift dips (1.1, 1.4, 2.0 rad/s), so
    # the physical check is the sea state's: JONSWAP Hs 6 m, Tp 6-14 s, 200 components,
    # measured 3.2e5, 1.9e5, 9.5e4, 3.8e4 N s/m (about 1-3 % of the semi's critical surge
    # damping). With one drift heading the heading derivative is unknown (zero): no sway
    # damping from waves along x.
    qtf = (Path(__file__).resolve().parents[1] / "data" / "iea15_wamit"
           / "IEA-15-240-RWT-UMaineSemi.12d")
    db = add_second_order(semi.body.database.copy(), {"12d": qtf}, "period", 1025.0, G,
                          1.0)
    case = dataclasses.replace(semi, drift_damping=True,
                               body=dataclasses.replace(semi.body, database=db))
    for w in (0.5, 0.6, 0.7, 0.8):
        waves = regular(2.0, 2 * np.pi / w, direction=0.0, depth=200.0, g=G)
        b = VesselSystem(dataclasses.replace(case, waves=waves)).drift_damping(0.0)
        assert b[0, 0] > 0, (w, b[0, 0])
    previous = np.inf
    for tp in (6.0, 10.0, 14.0):
        waves = irregular(lambda x, tp=tp: jonswap(x, 6.0, tp), 200, 0.25, 2.5, 1, 0.0,
                          depth=200.0, g=G)
        b = VesselSystem(dataclasses.replace(case, waves=waves)).drift_damping(0.0)
        assert 0 < b[0, 0] < previous  # shorter seas drift and damp more
        previous = b[0, 0]


def test_drift_damping_needs_drift_coefficients(semi):
    with pytest.raises(CaseError, match="drift_damping"):
        VesselSystem(dataclasses.replace(semi, drift_damping=True))
