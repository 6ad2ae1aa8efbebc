"""Case-file schema of a moored vessel on catenary lines (``kind: mooring``)."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from .schema import (
    Coordinate,
    Degrees,
    Depth,
    FailureSpec,
    Friction,
    Gravity,
    LineLength,
    NonNegative,
    Number,
    Positive,
    Strict,
    WaterDensity,
    check_failures,
    failures_field,
)

Point = Annotated[list[Coordinate], Field(min_length=3, max_length=3)]


class LineTypeSpec(Strict):
    """A line type: from a material and nominal diameter, or given explicitly."""

    material: Literal["chain", "chain_studlink", "wire", "wire_fibre_core", "nylon",
                      "polyester", "polypropylene", "custom"] = Field(
        description="material (formulas in moorsim.lines.linetypes) or custom")
    diameter_m: Annotated[float, Field(gt=0, le=2.0)] = Field(
        description="nominal diameter [m] (custom: the volume-equivalent diameter, for "
                    "buoyancy)")
    grade: Literal["ORQ", "R3", "R3S", "R4", "R4S", "R5"] = Field(
        "R4", description="chain grade for the breaking load")
    mass_kgpm: Positive | None = Field(None, description="custom: mass in air [kg/m]")
    ea_N: Positive | None = Field(None, description="custom: axial stiffness EA [N]")
    mbl_N: Positive | None = Field(None, description="custom: minimum breaking load [N]")

    @model_validator(mode="after")
    def _custom(self) -> LineTypeSpec:
        given = [self.mass_kgpm, self.ea_N, self.mbl_N]
        if self.material == "custom" and any(v is None for v in given):
            raise ValueError("a custom line type needs mass_kgpm, ea_N and mbl_N")
        if self.material != "custom" and any(v is not None for v in given):
            raise ValueError("mass_kgpm, ea_N, mbl_N are only for material: custom")
        return self


class SegmentSpec(Strict):
    """One segment of a multi-segment line."""

    type: str = Field(description="a key of line_types")
    length_m: LineLength = Field(description="unstretched length [m]")


class ConnectorSpec(Strict):
    """A connector between segments: clump weight and/or buoy."""

    mass_kg: NonNegative = Field(0.0, description="lumped mass [kg]")
    volume_m3: NonNegative = Field(0.0, description="displaced volume [m^3]")


class MooringLineSpec(Strict):
    """One mooring line from an earth anchor to a fairlead on the hull or turret: one
    type and length, or segments (anchor to fairlead) with connectors between them."""

    name: str = Field(description="label")
    type: str | None = Field(None, description="a key of line_types (single segment)")
    length_m: LineLength | None = Field(None, description="unstretched length [m]")
    segments: list[SegmentSpec] | None = Field(None, description="segments from the anchor")
    connectors: list[ConnectorSpec] = Field(default_factory=list,
                                            description="one between each pair of segments")
    anchor_m: Point = Field(description="anchor (x, y, z) in earth axes [m]")
    fairlead_m: Point = Field(description="fairlead (x, y, z) [m] in body axes, or in "
                                          "turret axes when the case has a turret")
    friction: Friction = Field(0.0, description="seabed Coulomb friction coefficient [-]")

    @model_validator(mode="after")
    def _shape(self) -> MooringLineSpec:
        single = self.type is not None or self.length_m is not None
        if single == (self.segments is not None):
            raise ValueError("give either type and length_m, or segments")
        if single and (self.type is None or self.length_m is None):
            raise ValueError("a single-segment line needs both type and length_m")
        if self.segments is not None and len(self.connectors) != len(self.segments) - 1:
            raise ValueError(f"{len(self.segments)} segments need {len(self.segments) - 1} "
                             f"connectors, got {len(self.connectors)}")
        return self

    def types(self) -> list[str]:
        """The line types this line uses."""
        return [self.type] if self.segments is None else [sg.type for sg in self.segments]


class TurretSpec(Strict):
    """Turret on the hull: its centre in body axes, free on its bearing or locked."""

    x_m: Coordinate = Field(description="turret centre ahead of the CG [m]")
    y_m: Coordinate = Field(0.0, description="turret centre to port of the CG [m]")
    locked: bool = Field(False, description="true: the turret turns with the hull")
    inertia_kgm2: Positive | None = Field(
        None, description="turret yaw inertia [kg m^2]; needed for dynamics of a free turret")
    damping_Nmsprad: NonNegative = Field(0.0, description="bearing damping between turret "
                                                           "and hull [N m s/rad]")


class SteadyLoadSpec(Strict):
    """A steady load on the vessel (current, wind or mean drift, or their sum)."""

    name: str = Field("steady", description="label, e.g. current, wind, drift")
    force_N: NonNegative = Field(0.0, description="horizontal force [N]")
    direction_deg: Degrees = Field(0.0, description="direction the force acts towards [deg]")
    moment_Nm: Number = Field(0.0, description="yaw moment about the CG [N m]")


class HydrostaticsSpec(Strict):
    """Linear hydrostatic restoring of the hull about its reference point (6-DOF statics)."""

    c33_Npm: Positive = Field(description="heave stiffness rho g A_wp [N/m]")
    c44_Nmprad: Positive = Field(description="roll stiffness rho g V GM_T [N m/rad]")
    c55_Nmprad: Positive = Field(description="pitch stiffness rho g V GM_L [N m/rad]")
    c35_Nprad: Number = Field(0.0, description="heave-pitch coupling [N/rad] (= C53 [N m/m])")


class HullSpec(Strict):
    """Hull inertia and linear damping for time simulation (body axes)."""

    mass_kg: Positive = Field(description="displacement mass [kg]")
    yaw_inertia_kgm2: Positive = Field(description="yaw moment of inertia [kg m^2]")
    added_mass_surge_kg: NonNegative = Field(0.0, description="surge added mass [kg]")
    added_mass_sway_kg: NonNegative = Field(0.0, description="sway added mass [kg]")
    added_inertia_yaw_kgm2: NonNegative = Field(0.0, description="yaw added inertia [kg m^2]")
    damping_surge_Nspm: NonNegative = Field(0.0, description="surge damping [N s/m]")
    damping_sway_Nspm: NonNegative = Field(0.0, description="sway damping [N s/m]")
    damping_yaw_Nmsprad: NonNegative = Field(0.0, description="yaw damping [N m s/rad]")


class MooringCaseSpec(Strict):
    """A vessel moored by catenary lines (spread or turret)."""

    kind: Literal["mooring"] = Field(description="case kind")
    name: str = Field(description="case name")
    description: str = Field("", description="what the case is")
    source: str = Field("", description="where the data come from")
    water_density_kgpm3: WaterDensity = Field(1025.0, description="sea water density [kg/m^3]")
    gravity_mps2: Gravity = Field(9.80665, description="gravity [m/s^2]")
    depth_m: Depth = Field(description="water depth [m]")
    line_types: dict[str, LineTypeSpec] = Field(description="line types by name")
    lines: list[MooringLineSpec] = Field(min_length=1, description="the mooring lines")
    turret: TurretSpec | None = Field(None, description="turret; omit for spread mooring")
    hull: HullSpec | None = Field(None, description="inertia and damping; needed for "
                                                    "'moorsim simulate' of a mooring case")
    hydrostatics: HydrostaticsSpec | None = Field(
        None, description="hull hydrostatics; needed for 'moorsim statics --dof 6'")
    loads: SteadyLoadSpec | list[SteadyLoadSpec] = Field(
        default_factory=SteadyLoadSpec,
        description="steady load(s) for the static equilibrium, summed")
    failures: list[FailureSpec] = failures_field()

    @model_validator(mode="after")
    def _types(self) -> MooringCaseSpec:
        for ln in self.lines:
            for t in ln.types():
                if t not in self.line_types:
                    raise ValueError(f"line {ln.name!r}: type {t!r} is not in line_types "
                                     f"({', '.join(self.line_types)})")
        check_failures(self.failures, [ln.name for ln in self.lines])
        return self
