"""Case-file schema of a vessel in waves (``kind: vessel``): the 6-DOF Cummins time
domain and its frequency-domain response."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from .mooring_schema import LineTypeSpec, MooringLineSpec
from .schema import (
    Coordinate,
    CurrentSpec,
    FailureSpec,
    Fraction,
    Friction,
    HullLength,
    NonNegative,
    Positive,
    Strict,
    check_failures,
    failures_field,
)
from .turret_schema import CurrentModelSpec, TurretWindSpec

DOF_NAMES = ("surge", "sway", "heave", "roll", "pitch", "yaw")
Dof = Literal["surge", "sway", "heave", "roll", "pitch", "yaw"]
Finite = Annotated[float, Field(allow_inf_nan=False)]
Vector3 = Annotated[list[Finite], Field(min_length=3, max_length=3)]
Point3 = Annotated[list[Coordinate], Field(min_length=3, max_length=3)]
Row = Annotated[list[NonNegative], Field(min_length=2, max_length=2)]
MAX_PARALLEL = 20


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
    discretisation: Literal["equal-area", "random", "equal-width"] = Field(
        "equal-area", description="component frequencies: bins of equal energy, random "
                                  "in equal bins, or the centres of equal bins (the "
                                  "record repeats after 2 pi / bin width)")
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


def _increasing(rows: list[list[float]], what: str) -> None:
    """Refuse a table whose abscissa or tension does not increase strictly, or that has
    a tension at zero (a jump at slack)."""
    x = [r[0] for r in rows]
    t = [r[1] for r in rows]
    for k in range(1, len(rows)):
        if not (x[k] > x[k - 1] and t[k] > t[k - 1]):
            raise ValueError(f"{what} is not monotonic at row {k} ({x[k - 1]:g}, "
                             f"{t[k - 1]:g}) -> ({x[k]:g}, {t[k]:g}); allowed: both "
                             "columns strictly increasing")
    if x[0] == 0.0 and t[0] != 0.0:
        raise ValueError(f"{what} starts at ({x[0]:g}, {t[0]:g}); allowed: zero tension "
                         "at zero elongation (no jump at slack)")


class LoadCurveSpec(Strict):
    """A load-elongation curve of one wire or tail: a table or a polynomial, in strain
    or in elongation; zero tension below zero elongation (slack, no compression)."""

    table: Annotated[list[Row], Field(min_length=1, max_length=200)] | None = Field(
        None, description="rows (x, tension [N]), x the strain [-] or elongation [m] "
                          "(see of), both strictly increasing, >= 0; piecewise linear, "
                          "from (0, 0) (added before a first x > 0), the last segment "
                          "extended")
    polynomial_N: Annotated[list[Finite], Field(min_length=1, max_length=6)] | None = Field(
        None, description="coefficients c1..cn of T = sum_k c_k x^k, k >= 1 [N] (x the "
                          "strain, or the elongation in m: c_k in N/m^k); T must "
                          "increase with x up to twice the MBL")
    of: Literal["strain", "elongation"] = Field(
        "strain", description="x of the curve: strain [-] of the element's unstretched "
                              "length, or elongation [m]")

    @model_validator(mode="after")
    def _one(self) -> LoadCurveSpec:
        if (self.table is None) == (self.polynomial_N is None):
            raise ValueError("give one of table, polynomial_N")
        if self.table is not None:
            _increasing(self.table, "table")
        return self

    def check_polynomial(self, mbl_n: float, where: str) -> None:
        """Refuse a polynomial whose tension does not rise from 0 to twice ``mbl_n``
        [N] (within 100 % strain or 100 m)."""
        if self.polynomial_N is None:
            return
        import numpy as np

        c = np.asarray(self.polynomial_N, float)
        x = np.linspace(0.0, 1.0 if self.of == "strain" else 100.0, 4001)
        t = sum(ck * x ** (k + 1) for k, ck in enumerate(c))
        top = int(np.argmax(t >= 2.0 * mbl_n)) if np.any(t >= 2.0 * mbl_n) else x.size - 1
        bad = np.flatnonzero(np.diff(t[:top + 1]) <= 0.0)
        if top == 0 or bad.size:
            at = x[bad[0]] if bad.size else 0.0
            raise ValueError(f"{where}.polynomial_N {list(c)} is not monotonic (tension "
                             f"stops rising at x = {at:.4g}); allowed: a tension rising "
                             f"from 0 to twice the MBL ({2 * mbl_n:.4g} N)")


class TailSpec(Strict):
    """A synthetic tail in series with the wire (each branch its own)."""

    length_m: Annotated[float, Field(gt=0, le=1000)] = Field(
        description="unstretched length of the tail [m]")
    curve: LoadCurveSpec = Field(description="its load-elongation curve")


class JettyLineSpec(Strict):
    """A jetty or quay line from a ship chock to a shore bollard: parallel identical
    branches, each a wire with an optional tail in series."""

    name: str = Field(description="label")
    role: Literal["breast", "spring", "head", "stern"] = Field(
        "breast", description="OCIMF MEG layout name (informational: the results' "
                              "jetty_line_role coordinate)")
    chock_m: Point3 = Field(description="chock (fairlead) (x, y, z) in body axes [m]")
    bollard_m: Point3 = Field(description="shore bollard (x, y, z) in earth axes [m]")
    n_parallel: Annotated[int, Field(ge=1, le=MAX_PARALLEL)] = Field(
        1, description="identical parallel branches (wires) of the line")
    mbl_N: Annotated[float, Field(gt=0, le=1e9)] = Field(
        description="minimum breaking load of one branch [N] (the line's: n_parallel x)")
    wire: LoadCurveSpec = Field(description="load-elongation curve of one wire")
    tail: TailSpec | None = Field(None, description="a tail in series (none: wire only)")
    pretension_N: Annotated[float, Field(gt=0, le=1e9)] | None = Field(
        None, description="the line's tension at rest [N]: sets the unstretched length "
                          "(or give length_m)")
    length_m: Annotated[float, Field(gt=0, le=1e4)] | None = Field(
        None, description="unstretched length of a branch, wire plus tail [m]")

    @model_validator(mode="after")
    def _length(self) -> JettyLineSpec:
        if (self.pretension_N is None) == (self.length_m is None):
            raise ValueError("give one of pretension_N, length_m")
        tail = self.tail.length_m if self.tail else 0.0
        if self.length_m is not None and self.length_m <= tail:
            raise ValueError(f"length_m {self.length_m:g} m is not longer than the tail "
                             f"({tail:g} m); allowed: > {tail:g} m")
        self.wire.check_polynomial(self.mbl_N, "wire")
        if self.tail:
            self.tail.curve.check_polynomial(self.mbl_N, "tail.curve")
        return self


class FenderSpec(Strict):
    """A fender: a contact point of the hull against a panel plane fixed in earth;
    compression only, with regularised Coulomb friction in the panel plane."""

    name: str = Field(description="label")
    contact_m: Point3 = Field(description="contact point of the hull (x, y, z) in body "
                                          "axes [m]")
    panel_point_m: Point3 = Field(description="a point of the fender's face (x, y, z) in "
                                              "earth axes [m]")
    panel_normal: Vector3 = Field(description="outward normal of the face, towards the "
                                              "ship (earth axes; normalised)")
    stiffness_Npm: Annotated[float, Field(gt=0, le=1e12)] | None = Field(
        None, description="linear stiffness [N/m] (or table)")
    table: Annotated[list[Row], Field(min_length=1, max_length=200)] | None = Field(
        None, description="rows (deflection [m], force [N]), both strictly increasing, "
                          "from (0, 0); the last segment extended")
    friction: Friction = Field(0.0, description="Coulomb friction coefficient of the "
                                                "face [-]")
    slip_velocity_mps: Annotated[float, Field(gt=0, le=1)] = Field(
        0.01, description="regularisation velocity v_eps of the friction [m/s]: "
                          "F_t = -mu F_n tanh(|v_t| / v_eps)")

    @model_validator(mode="after")
    def _curve(self) -> FenderSpec:
        if (self.stiffness_Npm is None) == (self.table is None):
            raise ValueError("give one of stiffness_Npm, table")
        if self.table is not None:
            _increasing(self.table, "table")
        if sum(v * v for v in self.panel_normal) < 1e-12:
            raise ValueError(f"panel_normal {self.panel_normal} is zero; allowed: a "
                             "nonzero vector")
        return self


class MoorDynSpec(Strict):
    """MoorDyn settings of ``line_dynamics: moordyn`` (docs/wave-time-domain.md,
    "Dynamic lines")."""

    segments: Annotated[int, Field(ge=1, le=500)] = Field(
        20, description="MoorDyn segments per catenary segment [-]")
    jetty_segments: Annotated[int, Field(ge=1, le=200)] = Field(
        4, description="MoorDyn segments per jetty-line element (wire, tail) [-]")
    time_step_s: Annotated[float, Field(gt=0, le=0.1)] = Field(
        1.0e-3, description="MoorDyn's internal time step dtM [s]")
    damping_ratio: Annotated[float, Field(gt=0, le=2)] = Field(
        0.8, description="internal axial damping of the lines, fraction of critical per "
                         "segment [-]")
    jetty_mass_kgpm: Annotated[float, Field(gt=0, le=1e3)] = Field(
        5.0, description="mass of one jetty-line branch [kg/m] (moorsim's jetty lines "
                         "are massless)")
    jetty_diameter_m: Annotated[float, Field(gt=0, le=1)] = Field(
        0.05, description="volume-equivalent diameter of one jetty-line branch [m]")
    ic_time_s: Annotated[float, Field(ge=0, le=3600)] = Field(
        120.0, description="longest dynamic relaxation of MoorDyn's initial condition [s]")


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
    jetty_lines: list[JettyLineSpec] = Field(
        default_factory=list, description="jetty and quay lines: chocks in body axes, "
                                          "bollards in earth axes [m]")
    fenders: list[FenderSpec] = Field(default_factory=list, description="fenders against "
                                      "panels fixed in earth")
    line_dynamics: Literal["quasi-static", "moordyn"] = Field(
        "quasi-static", description="catenary and jetty lines in a simulation: "
                                    "quasi-static (the line engine) or dynamic in MoorDyn "
                                    "(coupled every step; fenders stay in moorsim)")
    moordyn: MoorDynSpec = Field(default_factory=MoorDynSpec,
                                 description="MoorDyn settings (line_dynamics: moordyn)")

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
    failures: list[FailureSpec] = failures_field(
        "lines (catenary or jetty lines; fenders do not fail)")

    def component_names(self) -> list[str]:
        """Names of the mooring components a failure may name (the catenary and the
        jetty lines; fenders do not fail)."""
        return [ln.name for ln in self.mooring.lines] + [
            ln.name for ln in self.mooring.jetty_lines]

    @model_validator(mode="after")
    def _failures(self) -> VesselCaseSpec:
        check_failures(self.failures, self.component_names())
        return self

    @model_validator(mode="after")
    def _methods(self) -> VesselCaseSpec:
        if self.radiation == "convolution" and self.simulation.method not in ("RK4", "ABM4"):
            raise ValueError("radiation: convolution needs a fixed-step simulation.method "
                             "(RK4 or ABM4)")
        _bollards_outside(self)
        _dynamic_lines(self)
        return self


def _dynamic_lines(spec: VesselCaseSpec) -> None:
    """``line_dynamics: moordyn`` needs lines, RK4 without the convolution, and no
    failures (MoorDyn is advanced once a step and its state cannot be switched)."""
    m = spec.mooring
    if m.line_dynamics != "moordyn":
        return
    where = "mooring.line_dynamics: moordyn"
    if not m.lines and not m.jetty_lines:
        raise ValueError(f"{where}: the case has no lines; allowed: with mooring.lines or "
                         "mooring.jetty_lines")
    if spec.simulation.method != "RK4" or spec.radiation == "convolution":
        raise ValueError(f"{where}: simulation.method {spec.simulation.method!r} with "
                         f"radiation {spec.radiation!r} is not allowed; allowed: RK4 with "
                         "radiation state-space or none")
    if spec.failures:
        raise ValueError(f"{where}: failures are not allowed with dynamic lines; "
                         "allowed: line_dynamics: quasi-static")


def _bollards_outside(spec: VesselCaseSpec) -> None:
    """Refuse a bollard within the hull at rest: the box |x| < body.length_m / 2, |y| <
    the largest |y| of the chocks and fender contacts (they lie on the hull's sides), or
    within 0.1 m of its chock."""
    m = spec.mooring
    if not m.jetty_lines:
        return
    half_l = 0.5 * spec.body.length_m
    half_b = max(abs(p[1]) for p in [ln.chock_m for ln in m.jetty_lines]
                 + [f.contact_m for f in m.fenders])
    for k, ln in enumerate(m.jetty_lines):
        b, c = ln.bollard_m, ln.chock_m
        where = f"mooring.jetty_lines.{k}.bollard_m"
        if sum((bi - ci) ** 2 for bi, ci in zip(b, c, strict=True)) < 0.01:
            raise ValueError(f"{where}: {b} coincides with its chock {c}; allowed: at least "
                             "0.1 m from it")
        if abs(b[0]) < half_l and abs(b[1]) < half_b:
            raise ValueError(f"{where}: {b} lies inside the hull at rest (|x| < "
                             f"{half_l:g} m = body.length_m / 2 and |y| < {half_b:g} m, the "
                             "chocks' and fender contacts' largest |y|); allowed: outside "
                             "that box")
