"""Case-file schema (pydantic): every field with its unit; SI keys, ``_deg``/``_kn`` only
where the key says so. Converted to the frozen SI model by :mod:`moorsim.io.casefile`."""

from __future__ import annotations

import math
from typing import Annotated, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, TypeAdapter, ValidationError, model_validator

from ..model.case import Failure

# Bounds of case-file numbers (``moorsim cases --fields`` shows each field's). Every number
# is finite (NaN and inf are refused, except where a field documents inf) and of magnitude
# at most MAX; the physical quantities have tighter physical bounds.
MAX = 1e15  # largest magnitude of any number (SI or prime) [-]
Positive = Annotated[float, Field(gt=0, le=MAX)]
NonNegative = Annotated[float, Field(ge=0, le=MAX)]
Number = Annotated[float, Field(ge=-MAX, le=MAX)]
HullLength = Annotated[float, Field(gt=0, le=1000.0)]  # length, beam, draft of a hull [m]
LineLength = Annotated[float, Field(gt=0, le=1e5)]  # a hawser or line [m]
Depth = Annotated[float, Field(gt=0, le=11000.0)]  # water depth [m]
Coordinate = Annotated[float, Field(ge=-1e5, le=1e5)]  # a position [m]
CurrentMps = Annotated[float, Field(ge=0, le=10.0)]  # current speed [m/s]
CurrentKn = Annotated[float, Field(ge=0, le=20.0)]  # current speed [kn]
WindMps = Annotated[float, Field(ge=0, le=100.0)]  # wind speed [m/s]
WindKn = Annotated[float, Field(ge=0, le=200.0)]  # wind speed [kn]
Degrees = Annotated[float, Field(ge=-360.0, le=360.0)]  # an angle [deg]
Radians = Annotated[float, Field(ge=-6.2832, le=6.2832)]  # an angle [rad]
WaterDensity = Annotated[float, Field(ge=500.0, le=2000.0)]  # [kg/m^3]
Gravity = Annotated[float, Field(gt=0, le=30.0)]  # [m/s^2]
Area = Annotated[float, Field(gt=0, le=1e7)]  # a projected or wetted area [m^2]
Fraction = Annotated[float, Field(gt=0, le=1.0)]  # a share, e.g. a block coefficient [-]
Ratio = Annotated[float, Field(gt=0, le=1000.0)]  # a ratio of lengths [-]
Radius = Annotated[float, Field(ge=0, le=1000.0)]  # a radius on the hull [m]
ForceCoefficient = Annotated[float, Field(ge=-10, le=10)]  # a load coefficient [-]
Velocity = Annotated[float, Field(ge=-50, le=50)]  # a vessel velocity [m/s]
YawRate = Annotated[float, Field(ge=-10, le=10)]  # [rad/s]
AirDensity = Annotated[float, Field(gt=0, le=5.0)]  # [kg/m^3]
Friction = Annotated[float, Field(ge=0, le=10.0)]  # a Coulomb friction coefficient [-]


class Strict(BaseModel):
    """Base: unknown keys are errors, numbers must be finite, instances are frozen."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


def _one_of(obj: BaseModel, names: tuple[str, ...], required: bool = True) -> None:
    given = [n for n in names if getattr(obj, n) is not None]
    if len(given) > 1:
        raise ValueError(f"give only one of {', '.join(names)} (got {', '.join(given)})")
    if required and not given:
        raise ValueError(f"one of {', '.join(names)} is required")


class FailureSpec(Strict):
    """A mooring line (or other named mooring component) that breaks during a simulation:
    at a given time, at its minimum breaking load, or at a given tension. The run goes on
    with the transient; the result records when and why (``event_time``, ``event_kind``
    ``break_<line>``, the ``failures`` attribute)."""

    line: str = Field(description="name of the line that breaks (one of the case's lines)")
    at_s: Annotated[float, Field(ge=0, le=1e6)] | None = Field(
        None, description="breaks at this time [s] (exactly: the integration is split "
                          "there)")
    when: Literal["mbl"] | None = Field(
        None, description="mbl: breaks when its fairlead tension first reaches its "
                          "minimum breaking load (MBL) [N]")
    tension_N: Positive | None = Field(
        None, description="breaks when its fairlead tension first reaches this tension [N]")

    @model_validator(mode="after")
    def _one(self) -> FailureSpec:
        _one_of(self, ("at_s", "when", "tension_N"))
        return self


def failures_field(what: str = "lines"):
    """The ``failures`` field of a case kind whose components are ``what``."""
    return Field(default_factory=list,
                 description=f"{what} that break during a simulation (at a time [s], at "
                             "their MBL or at a tension [N])")


def check_failures(failures: list[FailureSpec], names: list[str]) -> None:
    """Every failure names one of the case's components ``names``, and one only;
    ValueError (one line) otherwise."""
    for i, f in enumerate(failures):
        if f.line not in names:
            allowed = ", ".join(names) if names else "none: the case has no lines"
            raise ValueError(f"failures[{i}].line: {f.line!r} is not a line of the case; "
                             f"allowed: {allowed}")
        if names.count(f.line) > 1:
            raise ValueError(f"failures[{i}].line: {f.line!r} names {names.count(f.line)} "
                             "components (a catenary and a jetty line?); allowed: a name "
                             "that is unique among the case's lines")


def failures_of(specs: list[FailureSpec]) -> tuple[Failure, ...]:
    """The frozen failures of a case's ``failures`` list."""
    return tuple(Failure(f.line, at_s=f.at_s, tension_N=f.tension_N, mbl=f.when == "mbl")
                 for f in specs)


