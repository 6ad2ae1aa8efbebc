"""The frozen SPM case: vessel, hawser, terminal, environment and simulation defaults."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

from .environment import Current, Drift, Wind
from .hawser import Hawser
from .vessel import Vessel


@dataclass(frozen=True)
class InitialCondition:
    """Initial state of a simulation.

    Either absolute (``x_m``, ``y_m``, ``psi_rad``) or relative to equilibrium number
    ``from_equilibrium`` (1-based, in the order of :func:`moorsim.analysis.equilibria`)
    plus offsets ``dx_m``, ``dy_m``, ``dpsi_rad`` (and, for a vessel in waves, ``dz_m``,
    ``droll_rad``, ``dpitch_rad``). Velocities: ``None`` means at rest over
    ground (the vessel drifts with nothing but the current acting on it); otherwise the
    velocities relative to the water [m/s, rad/s].
    """

    x_m: float | None = None
    y_m: float | None = None
    psi_rad: float | None = None
    from_equilibrium: int | None = None
    dx_m: float = 0.0
    dy_m: float = 0.0
    dpsi_rad: float = 0.0
    dz_m: float = 0.0
    droll_rad: float = 0.0
    dpitch_rad: float = 0.0
    u_mps: float | None = None
    v_mps: float | None = None
    r_radps: float = 0.0


@dataclass(frozen=True)
class Failure:
    """A named mooring component (a line) that breaks during a simulation: at time
    ``at_s`` [s], or when its tension first reaches ``tension_N`` [N] (``mbl``: its
    minimum breaking load). Exactly one of the three is given."""

    component: str
    at_s: float | None = None
    tension_N: float | None = None
    mbl: bool = False

    def describe(self) -> str:
        """When it breaks, in words: 'at 600 s', 'at MBL', 'at 8e+06 N'."""
        if self.at_s is not None:
            return f"at {self.at_s:g} s"
        return "at MBL" if self.mbl else f"at {self.tension_N:.4g} N"


@dataclass(frozen=True)
class SimulationSettings:
    """Defaults of a time simulation: end time [s], initial condition, limits, tolerances;
    the step of a fixed-step integrator [s] (None: the output step) and the start-up time
    left out of the statistics [s]."""

    t_end_s: float = 3600.0
    initial: InitialCondition = field(default_factory=InitialCondition)
    tension_limit_N: float | None = None
    rtol: float = 1e-8
    output_step_s: float | None = None
    time_step_s: float | None = None
    statistics_skip_s: float = 0.0


@dataclass(frozen=True)
class Terminal:
    """Mooring terminal (SPM buoy treated as fixed) in earth axes [m]."""

    x_m: float = 0.0
    y_m: float = 0.0


@dataclass(frozen=True)
class SPMCase:
    """A single point mooring case: one vessel on one elastic hawser to a fixed terminal."""

    name: str
    vessel: Vessel
    hawser: Hawser
    current: Current
    terminal: Terminal = field(default_factory=Terminal)
    wind: Wind | None = None
    drift: Drift | None = None
    water_density_kgpm3: float = 1025.0
    simulation: SimulationSettings = field(default_factory=SimulationSettings)
    description: str = ""
    failures: tuple[Failure, ...] = ()  # the hawser ("hawser") breaking in a simulation

    def with_current(self, speed_mps: float | None = None,
                     direction_rad: float | None = None) -> SPMCase:
        """A new case with the current speed [m/s] and/or direction [rad] changed."""
        cur = Current(
            self.current.speed_mps if speed_mps is None else speed_mps,
            self.current.direction_rad if direction_rad is None else direction_rad,
        )
        return dataclasses.replace(self, current=cur)

    def with_hawser(self, **changes: float) -> SPMCase:
        """A new case with hawser fields changed (e.g. ``working_length_m=60.0``)."""
        return dataclasses.replace(self, hawser=dataclasses.replace(self.hawser, **changes))
