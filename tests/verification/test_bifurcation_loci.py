"""Two-parameter loci of folds, pitchforks and Hopf points by continuation of the
extended system: normal forms with closed-form loci, and the turret FPSO chart."""

from __future__ import annotations

import numpy as np
import pytest

from moorsim import api
from moorsim.analysis.bifurcation_loci import bialternate, loci, trace, trace_pitchfork
from moorsim.analysis.chart import chart_grid
from moorsim.io.presets import CURRENT, hopf_test


def test_bialternate_eigenvalues_are_pair_sums():
    a = np.random.default_rng(7).normal(size=(6, 6))
    lam = np.linalg.eigvals(a)
    pairs = np.prod([lam[i] + lam[j] for i in range(6) for j in range(i)])
    assert np.linalg.det(bialternate(a)) == pytest.approx(pairs.real, rel=1e-10)
    assert abs(pairs.imag) < 1e-9


class _Member:
    """A two-state vector field at fixed (a, b): the interface the loci use."""

    state_names, length_m = ("x", "y"), 1.0

    def __init__(self, f, jac):
        self.f, self.jac = f, jac

    def residual(self, x):
        return self.f(x)

    def jacobian(self, x):
        return self.jac(x)

    def state_scales(self):
        return np.ones(2)


class _Family:
    """(a, b) -> the member system: the family callable the loci use."""

    def __init__(self, field):
        self.field = field

    def __call__(self, values):
        a, b = values
        return _Member(*self.field(a, b))


def _cusp(a, b):  # x' = a + b x - x^3, y' = -y: folds on 27 a^2 = 4 b^3
    return (lambda x: np.array([a + b * x[0] - x[0] ** 3, -x[1]]),
            lambda x: np.array([[b - 3 * x[0] ** 2, 0.0], [0.0, -1.0]]))


def _hopf(a, b):  # Hopf normal form with mu = a + b: Hopf points on a + b = 0
    mu = a + b
    return (lambda x: np.array([mu * x[0] - x[1], x[0] + mu * x[1]]),
            lambda x: np.array([[mu, -1.0], [1.0, mu]]))


def _pitchfork(a, b):  # x' = (a - b^2) x - x^3, y' = -y: pitchfork of x = 0 on a = b^2
    return (lambda x: np.array([(a - b * b) * x[0] - x[0] ** 3, -x[1]]),
            lambda x: np.array([[a - b * b - 3 * x[0] ** 2, 0.0], [0.0, -1.0]]))


def test_cusp_fold_locus_is_located_to_1e_8():
    # a fold at b = 1: x = 1/sqrt(3), a = -2/(3 sqrt(3))
    x0 = np.array([1 / np.sqrt(3), 0.0])
    lc = trace(_Family(_cusp), "static", x0, -2 / (3 * np.sqrt(3)), 1.0,
               ((-1.0, 0.0), (0.2, 2.0)))
    a, b = lc.points.T
    assert len(a) > 10 and b.min() < 0.3 and b.max() > 1.9
    np.testing.assert_allclose(27 * a**2, 4 * b**3, atol=1e-8)


def test_hopf_locus_of_the_normal_form():
    lc = trace(_Family(_hopf), "hopf", np.zeros(2), 0.0, 0.0, ((-1.0, 1.0), (-1.0, 1.0)))
    a, b = lc.points.T
    assert len(a) > 10 and np.ptp(b) > 1.5
    np.testing.assert_allclose(a + b, 0.0, atol=1e-8)


def test_pitchfork_locus_of_the_normal_form():
    lc = trace_pitchfork(_Family(_pitchfork), np.zeros(2), 0.25, 0.5,
                         ((0.0, 1.0), (0.0, 1.0)))
    a, b = lc.points.T
    assert len(a) > 5 and b.min() < 0.05 and b.max() > 0.95
    np.testing.assert_allclose(a, b * b, atol=1e-7)


@pytest.fixture(scope="module")
def fpso_loci():
    return loci(api.load("garzarios1997-fpso").system, ("turret.x_L", "depth_m"),
                ((0.30, 0.50), (400.0, 2000.0)))