class AddedMassSpec(Strict):
    """Acceleration derivatives: kg, kg m, kg m^2 (normalisation si) or prime values
    X_udot/(rho/2 L^3), Y_rdot/(rho/2 L^4), N_rdot/(rho/2 L^5) (normalisation bernitsas1986)."""

    X_udot: Number = Field(0.0, description="surge added-mass derivative [kg | rho/2 L^3]")
    Y_vdot: Number = Field(0.0, description="sway added-mass derivative [kg | rho/2 L^3]")
    Y_rdot: Number = Field(0.0, description="sway-yaw coupling derivative [kg m | rho/2 L^4]")
    N_vdot: Number = Field(0.0, description="yaw-sway coupling derivative [kg m | rho/2 L^4]")
    N_rdot: Number = Field(0.0, description="yaw added-inertia derivative [kg m^2 | rho/2 L^5]")


class ExpansionSpec(Strict):
    """Taylor coefficients keyed by monomial (``v``, ``vvr``, ``u|u|``, ``0``): SI
    [N or N m per unit of the monomial] or prime values of the declared normalisation."""

    X: dict[str, Number] = Field(default_factory=dict, description="surge force terms")
    Y: dict[str, Number] = Field(default_factory=dict, description="sway force terms")
    N: dict[str, Number] = Field(default_factory=dict, description="yaw moment terms")


class ManoeuvringSpec(Strict):
    """Slow-motion manoeuvring model of the hull (eqs. 54-57 of Bernitsas & Papoulias)."""

    normalisation: Literal["si", "bernitsas1986"] = Field(
        description="'si': dimensional values; 'bernitsas1986': prime system of that paper "
                    "(lengths L, velocities U, forces rho/2 L^2 U^2)")
    reference_speed_mps: Annotated[float, Field(gt=0, le=50.0)] | None = Field(
        None, description="speed U of the prime system [m/s] (bernitsas1986)")
    reference_speed_kn: Annotated[float, Field(gt=0, le=100.0)] | None = Field(
        None, description="speed U of the prime system [kn] (bernitsas1986)")
    mass: Positive = Field(description="vessel mass [kg | rho/2 L^3]")
    yaw_inertia: Positive = Field(description="yaw moment of inertia about the CG "
                                              "[kg m^2 | rho/2 L^5]")
    added_mass: AddedMassSpec = Field(default_factory=AddedMassSpec)
    hull: ExpansionSpec = Field(default_factory=ExpansionSpec,
                                description="hull terms of X, Y, N in relative u, v, r, d")
    propeller: ExpansionSpec | None = Field(
        None, description="propeller-dependent terms (index 0 of the paper); omit for none")

    @model_validator(mode="after")
    def _reference_speed(self) -> ManoeuvringSpec:
        speeds = ("reference_speed_mps", "reference_speed_kn")
        _one_of(self, speeds, required=self.normalisation == "bernitsas1986")
        return self


class VesselSpec(Strict):
    """The moored vessel."""

    name: str = Field("vessel", description="label")
    length_m: HullLength = Field(description="length L [m] (scale of the prime system)")
    fairlead_x_m: Coordinate = Field(description="fairlead ahead of the CG, body x [m]")
    fairlead_y_m: Coordinate = Field(0.0, description="fairlead to port of the CG, body y [m]")
    rudder_deg: float = Field(0.0, ge=-45, le=45, description="fixed rudder angle [deg]")
    manoeuvring: ManoeuvringSpec


