"""Cross-code reference data for the catenary (MoorPy and MoorDyn test suites).

Provenance of every number is in ``peer_catenary_cases.json`` next to this file.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from moorsim import catenary

CASES = json.loads((Path(__file__).parent / "peer_catenary_cases.json").read_text())
KEYS = ("HA", "VA", "HF", "VF", "LBot")


def _values(res) -> dict[str, float]:
    return {k: float(getattr(res, k)) for k in KEYS}


@pytest.mark.parametrize("case", CASES["moorpy"], ids=lambda c: f"moorpy{c['id']}")
def test_moorpy_catenary_solutions(case):
    ours = _values(catenary(*case["in"]))
    if case["id"] == 7:
        # MoorPy's expectation is its straight massless-spring fallback (VA = VF: the line
        # weight is not carried); the exact catenary carries w L = 1113 N and is 2.7 % higher.
        assert ours["VF"] - ours["VA"] == pytest.approx(case["in"][4] * case["in"][2], rel=1e-9)
        # measured 1.027685; held to one unit of the 4th decimal (was 5e-4)
        assert ours["HF"] / case["expected"]["HF"] == pytest.approx(1.0277, abs=1e-4)
    else:  # upstream assertion: rtol 1e-5 on all five values (measured <= 7.3e-6)
        for k in KEYS:
            assert ours[k] == pytest.approx(case["expected"][k], rel=1e-5, abs=1e-6)
    if case["exact"]:  # independent exact solve, printed to 4-8 significant digits
        # (measured <= 7.8e-8)
        for k in KEYS:
            assert ours[k] == pytest.approx(case["exact"][k], rel=2e-7, abs=1e-3)


def test_symmetric_u_equals_two_half_lines():
    # MoorPy test_catenary_symmetricU: a U hung between two ends 20 m above the seabed is
    # two half lines with touchdown, back to back.
    half = catenary(*CASES["symmetric_u"]["half"])
    full = catenary(*CASES["symmetric_u"]["full"])
    assert int(full.profile) == 10 and int(half.profile) == 2
    assert float(full.HF) == pytest.approx(float(half.HF), rel=1e-9)
    assert float(full.VF) == pytest.approx(float(half.VF), rel=1e-9)
    assert float(full.VA) == pytest.approx(-float(half.VF), rel=1e-9)
    assert float(full.LBot) == pytest.approx(2 * float(half.LBot), rel=1e-9)
    obs = CASES["symmetric_u"]["observed_moorpy"]  # measured 1.3e-7 / 7.4e-8 (was 1e-5)
    assert float(half.HF) == pytest.approx(obs["HF"], rel=3e-7)
    assert float(half.VF) == pytest.approx(obs["VF"], rel=3e-7)


@pytest.mark.parametrize("case", CASES["moordyn_chain"], ids=lambda c: c["case"])
def test_moordyn_quasi_static_chain(case):
    res = catenary(*case["in"])
    fair, anchor = float(res.fairlead_tension) / 1e3, float(res.anchor_tension) / 1e3
    # MoorDyn's OrcaFlex-derived static references, its own tolerance of 10 %; measured
    # within 1.0 % (fairlead) and 1.1 % (anchor, WD0050), so held to 2.5 % as well
    assert fair == pytest.approx(case["expected_kN"]["fairlead"], rel=case["rtol"])
    assert anchor == pytest.approx(case["expected_kN"]["anchor"], rel=case["rtol"])
    assert fair == pytest.approx(case["expected_kN"]["fairlead"], rel=0.025)
    assert anchor == pytest.approx(case["expected_kN"]["anchor"], rel=0.025)
    assert fair == pytest.approx(case["exact_fairlead_kN"], abs=0.01)  # exact, frictionless


def test_seabed_friction_against_moorpy():
    # With friction the seabed part carries less tension, stretches less, and the whole
    # line sits tighter: HF rises 0.6 % and HA = HF - cb w LB. MoorPy 1.3.0 agrees to 1e-15.
    ref = CASES["moorpy_friction_run"]
    res = catenary(*ref["in"])
    for k in ("HF", "VF", "HA", "LBot"):
        assert float(getattr(res, k)) == pytest.approx(ref[k], rel=1e-12)
    cb, w = ref["in"][5], ref["in"][4]
    assert float(res.HA) == pytest.approx(float(res.HF) - cb * w * float(res.LBot), rel=1e-12)


def test_lowe_langley_stationary_jumper():
    case = CASES["lowe_langley"]
    res = _values(catenary(*case["in"]))
    for k, v in case["expected_kN"].items():  # measured within 0.072 kN: also held to 0.15
        assert res[k] / 1e3 == pytest.approx(v, abs=case["atol_kN"])
        assert res[k] / 1e3 == pytest.approx(v, abs=0.15)
    for k, v in case["exact_kN"].items():
        assert res[k] / 1e3 == pytest.approx(v, abs=1e-4)


def test_oc3_hywind_line():
    case = CASES["oc3_line1"]
    res = _values(catenary(*case["in"]))
    for k, v in case["exact_kN"].items():
        assert res[k] / 1e3 == pytest.approx(v, abs=0.01)


def test_line_that_moorpy_fails_on():
    case = CASES["hard"]
    res = _values(catenary(*case["in"]))
    for k, v in case["exact"].items():
        assert res[k] == pytest.approx(v, rel=1e-6, abs=1e-6)