def test_fpso_pitchfork_locus_is_the_closed_form_static_limit(fpso_loci):
    # the static limit is independent of depth (the paper) and equals N_eps/Y_eps of the
    # current model, 0.344036 (data notes: 0.3440); D_cc measured from midship (the CG)
    (pitch,) = [lc for lc in fpso_loci if lc.kind == "pitchfork"]
    assert pitch.points[:, 1].min() == pytest.approx(400.0)
    assert pitch.points[:, 1].max() == pytest.approx(2000.0)
    np.testing.assert_allclose(pitch.points[:, 0], CURRENT.static_turret_limit(), atol=1e-7)


def test_fpso_hopf_locus_of_the_aligned_equilibrium(fpso_loci):
    hopf = [lc for lc in fpso_loci if lc.kind == "hopf"]
    assert len(hopf) == 2
    # the locus reaching the forward edge is A's Hopf boundary (region I below, III above)
    (a_locus,) = [lc for lc in hopf if lc.points[:, 0].max() > 0.49]
    inside = a_locus.points[(a_locus.points[:, 0] > 0.35) & (a_locus.points[:, 0] < 0.5)]
    for x, h in inside[:: max(len(inside) // 6, 1)]:
        assert abs(hopf_test(x, h, 1.0)) < 1e-9  # A's pair on the imaginary axis
        assert hopf_test(x, h - 20.0, 1.0) < 0 < hopf_test(x, h + 20.0, 1.0)


def test_regression_snapshot_fpso_hopf_locus_shallowest_point(fpso_loci):
    # REGRESSION SNAPSHOT (moorsim's own value; the paper's Hopf boundaries need Tanaka's
    # fifth-order derivatives): A's Hopf locus is shallowest at D_cc/L = 0.42, h = 514 m
    (a_locus,) = [lc for lc in fpso_loci if lc.kind == "hopf" and lc.points[:, 0].max() > 0.49]
    inside = a_locus.points[(a_locus.points[:, 0] > 0.35) & (a_locus.points[:, 0] < 0.5)]
    lowest = inside[np.argmin(inside[:, 1])]
    assert 0.40 < lowest[0] < 0.44 and 500 < lowest[1] < 530


def test_fpso_loci_bound_every_region_change_of_the_grid(fpso_loci):
    xs, hs = np.linspace(0.30, 0.50, 11), np.linspace(400.0, 2000.0, 9)
    grid = chart_grid(api.load("garzarios1997-fpso").system, ("turret.x_L", "depth_m"), xs, hs)
    lab = grid.region.values
    assert {str(r) for r in lab.ravel()} == {"I", "II", "III", "IV", "V"}
    curves = [(lc.points - [0.30, 400.0]) / [0.20, 1600.0] for lc in fpso_loci]
    for i in range(len(xs)):
        for j in range(len(hs)):
            for ii, jj in ((i + 1, j), (i, j + 1)):
                if ii < len(xs) and jj < len(hs) and lab[i, j] != lab[ii, jj]:
                    # the straight segment between the two cell centres crosses a locus
                    p = np.array([(xs[i] - 0.30) / 0.2, (hs[j] - 400) / 1600])
                    q = np.array([(xs[ii] - 0.30) / 0.2, (hs[jj] - 400) / 1600])
                    assert any(_crosses(p, q, c) for c in curves), (lab[i, j], xs[i], hs[j])


def _crosses(p, q, curve) -> bool:
    """True when segment p-q intersects the polyline."""
    for u, v in zip(curve[:-1], curve[1:], strict=True):
        d1, d2 = q - p, v - u
        den = d1[0] * d2[1] - d1[1] * d2[0]
        if den == 0:
            continue
        w = u - p
        s = (w[0] * d2[1] - w[1] * d2[0]) / den
        t = (w[0] * d1[1] - w[1] * d1[0]) / den
        if 0 <= s <= 1 and 0 <= t <= 1:
            return True
    return False
