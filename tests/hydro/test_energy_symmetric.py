"""The energy check on a symmetric body (issue 14): a floating hemisphere's yaw damping
(and, about its centre, roll and pitch) is rounding noise or a discretisation remainder of
either sign; the check judges a mode only where its damping is significant against
``omega rho V L^2`` (:mod:`moorsim.hydro.scales`), so every frequency passes, and a real
failure of a significant mode still fails its frequency."""

from __future__ import annotations

import capytaine as cpt
import numpy as np
import pytest

from moorsim.hydro import energy, panel

OMEGA = np.array([0.5, 1.0, 1.5, 2.0, 3.0])  # kR 0.03 to 0.9 for R = 1 m


@pytest.fixture(scope="module")
def hemisphere():
    # 17 panels round: not mirror-symmetric in y, so the yaw, roll and pitch remainders
    # change sign between frequencies (-1e-7 .. 1e-3 kg m^2/s), as on the user's mesh
    mesh = cpt.mesh_sphere(radius=1.0, center=(0.0, 0.0, 0.0),
                           resolution=(9, 17)).immersed_part()
    return panel.solve(mesh, OMEGA, 0.0, cache=False, lid=True)


def _diag(ds, name="radiation_damping"):
    return np.einsum("wii->wi", ds[name].values)


def test_every_frequency_passes_on_a_hemisphere(hemisphere):
    b = _diag(hemisphere)
    yaw = b[:, 5]
    assert (yaw < 0).any() and (yaw > 0).any()  # the noise has both signs
    assert hemisphere.damping_check.values.all()
    assert (b[:, :3] > 0).all()  # surge, sway, heave radiate
    # the far field agrees with the pressure damping for the radiating modes
    far = hemisphere.far_field_damping.values[:, :3]
    np.testing.assert_allclose(far, b[:, :3], rtol=0.1)


def test_only_significant_modes_are_judged(hemisphere):
    judged = energy.judged(hemisphere, _diag(hemisphere),
                           hemisphere.far_field_damping.values)
    assert judged[:, :3].all()  # surge, sway, heave
    assert not judged[:, 5].any()  # yaw: noise


def test_a_failed_significant_mode_still_fails_its_frequency(hemisphere):
    ds = hemisphere.drop_vars("damping_check").copy(deep=True)
    heave = list(ds.radiating_dof.values).index("Heave")
    ds["radiation_damping"].values[2, heave, heave] *= -1.0
    ds["radiation_damping"].values[:, 5, 5] = [-1e-25, 1e-25, -1e-25, 2e-25, -3e-25]
    checked = energy.check_damping(ds)
    assert checked.damping_check.values.tolist() == [True, True, False, True, True]
    assert "Heave" in checked.damping_check.attrs["failed"]
    assert "Yaw" not in checked.damping_check.attrs["failed"]
