"""Wind on a vessel in waves: the steady load of the coefficient model at the relative
wind angle sets the calm-water equilibrium, and gusts make the load vary about it."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from moorsim import api
from moorsim.analysis.equilibria import find_equilibria
from moorsim.analysis.simulate import simulate
from moorsim.physics import wind_coefficients as wc
from moorsim.physics.wind import gusts
from moorsim.system.vessel import VesselSystem


def _case(**changes):
    case = api.load("oes-sphere-decay").case
    body = dataclasses.replace(case.body, fixed=(False, True, True, True, True, True),
                               linear_damping=np.diag([2e4, 0, 0, 0, 0, 0]))
    model = wc.OcimfWindModel("loaded", 100.0, 200.0, 10.0)
    return dataclasses.replace(case, body=body, wind_model=model, wind_speed_mps=20.0,
                               wind_direction_rad=0.0,
                               mooring_stiffness=np.diag([1e4, 0, 0, 0, 0, 0]), **changes)


def test_steady_wind_offsets_the_equilibrium():
    case = _case()
    fx = case.wind_model.loads(20.0, 0.0, 0.0)[0]
    assert fx > 0
    x = find_equilibria(VesselSystem(case))[0][0][0]
    assert x == pytest.approx(fx / 1e4, rel=1e-6)


def test_gusts_make_the_load_vary_about_the_mean():
    g = gusts("npd", 20.0, 300, 0.002, 0.5, seed=3)
    system = VesselSystem(_case(gusts=g))
    assert system.forced()
    ds = simulate(system, t_end_s=600.0, output_step_s=0.25)
    x = ds.statistics.sel(channel="x")
    mean_x = find_equilibria(system)[0][0][0]
    # the load is quadratic in the speed: gusts raise the mean a little (sigma_U^2/U^2)
    assert float(x.sel(statistic="mean")) == pytest.approx(mean_x, rel=0.15)
    assert float(x.sel(statistic="std")) > 0.05 * mean_x


def test_a_fixed_step_beyond_rk4_stability_is_refused():
    # the radiation states' fastest eigenvalue bounds the RK4 step (|lambda| h <= 2.5)
    from moorsim.errors import CaseError

    system = VesselSystem(_case())
    with pytest.raises(CaseError, match=r"simulation.time_step_s: 0.5 s is too long"):
        simulate(system, t_end_s=10.0, output_step_s=0.5)
