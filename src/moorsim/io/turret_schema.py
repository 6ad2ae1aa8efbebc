"""Case-file schema of a turret-moored vessel in current (``kind: turret``): hull, a
large-drift current model, optional wind, the turret on its bearing and n catenary legs
set by their horizontal pretension (Garza-Rios & Bernitsas 1997); optionally a sea state
whose mean wave drift (and wave drift damping) from the hull's drift table join the
slow-motion loads."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from .mooring_schema import LineTypeSpec
from .schema import (
    Area,
    Coordinate,
    CurrentKn,
    CurrentMps,
    Degrees,
    Depth,
    FailureSpec,
    Fraction,
    Gravity,
    HullLength,
    LineLength,
    NonNegative,
    Number,
    Positive,
    Radius,
    Ratio,
    Strict,
    WaterDensity,
    WindMps,
    _one_of,
    check_failures,
    failures_field,
)


class TurretHullSpec(Strict):
    """Main particulars and inertia; added masses default to Clarke et al. (1983)."""

    length_m: HullLength = Field(description="waterline length L [m]")
    beam_m: HullLength = Field(description="beam B [m]")
    draft_m: HullLength = Field(description="draft T [m]")
    block_coefficient: Fraction = Field(description="block coefficient C_B [-]")
    displacement_kg: Positive = Field(description="displacement mass [kg]")
    yaw_gyradius_L: Fraction = Field(0.25, description="yaw radius of gyration / L [-]")
    added_mass_surge_kg: NonNegative | None = Field(
        None, description="surge added mass [kg] (default 0.05 x displacement)")
    added_mass_sway_kg: NonNegative | None = Field(
        None, description="sway added mass [kg] (default Clarke 1983)")
    added_inertia_yaw_kgm2: NonNegative | None = Field(
        None, description="yaw added inertia [kg m^2] (default Clarke 1983)")


class CurrentModelSpec(Strict):
    """Large-drift current loads: Leite et al. (1998) short-wing + cross-flow model, the
    cross-flow strip integral, or Taylor derivatives (SI) in the ship's velocities
    relative to the water (u, v, r; keys as in SPM cases: 'v', 'vvr', 'u|u|')."""

    model: Literal["leite1998", "crossflow-strip", "derivatives"] = Field(
        "leite1998", description="current load model")
    wetted_area_m2: Area | None = Field(
        None, description="wetted hull area S [m^2] (leite1998, crossflow-strip)")
    cross_flow_cy: Annotated[float, Field(gt=0, le=10.0)] | None = Field(
        None, description="leite1998: beam-current drag coefficient C_Y [-]; "
                          "crossflow-strip: 2-D drag C_D [-] (default Hoerner at B/2T)")
    cross_flow_lever_L: float = Field(0.05, ge=-0.5, le=0.5,
                                      description="leite1998: lever l_Y/L of the "
                                                  "cross-flow force [-]")
    lift: bool = Field(True, description="crossflow-strip: add Clarke's lift and the Munk "
                                         "moment (the strip integral has neither)")
    X: dict[str, Number] = Field(default_factory=dict,
                                description="derivatives: surge terms [SI: N per unit]")
    Y: dict[str, Number] = Field(default_factory=dict,
                                description="derivatives: sway terms [SI: N per unit]")
    N: dict[str, Number] = Field(default_factory=dict,
                                description="derivatives: yaw terms [SI: N m per unit]")

    @model_validator(mode="after")
    def _needs(self) -> CurrentModelSpec:
        if self.model != "derivatives" and self.wetted_area_m2 is None:
            raise ValueError(f"current_model {self.model} needs wetted_area_m2")
        if self.model == "leite1998" and self.cross_flow_cy is None:
            raise ValueError("current_model leite1998 needs cross_flow_cy")
        if self.model == "derivatives" and not (self.X or self.Y or self.N):
            raise ValueError("current_model derivatives needs terms in X, Y or N")
        return self


class TurretCurrentSpec(Strict):
    """Uniform current: speed (m/s or knots) and the direction it flows towards."""

    speed_mps: CurrentMps | None = Field(None, description="current speed [m/s]")
    speed_kn: CurrentKn | None = Field(None, description="current speed [kn]")
    direction_deg: float = Field(180.0, ge=-360.0, le=360.0,
                                 description="direction the current flows towards [deg]")

    @model_validator(mode="after")
    def _speed(self) -> TurretCurrentSpec:
        _one_of(self, ("speed_mps", "speed_kn"))
        return self


class TurretWindSpec(Strict):
    """Steady wind by a coefficient model (OCIMF 1977 VLCC table or Blendermann 1994)."""

    model: Literal["ocimf1977-loaded", "ocimf1977-ballast", "blendermann1994"] = Field(
        description="wind coefficient model")
    preset: str = Field("tanker-loaded", description="blendermann1994: vessel type preset")
    speed_mps: WindMps = Field(description="wind speed at 10 m [m/s]")
    direction_deg: float = Field(180.0, ge=-360.0, le=360.0,
                                 description="direction the wind blows towards [deg]")
    frontal_area_m2: Area = Field(description="frontal projected area A_F [m^2]")
    lateral_area_m2: Area = Field(description="lateral projected area A_L [m^2]")
    lever_m: Coordinate = Field(0.0, description="blendermann1994: lateral area centre ahead "
                                            "of midship s_L [m]")


class TurretSpec(Strict):
    """The turret: position ahead of the CG, fairlead circle, bearing inertia and damping."""

    x_L: float | None = Field(None, ge=-0.5, le=0.5,
                              description="turret centre ahead of the CG / L [-]")
    x_m: Coordinate | None = Field(None, description="turret centre ahead of the CG [m]")
    radius_m: Radius = Field(description="fairlead circle radius [m]")
    fairlead_z_m: Annotated[float, Field(ge=-1e4, le=0.0)] | None = Field(None,
                                       description="fairlead height [m] (default -draft)")
    inertia_kgm2: Positive = Field(1e9, description="turret yaw inertia [kg m^2]")
    damping_Nmsprad: NonNegative = Field(1e9, description="bearing damping tau [N m s/rad]")

    @model_validator(mode="after")
    def _position(self) -> TurretSpec:
        _one_of(self, ("x_L", "x_m"))
        return self


class PretensionSpec(Strict):
    """Horizontal pretension P_H of each leg: % of breaking strength, a multiple of the
    vessel's current resistance in head current, or newtons."""

    percent_mbl: Positive | None = Field(None, le=100.0,
                                         description="P_H as % of the line breaking load [%]")
    resistance_multiple: Positive | None = Field(
        None, description="P_H as a multiple of the head-current resistance [-]")
    force_N: Positive | None = Field(None, description="P_H [N]")

    @model_validator(mode="after")
    def _one(self) -> PretensionSpec:
        _one_of(self, ("percent_mbl", "resistance_multiple", "force_N"))
        return self


