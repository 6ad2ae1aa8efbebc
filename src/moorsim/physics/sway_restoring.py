"""Sway restoring force of a ship held off a jetty by stiff fenders and pulled onto them by
pretensioned mooring lines: the asymmetric, piecewise-linear restoring of van Oortmerssen
(1976, 1977) in one degree of freedom.

Sway ``x`` [m] is positive away from the jetty and zero where the hull just touches the
uncompressed fenders. The lines (``n_lines`` of them, each of tension ``pretension`` [N]
at ``x = 0`` and stiffness ``k_line`` [N/m] along sway, breast lines) pull towards the
jetty and go slack at zero tension; the fenders (total stiffness ``k_fender`` [N/m]) push
only when compressed (``x < 0``). The restoring force is what the ship must be pushed
with to hold it at ``x``::

    f(x) = n_lines max(0, T0 + k_line x) - k_fender max(0, -x)     [N]

so that ``m x'' + c x' + f(x) = F(t)``; its rest position is
``x_e = -n T0 / (n k_line + k_fender)`` (the fenders compressed by the pretension).
"""

from __future__ import annotations

import numpy as np


def line_fender_sway(x, k_fender: float, k_line: float, pretension: float,
                     n_lines: int = 4) -> tuple[np.ndarray, np.ndarray]:
    """Restoring force f(x) [N] and its slope df/dx [N/m] at sway ``x`` [m] (see the
    module docstring); the slope is one-sided (right) at the kinks."""
    x = np.asarray(x, float)
    tension = pretension + k_line * x
    taut = tension > 0.0
    contact = x < 0.0
    force = n_lines * np.where(taut, tension, 0.0) - k_fender * np.where(contact, -x, 0.0)
    slope = n_lines * k_line * taut + k_fender * contact
    return force, slope


def rest_position(k_fender: float, k_line: float, pretension: float,
                  n_lines: int = 4) -> float:
    """Static sway [m] where the lines' pull balances the fenders' push (lines taut)."""
    return -n_lines * pretension / (n_lines * k_line + k_fender)
