"""Mirror symmetry: without a propeller the barge (SPM 3) is symmetric about the current."""

from __future__ import annotations

import numpy as np

from moorsim.analysis.stability import eigenvalues, stability

MIRROR = np.diag([1.0, -1.0, -1.0, 1.0, -1.0, -1.0])  # y, psi, v, r change sign


def test_rhs_is_mirror_equivariant(spm):
    system = spm(3).system
    rng = np.random.default_rng(3)
    for _ in range(20):
        y = rng.normal(0, 1, 6) * system.state_scales() * 0.3
        y[0] -= 1.5 * system.length_m
        assert np.allclose(system.rhs(0, MIRROR @ y), MIRROR @ system.rhs(0, y),
                           rtol=1e-12, atol=1e-14)


def test_symmetric_case_has_mirror_equilibria(spm):
    ds = stability(spm(3).system)
    assert ds.sizes["equilibrium"] == 3
    assert abs(float(ds.y.sel(equilibrium=1))) < 1e-9
    assert abs(float(ds.psi.sel(equilibrium=1))) < 1e-12
    a, b = ds.sel(equilibrium=2), ds.sel(equilibrium=3)
    assert float(a.x) == np.float64(b.x) or abs(float(a.x - b.x)) < 1e-9
    assert abs(float(a.y + b.y)) < 1e-9 and abs(float(a.psi + b.psi)) < 1e-12
    assert np.allclose(np.sort_complex(eigenvalues(ds, 2)), np.sort_complex(eigenvalues(ds, 3)),
                       rtol=1e-9)


def test_propeller_breaks_the_symmetry(spm):
    ds = stability(spm(1).system)
    assert abs(float(ds.psi.sel(equilibrium=1))) > 0.03  # 0.0369 in Table 1