class LegsSpec(Strict):
    """Identical catenary legs from the turret, spread evenly or at given angles."""

    count: int = Field(4, ge=1, le=64, description="number of legs")
    first_angle_deg: Degrees = Field(45.0, description="bearing of leg 1 from the bow, "
                                                     "counter-clockwise [deg]")
    angles_deg: list[Degrees] | None = Field(None, description="bearings of every leg [deg] "
                                                             "(overrides count)")
    length_m: LineLength | None = Field(None, description="unstretched leg length [m]")
    length_over_depth: Ratio | None = Field(None, description="leg length / depth [-]")
    line_type: LineTypeSpec = Field(description="the legs' line type")
    pretension: PretensionSpec = Field(description="horizontal pretension of each leg")
    drag: bool = Field(False, description="quasi-static line drag in the current")

    @model_validator(mode="after")
    def _length(self) -> LegsSpec:
        _one_of(self, ("length_m", "length_over_depth"))
        if self.angles_deg is not None and not self.angles_deg:
            raise ValueError("angles_deg needs at least one angle")
        return self


class TurretHydroSpec(Strict):
    """The hull's frequency-domain database: its mean drift coefficients give the slow
    motions' mean wave drift."""

    database: str = Field(description="a moorsim or Capytaine NetCDF with drift_force "
                                      "(path, relative to the case file)")


