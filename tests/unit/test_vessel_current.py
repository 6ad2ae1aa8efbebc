"""The large-drift current model of a vessel case (``current_model``): the same
models as the slow-motion kinds, on the velocity relative to the water. Its load sets
the equilibrium in a current, and it damps the slow motions with or without one."""

from __future__ import annotations

import pathlib

import numpy as np
import pytest
import yaml

import moorsim.cases
from moorsim import api
from moorsim.analysis.equilibria import find_equilibria
from moorsim.io.casefile import read_raw

MODEL = {"model": "crossflow-strip", "length_m": 100.0, "beam_m": 100.0, "draft_m": 20.0,
         "block_coefficient": 0.3, "wetted_area_m2": 9000.0}


def _case(tmp_path, **fields) -> pathlib.Path:
    raw = read_raw("iea15-semi-decay")
    raw["hydro"]["wamit"] = str(pathlib.Path(moorsim.cases.__file__).parent
                                / "data" / "iea15-semi" / "IEA-15-240-RWT-UMaineSemi")
    raw.update(fields)
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(raw))
    return path


def test_a_beam_current_pushes_the_semi_downstream(tmp_path):
    # 1 m/s towards +y on the strip model: the equilibrium moves towards +y and the
    # lines' restoring balances the model's own sway load there (checked by the
    # residual); without the model the current moves next to nothing (kinematics only)
    current = {"speed_mps": 1.0, "direction_deg": 90.0}
    with_model = api.load(str(_case(tmp_path, current=current, current_model=MODEL)))
    x = find_equilibria(with_model.system)[0][0]
    assert x[1] > 0.5  # measured 8.65 m (and 0.68 m in x: the three lines are not
    # symmetric about the y axis)
    assert np.abs(with_model.system.residual(x)[6:12]).max() < 1e-8
    bare = api.load(str(_case(tmp_path, current=current))).system
    # only the state-space fit's steady-state error on the relative velocity remains
    # (its memory force at zero frequency is not exactly zero): measured 0.76 mm
    assert np.abs(find_equilibria(bare)[0][0][:2]).max() < 0.01


def test_the_model_damps_the_slow_sway(tmp_path):
    # the linearised sway damping at rest in a 0.5 m/s current: positive with the model
    # (the square-law cross flow on the relative velocity), about zero without it
    from moorsim.analysis.frequency import linearised

    current = {"speed_mps": 0.5, "direction_deg": 0.0}
    damped = api.load(str(_case(tmp_path, current=current, current_model=MODEL))).system
    bare = api.load(str(_case(tmp_path, current=current))).system
    assert linearised(damped)[1][1, 1] > 1e4
    assert linearised(bare)[1][1, 1] == pytest.approx(0.0, abs=1.0)


def test_a_current_model_without_its_wetted_area_is_refused(tmp_path):
    from moorsim.errors import CaseError

    bad = {k: v for k, v in MODEL.items() if k != "wetted_area_m2"}
    with pytest.raises(CaseError, match="wetted_area_m2"):
        api.load(str(_case(tmp_path, current_model=bad)))


def test_a_vessel_at_rest_in_a_current_stays_at_rest(tmp_path):
    # the start at the equilibrium is at rest over ground (u, v minus the current), and
    # the radiation is driven by the motion over ground, so nothing moves: measured
    # 1e-9 m over 200 s (before: the body started at the current's speed over ground and
    # the fit's steady-state gain loaded it)
    from moorsim.analysis.simulate import simulate
    from moorsim.model.case import InitialCondition

    current = {"speed_mps": 1.0, "direction_deg": 30.0}
    system = api.load(str(_case(tmp_path, current=current, current_model=MODEL))).system
    x_eq = find_equilibria(system)[0][0]
    ds = simulate(system, t_end_s=200.0, output_step_s=0.5,
                  initial=InitialCondition(from_equilibrium=1))  # no decay offsets
    for k, name in enumerate(("x", "y", "z", "roll", "pitch", "psi")):
        assert np.max(np.abs(ds[name].values - x_eq[k])) < 1e-6, name
    assert np.allclose(system.radiation_velocity(x_eq), 0.0, atol=1e-12)
