"""Ship beside a quay wall by the image method (moorsim.hydro.quay).

Box barge 20 m x 8 m x 3 m, 328 panels (656 with the image).
"""

from __future__ import annotations

import logging

import numpy as np
import pytest

from moorsim.errors import CaseError
from moorsim.hydro import energy, hulls, panel, quay
from moorsim.hydro.database import DOFS, empty_database, read_database, write_database

L, B, T = 20.0, 8.0, 3.0
MIRROR = np.array([quay.IMAGE_SIGN[d] for d in DOFS])  # y -> -y signs of the six modes


@pytest.fixture(scope="module")
def barge():
    return hulls.box_barge(L, B, T)


def _diag(ds, name):
    return np.einsum("wii->wi", ds[name].values)


def _impedance(ds):
    w = ds.omega.values[:, None]
    return -w**2 * _diag(ds, "added_mass") + 1j * w * _diag(ds, "radiation_damping")


def test_two_image_formulations_agree(barge):
    omega, beta = [0.3, 0.9, 1.5], [0.0, np.pi / 4, 3 * np.pi / 4]
    sym = quay.solve_quay(barge, omega, beta, wall_distance=6.0, cache=False)
    multi = quay.solve_quay(barge, omega, beta, wall_distance=6.0, formulation="multibody",
                            cache=False)
    assert sym.attrs["formulation"] == "symmetric" and sym.attrs["wall_gap"] == 2.0
    for name in ("added_mass", "radiation_damping", "excitation_force",
                 "Froude_Krylov_force", "diffraction_force"):
        a, b = sym[name].values, multi[name].values
        assert np.abs(a - b).max() <= 1e-10 * np.abs(b).max(), name


@pytest.mark.slow
def test_two_image_formulations_agree_in_finite_depth_with_lid():
    mesh = hulls.box_barge(L, B, T, symmetry=True)
    kw = dict(wall_distance=7.0, water_depth=12.0, lid=True, cache=False)
    omega, beta = [0.1, 0.8], [np.pi / 3]
    sym = quay.solve_quay(mesh, omega, beta, **kw)
    multi = quay.solve_quay(mesh, omega, beta, formulation="multibody", **kw)
    assert sym.green_function.values.tolist() == [panel.FINGREEN, panel.PRONY]
    for name in ("added_mass", "radiation_damping", "excitation_force"):
        a, b = sym[name].values, multi[name].values
        # FinGreen3D with a lid is mirror-symmetric to ~1e-7 only
        assert np.abs(a - b).max() <= 1e-6 * np.abs(b).max(), name


def test_wall_far_away_recovers_open_water(barge):
    omega = [0.8, 1.1, 1.4, 1.7, 2.0]
    beta = [np.pi / 4]
    open_water = panel.solve(barge, omega, beta, cache=False)
    z0 = _impedance(open_water)
    far = {d: quay.solve_quay(barge, omega, beta, wall_distance=d, cache=False)
           for d in (2000.0, 8000.0)}
    # modes that radiate little towards the wall (along x): open water within 1 %
    for name in ("added_mass", "radiation_damping"):
        for dof in (0, 4, 5):  # surge, pitch, yaw
            got, ref = _diag(far[2000.0], name)[:, dof], _diag(open_water, name)[:, dof]
            assert np.all(np.abs(got / ref - 1.0) < 0.01), (name, DOFS[dof])
    # heave: within 2.5 % at 2 km; the image's waves fall off like 1/sqrt(k 2d), so the
    # deviation of sway, heave and roll halves when the distance is four times larger
    rel = {d: np.abs(_impedance(ds) - z0) / np.abs(z0) for d, ds in far.items()}
    assert rel[2000.0][:, 2].max() < 0.025
    rms = {d: np.sqrt((r**2).mean(axis=0)) for d, r in rel.items()}
    for dof in (1, 2, 3):
        assert 0.4 < rms[8000.0][dof] / rms[2000.0][dof] < 0.6, DOFS[dof]
    # excitation: the open-water body in the incident plus the reflected wave, the same
    # for the modes along x; the image's scattered waves fall off as 1/sqrt(k 2d) too
    k = open_water.wavenumber.values[:, None]
    b = beta[0]
    mirrored = panel.solve(barge, omega, [-b], cache=False).excitation_force.values[:, 0]
    dev = {}
    for d, ds in far.items():
        expected = (open_water.excitation_force.values[:, 0]
                    + np.exp(2j * k * d * np.sin(b)) * mirrored)
        dev[d] = np.abs(ds.excitation_force.values[:, 0] - expected) / np.abs(
            expected).max(axis=0)
    assert np.all(dev[2000.0][:, [0, 4, 5]] < 0.005)
    across = [1, 2, 3]  # sway, heave, roll: rms over them and the frequencies
    ratio = np.sqrt((dev[8000.0][:, across] ** 2).mean() / (dev[2000.0][:, across] ** 2).mean())
    assert 0.3 < ratio < 0.75, ratio


