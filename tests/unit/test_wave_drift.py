"""Wave drift in the vessel time domain: the mean drift of the components, and Newman's
slowly varying drift, exact for a constant drift coefficient (Newman 1974: with
T_ij = T constant the difference-frequency force of two components is
2 T a1 a2 cos((w1 - w2) t - (phi1 - phi2)) about the mean T (a1^2 + a2^2))."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import xarray as xr

from moorsim import api
from moorsim.errors import CaseError
from moorsim.model.waves import WaveComponents
from moorsim.physics.waves import wavenumber
from moorsim.system.vessel import VesselSystem

T_SURGE = -2.0e3  # N/m^2, pushing the body downwave (waves travel towards -x here)


@pytest.fixture(scope="module")
def sphere():
    return api.load("oes-sphere-decay").case


def _with_drift(case, drift: str, waves: WaveComponents) -> VesselSystem:
    db = case.body.database
    coeff = np.zeros((db.sizes["omega"], db.sizes["wave_direction"], 6))
    coeff[:, :, 0] = T_SURGE
    table = xr.DataArray(coeff, dims=("omega", "wave_direction", "influenced_dof"),
                         coords={"omega": db.omega, "wave_direction": db.wave_direction,
                                 "influenced_dof": db.influenced_dof})
    body = dataclasses.replace(case.body, database=db.assign(drift_force=table))
    return VesselSystem(dataclasses.replace(case, body=body, waves=waves, drift=drift))


def _two(a1=0.5, a2=0.3, w1=0.8, w2=0.9, phi=(0.3, 1.1)) -> WaveComponents:
    w = np.array([w1, w2])
    return WaveComponents(w, np.array([a1, a2]), wavenumber(w, 50.0, 9.81),
                          np.zeros(2), np.array(phi))


def test_mean_drift_is_the_sum_of_the_components(sphere):
    s = _with_drift(sphere, "mean", _two())
    for t in (0.0, 3.7, 40.0):
        f = s.drift_force(t, 0.0, 0.0, 0.0)
        assert f[0] == pytest.approx(T_SURGE * (0.5**2 + 0.3**2), rel=1e-12)
        assert np.allclose(f[1:], 0.0)


def test_newman_gives_the_difference_frequency_force(sphere):
    s = _with_drift(sphere, "newman", _two())
    t = np.linspace(0.0, 200.0, 2001)
    f = np.array([s.drift_force(ti, 0.0, 0.0, 0.0)[0] for ti in t])
    exact = T_SURGE * (0.5**2 + 0.3**2 + 2 * 0.5 * 0.3 * np.cos((0.8 - 0.9) * t - (0.3 - 1.1)))
    assert np.max(np.abs(f - exact)) < 1e-9 * abs(T_SURGE)


def test_drift_moves_the_equilibrium_and_newman_needs_coefficients(sphere):
    # the mean drift is a steady load of the calm-water equilibrium: a surge spring
    # of 1e4 N/m is displaced by the mean drift over its stiffness
    body = dataclasses.replace(sphere.body, fixed=(False, True, False, True, True, True))
    case = dataclasses.replace(sphere, body=body, mooring_stiffness=np.diag([1e4, 0, 0, 0, 0,
                                                                            0]))
    from moorsim.analysis.equilibria import find_equilibria

    x = find_equilibria(_with_drift(case, "mean", _two()))[0][0][0]
    assert x == pytest.approx(T_SURGE * (0.5**2 + 0.3**2) / 1e4, rel=1e-6)
    with pytest.raises(CaseError, match="newman needs the mean drift"):
        VesselSystem(dataclasses.replace(sphere, waves=_two(), drift="newman"))
