"""Qualitative regions of a turret mooring (Garza-Rios & Bernitsas 1997, Fig. 3) from its
equilibria: the aligned equilibrium A and, where A is statically unstable, the off-axis
equilibrium B (B' is its mirror), classified by their eigenvalues (the paper's
definitions):

* I   A stable;
* II  A statically unstable (pitchfork), B/B' stable;
* III A dynamically unstable (Hopf: an unstable complex pair only);
* IV  A unstable both ways (II and III merged);
* V   A statically unstable, B/B' dynamically unstable.

(Region IV is told from V here by A's complex pair: unstable in IV, stable in V.) What
the trajectories do in each region was checked by simulation
(tests/verification/test_turret_regions_by_simulation.py).
"""

from __future__ import annotations

import numpy as np

REGIONS = ("I", "II", "III", "IV", "V")


def unstable_counts(system, x, p=None) -> tuple[int, int]:
    """Numbers of unstable real eigenvalues and of unstable complex ones at ``x``."""
    lam = np.linalg.eigvals(system.jacobian(x, p))
    tol = 1e-12 * np.abs(lam).max()
    unstable = lam[lam.real > tol]
    real = int(np.sum(np.abs(unstable.imag) <= tol))
    return real, int(unstable.size - real)


def classify_equilibria(system, states, p=None) -> tuple[str, float]:
    """Region label from A, B, B' (as found) and the heading of B relative to A [rad]
    (0 when A is statically stable); a label ending in '?' when B was not found."""
    a = states[0]
    real_a, osc_a = unstable_counts(system, a, p)
    if real_a == 0:
        return ("I" if osc_a == 0 else "III"), 0.0
    if len(states) < 2:
        return "II?", 0.0
    b = states[1]
    real_b, osc_b = unstable_counts(system, b, p)
    if real_b + osc_b == 0:
        return ("II" if osc_a == 0 else "IV"), float(b[2] - a[2])
    return ("V" if osc_a == 0 else "IV"), float(b[2] - a[2])
