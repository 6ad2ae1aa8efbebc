"""Large-drift current loads on a hull, valid at any drift angle (0-180 deg).

Leite, Aranha, Umeda & de Conti (1998) short-wing + cross-flow model, in the velocity form
of the static part (complete formulas recovered from two independent public
implementations; confidence medium-high, shared/data/current_loads/models_report.md §2):

    X = rho/2 L T [ C_F S/(L T) U w_x - (k/2) w_x w_y^2 / U ]
    Y = rho/2 L T [ (C_Y - k/2) w_y|w_y| + (k/2) w_y^3/U + k (1 + 0.4 C_B B/T) w_y|w_x| ]
    N = rho/2 L^2 T [ -(l_Y/L)(C_Y - k/2) w_y|w_y| - k w_x w_y
                      - ((U + |w_x|)/(2U))^2 k (1/2 - 2.4 T/L) w_y|w_x| ]

with ``w`` the water velocity relative to the hull at midship (body axes, ``U = |w|``),
``k = pi T/L``, ``C_F = 0.09375/(log10 Re - 2)^2`` (ITTC-57 with form factor 1.25). The
yaw-rate terms are Clarke's (1983) linear derivatives on the L T base (high confidence):
``dY = rho/2 T L^2 C_r u_r r``, ``dN = -rho/2 T L^3 C_n |u_r| r`` with
``C_r = (k/2)(1 - 4.4 B/L + 0.16 B/T)`` and ``C_n = (k/4)(1 + 0.16 B/T - 2.2 B/L)``; the
undocumented nonlinear yaw-rate terms of the source codes are left out (low confidence).
The Munk moment is inside the model: do not add one. Moduli use a complex-step-safe abs.
Any other current model with the same ``loads`` method is a drop-in replacement.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .csafe import cabs, lift


@dataclass(frozen=True)
class LeiteCurrentModel:
    """Hull data of the Leite et al. (1998) model (SI): length, beam, draft, block
    coefficient, wetted area, beam-current coefficient C_Y, its lever l_Y/L."""

    length_m: float
    beam_m: float
    draft_m: float
    block_coefficient: float
    wetted_area_m2: float
    cross_flow_cy: float
    cross_flow_lever_L: float = 0.05
    water_density_kgpm3: float = 1025.0
    viscosity_m2ps: float = 1.19e-6

    @property
    def k(self) -> float:
        """Aspect parameter pi T/L."""
        return math.pi * self.draft_m / self.length_m

    @property
    def lift_slope(self) -> float:
        """dC2/d(drift) at head current: k (1 + 0.4 C_B B/T) (Clarke's -Y'_v)."""
        return self.k * (1 + 0.4 * self.block_coefficient * self.beam_m / self.draft_m)

    @property
    def moment_slope(self) -> float:
        """dC6/d(drift) at head current: k (1/2 + 2.4 T/L) (Clarke's -N'_v)."""
        return self.k * (0.5 + 2.4 * self.draft_m / self.length_m)

    def friction(self, speed):
        """C_F of ITTC-57 with a 1.25 form factor at the relative speed [m/s]
        (complex-step safe; Re floored at 1e3)."""
        def cf(u):
            re = np.maximum(np.asarray(u, float) * self.length_m / self.viscosity_m2ps, 1e3)
            return 0.09375 / (np.log10(re) - 2.0) ** 2

        def dcf(u):
            u = np.maximum(np.asarray(u, float), 1e3 * self.viscosity_m2ps / self.length_m)
            lg = np.log10(u * self.length_m / self.viscosity_m2ps) - 2.0
            return -2.0 * 0.09375 / lg**3 / (u * math.log(10.0))

        return lift(cf, dcf, speed)

    def loads(self, wx, wy, r=0.0):
        """X, Y [N] and N [N m] about midship for water velocity (wx, wy) relative to the
        hull [m/s] (body axes) and yaw rate r [rad/s]."""
        L, T, B = self.length_m, self.draft_m, self.beam_m
        k, cy, half_rho = self.k, self.cross_flow_cy, 0.5 * self.water_density_kgpm3
        u = np.sqrt(wx * wx + wy * wy)
        u_safe = np.where(np.real(u) > 0, u, 1.0)
        awx, awy = cabs(wx), cabs(wy)
        cf = self.friction(u)
        x = half_rho * L * T * (cf * self.wetted_area_m2 / (L * T) * u * wx
                                - 0.5 * k * wx * wy * wy / u_safe)
        y = half_rho * L * T * ((cy - 0.5 * k) * wy * awy + 0.5 * k * wy**3 / u_safe
                                + self.lift_slope * wy * awx)
        lever = ((u + awx) / (2.0 * u_safe)) ** 2
        n = half_rho * L * L * T * (-self.cross_flow_lever_L * (cy - 0.5 * k) * wy * awy
                                    - k * wx * wy
                                    - lever * k * (0.5 - 2.4 * T / L) * wy * awx)
        # Clarke's yaw-rate derivatives; the ship's surge velocity relative to water is -wx
        c_r = 0.5 * k * (1 - 4.4 * B / L + 0.16 * B / T)
        c_n = 0.25 * k * (1 + 0.16 * B / T - 2.2 * B / L)
        y = y + half_rho * T * L * L * c_r * (-wx) * r
        n = n - half_rho * T * L**3 * c_n * awx * r
        return x, y, n

    def coefficients(self, gamma, speed=1.0):
        """C1, C2, C6 at flow angle gamma [rad] (direction the water moves, 180 deg = head
        current) and relative speed [m/s], on L T and L^2 T."""
        wx, wy = speed * np.cos(gamma), speed * np.sin(gamma)
        x, y, n = self.loads(wx, wy)
        q = 0.5 * self.water_density_kgpm3 * speed**2 * self.length_m * self.draft_m
        return x / q, y / q, n / (q * self.length_m)

    def static_turret_limit(self) -> float:
        """Turret position x_T/L (ahead of midship) below which the aligned equilibrium
        loses static stability: N_eps/Y_eps = (1/2 + 2.4 T/L)/(1 + 0.4 C_B B/T)."""
        return self.moment_slope / self.lift_slope
