"""First-order radiation-diffraction databases from the panel method (Capytaine 3).

:func:`solve` returns the database of :mod:`moorsim.hydro.database` (added mass,
radiation damping, excitation = Froude-Krylov + diffraction, hydrostatic stiffness) for
the six rigid-body modes about ``reference_point``, in deep or finite water, cached on
disk by a hash of every input.

Green functions (``green_function="auto"``), chosen per frequency so that every run is
reproducible bit for bit (Capytaine 3.0's default finite-depth Green function fits its
Prony decomposition on randomly jittered points and differs run to run):

* deep water: Capytaine's default ``Delhommeau()`` (tabulated, deterministic), omega = 0
  and omega = inf included (radiation only there);
* finite depth, ``kh >= low_kh`` (default 0.25): ``Delhommeau`` with the Fortran (Nemoh)
  Prony decomposition, deterministic. Its fitted function is accurate to < 0.5 % for
  kh >= 0.25 and degrades below (errors of 10-100 % of the fitted function at kh 0.1-0.2,
  failures at isolated points such as kh = 0.05 and 0.1);
* finite depth, ``kh < low_kh`` and keel clearance ``(h - T) / h >= FINGREEN_CLEARANCE``
  (0.5): ``FinGreen3D`` (Liu et al., eigenfunction expansion), deterministic and smooth
  down to kh -> 0 (checked to kh = 0.01); at kh 0.15-0.25 it agrees with the Prony
  functions to 1-3 %; it is not used above ``low_kh`` because its error grows with k (it
  is 5-50 % off deep-water values at kh > 10 in Capytaine 3.0);
* finite depth, ``kh < low_kh`` and a smaller keel clearance: the Fortran Prony
  ``Delhommeau`` again, with a warning below kh 0.1. FinGreen3D's radiation damping
  breaks the energy (Haskind) identity when the hull comes close to the seabed, and it
  does not converge with the mesh. Measured on the 310 m tanker (T 18.9 m, 1012 panels
  with lid, omega 0.08 rad/s), direct heave damping against the Haskind value from the
  excitation over 36 headings: +3 / +6 / +10 / +17 / +26 % at clearance ratios
  0.58 / 0.47 / 0.37 / 0.27 / 0.17, against -1 to -3 % with the Prony function; at ratio
  0.17 (water 1.2 T) and 0.2 rad/s FinGreen3D gave heave +41 %, roll -54 %, pitch +76 %
  (A33 6.2e8 kg against 9.0e8), the Prony function -3 / +9 / -4 % (2400 panels: the same).
  The Prony function stays within 1-9 % of Haskind (roll 30 % with the lid at 0.05 rad/s)
  down to kh 0.03, but its added masses scatter by 5-10 % from one frequency to the next
  below kh ~0.1 (the fit failures above); FinGreen3D would be 25-60 % off there;
* finite depth, omega = inf: ``Delhommeau`` with the Prony decomposition of the
  infinite-frequency kernel fitted on fixed points (Capytaine's own fit, without the
  random jitter, which only guards against the kh singularity absent at infinite
  frequency); omega = 0 in finite depth is refused (the heave added mass diverges like
  -log(kh) in finite depth);
* ``deep_water_kh``: frequencies with kh above it are solved in deep water (only valid
  when the keel clearance is also large compared with the body).

Memory: one frequency at a time; after each the solver's matrix cache and Capytaine
3.0's ``NestedBlockCirculantMatrix.to_BlockCirculantMatrix`` LRU cache (it keeps every
frequency's matrices of a two-plane symmetric mesh alive, ~100 MiB per frequency at
2000 panels) are cleared, so the peak stays at one frequency's matrices.

Energy check: each radiation solve keeps its panel sources, from which the diagonal
damping is computed a second time from the radiated energy flux (``far_field_damping``,
:mod:`moorsim.hydro.energy`); rows where the two disagree, or a damping is negative, are
flagged in ``damping_check``. Mean drift needs the motion RAO (mass, radii of gyration):
:mod:`moorsim.hydro.drift`.
"""

