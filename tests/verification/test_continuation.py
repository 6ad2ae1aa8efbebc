"""Continuation: normal forms with known bifurcations, and the SPM cases."""

from __future__ import annotations

import numpy as np
import pytest

from moorsim import api
from moorsim.analysis.branches import continuation
from moorsim.analysis.continuation import Problem, continue_branch, switch_branch
from moorsim.analysis.equilibria import find_equilibria


def test_fold_normal_form_located():
    # x' = mu - 0.3 - (x - 2)^2: fold at mu = 0.3, x = 2
    p = Problem(lambda x, mu: np.array([mu - 0.3 - (x[0] - 2.0) ** 2]), 1)
    br = continue_branch(p, [3.0], 1.3, (-0.5, 2.0), direction=-1)
    (fold,) = [s for s in br.special if s.kind == "fold"]
    assert fold.mu == pytest.approx(0.3, abs=1e-8)
    assert fold.x[0] == pytest.approx(2.0, abs=1e-8)
    assert br.points[-1].x[0] < 2.0  # the branch turned at the fold


def test_pitchfork_normal_form_and_branch_switching():
    # x' = mu x - x^3: branch point at mu = 0 on x = 0, branches x = +-sqrt(mu)
    p = Problem(lambda x, mu: np.array([mu * x[0] - x[0] ** 3]), 1)
    br = continue_branch(p, [0.0], -1.0, (-1.0, 1.0))
    (bp,) = [s for s in br.special if s.kind == "branch point"]
    assert bp.mu == pytest.approx(0.0, abs=1e-8) and abs(bp.x[0]) < 1e-8
    new = switch_branch(p, bp, (-1.0, 1.0))
    assert len(new) == 2
    for b in new:
        for pt in b.points[1:]:
            assert abs(pt.x[0]) == pytest.approx(np.sqrt(pt.mu), rel=1e-7)
            assert pt.unstable == 0  # the bifurcating branches are stable
    assert {np.sign(b.points[-1].x[0]) for b in new} == {1.0, -1.0}
    # the trivial branch loses stability at the branch point
    assert br.points[0].unstable == 0 and br.points[-1].unstable == 1


def _hopf(x, mu):
    r2 = x[0] ** 2 + x[1] ** 2
    return np.array([mu * x[0] - x[1] - x[0] * r2, x[0] + mu * x[1] - x[1] * r2])


def test_hopf_normal_form_located_and_crossing():
    p = Problem(_hopf, 2)
    br = continue_branch(p, [0.0, 0.0], -0.5, (-0.5, 0.5))
    (hopf,) = [s for s in br.special if s.kind == "hopf"]
    assert hopf.mu == pytest.approx(0.0, abs=1e-8)
    assert np.allclose(np.sort(hopf.eigenvalues.imag), [-1.0, 1.0], atol=1e-8)
    for side, sign in ((-1e-3, -1.0), (1e-3, 1.0)):  # Re(lambda) = mu on each side
        lam = np.linalg.eigvals(p.fx(np.zeros(2), side))
        assert np.all(np.sign(lam.real) == sign)


@pytest.fixture(scope="module")
def spm1():
    return api.load("bernitsas1986-spm1").system


def test_spm_fold_in_propeller_thrust_at_the_cubic_discriminant(spm1):
    # heading balance (39): a5 s^3 + a3 s + k a1 = 0; its double root is at
    # k a1 = -sqrt(-4 a3^3 / (27 a5)) with a1 = -5.2763e-5 (case file), a3, a5 of Table 3
    vessel = spm1.case.vessel
    xp = vessel.fairlead_x_m / vessel.length_m
    a3, a5 = xp * -0.01153 + 0.007285, (xp * -0.3005 + 0.009669) / 6.0
    k_fold = np.sqrt(-4 * a3**3 / (27 * a5)) / 5.2763e-5
    ds = continuation(spm1, "propeller_scale", (0.0, 4.0), step=0.02)
    folds = ds.special_mu.values[ds.special_kind.values == "fold"]
    assert folds.size == 1
    assert folds[0] == pytest.approx(k_fold, rel=1e-6)
    below, _ = find_equilibria(spm1, {"propeller_scale": k_fold * 0.99})
    above, _ = find_equilibria(spm1, {"propeller_scale": k_fold * 1.01})
    assert (len(below), len(above)) == (3, 1)  # two equilibria meet and vanish


def test_spm_hopf_eigenvalues_cross_the_axis(spm1):
    ds = continuation(spm1, "propeller_scale", (0.0, 4.0), step=0.02)
    sel = ds.special_kind.values == "hopf"
    assert sel.sum() == 1
    mu_h, psi_h = float(ds.special_mu.values[sel][0]), float(ds.special_psi.values[sel][0])
    counts = []
    for mu in (mu_h - 2e-3, mu_h + 2e-3):
        eqs, _ = find_equilibria(spm1, {"propeller_scale": mu})
        near = min(eqs, key=lambda x: abs(x[2] - psi_h))
        lam = np.linalg.eigvals(spm1.jacobian(near, {"propeller_scale": mu}))
        counts.append(int(np.sum(lam.real > 0)))
    assert abs(counts[0] - counts[1]) == 2  # a complex pair crosses


def test_spm_continuation_in_hawser_length_passes_through_table1(paper_tables):
    # start from a 50 m hawser; at lw = L = 58.3875 m the branches must pass through the
    # Table 1 points of case 1 (x/L, y/L within 2e-3)
    loaded = api.load("bernitsas1986-spm1", ["hawser.working_length_m=50.0"])
    big_l = loaded.system.length_m
    ds = continuation(loaded.system, "working_length", (45.0, 65.0), step=0.02)
    rows = paper_tables["table1_critical_points"]["cases"]["1 barge, propeller, nylon"]
    found = []
    for b in np.unique(ds.branch.values):
        sel = ds.branch.values == b
        mu, xl, yl = ds.mu.values[sel], ds.x_L.values[sel], ds.y_L.values[sel]
        for i in range(mu.size - 1):
            if (mu[i] - big_l) * (mu[i + 1] - big_l) <= 0 and mu[i] != mu[i + 1]:
                f = (big_l - mu[i]) / (mu[i + 1] - mu[i])
                found.append((xl[i] + f * (xl[i + 1] - xl[i]), yl[i] + f * (yl[i + 1] - yl[i])))
    for y, _psi, x, _l, _t in rows.values():
        assert min(abs(fx - x) + abs(fy - y) for fx, fy in found) < 2e-3
