"""Verification of ``moorsim.catenary``: closure, stiffness, symmetry, closed forms."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from moorsim import CaseError, catenary
from moorsim.physics.catenary import closure
from moorsim.physics.random_lines import random_lines


def test_closure_on_100000_random_physical_lines():
    lines = random_lines(100_000, seed=2026)
    res = catenary(**lines)  # raises if any line fails: zero failures allowed
    assert set(np.unique(res.profile)) >= {1, 2, 3, 4, 5, 10}  # every profile is exercised
    xs, zs = closure(res, lines["length"], lines["ea"], lines["w"], lines["cb"])
    scale = np.maximum.reduce([lines["length"], lines["xf"], np.abs(lines["zf"])])
    slack = np.isin(res.profile, (4, 5))  # slack lines only bound the span from above
    ex = np.where(slack, np.maximum(lines["xf"] - xs, 0.0), np.abs(xs - lines["xf"])) / scale
    ez = np.abs(zs - lines["zf"]) / scale
    assert np.all(np.isfinite(ex)) and np.all(np.isfinite(ez))
    assert ex.max() < 1e-9 and ez.max() < 1e-9  # measured: 7e-12 and 3e-12
    for name in ("HF", "VF", "HA", "VA", "LBot"):
        assert np.all(np.isfinite(getattr(res, name)))
    assert np.all(res.HF >= 0) and np.all(res.LBot >= 0) and np.all(res.HA <= res.HF + 1e-9)


def _fd_stiffness(line, h):
    xf, zf, L, ea, w, cb = line
    k = np.empty((2, 2))
    for j, (dx, dz) in enumerate([(h, 0.0), (0.0, h)]):
        p = catenary(xf + dx, zf + dz, L, ea, w, cb)
        m = catenary(xf - dx, zf - dz, L, ea, w, cb)
        k[0, j] = (float(p.HF) - float(m.HF)) / (2 * h)
        k[1, j] = (float(p.VF) - float(m.VF)) / (2 * h)
    return k


def test_analytic_stiffness_matches_finite_differences():
    lines = random_lines(3000, seed=5)
    res = catenary(**lines)
    rng = np.random.default_rng(0)
    checked = {p: 0 for p in (1, 2, 3, 4, 5, 10)}
    cols = ("xf", "zf", "length", "ea", "w", "cb")
    for i in rng.permutation(3000):
        p = int(res.profile[i])
        if p not in checked or checked[p] >= 25:
            continue
        line = [float(lines[c][i]) for c in cols]
        h = 1e-6 * line[2]
        if line[1] - h < min(line[5], 0.0) or line[0] < h:
            continue  # a perturbation would put the fairlead below the seabed
        fd = _fd_stiffness(line, h)
        same = all(int(catenary(*(line[0] + s * a, line[1] + s * b, *line[2:])).profile) == p
                   for a, b in ((h, 0), (0, h)) for s in (1, -1))
        if not same:
            continue  # at a profile boundary the derivative jumps
        k = res.stiffness[i]
        scale = np.abs(k).max() + 1e-9
        assert np.allclose(k, fd, rtol=2e-4, atol=2e-4 * scale), (p, line, k, fd)
        checked[p] += 1
    assert min(checked.values()) >= 10, checked


def test_mirrored_line_equals_reversed_line():
    # anchor off the seabed and fairlead below it: solving it is the same line seen from
    # the other end (ends swapped, heights above the seabed exchanged)
    xf, zf, L, ea, w, ha = 300.0, -80.0, 380.0, 8e8, 900.0, 200.0
    down = catenary(xf, zf, L, ea, w, -ha)
    up = catenary(xf, -zf, L, ea, w, -(ha + zf))
    assert float(down.HF) == pytest.approx(float(up.HA), rel=1e-10)
    assert float(down.VF) == pytest.approx(-float(up.VA), rel=1e-10)
    assert float(down.VA) == pytest.approx(-float(up.VF), rel=1e-10)


def test_symmetric_line_has_symmetric_ends():
    res = catenary(200.0, 0.0, 260.0, 1e9, 500.0, -500.0)  # level ends, sag clear of seabed
    assert float(res.VF) == pytest.approx(-float(res.VA), rel=1e-12)
    assert float(res.VF) == pytest.approx(0.5 * 500.0 * 260.0, rel=1e-12)


@pytest.mark.parametrize("h_over_w", [50.0, 300.0, 2000.0])
def test_inextensible_limit_matches_closed_form(h_over_w):
    # classical catenary with its vertex at the anchor: x = a asinh(L/a), z = a (cosh(x/a) - 1)
    w, L = 1000.0, 500.0
    a = h_over_w
    xf, zf = a * np.arcsinh(L / a), a * (np.cosh(a * np.arcsinh(L / a) / a) - 1.0)
    res = catenary(xf, zf, L, 1e20, w, 0.0)
    assert float(res.HF) == pytest.approx(w * a, rel=1e-8)
    assert float(res.VF) == pytest.approx(w * L, rel=1e-8)
    assert float(res.LBot) == pytest.approx(0.0, abs=1e-6 * L)


def test_elastic_vertical_and_straight_lines():
    hang = catenary(0.0, 110.0, 100.0, 1e7, 50.0, 0.0)  # taut vertical: ZF = L + stretch
    vf = (110.0 - 100.0) * 1e7 / 100.0 + 0.5 * 50.0 * 100.0
    assert float(hang.VF) == pytest.approx(vf, rel=1e-12) and float(hang.HF) == 0.0
    spring = catenary(30.0, 40.0, 49.0, 1e6, 0.0)  # massless: T = EA (d - L)/L
    assert float(spring.fairlead_tension) == pytest.approx(1e6 * 1.0 / 49.0, rel=1e-12)
    slack = catenary(30.0, 40.0, 60.0, 1e6, 0.0)
    assert float(slack.fairlead_tension) == 0.0


def test_garza_rios_table1_identity_check_not_a_reproduction():
    # IDENTITY CHECK of the catenary solver, not a reproduction of the paper: Garza-Rios &
    # Bernitsas (1997), Table 1 lists the total fairlead tension T = P_H + w h of a leg with
    # touchdown (horizontal pretensions P_H in % of ABS = 5159 kN, depths h, w = 1510 N/m),
    # and T = H + w h holds for any inextensible catenary with touchdown. 12 of its 30
    # values (the 2 % and 2.5 % rows, missing from the OCR) were computed with this very
    # formula, and 3 OCR digit slips of the other rows corrected with it; so the table
    # tests that the solver obeys the identity, and counts as no published comparison.
    # Each point is solved: the anchor radius is found that gives HF = P_H (leg length
    # 5 h); T then comes from the solved catenary, not from the formula. Measured: T equals
    # P_H + w h to 1.7e-12 (relative; was held to 1e-9) and the tabulated value to
    # 0.005 kN (its rounding to 0.01 kN).
    data = json.loads((Path(__file__).parents[1] / "data" / "garzarios1997_tms.json").read_text())
    table = data["table1_total_tension_kN"]
    w = data["mooring_lines"]["weight_per_length_N_per_m"]
    ea = 1e18  # the paper's lines are inextensible
    for row in table["rows"].values():
        ph = row["P_H_kN"] * 1e3
        for h, t_kn in zip(table["water_depth_m"], row["T_kN"], strict=True):
            L = 5.0 * h
            xf = brentq(lambda x, h=h, L=L, ph=ph: float(catenary(x, h, L, ea, w).HF) - ph,
                        L - h + 1e-6, L, xtol=1e-13)
            res = catenary(xf, h, L, ea, w)
            assert int(res.profile) == 2
            t = float(res.fairlead_tension)
            assert t == pytest.approx(ph + w * h, rel=1e-11)
            assert t / 1e3 == pytest.approx(t_kn, abs=0.006)  # table printed to 0.01 kN


@pytest.mark.parametrize("args,fragment", [
    ((100, 50, -5, 1e9, 100), "length = -5.0 is not allowed"),
    ((100, 50, 0, 1e9, 100), "length = 0.0 is not allowed"),
    ((100, 50, 200, 0, 100), "ea = 0.0 is not allowed"),
    ((-1, 50, 200, 1e9, 100), "xf = -1.0 is not allowed"),
    ((100, -10, 200, 1e9, 100, 0.0), "fairlead is below the seabed"),
    ((100, -30, 200, 1e9, 100, -20.0), "fairlead is below the seabed"),
    ((np.nan, 50, 200, 1e9, 100), "give a finite number"),
])
def test_bad_input_names_the_line(args, fragment):
    with pytest.raises(CaseError, match=fragment) as err:
        catenary(*args)
    assert "line 0" in str(err.value)


def test_bad_input_in_a_batch_names_that_line():
    with pytest.raises(CaseError, match=r"line 2: length = -1.0"):
        catenary([100, 100, 100], 50, [200, 200, -1], 1e9, 100)
    with pytest.raises(CaseError, match=r"leg B: ea"):
        catenary([100, 100], 50, 200, [1e9, -3], 100, names=np.array(["leg A", "leg B"]))


def test_broadcasting_shapes():
    res = catenary(np.linspace(300, 400, 5)[:, None], np.array([100.0, 150.0]), 500.0, 1e9, 800)
    assert res.HF.shape == (5, 2) and res.stiffness.shape == (5, 2, 2, 2)
    single = catenary(350.0, 150.0, 500.0, 1e9, 800)
    assert float(res.HF[2, 1]) == pytest.approx(float(single.HF), rel=1e-14)
