"""Bifurcation loci of the Garza-Rios & Bernitsas (1997) FPSO in the (D_cc/L, h) plane."""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from ..system.garzarios1997 import CURRENT, fpso_case
from ..system.turret import TurretSystem
from .locus import trace_locus

BOX = ((0.30, 0.50), (400.0, 2000.0))


def hopf_test(turret_x_L: float, depth: float, pretension: float) -> float:
    """Real part [1/s] of A's critical complex eigenvalue pair (the largest)."""
    system = TurretSystem(fpso_case(depth, pretension, turret_x_L))
    a = system.equilibrium([0.0, 0.0, 0.0, 0.0])
    lam = np.linalg.eigvals(system.jacobian(a))
    pairs = lam[np.abs(lam.imag) > 1e-9 * np.abs(lam).max()]
    return float(pairs.real.max())


def hopf_locus(pretension: float, step: float = 0.04) -> np.ndarray:
    """Points (D_cc/L, h) of A's Hopf boundary inside BOX (empty if it has none): started
    from a sign change of the test along a column of the box."""
    for x in np.linspace(BOX[0][0], BOX[0][1], 11):
        hs = np.linspace(*BOX[1], 9)
        vals = [hopf_test(x, h, pretension) for h in hs]
        for i in range(len(hs) - 1):
            if vals[i] * vals[i + 1] < 0:
                h0 = brentq(lambda h, x=x: hopf_test(x, h, pretension), hs[i], hs[i + 1],
                            xtol=1e-3)
                return trace_locus(lambda a, b: hopf_test(a, b, pretension), (x, h0), BOX,
                                   step=step)
    return np.zeros((0, 2))


def static_locus() -> np.ndarray:
    """The static (pitchfork) boundary: D_cc/L = N_eps/Y_eps at every depth."""
    x = CURRENT.static_turret_limit()
    return np.array([[x, BOX[1][0]], [x, BOX[1][1]]])
