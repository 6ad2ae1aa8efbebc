"""Hull inertia in the horizontal plane: the one rigid-body type of every case kind."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class HullInertia:
    """Mass [kg], yaw inertia [kg m^2], added masses (positive, body axes, about the CG)
    and optional linear damping (positive, body axes).

    The mass matrix is ``[[m + a11, 0, 0], [0, m + a22, a26], [0, a62, Izz + a66]]``; in
    the manoeuvring sign convention of the SPM seed paper ``a11 = -X_udot``,
    ``a22 = -Y_vdot``, ``a26 = -Y_rdot``, ``a62 = -N_vdot``, ``a66 = -N_rdot``.
    """

    mass_kg: float
    yaw_inertia_kgm2: float
    added_mass_surge_kg: float = 0.0
    added_mass_sway_kg: float = 0.0
    added_inertia_yaw_kgm2: float = 0.0
    damping_surge_Nspm: float = 0.0
    damping_sway_Nspm: float = 0.0
    damping_yaw_Nmsprad: float = 0.0
    added_mass_sway_yaw_kgm: float = 0.0
    added_mass_yaw_sway_kgm: float = 0.0

    def mass(self) -> np.ndarray:
        """3x3 rigid-body plus added mass matrix [kg, kg m, kg m^2] (surge, sway, yaw)."""
        return np.array([
            [self.mass_kg + self.added_mass_surge_kg, 0.0, 0.0],
            [0.0, self.mass_kg + self.added_mass_sway_kg, self.added_mass_sway_yaw_kgm],
            [0.0, self.added_mass_yaw_sway_kgm,
             self.yaw_inertia_kgm2 + self.added_inertia_yaw_kgm2]])

    def damping(self) -> np.ndarray:
        """3x3 linear damping matrix [N s/m, N m s/rad] (diagonal)."""
        return np.diag([self.damping_surge_Nspm, self.damping_sway_Nspm,
                        self.damping_yaw_Nmsprad])
