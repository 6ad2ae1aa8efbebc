"""Leite et al. (1998) current model: published identities and the evaluated table."""

from __future__ import annotations

import numpy as np
import pytest

from moorsim.conventions import KNOT
from moorsim.physics.current_loads import LeiteCurrentModel

# Garza-Rios & Bernitsas (1997) tanker: L 259.4 m, B 43.1 m, T 16.13 m, C_B 0.83;
# S, C_Y and l_Y as evaluated in shared/data/current_loads/models_data.md, table D2
GR97 = LeiteCurrentModel(259.4, 43.1, 16.13, 0.83, 16393.0, 0.754, 0.05)

# table D2 (third-party evaluation of the same formulas at U_r = 2 kn, printed to 4
# decimals): an implementation cross-check, not a measurement. Measured: within 1.8e-4
# (C2 at 15 deg; all others <= 4e-5); enforced 4e-4 (was 1.5e-3)
D2 = {15: (+0.0025, +0.138, -0.0676), 45: (-0.0281, +0.547, -0.1390),
      90: (0.0, +0.754, -0.0328), 135: (+0.0281, +0.547, +0.0563), 180: (-0.0091, 0.0, 0.0)}


@pytest.mark.parametrize("deg", sorted(D2))
def test_coefficients_match_the_evaluated_table(deg):
    c1, c2, c6 = GR97.coefficients(np.radians(deg), 2.0 * KNOT)
    e1, e2, e6 = D2[deg]
    assert (c1, c2, c6) == pytest.approx((e1, e2, e6), abs=4e-4)


def test_beam_current_and_head_current_slopes():
    c1, c2, c6 = GR97.coefficients(np.pi / 2, 1.0)
    assert c2 == pytest.approx(GR97.cross_flow_cy, rel=1e-12)  # C2(90 deg) = C_Y exactly
    # slopes at head current are Clarke's linear derivatives, with their signs: water
    # moving a little to port (w_y > 0, flow angle just under 180 deg) pushes the hull to
    # port (C2 > 0) at a centre of pressure ahead of midship, so the bow turns to port,
    # away from the current (C6 > 0: the destabilising Munk moment); the mirror flow angle
    # reverses both. Measured: the finite difference is 1.8e-6 (relative) off the slope.
    assert GR97.lift_slope > 0 and GR97.moment_slope > 0
    eps = 1e-6
    for gamma, sign in ((np.pi - eps, 1.0), (np.pi + eps, -1.0)):
        _, c2e, c6e = GR97.coefficients(gamma, 1.0)
        assert c2e / eps == pytest.approx(sign * GR97.lift_slope, rel=4e-6)
        assert c6e / eps == pytest.approx(sign * GR97.moment_slope, rel=4e-6)


def test_static_turret_limit_closed_form():
    # x_crit/L = (1/2 + 2.4 T/L)/(1 + 0.4 C_B B/T) = 0.344 for this tanker (report §8)
    assert GR97.static_turret_limit() == pytest.approx(0.3440, abs=1e-4)


def test_mirror_symmetry_and_complex_step():
    x1, y1, n1 = GR97.loads(-1.0, 0.3, 0.001)
    x2, y2, n2 = GR97.loads(-1.0, -0.3, -0.001)
    assert (x1, y1, n1) == pytest.approx((x2, -y2, -n2), rel=1e-12)
    h = 1e-30
    z = GR97.loads(-1.0 + 0j, 0.3 + 1j * h, 0.0)[1]
    fd = (GR97.loads(-1.0, 0.3 + 1e-6, 0.0)[1] - GR97.loads(-1.0, 0.3 - 1e-6, 0.0)[1]) / 2e-6
    assert np.imag(z) / h == pytest.approx(fd, rel=1e-6)
