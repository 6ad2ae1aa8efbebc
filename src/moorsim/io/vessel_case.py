"""A vessel-in-waves case file (``kind: vessel``) to its frozen model: the hydrodynamic
database read and derived once (retardation functions, A_inf, the state-space fit;
cached by the contents of its source files), the rigid body, the sea and the rest."""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from importlib import resources
from pathlib import Path

import numpy as np
import xarray as xr

from ..errors import CaseError
from ..hydro.database import read_database
from ..hydro.panel import cached
from ..hydro.pipeline import derive
from ..model.case import InitialCondition, SimulationSettings
from ..model.floating import FloatingBody, VesselCase
from ..model.line_dynamics import LineDynamics
from ..model.shore import Fender, JettyLine, LoadCurve, ShoreMooring, shore_arrays
from ..physics import waves as wv
from ..physics.shore import branch_tension, unstretched_length
from .casefile import _angle, _speed
from .schema import failures_of
from .vessel_schema import DOF_NAMES, VesselCaseSpec

DERIVED_FORMAT = 2  # bump when derive() gives other results for the same inputs


def base_dir(source: str) -> Path:
    """The folder relative paths of a case are resolved in: the case file's own, or the
    bundled cases' package folder."""
    path = Path(source)
    if path.is_file():
        return path.resolve().parent
    return Path(str(resources.files("moorsim.cases")))


def _wamit_files(prefix: Path) -> list[Path]:
    """The run's ``.1`` (required), ``.3``, ``.hst`` and second-order ``.8``, ``.9``,
    ``.12d``, ``.12s`` files that exist (their contents key the derived cache)."""
    stem = prefix.with_suffix("") if prefix.suffix == ".1" else prefix
    files = [stem.with_name(stem.name + s)
             for s in (".1", ".3", ".hst", ".8", ".9", ".12d", ".12s")]
    missing = [f.name for f in files[:1] if not f.is_file()]
    if missing:
        raise CaseError(f"hydro.wamit: {str(stem)!r} has no {missing[0]} file")
    return [f for f in files if f.is_file()]


def database(spec, source: str) -> xr.Dataset:
    """The derived database of ``spec.hydro`` (read from the cache when it holds it)."""
    h = spec.hydro
    root = base_dir(source)
    if h.case:
        from .hydro_case import run_case

        raw = run_case(h.case)[0]
        files: list[Path] = []
    else:
        path = root / (h.wamit or h.database)
        files = _wamit_files(path) if h.wamit else [path]
        if not files[0].is_file():
            raise CaseError(f"hydro.database: {str(path)!r} not found")
        raw = None
    options = {"t_max": h.kernel_t_max_s, "dt": h.kernel_dt_s, "err": h.state_space_error,
               "rho": h.rho_kgpm3, "g": h.g_mps2, "ulen": h.ulen_m, "depth": h.water_depth_m,
               "fmt": DERIVED_FORMAT}
    digest = hashlib.sha256(json.dumps(options, sort_keys=True).encode())
    for f in files:
        digest.update(f.read_bytes())
    if raw is not None:
        digest.update(str(raw.attrs.get("case_hash", "")).encode())

    label = next(f"hydro.{k}: {getattr(h, k)!r}" for k in ("wamit", "database", "case")
                 if getattr(h, k))

    def compute() -> xr.Dataset:
        ds = raw if raw is not None else _read(files, h)
        check_database(ds, label, h.kernel_t_max_s, spec.radiation)  # before the derive
        return derive(ds, h.kernel_t_max_s, h.kernel_dt_s, h.state_space_error)

    out = cached(f"derived-{digest.hexdigest()[:20]}", True, None, compute)
    check_database(out, label, h.kernel_t_max_s, spec.radiation)
    return out


def check_database(ds: xr.Dataset, label: str, t_max: float, radiation: str) -> None:
    """One-line CaseError for a database the time domain cannot use: arrays missing, no
    way to A_inf, or a frequency grid too coarse for K(t) up to ``t_max`` [s]."""
    missing = [v for v in ("added_mass", "radiation_damping", "hydrostatic_stiffness")
               if v not in ds]
    if missing:
        raise CaseError(f"{label}: the database has no {', '.join(missing)}; the vessel time "
                        "domain needs added mass, radiation damping and hydrostatics")
    _check_added_mass_inf(ds, label)
    if radiation != "none":
        _check_kernel_range(ds, label, t_max)