from __future__ import annotations

import gc
import hashlib
import json
import logging
import os
import time
import warnings
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Literal

import capytaine as cpt
import numpy as np
import xarray as xr
from capytaine.bem.airy_waves import froude_krylov_force
from capytaine.green_functions.abstract_green_function import GreenFunctionEvaluationError
from capytaine.meshes.abstract_meshes import AbstractMesh
from capytaine.tools import prony_decomposition
from capytaine.tools.block_circulant_matrices import NestedBlockCirculantMatrix

from ..errors import CaseError, ConvergenceError
from . import energy, hulls
from .database import DOFS, empty_database, read_database, write_database

LOG = logging.getLogger(__name__)

GreenFunctionChoice = Literal["auto", "delhommeau", "fingreen3d"]
Progress = Callable[[int, int], None]

LOW_KH = 0.25
PRONY_NOISY_KH = 0.1  # below it the Fortran Prony fit is unreliable (module docstring)
FINGREEN_CLEARANCE = 0.5  # FinGreen3D only when (depth - draft) / depth >= this
CACHE_FORMAT = 4  # bump when the stored results of identical inputs change
DEFAULT_CACHE_DIR = Path("~/.cache/moorsim/hydro")
CACHE_ENV = "MOORSIM_HYDRO_CACHE"

DELHOMMEAU = "Delhommeau"  # deep water
PRONY = "Delhommeau(fortran Prony)"
PRONY_INF = "Delhommeau(fixed-point Prony, omega=inf)"
FINGREEN = "FinGreen3D"


# --------------------------------------------------------------------------- Green functions


class _InfiniteFrequencyDelhommeau(cpt.Delhommeau):
    """Delhommeau in finite depth at omega = inf: the Prony decomposition of the
    infinite-frequency kernel ``2 - 2 / (1 + exp(-2x))`` fitted on fixed points, so the
    result does not depend on a random draw (Capytaine 3.0 jitters the points)."""

    def find_best_exponential_decomposition(self, dimensionless_wavenumber, *, method=None):
        if dimensionless_wavenumber < 1e5:
            return super().find_best_exponential_decomposition(dimensionless_wavenumber,
                                                               method=method)
        return _infinite_frequency_prony()


_PRONY_INF_CACHE: list[np.ndarray] = []


def _infinite_frequency_prony() -> np.ndarray:
    if not _PRONY_INF_CACHE:
        def kernel(x):
            return 2.0 - 2.0 / (1.0 + np.exp(-2.0 * x))

        # the fit tries several sizes and catches failures of the smaller ones: run it
        # with a fixed error state so the caller's warning/numpy settings cannot change
        # which size is kept. Mean-square tolerance 1e-7 (8 exponentials, max error 0.007
        # on a kernel of size 2, as the Fortran fits at finite kh); Capytaine uses 1e-4.
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")
            for tol in (1e-7, 1e-6, 1e-4):
                try:
                    a, lamda = prony_decomposition.find_best_exponential_decomposition(
                        kernel, x_min=-0.1, x_max=20.0, n_exp_range=range(4, 31, 2),
                        tol=tol, noise_on_domain_points_std=0.0)
                    break
                except prony_decomposition.PronyDecompositionFailure:
                    continue
            else:
                raise ConvergenceError("no Prony decomposition of the infinite-frequency "
                                       "finite-depth kernel was found")
        _PRONY_INF_CACHE.append(np.stack([lamda, a]))
    return _PRONY_INF_CACHE[0]


def _new_green_function(label: str, fingreen_roots: int):
    if label == DELHOMMEAU:
        return cpt.Delhommeau()
    if label == PRONY:
        return cpt.Delhommeau(finite_depth_prony_decomposition_method="fortran")
    if label == PRONY_INF:
        return _InfiniteFrequencyDelhommeau(finite_depth_prony_decomposition_method="fortran")
    if label == FINGREEN:
        return cpt.FinGreen3D(nb_dispersion_roots=fingreen_roots)
    raise AssertionError(label)


