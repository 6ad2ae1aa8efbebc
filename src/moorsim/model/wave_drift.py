"""The mean wave drift of a sea state on a hull in the horizontal plane, for the
slow-motion (3-DOF) systems (frozen, SI).

The drift depends on the vessel's heading only through the relative wave heading
``b = beta - psi`` [rad] (``beta`` the direction the waves travel towards, earth; ``psi``
the heading). It is held per unit ``Hs^2`` as Fourier series in ``b`` (the trigonometric
interpolation of the drift table's headings, :mod:`moorsim.physics.slow_drift`), so that
the force at any heading and any ``Hs`` (the spectrum's shape fixed) is a few cosines.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class SlowDrift:
    """Mean wave drift and wave drift damping of one spectrum shape, per unit ``Hs^2``.

    ``force`` (3, n_coef): Fourier coefficients of the body-axes surge and sway force
    [N/m^2] and yaw moment about the database's reference point [N m/m^2];
    ``damping`` (3, 2, n_coef) or None: those of the wave drift damping [N s/m^3,
    N m s/m^3] acting as ``-B (u, v)`` on the velocities relative to the water [m/s];
    ``hs_m`` [m] and ``direction_rad`` [rad, towards] the case's sea state;
    ``variance_outside`` [-] the share of the spectrum's variance outside the drift
    table's frequencies (no drift from it).
    """

    force: np.ndarray = field(compare=False)
    damping: np.ndarray | None = field(compare=False)
    hs_m: float
    direction_rad: float
    tp_s: float
    variance_outside: float = 0.0