def _check_added_mass_inf(ds: xr.Dataset, label: str) -> None:
    """A_inf needs an ``omega = inf`` row or a finite added mass at every finite
    frequency (Ogilvie's relation from A(omega) and K(t))."""
    if "added_mass_inf" in ds and np.all(np.isfinite(ds.added_mass_inf.values)):
        return  # a derived database
    w = ds.omega.values.astype(float)
    a = ds.added_mass.transpose("omega", ...).values
    direct = np.isinf(w) & np.all(np.isfinite(a.reshape(w.size, -1)), axis=1)
    finite = np.isfinite(w) & (w > 0)
    if direct.any() or (finite.any() and np.all(np.isfinite(a[finite]))):
        return
    raise CaseError(f"{label}: no infinite-frequency added mass A_inf: the database has no "
                    "omega = inf row and its finite-frequency added mass has NaN, so "
                    "Ogilvie's relation cannot derive it; add an omega = inf solve "
                    "(Capytaine: omega = inf; WAMIT: period 0 in the .1 file) or the added "
                    "mass at every frequency")


def _check_kernel_range(ds: xr.Dataset, label: str, t_max: float) -> None:
    """K(t) from a frequency step d_omega is resolved only to t = pi/d_omega (the
    recurrence of the frequency grid): ``hydro.kernel_t_max_s`` beyond it is refused."""
    w = ds.omega.values.astype(float)
    w = w[np.isfinite(w) & (w >= 0)]
    if w.size < 2:
        return  # derive() names a grid this short
    d_omega = float(np.max(np.diff(w)))
    t_res = math.pi / d_omega
    if t_max > t_res * (1 + 1e-9):
        raise CaseError(f"hydro.kernel_t_max_s: {t_max:g} s is beyond what the database's "
                        f"frequencies resolve ({label}: step up to d_omega = {d_omega:.4g} "
                        f"rad/s gives K(t) only to t = pi/d_omega = {t_res:.4g} s); allowed: "
                        f"at most {t_res:.4g} s, or a database with frequencies at most "
                        f"{math.pi / t_max:.4g} rad/s apart")


def _read(files: list[Path], h) -> xr.Dataset:
    if files[0].suffix == ".1":
        from .wamit import read_wamit

        return read_wamit(files[0].with_suffix(""), rho=h.rho_kgpm3, g=h.g_mps2,
                          ulen=h.ulen_m, water_depth=h.water_depth_m)
    if files[0].suffix == ".nc":
        try:
            return read_database(files[0])
        except Exception:  # a Capytaine NetCDF rather than a moorsim one
            from .hydro_sources import read_capytaine

            return read_capytaine(files[0])
    raise CaseError(f"hydro.database: {files[0].name!r}: expected a .nc database")


def _diag(values: dict[str, float]) -> np.ndarray:
    out = np.zeros((6, 6))
    for name, v in values.items():
        k = DOF_NAMES.index(name)
        out[k, k] = float(v)
    return out


def body_of(spec: VesselCaseSpec, db: xr.Dataset) -> FloatingBody:
    """The rigid body with its database, hydrostatics and damping."""
    b = spec.body
    mass = (float(b.mass_kg) if b.mass_kg is not None
            else float(db.attrs.get("rho", 1025.0)) * b.displaced_volume_m3)
    if b.inertia_kgm2 is not None:
        inertia = np.diag(b.inertia_kgm2)
    else:
        inertia = np.diag(mass * np.asarray(b.radii_of_gyration_m) ** 2)
    c = db.hydrostatic_stiffness.transpose("influenced_dof", "radiating_dof").values.copy()
    for name, v in (b.hydrostatics or {}).items():
        k = DOF_NAMES.index(name)
        c[k, :], c[:, k] = 0.0, 0.0
        c[k, k] = float(v)
    quad = np.zeros(6)
    for name, v in b.quadratic_damping.items():
        quad[DOF_NAMES.index(name)] = float(v)
    fixed = tuple(d in b.fixed for d in DOF_NAMES)
    return FloatingBody(spec.name, mass, inertia, np.asarray(b.cog_m, float),
                        db, c, _diag(b.linear_damping), quad, fixed, spec.hydro.axisymmetric)


