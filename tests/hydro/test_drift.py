"""Free-floating RAO and far-field (Kochin) mean drift force (moorsim.hydro.drift)."""

from __future__ import annotations

import capytaine as cpt
import numpy as np
import pytest

from moorsim.errors import CaseError
from moorsim.hydro import hulls
from moorsim.hydro.drift import inertia_matrix, mean_drift, theta_grid
from moorsim.hydro.panel import solve
from moorsim.io.hydro_case import load_spec, run_case

RHO, G = 1025.0, 9.81
L, B, T = 20.0, 10.0, 4.0
OMEGA = np.array([0.4, 1.5, 2.5])  # kL = 0.33, 4.6, 12.7 in deep water
BETA = np.array([0.0, np.pi / 2, np.pi])
RADII = [3.0, 6.0, 6.0]


@pytest.fixture(scope="module")
def barge():
    return hulls.box_barge(L, B, T, omega_max=float(OMEGA.max()))


@pytest.fixture(scope="module")
def drift(barge):
    return mean_drift(barge, OMEGA, BETA, rho=RHO, g=G, radii_of_gyration=RADII,
                      center_of_mass=[0.0, 0.0, 0.0], lid=True, cache=False)


def test_inertia_matrix_parallel_axis():
    m, g, o = 2.0, np.array([1.0, 2.0, -3.0]), np.array([0.5, 0.0, 0.0])
    mat = inertia_matrix(m, g, [1.0, 2.0, 3.0], o)
    np.testing.assert_allclose(mat, mat.T)
    d = g - o
    np.testing.assert_allclose(mat[3, 3], m * (1.0 + d[1] ** 2 + d[2] ** 2))
    np.testing.assert_allclose(mat[3, 4], -m * d[0] * d[1])
    # a unit surge acceleration: moment about o is m d x e_x
    np.testing.assert_allclose(mat[3:, 0], m * np.cross(d, [1.0, 0.0, 0.0]))
    with pytest.raises(CaseError, match="radii_of_gyration"):
        inertia_matrix(m, g, [1.0, 2.0])


def test_theta_grid_covers_the_circle_with_margins():
    theta = theta_grid(36)
    assert theta[0] < 0.0 and theta[-1] > 2 * np.pi
    assert 0.0 in theta and 2 * np.pi in theta and np.all(np.diff(theta) > 0)


def test_head_sea_surge_drift_from_zero_to_the_reflection_limit(drift):
    surge = drift.drift_force.sel(influenced_dof="Surge")
    limit = RHO * G / 2 * B  # full reflection of a wave on the beam B [N/m^2]
    head = surge.sel(wave_direction=0.0).values / limit
    print("surge drift / (rho g B / 2), heading 0:", head)
    assert abs(head[0]) < 0.01  # long waves pass the barge
    assert np.all(head[1:] > 0)  # pushed down-wave (+x)
    assert 0.5 < head[-1] < 1.5  # kL = 12.7: close to full reflection
    # waves towards -x push it towards -x by the same amount (fore-aft symmetry)
    np.testing.assert_allclose(surge.sel(wave_direction=np.pi).values / limit, -head,
                               atol=1e-6)


def test_beam_sea_sway_drift_positive_and_symmetric_body_has_no_cross_drift(drift):
    df = drift.drift_force
    sway = df.sel(influenced_dof="Sway", wave_direction=np.pi / 2).values / (RHO * G / 2 * L)
    print("sway drift / (rho g L / 2), heading 90:", sway)
    assert abs(sway[0]) < 0.01 and np.all(sway[1:] > 0) and 0.5 < sway[-1] < 1.5
    scale = RHO * G / 2 * L
    assert np.all(np.abs(df.sel(influenced_dof="Sway", wave_direction=[0.0, np.pi])) < 1e-6 * scale)
    assert np.all(np.abs(df.sel(influenced_dof="Yaw")) < 1e-5 * scale * L)
    assert np.all(np.isnan(df.sel(influenced_dof=["Heave", "Roll", "Pitch"])))