@dataclass(frozen=True)
class SolverOptions:
    """Panel-method settings that change the numbers (all part of the cache key)."""

    green_function: GreenFunctionChoice = "auto"
    low_kh: float = LOW_KH
    deep_water_kh: float | None = None
    method: Literal["indirect", "direct"] = "indirect"
    fingreen_roots: int = 200

    def __post_init__(self):
        if self.green_function not in ("auto", "delhommeau", "fingreen3d"):
            raise CaseError(f"green_function must be 'auto', 'delhommeau' or 'fingreen3d', "
                            f"got {self.green_function!r}")
        if self.method not in ("indirect", "direct"):
            raise CaseError(f"method must be 'indirect' or 'direct', got {self.method!r}")
        if not self.low_kh >= 0:
            raise CaseError(f"low_kh must be >= 0, got {self.low_kh}")
        if self.deep_water_kh is not None and not self.deep_water_kh > 0:
            raise CaseError(f"deep_water_kh must be > 0 or None, got {self.deep_water_kh}")


@dataclass(frozen=True)
class Frequency:
    """How one frequency is solved."""

    omega: float
    wavenumber: float  # [rad/m] in the water depth of the case
    kh: float  # wavenumber * case depth (inf in deep water)
    green_function: str
    depth: float  # depth given to Capytaine (inf when solved as deep water)


def clearance_ratio(mesh: AbstractMesh, water_depth: float) -> float:
    """Keel clearance over water depth, ``(h - T) / h``, T the deepest panel vertex
    [-]; 1 in deep water."""
    if not np.isfinite(water_depth):
        return 1.0
    lowest = float(hulls.merged(mesh).vertices[:, 2].min())
    return (water_depth + lowest) / water_depth


def plan_frequencies(omega: np.ndarray, water_depth: float, g: float,
                     options: SolverOptions, clearance: float = 1.0) -> list[Frequency]:
    """The Green function and depth used for each omega (see the module docstring);
    ``clearance`` is :func:`clearance_ratio` of the hull."""
    plan = []
    deep = not np.isfinite(water_depth)
    for w in omega:
        if np.isinf(w):
            k = np.inf
        else:
            k = hulls.wavenumber(w, water_depth, g)
        kh = np.inf if deep or np.isinf(k) else k * water_depth
        if deep:
            if options.green_function == "fingreen3d":
                raise CaseError("green_function='fingreen3d' is for finite depth only")
            plan.append(Frequency(float(w), k, kh, DELHOMMEAU, np.inf))
            continue
        if w == 0.0:
            raise CaseError(f"omega = 0 is not available in finite depth (water depth "
                            f"{water_depth} m): the added mass diverges as kh -> 0; give "
                            "omega > 0 (FinGreen3D is used at low kh)")
        if np.isinf(w):
            if options.green_function == "fingreen3d":
                raise CaseError("FinGreen3D cannot solve omega = inf")
            plan.append(Frequency(float(w), k, kh, PRONY_INF, float(water_depth)))
            continue
        if options.deep_water_kh is not None and kh > options.deep_water_kh:
            plan.append(Frequency(float(w), k, kh, DELHOMMEAU, np.inf))
            continue
        if options.green_function == "fingreen3d":
            label = FINGREEN
        elif options.green_function == "delhommeau":
            label = PRONY
        elif kh < options.low_kh and clearance >= FINGREEN_CLEARANCE:
            label = FINGREEN
        else:
            label = PRONY
        plan.append(Frequency(float(w), k, kh, label, float(water_depth)))
    _warn_noisy_prony(plan, clearance)
    return plan


def _warn_noisy_prony(plan: Sequence[Frequency], clearance: float) -> None:
    noisy = [f.omega for f in plan if f.green_function == PRONY and f.kh < PRONY_NOISY_KH]
    if noisy:
        LOG.warning("keel clearance %.2f of the depth (< %.2f, FinGreen3D inaccurate): the "
                    "Prony Green function is used at kh < %.2g too (omega %s rad/s), where "
                    "its added masses scatter by 5-10 %% (moorsim.hydro.panel)", clearance,
                    FINGREEN_CLEARANCE, PRONY_NOISY_KH, np.round(noisy, 4).tolist())