class TurretWavesSpec(Strict):
    """A long-crested sea state for the slow-motion model: its mean wave drift
    ``F(psi) = 2 int S(omega) D(omega, beta - psi) domega`` on the hull (and optional wave
    drift damping). Hs 0 is calm water (no drift)."""

    spectrum: Literal["jonswap", "pierson-moskowitz"] = Field(
        "jonswap", description="wave spectrum")
    hs_m: Annotated[float, Field(ge=0, le=30.0)] = Field(
        description="significant wave height [m] (0: calm water)")
    tp_s: Annotated[float, Field(ge=2.0, le=30.0)] = Field(description="peak period [s]")
    gamma: Annotated[float, Field(ge=1, le=10)] = Field(
        3.3, description="JONSWAP peak enhancement [-] (fixed, so the drift scales as Hs^2)")
    direction_deg: float = Field(180.0, ge=-360.0, le=360.0,
                                 description="direction the waves travel towards [deg], "
                                             "counter-clockwise from earth x")
    drift_damping: bool = Field(
        False, description="wave drift damping (Aranha 1994, deep water) on the "
                           "velocities relative to the water")
    quadrature_points: Annotated[int, Field(ge=20, le=20000)] = Field(
        400, description="frequencies of the drift integral over the table's range [-]")


class TurretCaseSpec(Strict):
    """A turret-moored vessel in current and wind."""

    kind: Literal["turret"] = Field(description="case kind")
    name: str = Field(description="case name")
    description: str = Field("", description="what the case is")
    source: str = Field("", description="where the data come from")
    water_density_kgpm3: WaterDensity = Field(1025.0, description="sea water density [kg/m^3]")
    gravity_mps2: Gravity = Field(9.80665, description="gravity [m/s^2]")
    depth_m: Depth = Field(description="water depth h [m]")
    hull: TurretHullSpec = Field(description="hull particulars and inertia")
    current_model: CurrentModelSpec = Field(description="current load model")
    current: TurretCurrentSpec = Field(description="the current")
    wind: TurretWindSpec | None = Field(None, description="steady wind (optional)")
    turret: TurretSpec = Field(description="the turret")
    legs: LegsSpec = Field(description="the mooring legs")
    hydro: TurretHydroSpec | None = Field(
        None, description="the hull's hydrodynamic database (for waves)")
    waves: TurretWavesSpec | None = Field(
        None, description="sea state: mean wave drift among the slow-motion loads")
    failures: list[FailureSpec] = failures_field("legs (leg1, leg2, ...)")

    def component_names(self) -> list[str]:
        """The legs' names (leg1, leg2, ...: as :func:`moorsim.lines.legs.spread_legs`
        names them)."""
        n = len(self.legs.angles_deg) if self.legs.angles_deg else self.legs.count
        return [f"leg{i + 1}" for i in range(n)]

    @model_validator(mode="after")
    def _geometry(self) -> TurretCaseSpec:
        if self.waves is not None and self.hydro is None:
            raise ValueError("waves needs hydro.database (the hull's mean drift "
                             "coefficients)")
        if self.depth_m <= self.hull.draft_m:
            raise ValueError(f"depth_m {self.depth_m:g} must exceed the hull draft "
                             f"{self.hull.draft_m:g} m")
        x = self.turret.x_m if self.turret.x_m is not None else self.turret.x_L * \
            self.hull.length_m
        if abs(x) > 0.5 * self.hull.length_m:
            raise ValueError(f"turret position {x:g} m is outside the hull "
                             f"(|x| <= L/2 = {0.5 * self.hull.length_m:g} m)")
        length = self.legs.length_m or self.legs.length_over_depth * self.depth_m
        if length <= self.depth_m:
            raise ValueError(f"leg length {length:g} m must exceed the depth "
                             f"{self.depth_m:g} m (a catenary leg reaching the seabed)")
        check_failures(self.failures, self.component_names())
        return self