def test_near_wall_raises_sway_added_mass_and_heave_damping(barge):
    omega = [0.3, 0.5]
    open_water = panel.solve(barge, omega, [0.0], cache=False)
    wall = quay.solve_quay(barge, omega, [0.0], wall_distance=B / 2 + 2.0, cache=False)
    a22 = [_diag(ds, "added_mass")[:, 1] for ds in (open_water, wall)]
    b33 = [_diag(ds, "radiation_damping")[:, 2] for ds in (open_water, wall)]
    assert np.all(a22[1] > 1.2 * a22[0])
    # body and image heave in phase: close to twice the open-water damping
    assert np.all(b33[1] > 1.5 * b33[0]) and np.all(b33[1] < 2.1 * b33[0])
    assert np.all(_diag(wall, "radiation_damping") >= 0.0)
    # head seas along the wall: no reflected wave, the image only scatters
    x_open = open_water.excitation_force.sel(influenced_dof="Surge").values
    x_wall = wall.excitation_force.sel(influenced_dof="Surge").values
    assert np.abs(x_wall / x_open - 1.0).max() < 0.3


def test_starboard_wall_mirrors_the_port_wall(barge):
    omega, beta = [0.6], [np.pi / 3]
    port = quay.solve_quay(barge, omega, beta, wall_distance=7.0, cache=False)
    stbd = quay.solve_quay(barge, omega, [-beta[0]], wall_distance=7.0, side="starboard",
                           cache=False)
    signs = MIRROR[:, None] * MIRROR[None, :]
    for name in ("added_mass", "radiation_damping"):
        a, b = port[name].values[0], stbd[name].values[0] * signs
        assert np.abs(a - b).max() <= 1e-9 * np.abs(a).max(), name
    xa = port.excitation_force.values[0, 0]
    xb = stbd.excitation_force.values[0, 0] * MIRROR
    assert np.abs(xa - xb).max() <= 1e-9 * np.abs(xa).max()


def test_hull_crossing_the_wall_is_refused(barge):
    with pytest.raises(CaseError, match=r"crosses the quay wall: wall at y = 3 m"):
        quay.solve_quay(barge, [1.0], [0.0], wall_distance=3.0, cache=False)
    with pytest.raises(CaseError, match="side must be"):
        quay.solve_quay(barge, [1.0], [0.0], wall_distance=10.0, side="left", cache=False)


def test_quay_cache(barge, tmp_path):
    kw = dict(wall_distance=8.0, cache_dir=tmp_path)
    first = quay.solve_quay(barge, [0.7], [np.pi / 2], **kw)
    second = quay.solve_quay(barge, [0.7], [np.pi / 2], **kw)
    assert np.array_equal(first.excitation_force.values, second.excitation_force.values)
    quay.solve_quay(barge, [0.7], [np.pi / 2], wall_distance=9.0, cache_dir=tmp_path)
    assert len(list(tmp_path.glob("*.nc"))) == 2


def test_damping_check_flags_negative_diagonal_damping(caplog, tmp_path):
    ds = empty_database([0.05, 0.3, 1.2, np.inf], [0.0])
    b = np.zeros((4, 6, 6))
    b[:3] = np.diag([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]) * 1e6
    b[0, 1, 1] = -1e5  # sway at 0.05 rad/s
    b[2, 2, 2] = -1.0  # heave at 1.2 rad/s, within the tolerance (3e6 * 1e-5 = 30)
    b[1, 0, 1] = b[1, 1, 0] = -5e6  # off-diagonal terms may be negative
    ds["radiation_damping"].values[:] = b
    with caplog.at_level(logging.WARNING, logger="moorsim.hydro.energy"):
        energy.check_damping(ds)
    assert ds.damping_check.values.tolist() == [False, True, True, True]
    assert "0.05 rad/s: Sway -1e+05" in caplog.text and "Heave" not in caplog.text
    b[2, 2, 2] = -100.0
    ds["radiation_damping"].values[:] = b
    assert energy.check_damping(ds).damping_check.values.tolist() == [False, True, False, True]
    assert "1.2 rad/s: Heave" in ds.damping_check.attrs["failed"]
    back = read_database(write_database(ds, tmp_path / "db.nc"))
    assert back.damping_check.values.tolist() == [False, True, False, True]
    # the radiated energy flux: within 10 % of the mode's largest far-field value passes
    b[0, 1, 1], b[2, 2, 2] = 2e6, 3e6
    ds["radiation_damping"].values[:] = b
    far = np.einsum("wii->wi", b)
    far[3] = np.nan  # omega = inf: no far field
    far[1, 4] *= 1.15  # pitch at 0.3 rad/s: 0.75e6 off, 15 % of max 5e6
    far[2, 0] *= 1.05
    ds["far_field_damping"] = (("omega", "radiating_dof"), far)
    assert energy.check_damping(ds).damping_check.values.tolist() == [True, False, True, True]
    assert "0.3 rad/s: Pitch 5e+06" in ds.damping_check.attrs["failed"]