# --------------------------------------------------------------------------- inputs


@dataclass
class Body:
    """A hull prepared for solving: Capytaine body with the six rigid-body modes."""

    hull: AbstractMesh
    lid: AbstractMesh | None
    reference_point: np.ndarray
    center_of_mass: np.ndarray
    mass: float | None
    body: cpt.FloatingBody


def prepare_body(mesh_or_body, *, water_depth: float = np.inf, lid=None,
                 reference_point=None, center_of_mass=None, mass: float | None = None,
                 omega_max: float | None = None, g: float = 9.81) -> Body:
    """A :class:`Body` from a mesh or a :class:`capytaine.FloatingBody` (its mesh, lid,
    centre of mass, mass and rotation centre are taken when not given). The hull is
    clipped to its immersed part; ``lid`` is None/False (none), True (built by
    :func:`~moorsim.hydro.hulls.lid_mesh`) or a mesh. The centre of mass defaults to the
    centre of buoyancy and the mass to the displaced mass."""
    given_lid = None
    if isinstance(mesh_or_body, cpt.FloatingBody):
        fb = mesh_or_body
        hull = fb.mesh
        given_lid = fb.lid_mesh
        if center_of_mass is None and fb.center_of_mass is not None:
            center_of_mass = fb.center_of_mass
        if mass is None:
            mass = fb.mass
        if reference_point is None and fb.dofs:
            centre = fb.rotation_center
            if not np.any(np.isnan(centre)):
                reference_point = centre
    elif isinstance(mesh_or_body, AbstractMesh):
        hull = mesh_or_body
    else:
        raise CaseError(f"expected a capytaine mesh or FloatingBody, got "
                        f"{type(mesh_or_body).__name__}")
    if hull.nb_faces == 0:
        raise CaseError("the hull mesh has no panels")
    zmin, zmax = (float(z) for z in hull.z_span)
    if np.isfinite(water_depth) and -zmin >= water_depth - hulls.WATERLINE_TOL:
        raise CaseError(f"hull draft {-zmin:.4g} m reaches the sea bottom: water depth "
                        f"{water_depth:.4g} m (needs draft < depth)")
    if zmax > hulls.WATERLINE_TOL:
        hull = hull.immersed_part()
        LOG.info("hull clipped to its immersed part: %d panels", hull.nb_faces)
        if hull.nb_faces == 0:
            raise CaseError("the hull has no panels below the free surface")
    if lid is True:
        lid_m = hulls.lid_mesh(hull, omega_max=omega_max, g=g)
    elif lid is None:
        lid_m = given_lid
    elif lid is False:
        lid_m = None
    elif isinstance(lid, AbstractMesh):
        lid_m = lid
    else:
        raise CaseError(f"lid must be None, True, False or a mesh, got {type(lid).__name__}")
    ref = np.zeros(3) if reference_point is None else np.asarray(reference_point, float)
    if ref.shape != (3,) or not np.all(np.isfinite(ref)):
        raise CaseError(f"reference_point must be 3 finite numbers, got {reference_point}")
    probe = cpt.FloatingBody(mesh=hull)
    cog = (np.asarray(probe.center_of_buoyancy, float) if center_of_mass is None
           else np.asarray(center_of_mass, float))
    if cog.shape != (3,) or not np.all(np.isfinite(cog)):
        raise CaseError(f"center_of_mass must be 3 finite numbers, got {center_of_mass}")
    if mass is not None and not (np.isfinite(mass) and mass > 0):
        raise CaseError(f"mass must be > 0, got {mass}")
    body = cpt.FloatingBody(mesh=hull, lid_mesh=lid_m,
                            dofs=cpt.rigid_body_dofs(rotation_center=ref),
                            center_of_mass=cog, mass=None if mass is None else float(mass),
                            name="hull")
    return Body(hull, lid_m, ref, cog, None if mass is None else float(mass), body)


