"""Vessel and its slow-motion horizontal-plane manoeuvring model (SI, frozen)."""

from __future__ import annotations

from dataclasses import dataclass, field

from .hull import HullInertia
from .monomial import Monomial


@dataclass(frozen=True)
class ForceExpansion:
    """Taylor expansion of one force [N] or moment [N m] in (u, v, r, d)."""

    terms: tuple[Monomial, ...] = ()

    def coefficient(self, key: str) -> float:
        """SI coefficient of the monomial with canonical ``key`` (0 if absent)."""
        return sum(t.coefficient for t in self.terms if t.key == key)


@dataclass(frozen=True)
class ManoeuvringModel:
    """Hull inertia and hydrodynamic expansions of the manoeuvring model, all SI.

    ``inertia`` holds mass, yaw inertia and added masses (positive; in the manoeuvring
    sign convention ``a11 = -X_udot``, ``a22 = -Y_vdot``, ``a26 = -Y_rdot``,
    ``a62 = -N_vdot``, ``a66 = -N_rdot``). ``X``, ``Y`` [N] and ``N`` [N m] are functions
    of the velocities relative to the water; ``propeller_*`` hold the propeller-dependent
    terms (index 0 of the seed paper) so that a propeller can be switched off as a whole.
    The rigid-body terms ``+m v r`` (surge) and ``-m u r`` (sway) are added by the system;
    a model that already contains them in ``X_vr`` states ``X_vr = -m``.
    """

    inertia: HullInertia
    X: ForceExpansion = field(default_factory=ForceExpansion)
    Y: ForceExpansion = field(default_factory=ForceExpansion)
    N: ForceExpansion = field(default_factory=ForceExpansion)
    propeller_X: ForceExpansion = field(default_factory=ForceExpansion)
    propeller_Y: ForceExpansion = field(default_factory=ForceExpansion)
    propeller_N: ForceExpansion = field(default_factory=ForceExpansion)

    @property
    def mass_kg(self) -> float:
        """Rigid-body mass [kg]."""
        return self.inertia.mass_kg


@dataclass(frozen=True)
class Vessel:
    """A vessel: length, manoeuvring model, fairlead in body axes, fixed rudder angle."""

    name: str
    length_m: float
    manoeuvring: ManoeuvringModel
    fairlead_x_m: float
    fairlead_y_m: float = 0.0
    rudder_rad: float = 0.0
