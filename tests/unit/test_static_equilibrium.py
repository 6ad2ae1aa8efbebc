"""The one statics entry point of the CLI and the study
(:func:`moorsim.analysis.statics.static_equilibrium`): a System with a hull-less line
statics gives its lines' equilibrium, any other its equilibria; and the shared degree
parser the CLI uses."""

from __future__ import annotations

import numpy as np
import pytest

from moorsim import api
from moorsim.analysis.equilibria import equilibria
from moorsim.analysis.statics import static_equilibrium, statics
from moorsim.io.schema import degree_values


def test_a_mooring_case_gives_its_lines_statics():
    loaded = api.load("spread3-chain-200m")
    ds = static_equilibrium(loaded.system, loaded.case_hash)
    ref = statics(loaded.case.mooring, loaded.case.steady_load, loaded.case.name,
                  loaded.case_hash)
    assert ds.attrs["analysis"] == "statics" and ds.attrs["load_N"] == ref.attrs["load_N"]
    np.testing.assert_array_equal(ds.position.values, ref.position.values)
    np.testing.assert_array_equal(ds.stiffness.values, ref.stiffness.values)


def test_a_damaged_turret_drops_its_line():
    loaded = api.load("turret4-chain-200m")
    damaged = loaded.system.without_line("T1")
    ds = static_equilibrium(damaged, loaded.case_hash)
    ref = statics(loaded.case.mooring.without(["T1"]), loaded.case.steady_load,
                  loaded.case.name, loaded.case_hash)
    assert list(ds.line.values) == ["T2", "T3", "T4"]
    np.testing.assert_array_equal(ds.fairlead_tension.values, ref.fairlead_tension.values)


def test_six_dof_statics_as_a_dataset():
    loaded = api.load("spread3-chain-200m")
    ds = static_equilibrium(loaded.system, dof=6)
    assert ds.attrs["analysis"] == "statics6" and ds.attrs["iterations"] > 0
    assert list(ds.dof.values) == ["x", "y", "z", "roll", "pitch", "yaw"]
    assert ds.stiffness.shape == (6, 6) and np.all(np.diag(ds.stiffness.values) > 0)


def test_an_spm_gives_its_equilibria_and_no_stiffness():
    system = api.load("bernitsas1986-spm1").system
    ds = static_equilibrium(system)
    ref = equilibria(system)
    assert ds.attrs["analysis"] == "equilibria" and ds.sizes == ref.sizes
    np.testing.assert_array_equal(ds.psi.values, ref.psi.values)
    assert static_equilibrium(system, stiffness=True) is None


@pytest.mark.parametrize(("text", "why"), [
    ("0,x", "expected comma-separated degrees"), ("", "expected comma-separated degrees"),
    ("nan", "allowed finite angles"), ("0,-inf", "allowed finite angles"),
    ("361", "within +-360 deg"),
])
def test_degree_values_refuse_with_the_rule_broken(text, why):
    with pytest.raises(ValueError, match=why.replace("+", r"\+")):
        degree_values(text)


def test_degree_values():
    assert degree_values("0, 30,-360,360") == [0.0, 30.0, -360.0, 360.0]