def test_solve_quay_runs_the_damping_check(barge):
    ds = quay.solve_quay(barge, [0.5, np.inf], [0.0], wall_distance=B / 2 + 2.0, cache=False)
    assert ds.damping_check.dtype == bool and ds.damping_check.values.all()


def test_tanker_like_barge_in_shallow_water_near_a_wall(caplog):
    """300 x 47 x 19 m barge in 22.68 m (keel clearance 0.16 of the depth), 16.5 m from
    the wall, 274 panels, 0.05 rad/s (kh 0.076). FinGreen3D, which 'auto' no longer picks
    at this clearance (moorsim.hydro.panel), gives negative sway, roll and yaw damping
    (measured -9.2e5, -4.7e6, -1.3e8) while the radiated energy flux of the same solution
    is positive (3.3e6, 5.6e7, 1.8e8): the energy check flags it. The Prony Delhommeau
    that 'auto' picks gives positive sway, heave and yaw (6.0e4, 2.6e8, 6.7e7; far field
    5.4e4, 3.4e8, 4.1e7; this coarse mesh is not converged near the seabed)."""
    mesh = hulls.box_barge(300.0, 47.0, 19.0, panel_size=12.0)
    kw = dict(wall_distance=40.0, side="starboard", water_depth=22.68, lid=True, cache=False)
    auto = quay.solve_quay(mesh, [0.05], [np.pi], **kw)
    assert auto.green_function.values.tolist() == [panel.PRONY]
    assert np.all(_diag(auto, "radiation_damping")[0, [1, 2, 5]] > 0.0)
    with caplog.at_level(logging.WARNING, logger="moorsim.hydro.energy"):
        fin = quay.solve_quay(mesh, [0.05], [np.pi], green_function="fingreen3d", **kw)
    b, far = _diag(fin, "radiation_damping")[0], fin.far_field_damping.values[0]
    assert np.all(b[[1, 3, 5]] < 0.0) and np.all(far > 0.0)
    assert fin.damping_check.values.tolist() == [False]
    assert "fails the energy check" in caplog.text
    assert fin.damping_check.attrs["failed"].startswith("0.05 rad/s: Sway")


@pytest.mark.parametrize("depth", [np.inf, 8.0])
def test_far_field_damping_beside_the_wall(barge, depth):
    # the ship radiates half the energy of the ship-image pair (moorsim.hydro.energy);
    # measured far / pressure damping at 0.8 and 1.4 rad/s, wall 7 m from the centreline:
    # 0.92-1.04 deep and in 8 m (roll 0.92-0.96, yaw 0.948 deep at 0.8 rad/s, the rest
    # within 4.1 %); both formulations give the same far field to round-off
    kw = dict(wall_distance=7.0, water_depth=depth, cache=False)
    sym = quay.solve_quay(barge, [0.8, 1.4], [np.pi / 3], **kw)
    multi = quay.solve_quay(barge, [0.8, 1.4], [np.pi / 3], formulation="multibody", **kw)
    far, b = sym.far_field_damping.values, _diag(sym, "radiation_damping")
    print(depth, "far / pressure:", np.round(far / b, 3).tolist())
    np.testing.assert_allclose(multi.far_field_damping.values, far, rtol=1e-8)
    np.testing.assert_allclose(far, b, rtol=0.1)
    keep = [0, 1, 2, 4, 5]  # all but roll: within 6 %
    np.testing.assert_allclose(far[:, keep], b[:, keep], rtol=0.06)
    assert sym.damping_check.values.all()
