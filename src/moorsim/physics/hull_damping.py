"""Linear hull damping as a hull load model (the mooring kind's slow-motion damping)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class LinearDamping:
    """Loads ``X = b11 wx``, ``Y = b22 wy``, ``N = -b66 r`` [N, N, N m] from the water's
    velocity relative to the hull (wx, wy) [m/s] and the yaw rate r [rad/s], body axes."""

    surge_Nspm: float = 0.0
    sway_Nspm: float = 0.0
    yaw_Nmsprad: float = 0.0
    length_m: float | None = None

    def loads(self, wx, wy, r=0.0):
        """Body-axis damping load (complex-step safe)."""
        return self.surge_Nspm * wx, self.sway_Nspm * wy, -self.yaw_Nmsprad * r