def _grid(values, name: str, *, allow_inf: bool = False) -> np.ndarray:
    arr = np.atleast_1d(np.asarray(values, dtype=float)).ravel()
    if arr.size == 0:
        raise CaseError(f"{name} is empty")
    bad = np.isnan(arr) | (np.isinf(arr) if not allow_inf else np.isneginf(arr))
    if bad.any():
        raise CaseError(f"{name} must be finite numbers, got {arr[bad][:3].tolist()}")
    if np.unique(arr).size != arr.size:
        raise CaseError(f"{name} has repeated values: {np.sort(arr).tolist()}")
    return np.sort(arr)


def frequencies_and_headings(omega, wave_direction) -> tuple[np.ndarray, np.ndarray]:
    """Sorted, validated omega [rad/s] (0 and inf allowed) and headings [rad]."""
    w = _grid(omega, "omega", allow_inf=True)
    if (w < 0).any():
        raise CaseError(f"omega must be >= 0, got {w[w < 0][:3].tolist()}")
    beta = _grid(wave_direction, "wave_direction")
    if (np.abs(beta) > 2 * np.pi + 1e-9).any():
        raise CaseError(f"wave_direction is in radians, within [-2 pi, 2 pi]; got "
                        f"{beta[np.abs(beta) > 2 * np.pi][:3].tolist()}")
    return w, beta


def _check_physics(rho: float, g: float, water_depth: float) -> None:
    for name, value in (("rho", rho), ("g", g)):
        if not (np.isfinite(value) and value > 0):
            raise CaseError(f"{name} must be finite and > 0, got {value}")
    if not water_depth > 0:
        raise CaseError(f"water_depth must be > 0 (inf for deep water), got {water_depth}")


def check_body(prep: Body, omega: np.ndarray, water_depth: float, g: float) -> None:
    """:func:`~moorsim.hydro.hulls.check_mesh` plus a warning on irregular frequencies
    within the range when there is no lid."""
    finite = omega[np.isfinite(omega) & (omega > 0)]
    omega_max = float(finite.max()) if finite.size else None
    hulls.check_mesh(prep.hull, omega_max=omega_max, water_depth=water_depth, g=g,
                     lid=prep.lid)
    if prep.lid is None and omega_max is not None:
        first = float(prep.body.first_irregular_frequency_estimate(g=g))
        if omega_max > first:
            LOG.warning("irregular frequencies expected from omega ~ %.4g rad/s (estimate), "
                        "below omega_max = %.4g rad/s: pass lid=True", first, omega_max)


# --------------------------------------------------------------------------- cache


def mesh_digest(mesh: AbstractMesh | None) -> str:
    """sha256 of a mesh: its (merged) vertices and faces and its symmetry structure."""
    h = hashlib.sha256()
    if mesh is None:
        h.update(b"none")
        return h.hexdigest()
    structure, m = [], mesh
    while isinstance(m, cpt.ReflectionSymmetricMesh):
        structure.append(m.plane)
        m = m.half
    h.update(json.dumps(structure).encode())
    full = hulls.merged(mesh)
    h.update(np.ascontiguousarray(full.vertices, dtype="<f8").tobytes())
    h.update(np.ascontiguousarray(full.faces, dtype="<i8").tobytes())
    return h.hexdigest()


def cache_key(kind: str, prep: Body, omega: np.ndarray, beta: np.ndarray, water_depth: float,
              rho: float, g: float, options: SolverOptions, **extra) -> str:
    """sha256 of every input of a run: meshes, grids, depth, rho, g, mass properties,
    solver options, extra settings, Capytaine and cache-format versions."""
    spec = {
        "kind": kind, "format": CACHE_FORMAT, "capytaine": cpt.__version__,
        "hull": mesh_digest(prep.hull), "lid": mesh_digest(prep.lid),
        "omega": [float(x).hex() for x in omega], "wave_direction": [float(x).hex() for x in beta],
        "water_depth": float(water_depth).hex(), "rho": float(rho).hex(), "g": float(g).hex(),
        "reference_point": [float(x).hex() for x in prep.reference_point],
        "center_of_mass": [float(x).hex() for x in prep.center_of_mass],
        "mass": None if prep.mass is None else float(prep.mass).hex(),
        "options": asdict(options), "extra": extra,
    }
    return hashlib.sha256(json.dumps(spec, sort_keys=True, default=str).encode()).hexdigest()


