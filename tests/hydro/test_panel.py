"""Panel-method databases (moorsim.hydro.panel) and hull meshes (moorsim.hydro.hulls).

A 20 m x 8 m x 3 m box barge with 1 m panels (328 panels) and a few frequencies keeps the
whole file well under a minute.
"""

from __future__ import annotations

import logging
import time

import capytaine as cpt
import numpy as np
import pytest
import xarray as xr

from moorsim.errors import CaseError
from moorsim.hydro import hulls, panel
from moorsim.hydro.database import DOFS

L, B, T = 20.0, 8.0, 3.0
OMEGA = [0.4, 0.8, 1.2, 1.6]
BETA = [0.0, np.pi / 4, np.pi / 2]
RHO, G = 1025.0, 9.81


@pytest.fixture(scope="module")
def barge():
    return hulls.box_barge(L, B, T)


@pytest.fixture(scope="module")
def deep(barge):
    return panel.solve(barge, OMEGA, BETA, rho=RHO, g=G, cache=False)


def _bare_capytaine(mesh, omega, beta):
    """The same case through plain Capytaine calls."""
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)),
                            center_of_mass=mesh.center_of_buoyancy)
    problems = [cpt.RadiationProblem(body=body, omega=w, radiating_dof=d, rho=RHO, g=G)
                for w in omega for d in body.dofs]
    problems += [cpt.DiffractionProblem(body=body, omega=w, wave_direction=b, rho=RHO, g=G)
                 for w in omega for b in beta]
    results = cpt.BEMSolver().solve_all(problems, progress_bar=False)
    return cpt.assemble_dataset(results)


def test_deep_water_database_equals_bare_capytaine(barge, deep):
    ref = _bare_capytaine(barge, OMEGA, BETA)
    assert deep.sizes == {"omega": 4, "radiating_dof": 6, "influenced_dof": 6,
                          "wave_direction": 3}
    assert deep.attrs["water_depth"] == np.inf and deep.attrs["rho"] == RHO
    for name, dims in [("added_mass", ("omega", "radiating_dof", "influenced_dof")),
                       ("radiation_damping", ("omega", "radiating_dof", "influenced_dof")),
                       ("excitation_force", ("omega", "wave_direction", "influenced_dof")),
                       ("Froude_Krylov_force", ("omega", "wave_direction", "influenced_dof")),
                       ("diffraction_force", ("omega", "wave_direction", "influenced_dof")),
                       ("hydrostatic_stiffness", ("influenced_dof", "radiating_dof"))]:
        expected = ref[name].sel(influenced_dof=list(DOFS))
        if "radiating_dof" in dims:
            expected = expected.sel(radiating_dof=list(DOFS))
        expected = expected.transpose(*dims).values
        got = deep[name].values
        assert np.abs(got - expected).max() <= 1e-12 * np.abs(expected).max(), name
    # heave added mass and damping of the barge: magnitudes of the bare solve
    a33 = deep.added_mass.sel(radiating_dof="Heave", influenced_dof="Heave").values
    assert np.all((a33 > 0.8 * RHO * L * B * T) & (a33 < 2.0 * RHO * L * B * T))
    c33 = deep.hydrostatic_stiffness.sel(influenced_dof="Heave", radiating_dof="Heave")
    assert float(c33) == pytest.approx(RHO * G * L * B, rel=1e-12)


def test_radiation_matrices_symmetric_and_damping_positive(deep):
    for name in ("added_mass", "radiation_damping"):
        m = deep[name].values
        diag = np.abs(np.einsum("wii->wi", m)).max(axis=0)
        scale = np.sqrt(diag[:, None] * diag[None, :])
        # indirect method on 1 m panels: couplings symmetric to a few per cent
        # (sway-roll damping is the worst, 5 %); exact pairs are far closer
        assert np.all(np.abs(m - m.transpose(0, 2, 1)) <= 0.06 * scale), name
    damping = np.einsum("wii->wi", deep.radiation_damping.values)
    assert np.all(damping >= 0.0)


def test_zero_and_infinite_frequency_rows(barge):
    ds = panel.solve(barge, [np.inf, 1.0, 0.0], [0.0], cache=False)
    assert ds.omega.values.tolist() == [0.0, 1.0, np.inf]
    a33 = ds.added_mass.sel(radiating_dof="Heave", influenced_dof="Heave").values
    assert np.all(np.isfinite(a33)) and np.all(a33 > 0)
    for k in (0, 2):
        assert np.all(ds.radiation_damping.values[k] == 0.0)
        assert np.all(np.isnan(ds.excitation_force.values[k]))
    assert np.all(np.isfinite(ds.excitation_force.values[1]))
    with pytest.raises(CaseError, match="omega = 0 is not available in finite depth"):
        panel.solve(barge, [0.0, 1.0], [0.0], water_depth=10.0, cache=False)


