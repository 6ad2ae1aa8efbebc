"""Two-parameter Hopf locus of the turret FPSO against the grid classification."""

from __future__ import annotations

import numpy as np
import pytest

from moorsim.analysis.fpso_loci import hopf_locus, hopf_test, static_locus


@pytest.fixture(scope="module")
def locus():
    return hopf_locus(1.0, step=0.08)


def test_hopf_locus_separates_stable_and_oscillatory_A(locus):
    assert len(locus) > 8
    for x, h in locus[:: max(len(locus) // 6, 1)]:
        assert abs(hopf_test(x, h, 1.0)) < 1e-9  # on the locus
        # a short step either side in depth changes the sign of A's critical pair
        below, above = hopf_test(x, h - 25.0, 1.0), hopf_test(x, h + 25.0, 1.0)
        assert below * above < 0


def test_hopf_locus_shape_at_lowest_pretension(locus):
    # measured: shallowest at about D_cc/L = 0.42, h = 512 m; crosses the static limit
    # (0.3440) near h = 970 m and reaches the deep edge of the box near 0.33 L
    lowest = locus[np.argmin(locus[:, 1])]
    assert 0.40 < lowest[0] < 0.44 and 480 < lowest[1] < 540
    crossing = locus[np.argmin(np.abs(locus[:, 0] - static_locus()[0, 0]))]
    assert 850 < crossing[1] < 1100
