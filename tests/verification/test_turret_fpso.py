"""Turret FPSO of Garza-Rios & Bernitsas (1997) with the Leite et al. current model."""

from __future__ import annotations

import numpy as np
import pytest

from moorsim.analysis.continuation import Problem, continue_branch
from moorsim.io.presets import CURRENT, L, fpso_case
from moorsim.numerics.newton import newton
from moorsim.system.moored import MooredSystem


def _equilibrium(s: MooredSystem, q0, p=None) -> np.ndarray:
    """Equilibrium near the rest state at position q0 = (x, y, psi, theta)."""
    return newton(lambda z: s.residual(z, p), lambda z: s.jacobian(z, p),
                  s.rest_state(np.asarray(q0, float), p), **s.newton_options(p)).x


def _problem(system: MooredSystem) -> Problem:
    return Problem(lambda x, mu: system.residual(x, {"turret_x": mu}), 8,
                   fx=lambda x, mu: system.jacobian(x, {"turret_x": mu}),
                   x_scale=system.state_scales(), mu_scale=0.4 * L)


@pytest.mark.parametrize("depth,pretension", [(400.0, 2.5), (1000.0, 1.0), (2000.0, 1.5)])
def test_static_stability_limit_by_continuation(depth, pretension):
    # The aligned equilibrium A loses static stability (a pitchfork to B/B') at the turret
    # position x_T/L = N_eps/Y_eps = (1/2 + 2.4 T/L)/(1 + 0.4 C_B B/T) = 0.3440, measured
    # from midship (= the CG here), whatever the depth and pretension (the paper's
    # statement; its own model put it at about 0.36).
    system = MooredSystem(fpso_case(depth, pretension, 0.40))
    a = _equilibrium(system, [0.0, 0.0, 0.0, 0.0])
    branch = continue_branch(_problem(system), a, 0.40 * L, (0.25 * L, 0.55 * L), step=0.02,
                             direction=-1)
    bps = [s for s in branch.special if s.kind == "branch point"]
    assert len(bps) == 1
    assert bps[0].mu / L == pytest.approx(CURRENT.static_turret_limit(), abs=1e-6)
    assert abs(bps[0].x[1]) < 1e-6 and abs(bps[0].x[2]) < 1e-9  # on the aligned branch


def test_aligned_equilibrium_and_the_paper_fig6_point():
    # Fig. 6 of the paper: D_cc/L = 0.40, h = 1000 m, P_H1 lies in region III (A unstable
    # through a Hopf bifurcation, limit cycle about A); with the Leite model A has an
    # unstable complex pair there too, and no unstable real eigenvalue.
    system = MooredSystem(fpso_case(1000.0, 1.0, 0.40))
    a = _equilibrium(system, [0.0, 0.0, 0.0, 0.0])
    assert abs(a[1]) < 1e-9 and abs(a[2]) < 1e-12  # symmetric: on the current axis
    lam = np.linalg.eigvals(system.jacobian(a))
    unstable = lam[lam.real > 0]
    assert unstable.size == 2 and np.all(np.abs(unstable.imag) > 0)
