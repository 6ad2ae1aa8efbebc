"""The frozen model of a vessel on catenary lines (spread or turret mooring): hull,
hull load model, lines, environment and steady loads (SI)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .case import Failure, InitialCondition, SimulationSettings
from .hull import HullInertia
from .lines import MooringSystem
from .wave_drift import SlowDrift


@dataclass(frozen=True)
class MooredCase:
    """A vessel moored by catenary lines.

    ``hull_loads`` gives the hydrodynamic hull load in body axes from the water's
    velocity relative to the hull: an object with ``loads(wx, wy, r)`` -> (X, Y, N)
    [N, N, N m] (a large-drift current model of :mod:`moorsim.physics.current_models`
    or :class:`moorsim.physics.hull_damping.LinearDamping`). ``wind_model`` has
    ``loads(speed, direction, heading)``. ``steady_load`` is (Fx, Fy) [N] in earth axes
    and Mz [N m] about the CG. ``hull`` is None for a case that only has statics;
    ``hydrostatics`` the 6x6 linear restoring matrix [N/m, N m/rad] for 6-DOF statics;
    ``wave_drift`` the mean wave drift of a sea state (per unit Hs^2) or None.
    ``failures`` the lines that break in a simulation.
    """

    name: str
    hull: HullInertia | None
    mooring: MooringSystem
    hull_loads: object | None = None
    current_speed_mps: float = 0.0
    current_direction_rad: float = np.pi
    wind_model: object | None = None
    wind_speed_mps: float = 0.0
    wind_direction_rad: float = np.pi
    steady_load: tuple[float, float, float] = (0.0, 0.0, 0.0)
    line_drag: bool = False
    description: str = ""
    simulation: SimulationSettings = field(default_factory=lambda: SimulationSettings(
        initial=InitialCondition(from_equilibrium=1)))
    hydrostatics: np.ndarray | None = field(default=None, compare=False)
    wave_drift: SlowDrift | None = None
    failures: tuple[Failure, ...] = ()
    spec: object | None = field(default=None, compare=False, repr=False)

    @property
    def length_m(self) -> float:
        """Characteristic length [m]: the hull load model's length, else the mooring's
        anchor radius."""
        length = getattr(self.hull_loads, "length_m", None)
        if length:
            return float(length)
        return float(max(np.abs(self.mooring.arrays()["anchor"][:, :2]).max(), 1.0))
