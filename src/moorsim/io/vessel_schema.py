"""Case-file schema of a vessel in waves (``kind: vessel``): the 6-DOF Cummins time
domain and its frequency-domain response."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from .mooring_schema import LineTypeSpec, MooringLineSpec
from .schema import CurrentSpec, Fraction, HullLength, NonNegative, Positive, Strict
from .turret_schema import CurrentModelSpec, TurretWindSpec

DOF_NAMES = ("surge", "sway", "heave", "roll", "pitch", "yaw")
Dof = Literal["surge", "sway", "heave", "roll", "pitch", "yaw"]
Finite = Annotated[float, Field(allow_inf_nan=False)]
Vector3 = Annotated[list[Finite], Field(min_length=3, max_length=3)]


class HydroSourceSpec(Strict):
    """Where the hydrodynamic database comes from, and how its time-domain products are
    derived (cached after the first run)."""

    wamit: str | None = Field(None, description="WAMIT output prefix or .1 file, relative "
                                                "to the case file (.1, .3, .hst; the "
                                                ".8/.9 drift and .12d/.12s QTF beside "
                                                "them are read too)")
    database: str | None = Field(None, description="a moorsim or Capytaine NetCDF "
                                                   "database, relative to the case file")
    case: str | None = Field(None, description="a kind: hydro case (solved by Capytaine)")
    rho_kgpm3: Positive | None = Field(None, description="WAMIT: water density [kg/m^3] "
                                                         "(default: the run's files)")
    g_mps2: Positive | None = Field(None, description="WAMIT: gravity [m/s^2]")
    ulen_m: Positive | None = Field(None, description="WAMIT: length scale ULEN [m]")
    water_depth_m: Positive | None = Field(None, description="WAMIT: water depth [m] "
                                                             "(default: the run's files)")
    kernel_t_max_s: Annotated[float, Field(gt=0, le=1000)] = Field(
        60.0, description="last time of the retardation functions K(t) [s]")
    kernel_dt_s: Annotated[float, Field(gt=0, le=1)] = Field(
        0.02, description="time step of K(t) [s]")
    state_space_error: Annotated[float, Field(gt=0, lt=0.5)] = Field(
        0.01, description="target relative L2 error of the state-space fit of K(t)")
    axisymmetric: bool = Field(False, description="the body's loads do not depend on the "
                                                  "wave heading (one database heading)")

    @model_validator(mode="after")
    def _one(self) -> HydroSourceSpec:
        given = [k for k in ("wamit", "database", "case") if getattr(self, k)]
        if len(given) != 1:
            raise ValueError("give exactly one of wamit, database, case")
        return self


class BodySpec(Strict):
    """The rigid body: mass and inertia about its centre of gravity, the DOFs it moves
    in, and viscous damping added to the radiation damping."""

    mass_kg: Positive | None = Field(None, description="mass [kg] (or displaced_volume_m3)")
    displaced_volume_m3: Positive | None = Field(
        None, description="free floating: the mass is rho times this displaced volume "
                          "[m^3] (weight equals buoyancy)")
    cog_m: Vector3 = Field([0.0, 0.0, 0.0], description="centre of gravity from the "
                                                          "database's reference point [m]")
    inertia_kgm2: Vector3 | None = Field(None, description="Ixx, Iyy, Izz about the CG "
                                                           "[kg m^2]")
    radii_of_gyration_m: Vector3 | None = Field(None, description="rxx, ryy, rzz about "
                                                                  "the CG [m]")
    fixed: list[Dof] = Field(default_factory=list, description="DOFs held at their "
                                                               "initial value")
    linear_damping: dict[Dof, NonNegative] = Field(
        default_factory=dict, description="linear viscous damping per DOF [N s/m, "
                                          "N m s/rad]")
    quadratic_damping: dict[Dof, NonNegative] = Field(
        default_factory=dict, description="quadratic viscous damping per DOF [N s^2/m^2, "
                                          "N m s^2/rad^2]")
    hydrostatics: dict[Dof, Finite] | None = Field(
        None, description="diagonal hydrostatic stiffness [N/m, N m/rad] replacing the "
                          "database's (heave, roll, pitch)")
    length_m: Positive = Field(1.0, description="length scale of nondimensional output [m]")

    @model_validator(mode="after")
    def _inertia(self) -> BodySpec:
        if (self.inertia_kgm2 is None) == (self.radii_of_gyration_m is None):
            raise ValueError("give one of inertia_kgm2, radii_of_gyration_m")
        if (self.mass_kg is None) == (self.displaced_volume_m3 is None):
            raise ValueError("give one of mass_kg, displaced_volume_m3")
        return self


class WavesSpec(Strict):
    """The sea: a regular wave, or an irregular sea from a spectrum, its directions, its
    discretisation and seed."""

    spectrum: Literal["regular", "jonswap", "pierson-moskowitz", "ochi-hubble", "table"] = (
        Field(description="regular wave or spectrum"))
    height_m: Positive | None = Field(None, description="regular: wave height [m]")
    period_s: Positive | None = Field(None, description="regular: wave period [s]")
    hs_m: Positive | None = Field(None, description="significant wave height [m]")
    tp_s: Positive | None = Field(None, description="peak period [s]")
    gamma: Annotated[float, Field(ge=1, le=10)] | None = Field(
        None, description="JONSWAP peak enhancement (default: the DNV rule from Hs, Tp)")
    ochi_hubble: Annotated[list[Positive], Field(min_length=6, max_length=6)] | None = Field(
        None, description="Ochi-Hubble: Hs1 [m], Tp1 [s], lambda1, Hs2, Tp2, lambda2")
    table: list[Annotated[list[NonNegative], Field(min_length=2, max_length=2)]] | None = (
        Field(None, description="table: rows (omega [rad/s], S [m^2 s/rad])"))
    direction_deg: Finite = Field(0.0, description="direction the waves travel towards "
                                                   "[deg], counter-clockwise from earth x")
    phase_deg: Finite = Field(0.0, description="regular: phase of the crest [deg]")
    spreading_s: Positive | None = Field(None, description="cos-2s spreading exponent "
                                                           "(none: long-crested)")
    n_directions: Annotated[int, Field(ge=1, le=101)] = Field(
        1, description="directions per frequency with spreading")
    n_components: Annotated[int, Field(ge=1, le=20000)] = Field(
        200, description="frequency components")
    omega_range_radps: Annotated[list[Positive], Field(min_length=2, max_length=2)] = Field(
        [0.2, 2.5], description="frequency range of the components [rad/s]")
    discretisation: Literal["equal-area", "random"] = Field(
        "equal-area", description="component frequencies: bins of equal energy, or random "
                                  "in equal bins")
    seed: Annotated[int, Field(ge=0)] = Field(1, description="seed of the random phases")
    ramp_s: NonNegative = Field(0.0, description="start-up ramp of the wave loads [s]")
    drift: Literal["mean", "newman", "qtf", "none"] = Field(
        "mean", description="wave drift: the mean of the database's mean drift "
                            "coefficients, Newman's slowly varying drift from them, the "
                            "full difference-frequency QTF (WAMIT .12d), or none")
    drift_damping: bool = Field(
        False, description="wave drift damping from the mean drift coefficients (Aranha "
                           "1994, deep water): the drift force's change with the body's "
                           "horizontal velocity relative to the water")
    point_m: Annotated[list[Finite], Field(min_length=2, max_length=2)] | None = Field(
        None, description="earth (x, y) [m] where the wave elevation is also output")

    @model_validator(mode="after")
    def _complete(self) -> WavesSpec:
        need = {"regular": ("height_m", "period_s"), "jonswap": ("hs_m", "tp_s"),
                "pierson-moskowitz": ("hs_m", "tp_s"), "ochi-hubble": ("ochi_hubble",),
                "table": ("table",)}[self.spectrum]
        missing = [k for k in need if getattr(self, k) is None]
        if missing:
            raise ValueError(f"spectrum {self.spectrum} needs {', '.join(missing)}")
        lo, hi = self.omega_range_radps
        if not lo < hi:
            raise ValueError("omega_range_radps must be (low, high) with low < high")
        return self


class VesselWindSpec(TurretWindSpec):
    """Wind: a coefficient model at the relative wind angle, a mean speed at the
    reference height and, with a spectrum, gusts."""

    hull_length_m: Positive = Field(description="hull length of the coefficient model [m]")
    spectrum: Literal["none", "api", "npd", "davenport"] = Field(
        "none", description="gust spectrum (none: steady wind)")
    height_m: Positive = Field(10.0, description="reference height of the speed [m]")
    n_components: Annotated[int, Field(ge=1, le=10000)] = Field(
        200, description="gust components")
    f_range_hz: Annotated[list[Positive], Field(min_length=2, max_length=2)] = Field(
        [0.0005, 0.5], description="frequency range of the gusts [Hz]")
    seed: Annotated[int, Field(ge=0)] = Field(2, description="seed of the gust phases")


class VesselCurrentModelSpec(CurrentModelSpec):
    """Large-drift current loads on surge, sway and yaw from the velocity relative to the
    water (the low-frequency damping the radiation does not give), with the hull
    particulars the model needs."""

    length_m: HullLength = Field(description="waterline length L [m]")
    beam_m: HullLength = Field(description="beam B [m]")
    draft_m: HullLength = Field(description="draft T [m]")
    block_coefficient: Fraction = Field(0.8, description="block coefficient C_B [-]")


class VesselMooringSpec(Strict):
    """Moorings: catenary lines (the line engine, quasi-static, 6-DOF fairlead loads)
    and/or linear springs about the earth origin (horizontal) and rest (vertical)."""

    stiffness: dict[Dof, NonNegative] = Field(
        default_factory=dict, description="diagonal stiffness [N/m, N m/rad]")
    depth_m: Positive | None = Field(None, description="water depth of the lines [m]")
    line_types: dict[str, LineTypeSpec] = Field(default_factory=dict,
                                                description="line types by name")
    lines: list[MooringLineSpec] = Field(default_factory=list, description="the lines: "
                                         "anchors earth, fairleads in body axes [m]")
    trim: bool = Field(True, description="ballast trim: the lines' vertical load and "
                                         "roll/pitch moments at rest are balanced (the "
                                         "body floats level at rest on its moorings)")

    @model_validator(mode="after")
    def _depth(self) -> VesselMooringSpec:
        if self.lines and self.depth_m is None:
            raise ValueError("lines need depth_m")
        return self


class VesselInitialSpec(Strict):
    """Offsets from the calm-water equilibrium at the start, at rest."""

    dx_m: Finite = Field(0.0, description="surge offset [m]")
    dy_m: Finite = Field(0.0, description="sway offset [m]")
    dz_m: Finite = Field(0.0, description="heave offset [m]")
    droll_deg: Finite = Field(0.0, description="roll offset [deg]")
    dpitch_deg: Finite = Field(0.0, description="pitch offset [deg]")
    dpsi_deg: Finite = Field(0.0, description="yaw offset [deg]")


class VesselSimulationSpec(Strict):
    """Defaults of ``moorsim simulate`` for this case."""

    t_end_s: Annotated[float, Field(gt=0, le=1e6)] = Field(600.0, description="end time [s]")
    output_step_s: Annotated[float, Field(gt=0, le=100)] = Field(
        0.1, description="output interval [s]")
    time_step_s: Annotated[float, Field(gt=0, le=10)] | None = Field(
        None, description="fixed integration step [s] (default: the output step)")
    method: Literal["RK4", "ABM4", "DOP853", "RK45", "Radau", "LSODA"] = Field(
        "RK4", description="integrator (RK4, ABM4: fixed step; the others adaptive)")
    rtol: Annotated[float, Field(gt=0, lt=1e-2)] = Field(1e-7, description="adaptive "
                                                          "integrators: relative tolerance")
    statistics_skip_s: NonNegative = Field(0.0, description="start-up time left out of "
                                                            "the statistics [s]")
    initial: VesselInitialSpec = Field(default_factory=VesselInitialSpec)


class VesselCaseSpec(Strict):
    """A vessel in waves."""

    kind: Literal["vessel"] = Field(description="case kind")
    name: str = Field(description="case name")
    description: str = Field("", description="what the case is")
    source: str = Field("", description="where the data come from")
    hydro: HydroSourceSpec
    body: BodySpec
    waves: WavesSpec | None = Field(None, description="the sea (none: calm water)")
    current: CurrentSpec | None = Field(None, description="uniform current (optional)")
    current_model: VesselCurrentModelSpec | None = Field(
        None, description="large-drift current loads on the relative velocity (optional; "
                          "with or without a current they damp the slow motions)")
    wind: VesselWindSpec | None = Field(None, description="wind (optional)")
    mooring: VesselMooringSpec = Field(default_factory=VesselMooringSpec)
    radiation: Literal["state-space", "convolution", "none"] = Field(
        "state-space", description="radiation memory: the state-space fit (fast), the "
                                   "direct convolution of K(t) (reference; RK4 or ABM4) "
                                   "or none (A_inf only, no radiation damping: "
                                   "verification)")
    simulation: VesselSimulationSpec = Field(default_factory=VesselSimulationSpec)

    @model_validator(mode="after")
    def _methods(self) -> VesselCaseSpec:
        if self.radiation == "convolution" and self.simulation.method not in ("RK4", "ABM4"):
            raise ValueError("radiation: convolution needs a fixed-step simulation.method "
                             "(RK4 or ABM4)")
        return self
