"""Current-load models behind one interface: the cross-flow strip integral (closed form
against quadrature) and Taylor derivatives, each a drop-in for the turret system."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import quad

from moorsim import api
from moorsim.analysis.branches import continuation
from moorsim.numerics.newton import newton
from moorsim.physics.current_models import CrossFlowStripModel, hoerner_cd, strip_integrals

L = 259.4


def _equilibrium(s, q0, p=None) -> np.ndarray:
    """Equilibrium near the rest state at position q0 = (x, y, psi, theta)."""
    return newton(lambda z: s.residual(z, p), lambda z: s.jacobian(z, p),
                  s.rest_state(np.asarray(q0, float), p), **s.newton_options(p)).x


@pytest.mark.parametrize("v, r", [(0.5, 1e-3), (0.1, 3e-3), (-0.2, 0.01), (0.3, 0.0),
                                  (0.0, 2e-3), (1e-3, -5e-3)])
def test_strip_integrals_are_exact(v, r):
    pts = [-v / r] if r and abs(v / r) < L / 2 else None
    e0 = quad(lambda x: (v + x * r) * abs(v + x * r), -L / 2, L / 2, points=pts)[0]
    e1 = quad(lambda x: x * (v + x * r) * abs(v + x * r), -L / 2, L / 2, points=pts)[0]
    i0, i1 = strip_integrals(np.float64(v), np.float64(r), L)
    assert i0 == pytest.approx(e0, rel=1e-12, abs=1e-12)
    assert i1 == pytest.approx(e1, rel=1e-12, abs=1e-9)


def test_strip_integrals_are_complex_step_safe():
    for v, r in [(0.5, 1e-3), (0.05, 3e-3)]:
        cs = np.imag(strip_integrals(v + 1e-30j, r, L)[0]) / 1e-30
        fd = (strip_integrals(v + 1e-7, r, L)[0] - strip_integrals(v - 1e-7, r, L)[0]) / 2e-7
        assert cs == pytest.approx(fd, rel=1e-7)


def test_beam_current_drag_is_hoerners():
    # B/2T = 1.336 of the Garza-Rios tanker: C_D = 0.754 (shared/data D1)
    assert hoerner_cd(43.1, 16.13) == pytest.approx(0.754, abs=1e-3)
    m = CrossFlowStripModel(L, 43.1, 16.13, 0.83, 16393.0)
    y = m.loads(0.0, 1.0)[1]
    assert y == pytest.approx(0.5 * 1025 * L * 16.13 * m.cd, rel=1e-12)


STRIP = ["current_model.model=crossflow-strip", "current_model.cross_flow_cy=null"]
K = np.pi * 16.13 / L
HALF = 0.5 * 1025 * L * 16.13
DERIV = ["current_model.model=derivatives", "current_model.wetted_area_m2=null",
         "current_model.cross_flow_cy=null",
         f"current_model.X={{'u|u|': {-HALF * 0.004!r}}}",
         f"current_model.Y={{'v|u|': {-HALF * 0.3686!r}, 'v|v|': {-HALF * 0.754!r}}}",
         f"current_model.N={{'v|u|': {-HALF * L * 0.1268!r}}}"]


@pytest.mark.parametrize("sets, limit", [
    (STRIP, 0.344036),  # the same Clarke slopes as Leite: N_eps/Y_eps
    (DERIV, 0.1268 / 0.3686),  # N_v/Y_v of the given derivatives
])
def test_drop_in_models_give_their_static_turret_limit(sets, limit):
    loaded = api.load("garzarios1997-fpso", sets)
    a = _equilibrium(loaded.system, [0.0, 0.0, 0.0, 0.0])
    assert np.max(np.abs(loaded.system.residual(a))) < 1e-9
    ds = continuation(loaded.system, "turret.x_L", (0.25, 0.45), 0.02,
                      case_hash=loaded.case_hash)
    kinds = list(ds.special_kind.values)
    assert "branch point" in kinds
    assert ds.special_mu.values[kinds.index("branch point")] == pytest.approx(limit, abs=1e-5)