def cache_directory(cache_dir: str | Path | None = None) -> Path:
    """The folder given, else ``$MOORSIM_HYDRO_CACHE``, else ``~/.cache/moorsim/hydro``."""
    if cache_dir is None:
        cache_dir = os.environ.get(CACHE_ENV) or DEFAULT_CACHE_DIR
    return Path(cache_dir).expanduser()


def cached(key: str, cache: bool, cache_dir, compute: Callable[[], xr.Dataset]) -> xr.Dataset:
    """``compute()`` stored as ``<cache_dir>/<key>.nc``; read back when present. With a
    cache, a fresh result is returned as read back, so both calls give the same object."""
    if not cache:
        return compute()
    path = cache_directory(cache_dir) / f"{key}.nc"
    if path.is_file():
        try:
            ds = read_database(path)
            LOG.info("hydrodynamic database read from cache %s", path)
            return ds
        except (OSError, ValueError) as err:  # unreadable entry: solve again
            LOG.warning("ignoring unreadable cache entry %s: %s", path, err)
    ds = compute()
    ds.attrs["cache_key"] = key
    write_database(ds, path)
    return read_database(path)


# --------------------------------------------------------------------------- solving


class Solvers:
    """One Capytaine solver per Green function, created fresh for each run."""

    def __init__(self, options: SolverOptions):
        self.options = options
        self._solvers: dict[str, cpt.BEMSolver] = {}

    def __getitem__(self, label: str) -> cpt.BEMSolver:
        if label not in self._solvers:
            gf = _new_green_function(label, self.options.fingreen_roots)
            self._solvers[label] = cpt.BEMSolver(green_function=gf, method=self.options.method)
        return self._solvers[label]

    def release(self) -> None:
        """Drop the cached influence matrices (see the module docstring on memory)."""
        for solver in self._solvers.values():
            solver.engine.last_computed_matrices = None
            solver.engine.last_computed_inputs = None
        NestedBlockCirculantMatrix.to_BlockCirculantMatrix.cache_clear()


def run_problem(solver: cpt.BEMSolver, problem, freq: Frequency, keep_details: bool = False):
    """Solve one Capytaine problem (``keep_details``: keep the panel sources, e.g. for
    Kochin functions); Green function failures become ConvergenceError."""
    try:
        # Capytaine's own wavelength/irregular-frequency checks only log; check_body
        # has run the equivalent checks once for the whole grid
        return solver.solve(problem, keep_details=keep_details, _check_wavelength=False)
    except (GreenFunctionEvaluationError, NotImplementedError) as err:
        raise ConvergenceError(f"{freq.green_function} failed at omega = {freq.omega:.6g} "
                               f"rad/s (kh = {freq.kh:.4g}): {err}") from err


def far_field(solver: cpt.BEMSolver, body, freq: Frequency, rho: float,
              g: float) -> energy.FarField | None:
    """The source-to-Kochin map for the energy check (:mod:`moorsim.hydro.energy`), or
    None where it cannot be computed: omega 0 or inf, or the direct method (no panel
    sources). Radiation solves keep their sources when it is not None."""
    if not (0.0 < freq.omega < np.inf and solver.method == "indirect"):
        return None
    return energy.FarField(body, freq.omega, freq.wavenumber, freq.depth, rho, g)