def spectrum_of(spec: VesselCaseSpec):
    """The case's wave spectrum ``S(omega)`` [m^2 s/rad] as a function, or None (calm
    water or a regular wave)."""
    w = spec.waves
    if w is None or w.spectrum == "regular":
        return None
    return {
        "jonswap": lambda x: wv.jonswap(x, w.hs_m, w.tp_s, w.gamma),
        "pierson-moskowitz": lambda x: wv.pierson_moskowitz(x, w.hs_m, w.tp_s),
        "ochi-hubble": lambda x: wv.ochi_hubble(x, *w.ochi_hubble),
        "table": lambda x: wv.table_spectrum(*np.asarray(w.table, float).T)(x)}[w.spectrum]


def sea_at(spec: VesselCaseSpec, omega, heading_deg: float | None = None
           ) -> tuple[np.ndarray, float, bool]:
    """The sea of a response at ``omega`` [rad/s]: the case's wave spectrum there
    [m^2 s/rad] (zeros in calm water or a regular wave), the wave direction [rad]
    (``heading_deg`` [deg] where given, else the case's waves', 0 without waves) and
    whether the case has a spectrum."""
    spectrum = spectrum_of(spec)
    w = np.asarray(omega, float)
    direction = spec.waves.direction_deg if spec.waves is not None else 0.0
    return (spectrum(w) if spectrum is not None else np.zeros_like(w),
            math.radians(direction if heading_deg is None else heading_deg),
            spectrum is not None)


def waves_of(spec: VesselCaseSpec, db: xr.Dataset):
    """The regular components of the case's sea (None: calm water)."""
    w = spec.waves
    if w is None:
        return None
    depth, g = float(db.attrs.get("water_depth", math.inf)), float(db.attrs.get("g", wv.G))
    beta = math.radians(w.direction_deg)
    if w.spectrum == "regular":
        return wv.regular(w.height_m, w.period_s, beta, math.radians(w.phase_deg), depth, g,
                          w.ramp_s)
    lo, hi = w.omega_range_radps
    return wv.irregular(spectrum_of(spec), w.n_components, lo, hi, w.seed, beta,
                        w.spreading_s, w.n_directions, w.discretisation, depth, g, w.ramp_s)


def _curve(spec, of: str | None = None) -> LoadCurve:
    """A :class:`LoadCurve` of a curve spec (a table gets its (0, 0) row)."""
    if getattr(spec, "polynomial_N", None) is not None:
        return LoadCurve(coefficients=tuple(spec.polynomial_N), of=of or spec.of)
    rows = [list(r) for r in spec.table]
    if rows[0][0] > 0.0:
        rows = [[0.0, 0.0], *rows]
    return LoadCurve(x=tuple(r[0] for r in rows), tension_N=tuple(r[1] for r in rows),
                     of=of or spec.of)


def _jetty_line(k: int, ln) -> JettyLine:
    """One jetty line; its unstretched length from the pretension at rest when given."""
    tail_l = ln.tail.length_m if ln.tail else 0.0
    base = JettyLine(ln.name, tuple(ln.chock_m), tuple(ln.bollard_m),
                     ln.length_m or 2.0 * tail_l + 1.0, _curve(ln.wire), ln.mbl_N,
                     ln.n_parallel, _curve(ln.tail.curve) if ln.tail else None, tail_l,
                     ln.role, ln.pretension_N)
    if ln.length_m is not None:
        return base
    where = f"mooring.jetty_lines.{k}.pretension_N"
    d0 = float(np.linalg.norm(np.subtract(ln.bollard_m, ln.chock_m)))
    if d0 <= tail_l:
        raise CaseError(f"{where}: the chock-bollard distance at rest {d0:.4g} m is not "
                        f"longer than the tail ({tail_l:g} m); allowed: a tail shorter "
                        "than the distance")

    def tension_at(length: float) -> float:
        a = shore_arrays((dataclasses.replace(base, length_m=length),), ())
        return ln.n_parallel * branch_tension(a, a["wire"][0], a["tail"][0], d0 - length)[0]

    try:
        length = unstretched_length(d0, ln.pretension_N, tension_at,
                                    tail_l + 1e-9 * (d0 - tail_l))
    except ValueError as err:
        raise CaseError(f"{where}: {err}; allowed: a smaller pretension") from None
    return dataclasses.replace(base, length_m=length)