def test_rao_matches_capytaine_rao_of_the_panel_database(barge, drift):
    db = solve(barge, OMEGA, BETA, rho=RHO, g=G, center_of_mass=[0.0, 0.0, 0.0], lid=True,
               cache=False)
    db["inertia_matrix"] = drift.inertia_matrix
    expected = cpt.post_pro.rao(db).transpose("omega", "wave_direction", "radiating_dof")
    np.testing.assert_allclose(drift.rao.values, expected.values, rtol=1e-6, atol=1e-9)
    heave = np.abs(drift.rao.sel(radiating_dof="Heave", wave_direction=0.0).values)
    assert heave[0] == pytest.approx(1.0, abs=0.1)  # long waves: follows the surface
    assert drift.attrs["mass"] == pytest.approx(RHO * L * B * T, rel=1e-6)


def test_yaw_drift_is_about_the_reference_point(barge):
    kw = dict(rho=RHO, g=G, radii_of_gyration=RADII, center_of_mass=[0.0, 0.0, 0.0],
              cache=False)
    at_origin = mean_drift(barge, [1.5], [np.pi / 2], **kw).drift_force
    shifted = mean_drift(barge, [1.5], [np.pi / 2], reference_point=[5.0, 0.0, 0.0],
                         **kw).drift_force
    fy = float(at_origin.sel(influenced_dof="Sway").item())
    np.testing.assert_allclose(shifted.sel(influenced_dof=["Surge", "Sway"]).values,
                               at_origin.sel(influenced_dof=["Surge", "Sway"]).values,
                               rtol=1e-6, atol=1e-6 * abs(fy))
    mz = float(shifted.sel(influenced_dof="Yaw").item())
    assert mz == pytest.approx(float(at_origin.sel(influenced_dof="Yaw").item()) - 5.0 * fy,
                               rel=1e-6, abs=1e-6 * abs(fy) * L)


def test_inertia_with_quay_is_refused():
    with pytest.raises(CaseError, match="needs open water"):
        load_spec("vanoortmerssen-tanker-quay", ["inertia.radii_of_gyration_m=[15, 60, 60]"])


SMALL = ["hull.length_m=20", "hull.beam_m=8", "hull.draft_m=3", "water_depth_m=30",
         "frequencies.omega_min_radps=0.3", "frequencies.omega_max_radps=1.5",
         "frequencies.count=6", "headings_deg=[180.0, 90.0]", "retardation.t_max_s=30"]


def test_case_with_inertia_adds_rao_and_drift(tmp_path):
    spec = load_spec("hydro-barge", ["inertia.radii_of_gyration_m=[6.0, 18.0, 18.0]"])
    assert spec.inertia.radii_of_gyration_m == [6.0, 18.0, 18.0] and spec.inertia.mass_kg is None
    ds, _ = run_case("hydro-barge", [*SMALL, "inertia.radii_of_gyration_m=[3.0, 6.0, 6.0]"],
                     tmp_path)
    assert {"drift_force", "rao", "inertia_matrix"} <= set(ds)
    assert ds.drift_force.dims == ("omega", "wave_direction", "influenced_dof")
    assert ds.rao.dims == ("omega", "wave_direction", "radiating_dof")
    assert np.isinf(ds.omega.values[-1]) and np.all(np.isnan(ds.drift_force.values[-1]))
    # finite depth (30 m): headings 180 (towards -x) and 90 deg (towards +y) at 1.5 rad/s
    top = ds.drift_force.isel(omega=-2)
    assert float(top.sel(wave_direction=np.pi, influenced_dof="Surge")) < 0
    assert float(top.sel(wave_direction=np.pi / 2, influenced_dof="Sway")) > 0
    assert ds.attrs["drift_mass"] == pytest.approx(RHO * 20 * 8 * 3, rel=1e-6)
    again, _ = run_case("hydro-barge", [*SMALL, "inertia.radii_of_gyration_m=[3.0, 6.0, 6.0]"],
                        tmp_path)
    np.testing.assert_array_equal(again.drift_force.values, ds.drift_force.values)


# --------------------------------------------------------------------------- finite depth

DEPTH = 10.0  # keel clearance 0.6 of the depth: Prony Delhommeau at kh 0.88 and 2.33
SHALLOW_OMEGA = np.array([0.8, 1.5])


@pytest.fixture(scope="module")
def shallow_drift(barge):
    return mean_drift(barge, SHALLOW_OMEGA, [0.0, np.pi / 2], water_depth=DEPTH, rho=RHO, g=G,
                      radii_of_gyration=RADII, center_of_mass=[0.0, 0.0, 0.0], lid=True,
                      cache=False)