class PowerLawSpec(Strict):
    """Synthetic rope ``T = Sb p eps^q`` (eqs. 15-17), slack for eps <= 0."""

    law: Literal["power"]
    working_length_m: LineLength = Field(description="unstretched working length lw [m]")
    breaking_strength_N: Positive = Field(description="average breaking strength Sb [N]")
    p: Positive = Field(description="empirical constant p [-]")
    q: Annotated[float, Field(ge=1, le=10)] = Field(description="empirical exponent q [-]")


class TableSpec(Strict):
    """Tabulated load-elongation curve, monotone cubic between points."""

    law: Literal["table"]
    working_length_m: LineLength = Field(description="unstretched working length lw [m]")
    strain: list[NonNegative] = Field(description="strain points (l - lw)/lw [-], from 0")
    tension_N: list[NonNegative] = Field(description="tension at each strain point [N]")
    breaking_strength_N: Positive | None = Field(None, description="breaking strength [N]")

    @model_validator(mode="after")
    def _curve(self) -> TableSpec:
        if len(self.strain) != len(self.tension_N) or len(self.strain) < 2:
            raise ValueError("strain and tension_N need the same length, at least 2 points")
        if self.strain[0] != 0.0 or self.tension_N[0] != 0.0:
            raise ValueError("the curve must start at strain 0, tension 0")
        if any(b <= a for a, b in zip(self.strain, self.strain[1:], strict=False)) or any(
                b <= a for a, b in zip(self.tension_N, self.tension_N[1:], strict=False)):
            raise ValueError("strain and tension_N must both increase strictly")
        return self


class TerminalSpec(Strict):
    """Fixed mooring terminal in earth axes."""

    x_m: Coordinate = Field(0.0, description="earth x [m]")
    y_m: Coordinate = Field(0.0, description="earth y [m]")


class FlowSpec(Strict):
    """A uniform flow: speed (m/s or kn) and the direction it goes towards (deg or rad),
    counter-clockwise from earth x."""

    speed_mps: WindMps | None = Field(None, description="speed [m/s]")
    speed_kn: WindKn | None = Field(None, description="speed [kn]")
    direction_deg: Degrees | None = Field(None, description="direction towards [deg]")
    direction_rad: Radians | None = Field(None, description="direction towards [rad]")

    @model_validator(mode="after")
    def _units(self) -> FlowSpec:
        _one_of(self, ("speed_mps", "speed_kn"))
        _one_of(self, ("direction_deg", "direction_rad"))
        return self


class CurrentSpec(FlowSpec):
    """Uniform current; direction it flows towards, counter-clockwise from earth x."""

    speed_mps: CurrentMps | None = Field(None, description="speed [m/s]")
    speed_kn: CurrentKn | None = Field(None, description="speed [kn]")


class WindCoefficientsSpec(Strict):
    """Wind coefficients against the angle of attack (wind from, CCW from the bow)."""

    attack_deg: list[Degrees] = Field(description="angle of attack [deg], 0 = head wind")
    cx: list[ForceCoefficient] = Field(description="C_X [-] on the transverse area")
    cy: list[ForceCoefficient] = Field(description="C_Y [-] on the lateral area")
    cz: list[ForceCoefficient] = Field(description="C_Z [-] on lateral area times L")

    @model_validator(mode="after")
    def _lengths(self) -> WindCoefficientsSpec:
        if not len(self.attack_deg) == len(self.cx) == len(self.cy) == len(self.cz) >= 2:
            raise ValueError("attack_deg, cx, cy, cz need the same length (at least 2)")
        return self


class WindSpec(FlowSpec):
    """Steady wind, eqs. (18)-(20); direction it blows towards."""

    air_density_kgpm3: AirDensity = Field(1.225, description="air density [kg/m^3]")
    transverse_area_m2: Area = Field(description="transverse projected area A_T [m^2]")
    lateral_area_m2: Area = Field(description="lateral projected area A_L [m^2]")
    coefficients: WindCoefficientsSpec


class DriftSpec(Strict):
    """Steady mean wave drift force (earth frame) and yaw moment."""

    force_N: NonNegative = Field(description="magnitude [N]")
    direction_deg: Degrees | None = Field(None, description="direction towards [deg]")
    direction_rad: Radians | None = Field(None, description="direction towards [rad]")
    moment_Nm: Number = Field(0.0, description="yaw moment about the CG [N m]")

    @model_validator(mode="after")
    def _units(self) -> DriftSpec:
        _one_of(self, ("direction_deg", "direction_rad"))
        return self