def test_finite_depth_reproducible_and_green_function_choice(barge):
    omega = [0.12, 0.5, 1.5, np.inf]  # kh 0.12 (FinGreen3D), 0.53, 4.1, inf (Prony)

    def run():
        return panel.solve(barge, omega, [0.0, np.pi / 2], water_depth=10.0, cache=False)

    first, second = run(), run()
    assert first.green_function.values.tolist() == [
        panel.FINGREEN, panel.PRONY, panel.PRONY, panel.PRONY_INF]
    for name in ("added_mass", "radiation_damping", "excitation_force"):
        assert np.array_equal(first[name].values, second[name].values, equal_nan=True), name
    assert np.all(np.isfinite(first.added_mass.values))
    # the shallow-water heave added mass grows as omega -> 0 and exceeds deep water
    a33 = first.added_mass.sel(radiating_dof="Heave", influenced_dof="Heave").values
    assert a33[0] > a33[1] > a33[2]
    kh = first.wavenumber.values[:3] * 10.0
    assert kh[0] < panel.LOW_KH <= kh[1]


def test_cache_rerun_identical_and_fast(barge, tmp_path, capsys):
    calls = []

    def solve(rho=RHO):
        t0 = time.perf_counter()
        ds = panel.solve(barge, [0.3, 0.6, 0.9, 1.2, 1.5], BETA, rho=rho, cache_dir=tmp_path,
                         progress=lambda done, total: calls.append((done, total)))
        return ds, time.perf_counter() - t0

    first, t_first = solve()
    assert calls == [(k, 5) for k in range(1, 6)]
    second, t_second = solve()
    assert calls == [(k, 5) for k in range(1, 6)]  # read back: nothing solved
    xr.testing.assert_identical(first, second)
    assert len(list(tmp_path.glob("*.nc"))) == 1
    with capsys.disabled():
        print(f"\n[hydro cache] first {t_first:.3f} s, rerun {t_second:.4f} s, "
              f"x{t_first / t_second:.0f}")
    assert t_second * 5.0 < t_first
    other, _ = solve(rho=1000.0)  # any input change is a new entry
    assert len(list(tmp_path.glob("*.nc"))) == 2
    assert not np.allclose(other.added_mass.values, first.added_mass.values)


# --------------------------------------------------------------------------- mesh checks


def test_inside_out_mesh_is_refused_with_its_volume(barge):
    inverted = hulls.flipped(barge)
    with pytest.raises(CaseError, match=r"inside out: displaced volume -480 m\^3"):
        hulls.check_mesh(inverted)
    with pytest.raises(CaseError, match="inside out"):
        panel.solve(inverted, [1.0], [0.0], cache=False)


def test_hull_deeper_than_the_water_is_refused(barge):
    with pytest.raises(CaseError, match=r"draft 3 m reaches the sea bottom: water depth 2\.5"):
        hulls.check_mesh(barge, water_depth=2.5)
    with pytest.raises(CaseError, match="draft 3 m reaches the sea bottom"):
        panel.solve(barge, [1.0], [0.0], water_depth=3.0, cache=False)


def test_open_and_emerging_meshes_are_refused(barge):
    m = hulls.merged(barge)
    bottom = np.flatnonzero(np.isclose(m.faces_centers[:, 2], -T))[:3]
    holed = m.extract_faces([k for k in range(m.nb_faces) if k not in set(bottom)])
    with pytest.raises(CaseError, match=r"not watertight: 8 panel edges below the waterline"):
        hulls.check_mesh(holed)
    box = cpt.mesh_parallelepiped(size=(L, B, 2 * T), center=(0, 0, 0), resolution=(10, 4, 6))
    with pytest.raises(CaseError, match=r"reaches z = 3 m above the free surface"):
        hulls.check_mesh(box)


def test_coarse_panels_warn_with_the_numbers(barge, caplog):
    with caplog.at_level(logging.WARNING, logger="moorsim.hydro.hulls"):
        report = hulls.check_mesh(barge, omega_max=4.0)
    lam = 2 * np.pi * G / 16.0
    assert report.panels_per_wavelength == pytest.approx(lam / 1.0)
    (msg,) = report.warnings
    assert msg in caplog.text
    assert f"wavelength {lam:.4g} m" in msg and "longest panel edge 1 m" in msg
    assert "3.85 panels per wavelength (< 6)" in msg
    assert not hulls.check_mesh(barge, omega_max=2.0).warnings


def test_panel_size_follows_the_shortest_wavelength():
    lam = hulls.wavelength(2.0, water_depth=10.0)
    k = 2 * np.pi / lam
    assert 4.0 == pytest.approx(G * k * np.tanh(k * 10.0), rel=1e-12)
    mesh = hulls.box_barge(L, B, T, omega_max=2.0, water_depth=10.0)
    report = hulls.check_mesh(mesh, omega_max=2.0, water_depth=10.0)
    assert report.panels_per_wavelength >= hulls.DEFAULT_PANELS_PER_WAVELENGTH - 1e-9
    assert not report.warnings


