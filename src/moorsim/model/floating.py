"""Frozen model of a vessel in waves: the rigid body, its hydrodynamic database and
viscous damping, and the case around it (waves, current, wind, moorings).

Axes and DOFs as in :mod:`moorsim.hydro.database` (body axes at the database's reference
point; DOFs surge, sway, heave, roll, pitch, yaw). SI units throughout.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import xarray as xr

from .case import Failure, SimulationSettings
from .line_dynamics import LineDynamics
from .lines import MooringSystem
from .shore import ShoreMooring
from .waves import WaveComponents

RADIATION_METHODS = ("state-space", "convolution", "none")


def skew(r) -> np.ndarray:
    """The cross-product matrix ``S(r)``: ``S(r) b = r x b``."""
    x, y, z = np.asarray(r, float)
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


@dataclass(frozen=True)
class FloatingBody:
    """A rigid body with its hydrodynamic database.

    ``mass_kg``; ``inertia_kgm2`` (3, 3) about the centre of gravity; ``cog_m`` (3,)
    from the database's reference point (body axes); ``database``: a derived database
    (retardation, A_inf, state space: :func:`moorsim.hydro.pipeline.derive`);
    ``hydrostatics`` (6, 6) [N/m, N, N m/rad] about the reference point;
    ``linear_damping`` (6, 6) [N s/m ...] and ``quadratic_damping`` (6,) [N s^2/m^2,
    N m s^2/rad^2] per DOF, added to the radiation damping; ``fixed`` (6,) bool: DOFs held
    at their initial value; ``axisymmetric``: the body's loads do not depend on the wave
    heading (a database with one heading may then serve every heading).
    """

    name: str
    mass_kg: float
    inertia_kgm2: np.ndarray
    cog_m: np.ndarray
    database: xr.Dataset
    hydrostatics: np.ndarray
    linear_damping: np.ndarray = field(default_factory=lambda: np.zeros((6, 6)))
    quadratic_damping: np.ndarray = field(default_factory=lambda: np.zeros(6))
    fixed: tuple[bool, ...] = (False,) * 6
    axisymmetric: bool = False

    def rigid_mass(self) -> np.ndarray:
        """The 6x6 rigid-body mass matrix about the reference point [kg, kg m, kg m^2]."""
        m, s = self.mass_kg, skew(self.cog_m)
        out = np.zeros((6, 6))
        out[:3, :3] = m * np.eye(3)
        out[:3, 3:] = -m * s
        out[3:, :3] = m * s
        out[3:, 3:] = np.asarray(self.inertia_kgm2, float) - m * s @ s
        return out

    def added_mass_inf(self) -> np.ndarray:
        """A_inf (6, 6) [influenced, radiating] of the database."""
        return self.database.added_mass_inf.transpose("influenced_dof",
                                                      "radiating_dof").values.astype(float)

    @property
    def free(self) -> np.ndarray:
        """Indices of the DOFs that move."""
        return np.flatnonzero(~np.asarray(self.fixed, bool))


@dataclass(frozen=True)
class VesselCase:
    """A vessel in waves: the body, the sea, current and wind, and its moorings.

    ``waves``: the regular components (None: calm water); ``radiation``: one of
    :data:`RADIATION_METHODS` (the state-space fit is the default; ``convolution`` the
    reference, with the kernel truncated at ``kernel_t_max_s``; ``none``: no memory
    force, A_inf only and no radiation damping, for verification: the undamped body
    conserves its energy); ``drift``: ``mean``
    (mean wave drift of each component from the database, if it has one), ``newman``
    (Newman's slowly varying drift from the same coefficients), ``qtf`` (the full
    difference-frequency QTF sum over pairs of components) or ``none``;
    ``drift_damping``: wave drift damping from the mean drift coefficients (Aranha 1994,
    deep water) on the body's horizontal velocity relative to the water;
    ``mooring``: catenary lines (6-DOF fairlead loads of the quasi-static line engine) or
    None; ``shore``: jetty and quay lines and fenders (:mod:`moorsim.model.shore`) or
    None; ``trim``: their (the lines' and jetty lines') vertical load and roll and pitch
    moments at rest are balanced by ballast (constant), so the body floats at rest
    where the database was computed;
    ``mooring_stiffness`` (6, 6) [N/m ...]: a linear spring about the earth origin (heave,
    roll and pitch about rest); ``steady_load``: (Fx, Fy) earth [N] and Mz [N m];
    ``hull_loads``: a large-drift current model on the relative velocity (low-frequency
    surge, sway and yaw; see docs/wave-time-domain.md for what each term covers) or None;
    ``wind_model`` with its speed and direction, and ``gusts`` (a
    :class:`moorsim.physics.wind.Gusts`, None: steady) added to the speed; ``length_m``
    the length scale (hull length or body size) of nondimensional output; ``failures``:
    the lines that break during a simulation (:class:`moorsim.model.case.Failure`);
    ``line_dynamics``: None (quasi-static lines) or the MoorDyn settings with which a
    simulation runs the catenary and jetty lines dynamically
    (:mod:`moorsim.system.moordyn_lines`).
    """

    name: str
    body: FloatingBody
    waves: WaveComponents | None = None
    radiation: str = "state-space"
    kernel_t_max_s: float | None = None
    drift: str = "mean"
    drift_damping: bool = False
    mooring: MooringSystem | None = None
    shore: ShoreMooring | None = None
    trim: bool = True
    mooring_stiffness: np.ndarray = field(default_factory=lambda: np.zeros((6, 6)))
    steady_load: tuple[float, float, float] = (0.0, 0.0, 0.0)
    current_speed_mps: float = 0.0
    current_direction_rad: float = 0.0
    hull_loads: object | None = None
    wind_model: object | None = None
    wind_speed_mps: float = 0.0
    wind_direction_rad: float = 0.0
    gusts: object | None = None
    length_m: float = 1.0
    wave_point_m: tuple[float, float] | None = None
    simulation: SimulationSettings = field(default_factory=SimulationSettings)
    method: str = "RK4"
    spec: object | None = None
    failures: tuple[Failure, ...] = ()
    line_dynamics: LineDynamics | None = None
