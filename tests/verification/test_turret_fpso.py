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


def test_static_turret_limit_against_the_paper_predicted():
    # PREDICTED, and different from the paper for a known cause. Garza-Rios & Bernitsas
    # (1997), text on Fig. 3: for D_cc/L below about 0.36 the dynamics about A do not
    # depend on depth or pretension (the static limit; the print gives two digits,
    # 0.355-0.365). moorsim's current model (Leite et al. 1998, short wing + cross flow,
    # with Clarke's linear slopes at head current) puts the limit at N_eps/Y_eps =
    # (1/2 + 2.4 T/L)/(1 + 0.4 C_B B/T) = 0.3440 L from midship (= the CG here): 0.016 L
    # (4.2 m, -4.4 %) aft of the paper's. The cause: the limit is the ratio of the yaw
    # moment to the sway force slope at small drift, and the paper's comes from its own
    # (Tanaka's fifth-order) hull derivatives, which are not public, where moorsim's comes
    # from Clarke's regression formulas; no depth, pretension or line setting moves it.
    # (On L_OA instead of L_wl it would be 0.340.) Measured difference 0.016 L, enforced
    # 0.03 L; the sign (moorsim aft of the paper) is asserted too.
    paper = 0.36
    ours = CURRENT.static_turret_limit()
    assert ours == pytest.approx(0.3440, abs=5e-5)
    assert ours == pytest.approx(paper, abs=0.03) and ours < paper


@pytest.mark.parametrize("depth,pretension", [(400.0, 2.5), (1000.0, 1.0), (2000.0, 1.5)])
def test_static_stability_limit_by_continuation_matches_the_closed_form(depth, pretension):
    # Self-consistency (moorsim against moorsim, not the paper): the aligned equilibrium A
    # loses static stability (a pitchfork to B/B') at the turret position x_T/L =
    # N_eps/Y_eps = 0.3440 of the current model, measured from midship (= the CG here),
    # whatever the depth and pretension (the paper's statement; its own value, about 0.36,
    # differs for the cause given in test_static_turret_limit_against_the_paper_predicted).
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