def _solve_frequency(solver, prep: Body, freq: Frequency, beta: np.ndarray, rho: float,
                     g: float):
    n = len(DOFS)
    added, damping = np.zeros((n, n)), np.zeros((n, n))
    far = np.full(n, np.nan)
    field = far_field(solver, prep.body, freq, rho, g)
    for i, dof in enumerate(DOFS):
        pb = cpt.RadiationProblem(body=prep.body, omega=freq.omega, radiating_dof=dof,
                                  water_depth=freq.depth, rho=rho, g=g)
        res = run_problem(solver, pb, freq, keep_details=field is not None)
        added[i] = [res.added_mass[d] for d in DOFS]
        damping[i] = [res.radiation_damping[d] for d in DOFS]
        if field is not None:
            far[i] = field.damping(res.sources)
    fk = np.full((beta.size, n), np.nan + 0j)
    diff = np.full((beta.size, n), np.nan + 0j)
    if 0.0 < freq.omega < np.inf:
        for b, heading in enumerate(beta):
            pb = cpt.DiffractionProblem(body=prep.body, omega=freq.omega,
                                        wave_direction=float(heading),
                                        water_depth=freq.depth, rho=rho, g=g)
            res = run_problem(solver, pb, freq)
            force = froude_krylov_force(pb)
            fk[b] = [force[d] for d in DOFS]
            diff[b] = [res.forces[d] for d in DOFS]
    return added, damping, fk, diff, far


def run_frequencies(plan: Sequence[Frequency], solvers: Solvers, one: Callable,
                    progress: Progress | None = None) -> list:
    """``one(solver, freq)`` for each frequency, releasing caches after each."""
    out = []
    total = len(plan)
    for done, freq in enumerate(plan, start=1):
        t0 = time.perf_counter()
        out.append(one(solvers[freq.green_function], freq))
        solvers.release()
        LOG.debug("omega %.5g rad/s (%s) solved in %.2f s", freq.omega, freq.green_function,
                  time.perf_counter() - t0)
        if progress is not None:
            progress(done, total)
    gc.collect()
    return out


def hydrostatic_stiffness(prep: Body, rho: float, g: float) -> np.ndarray:
    """Capytaine's hydrostatic stiffness (influenced_dof, radiating_dof) of the hull."""
    k = prep.body.compute_hydrostatic_stiffness(rho=rho, g=g)
    return k.sel(influenced_dof=list(DOFS), radiating_dof=list(DOFS)).values.astype(float)


def assemble(plan: Sequence[Frequency], beta: np.ndarray, results: Sequence, prep: Body,
             rho: float, g: float, water_depth: float, options: SolverOptions,
             source: str, **attrs) -> xr.Dataset:
    """The database of :mod:`~moorsim.hydro.database` from per-frequency results
    ``(added, damping, fk, diffraction, far-field damping)``."""
    omega = np.array([f.omega for f in plan])
    ds = empty_database(omega, beta, rho=rho, g=g, water_depth=water_depth, source=source,
                        reference_point=prep.reference_point)
    ds["added_mass"].values[:] = np.stack([r[0] for r in results])
    ds["radiation_damping"].values[:] = np.stack([r[1] for r in results])
    fk = np.stack([r[2] for r in results])
    diff = np.stack([r[3] for r in results])
    dims = ("omega", "wave_direction", "influenced_dof")
    ds["Froude_Krylov_force"] = (dims, fk)
    ds["diffraction_force"] = (dims, diff)
    ds["excitation_force"].values[:] = fk + diff
    ds["far_field_damping"] = (("omega", "radiating_dof"), np.stack([r[4] for r in results]))
    ds["far_field_damping"].attrs.update(
        units="kg/s, kg m/s, kg m^2/s",
        description="diagonal radiation damping from the radiated energy flux (Kochin "
                    "function, moorsim.hydro.energy); NaN at omega 0 and inf")
    ds["hydrostatic_stiffness"].values[:] = hydrostatic_stiffness(prep, rho, g)
    ds = ds.assign_coords(
        wavenumber=("omega", np.array([f.wavenumber for f in plan])),
        green_function=("omega", np.array([f.green_function for f in plan], dtype=object)))
    ds["added_mass"].attrs["units"] = "kg, kg m, kg m^2"
    ds["radiation_damping"].attrs["units"] = "kg/s, kg m/s, kg m^2/s"
    ds["excitation_force"].attrs["units"] = "N/m, N m/m (per unit wave amplitude)"
    displaced = float(prep.body.disp_volume)
    ds.attrs.update(
        capytaine_version=cpt.__version__, solver_options=json.dumps(asdict(options)),
        center_of_mass=[float(x) for x in prep.center_of_mass],
        mass=float(prep.mass) if prep.mass is not None else rho * displaced,
        displaced_volume=displaced, nb_panels=int(prep.hull.nb_faces),
        nb_lid_panels=int(prep.lid.nb_faces) if prep.lid is not None else 0, **attrs)
    return ds