@pytest.mark.parametrize("which", ["deep", "shallow"])
def test_far_field_damping_matches_the_pressure_damping(barge, drift, shallow_drift, which):
    # energy flux of the Kochin function against pressure integration; measured 0.2-3.8 %
    # deep at kL 0.33 and 4.6, 0.2-2.5 % at kh 0.88 and 2.33 (the finite-depth coefficient
    # m / ((m^2 - nu^2) h + nu) is 0.93 at kh 0.88: without it the far field is 7 % off).
    # Deep, kL 12.7 (kT 2.5): heave 6.1x and pitch 2.2x the pressure damping, which is
    # then a small difference of large pressures (true heave damping ~ exp(-2kT)): not
    # compared
    ds, depth, omega = ((drift, np.inf, OMEGA) if which == "deep"
                        else (shallow_drift, DEPTH, SHALLOW_OMEGA))
    db = solve(barge, omega, [0.0], water_depth=depth, rho=RHO, g=G, lid=True, cache=False)
    rows = [0, 1]  # deep: kL 0.33 and 4.6; shallow: both
    direct = np.einsum("wii->wi", db.radiation_damping.values)[rows]
    far = ds.far_field_damping.values[rows]
    big = direct > 0.05 * direct.max(axis=0)  # modes that radiate at that frequency
    print(which, "far / pressure damping:", np.round(far / direct, 4).tolist(), big.tolist())
    np.testing.assert_allclose(far[big], direct[big], rtol=0.04)


def test_scaled_kochin_conserves_energy_in_finite_depth(barge):
    # optical theorem of a fixed body: coef1 Im(i H(beta)) = -coef2 int |H|^2 with
    # Capytaine's coefficients holds for H / tanh(kh) (moorsim.hydro.drift docstring);
    # measured 0.3 % at kh 0.88, while Capytaine's own Kochin function is off by tanh(kh)
    from capytaine.post_pro import compute_kochin

    from moorsim.hydro import panel
    from moorsim.hydro.energy import kochin_scale

    w, beta = 0.8, np.pi / 2
    prep = panel.prepare_body(barge, water_depth=DEPTH, lid=True, omega_max=w, g=G)
    options = panel.SolverOptions()
    freq = panel.plan_frequencies(np.array([w]), DEPTH, G, options)[0]
    solver = panel.Solvers(options)[freq.green_function]
    pb = cpt.DiffractionProblem(body=prep.body, omega=w, wave_direction=beta,
                                water_depth=DEPTH, rho=RHO, g=G)
    res = panel.run_problem(solver, pb, freq, keep_details=True)
    theta = np.linspace(0.0, 2 * np.pi, 721)
    h_raw = 1j * compute_kochin(res, theta)
    h_beta = 1j * compute_kochin(res, np.array([beta]))[0]
    m, nu = freq.wavenumber, w**2 / G
    coef1 = 2 * np.pi * RHO * w
    coef2 = 2 * np.pi * RHO * m * nu**2 / ((m**2 - nu**2) * DEPTH + nu)
    s = kochin_scale(freq.wavenumber, freq.depth)
    assert s == pytest.approx(1.0 / np.tanh(m * DEPTH))
    linear = -coef1 * (s * h_beta).imag
    quadratic = coef2 * np.trapezoid(np.abs(s * h_raw) ** 2, theta)
    assert linear == pytest.approx(quadratic, rel=0.01)
    unscaled = coef2 * np.trapezoid(np.abs(h_raw) ** 2, theta) / (-coef1 * h_beta.imag)
    assert unscaled == pytest.approx(np.tanh(m * DEPTH), rel=0.01)


def test_finite_depth_beam_sea_drift_near_the_reflection_limit(shallow_drift):
    sway = shallow_drift.drift_force.sel(influenced_dof="Sway", wave_direction=np.pi / 2).values
    kh = np.array([hulls.wavenumber(w, DEPTH, G) * DEPTH for w in SHALLOW_OMEGA])
    limit = RHO * G / 2 * L * (1 + 2 * kh / np.sinh(2 * kh))  # full reflection, depth h
    ratio = sway / limit
    # measured 0.0075 at kh 0.88 (long waves pass) and 0.87 at kh 2.33 (mostly
    # reflected); Capytaine's unscaled formula gives 0.0049 and 0.856 here (at kh 0.88
    # the drift of this barge is 1.5x Capytaine's)
    print("finite-depth sway drift / reflection limit:", ratio)
    assert 0.0 < ratio[0] < 0.05 and 0.7 < ratio[1] < 1.0