# --------------------------------------------------------------------------- hulls


@pytest.mark.parametrize("cb", [0.5, 0.7, 0.85, 0.99])
def test_ship_hull_volume_matches_block_coefficient(cb):
    length, beam, draft = 120.0, 20.0, 8.0
    mesh = hulls.ship_hull(length, beam, draft, cb)
    report = hulls.check_mesh(mesh)  # watertight, outward normals
    assert report.volume == pytest.approx(length * beam * draft * cb, rel=0.01)
    form = hulls.ship_form(length, beam, draft, cb)
    assert form.midship_coefficient * form.prismatic_coefficient == pytest.approx(cb)
    assert report.draft == pytest.approx(draft)
    span = np.ptp(hulls.merged(mesh).vertices, axis=0)
    assert span == pytest.approx([length, beam, draft])
    quarter = hulls.ship_hull(length, beam, draft, cb, symmetry=True)
    assert hulls.check_mesh(quarter).volume == pytest.approx(report.volume, rel=1e-12)


def test_lid_and_mesh_files(barge, tmp_path):
    lid = hulls.lid_mesh(barge, omega_max=3.0)
    assert np.all(lid.faces_normals[:, 2] == pytest.approx(-1.0))
    assert -T / 2 <= lid.vertices[0, 2] < 0.0
    assert 0.8 * L * B < lid.faces_areas.sum() < L * B
    sym = hulls.lid_mesh(hulls.box_barge(L, B, T, symmetry=True))
    assert isinstance(sym, cpt.ReflectionSymmetricMesh)
    m = hulls.merged(barge)
    path = tmp_path / "barge.gdf"
    rows = [f"{x:.6f} {y:.6f} {z:.6f}" for face in m.faces for x, y, z in m.vertices[face]]
    path.write_text("barge\n1.0 9.81\n0 0\n" + f"{m.nb_faces}\n" + "\n".join(rows) + "\n")
    loaded = hulls.load_mesh(path)
    assert loaded.nb_faces == m.nb_faces
    assert hulls.check_mesh(loaded).volume == pytest.approx(L * B * T)
    with pytest.raises(CaseError, match="not found"):
        hulls.load_mesh(tmp_path / "missing.gdf")


def test_lid_run_and_irregular_frequency_warning(barge, caplog):
    omega = [2.0, 2.4]  # first irregular frequency of the barge ~2.2 rad/s
    with caplog.at_level(logging.WARNING, logger="moorsim.hydro.panel"):
        bare = panel.solve(barge, omega, [0.0], cache=False)
    assert "irregular frequencies expected from omega ~ 2.205" in caplog.text
    lidded = panel.solve(barge, omega, [0.0], lid=True, cache=False)
    assert lidded.attrs["nb_lid_panels"] > 0
    # away from the irregular frequency the lid changes little
    a33 = [ds.added_mass.sel(radiating_dof="Heave", influenced_dof="Heave").values[0]
           for ds in (bare, lidded)]
    assert a33[1] == pytest.approx(a33[0], rel=0.05)


def test_small_keel_clearance_uses_prony_which_passes_the_energy_check():
    """The 310 m tanker hull in water 1.2 T (keel clearance 0.17 of the depth): 'auto'
    keeps the Prony Delhommeau below low_kh, whose pressure damping matches the radiated
    energy flux; FinGreen3D, forced, does not (module docstring). Measured far / pressure
    damping, surge..yaw: Prony 1.023 / 1.010 / 0.994 / 0.949 / 0.982 / 1.013 at 0.08 rad/s
    (0.2 rad/s within 0.6 % of these); FinGreen3D at 0.2 rad/s 0.965 / 0.983 / 0.935 /
    0.17 / 0.976 / 0.996 (its heave damping is also 41 % above the Haskind value)."""
    mesh = hulls.ship_hull(310.0, 47.17, 18.9, 0.85, panel_size=7.2, symmetry=True)
    kw = dict(water_depth=22.68, lid=True, cache=False)
    auto = panel.solve(mesh, [0.08, 0.2], [0.0], **kw)
    assert auto.green_function.values.tolist() == [panel.PRONY, panel.PRONY]
    b = np.einsum("wii->wi", auto.radiation_damping.values)
    ratio = auto.far_field_damping.values / b
    print("Prony: far / pressure damping", np.round(ratio, 3).tolist())
    assert auto.damping_check.values.all()
    np.testing.assert_allclose(ratio, 1.0, atol=0.1)
    fin = panel.solve(mesh, [0.2], [0.0], green_function="fingreen3d", **kw)
    ratio = fin.far_field_damping.values / np.einsum("wii->wi", fin.radiation_damping.values)
    print("FinGreen3D: far / pressure damping", np.round(ratio, 3).tolist())
    assert fin.damping_check.values.tolist() == [False]
    assert "Roll" in fin.damping_check.attrs["failed"]