class InitialSpec(Strict):
    """Initial condition: absolute, or offsets from equilibrium ``from_equilibrium``."""

    from_equilibrium: Annotated[int, Field(ge=1)] | None = Field(
        None, description="start from equilibrium number k (1-based) plus offsets")
    x_m: Coordinate | None = Field(None, description="CG earth x [m]")
    y_m: Coordinate | None = Field(None, description="CG earth y [m]")
    psi_deg: Degrees | None = Field(None, description="heading [deg]")
    psi_rad: Radians | None = Field(None, description="heading [rad]")
    dx_m: Coordinate = Field(0.0, description="offset of x from the equilibrium [m]")
    dy_m: Coordinate = Field(0.0, description="offset of y from the equilibrium [m]")
    dpsi_deg: Degrees = Field(0.0, description="offset of the heading [deg]")
    u_mps: Velocity | None = Field(None, description="surge velocity relative to water [m/s]; "
                                                  "omitted: at rest over ground")
    v_mps: Velocity | None = Field(None, description="sway velocity relative to water [m/s]")
    r_radps: YawRate = Field(0.0, description="yaw rate [rad/s]")

    @model_validator(mode="after")
    def _complete(self) -> InitialSpec:
        _one_of(self, ("psi_deg", "psi_rad"), required=False)
        absolute = (self.x_m, self.y_m)
        if self.from_equilibrium is None and all(v is None for v in absolute):
            object.__setattr__(self, "from_equilibrium", 1)  # offsets alone: from eq. 1
        if self.from_equilibrium is None and any(v is None for v in absolute):
            raise ValueError("give x_m and y_m (and psi_deg), or from_equilibrium")
        return self


class SimulationSpec(Strict):
    """Defaults of ``moorsim simulate`` for this case."""

    t_end_s: Positive = Field(3600.0, description="end time [s]")
    output_step_s: Positive | None = Field(None, description="output interval [s]; "
                                           "default L/(20 Uc)")
    tension_limit_N: Positive | None = Field(None, description="tension event level [N]")
    rtol: Annotated[float, Field(gt=0, lt=1e-2)] = Field(1e-8, description="relative "
                                                          "tolerance of the integrator [-]")
    initial: InitialSpec | None = Field(None, description="initial condition")


class CaseSpec(Strict):
    """A single point mooring case file."""

    name: str = Field(description="case name")
    description: str = Field("", description="what the case is")
    source: str = Field("", description="where the data come from")
    water_density_kgpm3: WaterDensity = Field(1025.0, description="sea water density [kg/m^3]")
    vessel: VesselSpec
    hawser: Annotated[PowerLawSpec | TableSpec, Field(discriminator="law")]
    terminal: TerminalSpec = Field(default_factory=TerminalSpec)
    current: CurrentSpec
    wind: WindSpec | None = None
    drift: DriftSpec | None = None
    simulation: SimulationSpec = Field(default_factory=SimulationSpec)
    failures: list[FailureSpec] = failures_field("the hawser (line: hawser)")

    @model_validator(mode="after")
    def _failures(self) -> CaseSpec:
        check_failures(self.failures, ["hawser"])
        for i, f in enumerate(self.failures):
            if f.when == "mbl" and self.hawser.breaking_strength_N is None:
                raise ValueError(f"failures[{i}].when: 'mbl' but the hawser has no "
                                 "breaking_strength_N; allowed: at_s or tension_N, or give "
                                 "hawser.breaking_strength_N")
        return self


def grid_values(value: str | list[float]) -> list[float]:
    """A grid from ``"start:stop:n"`` (evenly spaced, ends included) or a list of values;
    ValueError naming what is allowed otherwise."""
    if not isinstance(value, str):
        return [float(v) for v in value]
    try:
        a, b, n = value.split(":")
        start, stop, count = float(a), float(b), int(n)
    except ValueError:
        raise ValueError(f"grid {value!r}: expected 'start:stop:n' or a list of values") \
            from None
    if not 1 <= count <= 10_000 or not all(map(math.isfinite, (start, stop))):
        raise ValueError(f"grid {value!r}: need finite ends and 1 <= n <= 10000")
    return [float(v) for v in np.linspace(start, stop, count)]


def degree_values(text: str) -> list[float]:
    """Comma-separated angles [deg], each a :data:`Degrees` (finite, within +-360);
    ValueError saying which of the two rules the text breaks otherwise."""
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        raise ValueError("expected comma-separated degrees") from None
    try:
        return TypeAdapter(list[Degrees]).validate_python(values)
    except ValidationError:
        raise ValueError("allowed finite angles within +-360 deg") from None
