"""Free-floating motion RAO and far-field (Kochin / Maruo) mean drift force (Capytaine 3).

:func:`mean_drift` solves radiation and diffraction again at each frequency, with the
Green function and depth that :func:`moorsim.hydro.panel.plan_frequencies` chooses (the
same solvers as :func:`moorsim.hydro.panel.solve`, so the added mass, damping and
excitation agree with the first-order database), but keeping the panel source
strengths, from which Capytaine computes the Kochin functions of the radiated and
diffracted waves. From these it returns

* ``rao`` (omega, wave_direction, radiating_dof), complex: the free-floating motion per
  unit wave amplitude [m/m, rad/m] about the reference point, from
  ``(-omega^2 (M + A) - i omega B + C) X = F_exc`` (:func:`capytaine.post_pro.rao`),
  ``M`` the rigid-body inertia (:func:`inertia_matrix`: mass, centre of gravity and radii
  of gyration about the centre of gravity), ``C`` Capytaine's hydrostatic stiffness of the
  hull with that mass and centre of gravity; no mooring, no viscous damping;
* ``drift_force`` (omega, wave_direction, influenced_dof), real: the mean (second-order,
  time-averaged) wave force per unit wave amplitude squared [N/m^2] in surge and sway and
  moment [N m/m^2] in yaw about the vertical axis through the reference point, from
  Capytaine's far-field formula :func:`capytaine.post_pro.far_field_mean_drift_force`
  (momentum flux through a control surface at infinity: horizontal modes only). Heave,
  roll and pitch are NaN (the far-field method has no vertical or overturning mean
  load). Unidirectional regular waves: the diagonal ``wave_direction_k = wave_direction_l``
  of Capytaine's bidirectional output.

Depth: Capytaine 3.0's finite-depth version (the ``cosh`` depth factor in the Kochin
function, coefficients ``coef1 = 2 pi rho omega`` on the incident-scattered interference
term and ``coef2 = 2 pi rho m nu^2 / ((m^2 - nu^2) h + nu)`` on the ``|H|^2`` term, ``m``
the wavenumber, ``nu = omega^2 / g``) breaks energy conservation by the factor
``tanh(m h)``: with the energy flux of :mod:`moorsim.hydro.energy` (which reproduces
the pressure-integrated damping to 1-3 % at kh 0.88 and 2.33), the ``|H|^2`` coefficient
must be ``coef2 / tanh^2(m h)``, and the optical theorem (energy balance of a fixed body)
then needs ``coef1 / tanh(m h)``; that pair is consistent to 0.3 %, Capytaine's is off by
``tanh(m h)`` (``tests/hydro/test_drift.py``). Both corrections follow from scaling every
Kochin function by ``1 / tanh(m h)`` (:func:`moorsim.hydro.energy.kochin_scale`) before
Capytaine's formula, which :func:`mean_drift` does (a no-op in deep water). On a box
barge in 10 m of water the beam-sea drift at kh 0.88 is 1.5 times Capytaine's.

Not available: omega = 0 and omega = inf (NaN rows), forward speed, a quay wall (the
far-field formula needs open water all round), the ``direct`` BEM method (no sources).

Capytaine's convention: ``wave_direction`` is the direction the waves travel towards
(0: towards +x), so a positive surge drift at heading 0 pushes the body down-wave.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Sequence
from pathlib import Path

import capytaine as cpt
import numpy as np
import xarray as xr
from capytaine.bem.airy_waves import froude_krylov_force
from capytaine.post_pro import compute_kochin, far_field_mean_drift_force, rao

from ..errors import CaseError
from . import energy
from .database import DOFS
from .panel import (
    LOW_KH,
    Body,
    Frequency,
    GreenFunctionChoice,
    Progress,
    SolverOptions,
    Solvers,
    _check_physics,
    cache_key,
    cached,
    check_body,
    clearance_ratio,
    frequencies_and_headings,
    hydrostatic_stiffness,
    plan_frequencies,
    prepare_body,
    run_frequencies,
    run_problem,
)

LOG = logging.getLogger(__name__)

HORIZONTAL = ("Surge", "Sway", "Yaw")
DEFAULT_N_THETA = 360  # Kochin-function directions over the circle (1 degree)


def inertia_matrix(mass: float, center_of_mass, radii_of_gyration,
                   reference_point=(0.0, 0.0, 0.0)) -> np.ndarray:
    """6x6 rigid-body inertia matrix [kg, kg m, kg m^2] about ``reference_point``.

    ``radii_of_gyration`` (kxx, kyy, kzz) [m] are about axes through the centre of mass
    ``center_of_mass`` [m] parallel to x, y, z (no products of inertia there); the
    matrix is shifted to the reference point (parallel-axis theorem and the coupling
    ``m (G - O) x``)."""
    m = float(mass)
    if not (np.isfinite(m) and m > 0):
        raise CaseError(f"mass must be > 0, got {mass}")
    k = np.asarray(radii_of_gyration, float)
    if k.shape != (3,) or not np.all(np.isfinite(k)) or np.any(k < 0):
        raise CaseError(f"radii_of_gyration must be 3 numbers >= 0, got {radii_of_gyration}")
    d = np.asarray(center_of_mass, float) - np.asarray(reference_point, float)
    skew = np.array([[0.0, -d[2], d[1]], [d[2], 0.0, -d[0]], [-d[1], d[0], 0.0]])
    inertia_g = m * np.diag(k ** 2)
    inertia_o = inertia_g + m * (d @ d * np.eye(3) - np.outer(d, d))
    out = np.zeros((6, 6))
    out[:3, :3] = m * np.eye(3)
    out[:3, 3:] = -m * skew
    out[3:, :3] = m * skew
    out[3:, 3:] = inertia_o
    return out


def theta_grid(n_theta: int = DEFAULT_N_THETA) -> np.ndarray:
    """Kochin directions [rad]: ``n_theta`` steps over [0, 2 pi] (both ends included, as
    Capytaine's formula integrates over that slice) plus two steps beyond each end (it
    refuses a wave direction at the border of the grid)."""
    if n_theta < 8:
        raise CaseError(f"n_theta must be >= 8, got {n_theta}")
    step = 2 * np.pi / n_theta
    inner = np.linspace(0.0, 2 * np.pi, n_theta + 1)
    return np.concatenate([[-2 * step, -step], inner, 2 * np.pi + step * np.array([1.0, 2.0])])


def _drift_frequency(solver, prep: Body, freq: Frequency, beta_solve: np.ndarray,
                     theta: np.ndarray, inertia: np.ndarray, stiffness: np.ndarray,
                     rho: float, g: float):
    """RAO (beta, dof) and drift (beta, [Fx, Fy, Mz about the origin]) at one omega."""
    n, nb = len(DOFS), beta_solve.size
    if not 0.0 < freq.omega < np.inf:
        return np.full((nb, n), np.nan + 0j), np.full((nb, 3), np.nan), np.full((n, 2), np.nan)
    added, damping = np.zeros((n, n)), np.zeros((n, n))
    k_rad = np.zeros((n, theta.size), complex)
    for i, dof in enumerate(DOFS):
        pb = cpt.RadiationProblem(body=prep.body, omega=freq.omega, radiating_dof=dof,
                                  water_depth=freq.depth, rho=rho, g=g)
        res = run_problem(solver, pb, freq, keep_details=True)
        added[i] = [res.added_mass[d] for d in DOFS]
        damping[i] = [res.radiation_damping[d] for d in DOFS]
        k_rad[i] = compute_kochin(res, theta)
    excitation = np.zeros((nb, n), complex)
    k_diff = np.zeros((nb, theta.size), complex)
    for b, heading in enumerate(beta_solve):
        pb = cpt.DiffractionProblem(body=prep.body, omega=freq.omega,
                                    wave_direction=float(heading), water_depth=freq.depth,
                                    rho=rho, g=g)
        res = run_problem(solver, pb, freq, keep_details=True)
        fk = froude_krylov_force(pb)
        excitation[b] = [res.forces[d] + fk[d] for d in DOFS]
        k_diff[b] = compute_kochin(res, theta)
    inner = (theta >= 0.0) & (theta <= 2 * np.pi)
    flux = np.trapezoid(np.abs(k_rad[:, inner]) ** 2, theta[inner], axis=1)
    far = energy.far_field_coefficient(freq.omega, freq.wavenumber, freq.depth, rho, g) * flux
    scale = energy.kochin_scale(freq.wavenumber, freq.depth)
    k_rad, k_diff = k_rad * scale, k_diff * scale
    dofs = list(DOFS)
    ds = xr.Dataset(
        {"added_mass": (("omega", "radiating_dof", "influenced_dof"), added[None]),
         "radiation_damping": (("omega", "radiating_dof", "influenced_dof"), damping[None]),
         "excitation_force": (("omega", "wave_direction", "influenced_dof"), excitation[None]),
         "inertia_matrix": (("influenced_dof", "radiating_dof"), inertia),
         "hydrostatic_stiffness": (("influenced_dof", "radiating_dof"), stiffness),
         "kochin_radiation": (("omega", "radiating_dof", "theta"), k_rad[None]),
         "kochin_diffraction": (("omega", "wave_direction", "theta"), k_diff[None])},
        coords={"omega": [freq.omega], "wave_direction": beta_solve, "radiating_dof": dofs,
                "influenced_dof": dofs, "theta": theta, "wavenumber": freq.wavenumber,
                "water_depth": freq.depth, "rho": rho, "g": g})
    x = rao(ds).transpose("omega", "wave_direction", "radiating_dof")
    drift = far_field_mean_drift_force(x, ds)
    diag = np.arange(nb)
    out = np.stack([drift[f"drift_force_{c}"].values[0][diag, diag]
                    for c in ("surge", "sway", "yaw")], axis=-1)
    imag = np.abs(out.imag).max(initial=0.0)
    size = np.abs(out.real).max(initial=0.0)
    if imag > 1e-6 * max(size, 1e-300):
        LOG.debug("omega %.5g: drift imaginary part %.3g (real scale %.3g)", freq.omega,
                  imag, size)
    return x.values[0], out.real, np.stack([np.diag(damping), far], axis=-1)


def drift_database(prep: Body, omega: np.ndarray, beta: np.ndarray, water_depth: float,
                   rho: float, g: float, radii_of_gyration, *,
                   options: SolverOptions | None = None, n_theta: int = DEFAULT_N_THETA,
                   progress: Progress | None = None) -> xr.Dataset:
    """RAO and far-field mean drift of a prepared body (see the module docstring) on
    sorted, validated grids; the inertia uses ``prep.mass`` (default: displaced mass)
    and ``prep.center_of_mass``."""
    options = options or SolverOptions()
    if options.method != "indirect":
        raise CaseError("the far-field mean drift needs the panel sources: method='indirect'")
    mass = prep.mass if prep.mass is not None else rho * float(prep.body.disp_volume)
    inertia = inertia_matrix(mass, prep.center_of_mass, radii_of_gyration,
                             prep.reference_point)
    stiffness = hydrostatic_stiffness(prep, rho, g)
    theta = theta_grid(n_theta)
    # Capytaine's formula wants the headings inside [0, 2 pi): solve each distinct one
    wrapped = np.mod(beta, 2 * np.pi)
    wrapped[np.isclose(wrapped, 2 * np.pi, rtol=0.0, atol=1e-12)] = 0.0
    beta_solve, back = np.unique(wrapped, return_inverse=True)
    plan = plan_frequencies(omega, water_depth, g, options,
                            clearance_ratio(prep.hull, water_depth))
    solvers = Solvers(options)
    t0 = time.perf_counter()
    results = run_frequencies(
        plan, solvers,
        lambda s, f: _drift_frequency(s, prep, f, beta_solve, theta, inertia, stiffness,
                                      rho, g),
        progress)
    x = np.stack([r[0] for r in results])[:, back]
    f = np.stack([r[1] for r in results])[:, back]
    energy = np.stack([r[2] for r in results])  # (omega, dof, [pressure, far field])
    # yaw moment about the reference point: M_ref = M_origin - (r x F)_z
    rx, ry = prep.reference_point[:2]
    f[..., 2] -= rx * f[..., 1] - ry * f[..., 0]
    drift = np.full((omega.size, beta.size, len(DOFS)), np.nan)
    for j, dof in enumerate(HORIZONTAL):
        drift[..., DOFS.index(dof)] = f[..., j]
    dofs = list(DOFS)
    ds = xr.Dataset(
        {"rao": (("omega", "wave_direction", "radiating_dof"), x),
         "drift_force": (("omega", "wave_direction", "influenced_dof"), drift),
         "inertia_matrix": (("influenced_dof", "radiating_dof"), inertia),
         "drift_hydrostatic_stiffness": (("influenced_dof", "radiating_dof"), stiffness),
         "far_field_damping": (("omega", "radiating_dof"), energy[..., 1])},
        coords={"omega": omega, "wave_direction": beta, "radiating_dof": dofs,
                "influenced_dof": dofs})
    ds["rao"].attrs.update(units="m/m, rad/m (per unit wave amplitude)",
                           description="free-floating motion RAO about the reference point")
    ds["drift_force"].attrs.update(
        units="N/m^2, N m/m^2 (per unit wave amplitude squared)",
        description="far-field (Kochin) mean drift force; surge, sway, yaw about the "
                    "reference point; NaN for heave, roll, pitch")
    ds["inertia_matrix"].attrs["units"] = "kg, kg m, kg m^2"
    ds["far_field_damping"].attrs.update(
        units="kg/s, kg m/s, kg m^2/s",
        description="diagonal radiation damping B_jj from the radiated energy flux "
                    "(Kochin function, module docstring): an energy check on the "
                    "pressure-integrated radiation_damping")
    ds.attrs.update(
        rho=float(rho), g=float(g), water_depth=float(water_depth),
        reference_point=[float(v) for v in prep.reference_point],
        center_of_mass=[float(v) for v in prep.center_of_mass], mass=float(mass),
        radii_of_gyration=[float(v) for v in np.asarray(radii_of_gyration, float)],
        n_theta=int(n_theta), capytaine_version=cpt.__version__,
        drift_method="capytaine far_field_mean_drift_force (Kochin)",
        drift_seconds=time.perf_counter() - t0)
    return ds


def mean_drift(mesh_or_body, omega, wave_direction=0.0, water_depth: float = np.inf,
               rho: float = 1025.0, g: float = 9.81, *,
               radii_of_gyration: Sequence[float], mass: float | None = None,
               center_of_mass=None, reference_point=None, lid=None,
               green_function: GreenFunctionChoice = "auto", low_kh: float = LOW_KH,
               deep_water_kh: float | None = None, fingreen_roots: int = 200,
               n_theta: int = DEFAULT_N_THETA, check: bool = True, cache: bool = True,
               cache_dir: str | Path | None = None,
               progress: Progress | None = None) -> xr.Dataset:
    """Free-floating RAO and far-field mean drift force of a hull in open water.

    Parameters as :func:`moorsim.hydro.panel.solve` (omega [rad/s], wave_direction [rad]
    towards which the waves travel, water_depth [m], rho [kg/m^3], g [m/s^2], mesh,
    lid, Green-function options, cache), plus

    radii_of_gyration : (kxx, kyy, kzz) [m] about the centre of gravity.
    mass : [kg], default the displaced mass.
    center_of_mass : centre of gravity [m], default the centre of buoyancy.
    n_theta : number of Kochin directions over the circle.

    Returns a dataset with ``rao``, ``drift_force``, ``inertia_matrix``,
    ``drift_hydrostatic_stiffness`` and ``far_field_damping`` (omega, radiating_dof; the
    diagonal damping from the radiated energy flux, to check the pressure-integrated one)
    (module docstring), cached like the panel database.
    """
    _check_physics(rho, g, water_depth)
    w, beta = frequencies_and_headings(omega, wave_direction)
    options = SolverOptions(green_function, low_kh, deep_water_kh, "indirect", fingreen_roots)
    finite = w[np.isfinite(w) & (w > 0)]
    prep = prepare_body(mesh_or_body, water_depth=water_depth, lid=lid,
                        reference_point=reference_point, center_of_mass=center_of_mass,
                        mass=mass, omega_max=float(finite.max()) if finite.size else None, g=g)
    radii = [float(v) for v in np.asarray(radii_of_gyration, float).ravel()]
    inertia_matrix(1.0, prep.center_of_mass, radii)  # validate before solving
    key = cache_key("far_field_drift", prep, w, beta, water_depth, rho, g, options,
                    radii_of_gyration=[v.hex() for v in radii], n_theta=int(n_theta))

    def compute() -> xr.Dataset:
        if check:
            check_body(prep, w, water_depth, g)
        return drift_database(prep, w, beta, water_depth, rho, g, radii, options=options,
                              n_theta=n_theta, progress=progress)

    return cached(key, cache, cache_dir, compute)