def solve(mesh_or_body, omega, wave_direction=0.0, water_depth: float = np.inf,
          rho: float = 1025.0, g: float = 9.81, *, reference_point=None, center_of_mass=None,
          mass: float | None = None, lid=None, green_function: GreenFunctionChoice = "auto",
          low_kh: float = LOW_KH, deep_water_kh: float | None = None,
          method: Literal["indirect", "direct"] = "indirect", fingreen_roots: int = 200,
          check: bool = True, cache: bool = True, cache_dir: str | Path | None = None,
          progress: Progress | None = None) -> xr.Dataset:
    """Radiation-diffraction database of a hull in open water (Capytaine 3).

    Parameters
    ----------
    mesh_or_body : capytaine mesh or FloatingBody
        The hull (clipped to its immersed part here); a FloatingBody also gives its lid,
        centre of mass, mass and rotation centre.
    omega : rad/s, may include 0 (deep water only) and ``inf`` (radiation only there;
        the excitation is NaN and the damping 0 at those rows).
    wave_direction : rad, Capytaine's beta (direction the waves travel towards).
    water_depth : m, ``inf`` for deep water.
    reference_point : rotation centre of the six modes [m], default origin.
    center_of_mass, mass : for the hydrostatic stiffness (default: centre of
        buoyancy and displaced mass).
    lid : None/False, True (built for the frequency range) or a lid mesh.
    green_function, low_kh, deep_water_kh, method, fingreen_roots : solver options
        (module docstring).
    check : run :func:`~moorsim.hydro.hulls.check_mesh` first (when not cached).
    cache, cache_dir : results stored under ``cache_dir`` (default
        ``$MOORSIM_HYDRO_CACHE`` or ``~/.cache/moorsim/hydro``), keyed by a hash of
        all inputs; a rerun reads them back.
    progress : ``progress(done, total)`` after each frequency.

    Returns the database of :mod:`moorsim.hydro.database`, omega and headings sorted,
    with ``Froude_Krylov_force`` and ``diffraction_force``, the energy check
    (``far_field_damping`` and ``damping_check``, :mod:`moorsim.hydro.energy`),
    coordinates ``wavenumber`` and ``green_function`` (per omega) and attrs on the run.
    """
    _check_physics(rho, g, water_depth)
    w, beta = frequencies_and_headings(omega, wave_direction)
    options = SolverOptions(green_function, low_kh, deep_water_kh, method, fingreen_roots)
    finite = w[np.isfinite(w) & (w > 0)]
    prep = prepare_body(mesh_or_body, water_depth=water_depth, lid=lid,
                        reference_point=reference_point, center_of_mass=center_of_mass,
                        mass=mass, omega_max=float(finite.max()) if finite.size else None, g=g)
    plan = plan_frequencies(w, water_depth, g, options, clearance_ratio(prep.hull, water_depth))
    key = cache_key("open_water", prep, w, beta, water_depth, rho, g, options)

    def compute() -> xr.Dataset:
        if check:  # a mesh that fails never reaches the cache
            check_body(prep, w, water_depth, g)
        solvers = Solvers(options)
        t0 = time.perf_counter()
        results = run_frequencies(
            plan, solvers, lambda s, f: _solve_frequency(s, prep, f, beta, rho, g), progress)
        return assemble(plan, beta, results, prep, rho, g, water_depth, options,
                        source=f"capytaine {cpt.__version__} (moorsim.hydro.panel.solve)",
                        solve_seconds=time.perf_counter() - t0)

    return energy.check_damping(cached(key, cache, cache_dir, compute))