def shore_of(m) -> ShoreMooring | None:
    """The jetty lines and fenders of a ``mooring`` section (None: neither)."""
    if not m.jetty_lines and not m.fenders:
        return None
    fenders = []
    for f in m.fenders:
        n = np.asarray(f.panel_normal, float)
        curve = (LoadCurve(coefficients=(f.stiffness_Npm,), of="elongation")
                 if f.stiffness_Npm is not None else _curve(f, "elongation"))
        fenders.append(Fender(f.name, tuple(f.contact_m), tuple(f.panel_point_m),
                              tuple(n / np.linalg.norm(n)), curve, f.friction,
                              f.slip_velocity_mps))
    return ShoreMooring(tuple(_jetty_line(k, ln) for k, ln in enumerate(m.jetty_lines)),
                        tuple(fenders))


def to_vessel(spec: VesselCaseSpec, source: str) -> VesselCase:
    """The frozen model of a vessel case."""
    db = database(spec, source)
    sim = spec.simulation
    ini = sim.initial
    initial = InitialCondition(from_equilibrium=1, dx_m=ini.dx_m, dy_m=ini.dy_m,
                               dz_m=ini.dz_m, droll_rad=math.radians(ini.droll_deg),
                               dpitch_rad=math.radians(ini.dpitch_deg),
                               dpsi_rad=math.radians(ini.dpsi_deg))
    settings = SimulationSettings(t_end_s=sim.t_end_s, initial=initial, rtol=sim.rtol,
                                  output_step_s=sim.output_step_s,
                                  time_step_s=sim.time_step_s,
                                  statistics_skip_s=sim.statistics_skip_s)
    point = tuple(spec.waves.point_m) if spec.waves and spec.waves.point_m else None
    m = spec.mooring
    lines = None
    if m.lines:
        from .mooring_case import mooring_lines

        lines = mooring_lines(m.depth_m, m.line_types, m.lines,
                              rho=float(db.attrs.get("rho", 1025.0)),
                              g=float(db.attrs.get("g", wv.G)))
    wind, c = spec.wind, spec.current
    gust = None
    if wind is not None and wind.spectrum != "none":
        from ..physics.wind import gusts

        gust = gusts(wind.spectrum, wind.speed_mps, wind.n_components, *wind.f_range_hz,
                     wind.seed, wind.height_m)
    from .turret_case import current_model_of, wind_model

    return VesselCase(spec.name, body_of(spec, db), waves_of(spec, db), spec.radiation,
                      spec.hydro.kernel_t_max_s,
                      drift=spec.waves.drift if spec.waves else "mean",
                      drift_damping=bool(spec.waves.drift_damping) if spec.waves else False,
                      mooring=lines, shore=shore_of(m), trim=m.trim,
                      mooring_stiffness=_diag(m.stiffness),
                      current_speed_mps=_speed(c.speed_mps, c.speed_kn) if c else 0.0,
                      current_direction_rad=_angle(c.direction_deg, c.direction_rad) if c
                      else 0.0,
                      wind_model=wind_model(wind, wind.hull_length_m) if wind else None,
                      hull_loads=(current_model_of(spec.current_model, spec.current_model,
                                                   float(db.attrs.get("rho", 1025.0)))
                                  if spec.current_model else None),
                      wind_speed_mps=wind.speed_mps if wind else 0.0,
                      wind_direction_rad=math.radians(wind.direction_deg) if wind else 0.0,
                      gusts=gust,
                      length_m=spec.body.length_m, wave_point_m=point, simulation=settings,
                      method=sim.method, spec=spec, failures=failures_of(spec.failures),
                      line_dynamics=line_dynamics_of(m))


def line_dynamics_of(m) -> LineDynamics | None:
    """The MoorDyn settings of a ``mooring`` section (None: quasi-static lines)."""
    if m.line_dynamics != "moordyn":
        return None
    return LineDynamics(**m.moordyn.model_dump())
