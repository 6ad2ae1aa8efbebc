"""A ship beside a vertical quay wall, by the method of images (Capytaine 3).

The wall is the plane ``y = y_w`` parallel to the ship's centreline, ``y_w = +d`` for a
wall on the port side (``side="port"``) and ``-d`` on the starboard side, ``d`` the
distance from the centreline (body axes) to the wall. No flow through the wall,
``d phi / d y = 0`` at ``y = y_w``, holds for any potential that is symmetric about the
wall, so the wall is replaced by the mirror image of the ship (``y -> 2 y_w - y``) in
open water, moving as the mirror image of the ship's motion. Mirroring a rigid-body
mode gives the same mode of the image about the mirrored rotation centre with the sign
:data:`IMAGE_SIGN` (+ surge, - sway, + heave, - roll, + pitch, - yaw).

Waves: an incident wave of heading ``beta`` (travelling towards ``(cos beta, sin
beta)``, unit amplitude) and its reflection, the wave of heading ``-beta`` with the
phase ``exp(2 i k y_w sin beta)`` (the incident wave mirrored about the wall), make the
symmetric incident field; the excitation is the sum of the two diffractions, computed
with the image present. Waves along the wall (``sin beta = 0``) satisfy the wall
condition by themselves: no reflected wave is added there (the limit ``sin beta -> 0``
of incident + reflected is one wave of twice the amplitude).

Two independent formulations give the coefficients of the real ship:

* ``"symmetric"`` (default): body and image as one body, meshed with Capytaine's
  reflection symmetry about the wall (the solve uses a frame with the wall at y = 0;
  forces are moved back with the phase of the incident wave), whose six motion modes
  are the generalised modes "ship mode + mirrored image mode"; the forces are read on
  the ship's panels only. Six radiation problems per frequency, block-circulant
  influence matrices (half the memory; 1.5-2.5x faster than the multibody form on 650
  to 2700 panels).
* ``"multibody"``: ship and image as two Capytaine bodies with six modes each (twelve
  radiation problems, plain matrices); the wall coefficient of mode ``j`` is the ship's
  coefficient plus ``IMAGE_SIGN[j]`` times the image's coefficient on the ship.

They agree to round-off (``tests/hydro/test_quay.py``); the wall moving away recovers the
open-water radiation coefficients (the image's waves reach the ship attenuated like
``1 / sqrt(k 2 d)``). The excitation keeps the reflected wave whatever the distance.

Energy check (``damping_check``, :mod:`moorsim.hydro.energy`). The wave energy radiated
by one mode of the ship beside the wall is >= 0 and is half that radiated by the
ship-image pair into open water, so every diagonal damping ``B_ii >= 0`` and ``B_ii``
equals ``far_field_damping`` (omega, radiating_dof), half the pair's energy flux from its
Kochin function (measured on a 20 m barge 3 m from the wall: within 0.92-1.04 at 0.8 and
1.4 rad/s, deep and in 8 m; both formulations agree to round-off). A frequency where a
``B_ii`` is negative or far from the energy flux is flagged False (a warning names the
frequencies and modes): a numerical failure, not physics. The van Oortmerssen tanker
(``vanoortmerssen-tanker-quay``: parametric ship 310 x 47.17 x 18.9 m, 1560 panels + lid,
22.68 m depth, keel clearance 3.78 m, gap to the wall 16.5 m, 0.02-1.2 rad/s; Capytaine
3.0) passes at every frequency: far-field / pressure damping from 0.1 to 1.2 rad/s
1.00-1.07 for surge, sway and yaw, 0.96-1.26 for roll (1.26 at 0.1 rad/s, where roll
damping is 1e-3 of its peak), 0.98-1.09 for heave and pitch up to 0.9 rad/s, rising to
2.4 and 1.6 at 1.2 rad/s where their damping is 0.2 and 0.7 % of its peak; below 0.1
rad/s sway and roll damping are ~1e-5 of their peaks and the two estimates differ by up
to 29x (the floor of the check). Two failures met on the way, both caught by this check:

* FinGreen3D at low kh (0.05-0.15 rad/s): sway, roll and yaw ``B_ii < 0`` (0.05 rad/s:
  -2.8e5 kg/s, -1.2e6, -2.1e7 against open water +2.2e6, +2.1e6, +1.2e8). FinGreen3D
  breaks the energy identities near the seabed (:mod:`moorsim.hydro.panel`), and the
  near-cancellation of ship and image makes it visible: mirrored, their sway, roll and
  yaw are opposite, a pair ``2 d = 80 m`` apart with ``k 2 d = 0.27``, a quadrupole. The
  Prony Delhommeau, which 'auto' now uses at this clearance, gives positive values
  (0.06 rad/s: sway 8.5e4, roll 9.5e4, yaw 1.2e8);
* a lid 6.6 m deep (below the height where its own irregular frequencies reach the
  range, :func:`moorsim.hydro.hulls.lid_mesh`): heave ``B_33 = -7.4e6`` at 1.2 rad/s.

Gap resonance: between ship and wall the potential flow has sharp, undamped resonances
(the second longitudinal sloshing mode of the gap, ``k L = 2 pi``, near 0.25-0.27 rad/s
here): sway damping peaks at 9.6e8 kg/s (open water 1.2e8), heave damping at 1.5e9, and
the sway added mass is negative from 0.26 to 0.82 rad/s. Real gaps damp these by flow
separation, which potential flow does not have.
"""

from __future__ import annotations

import logging
import time
from pathlib import Path
from typing import Literal

import capytaine as cpt
import numpy as np
import xarray as xr
from capytaine.bem.airy_waves import froude_krylov_force
from capytaine.meshes.abstract_meshes import AbstractMesh

from ..errors import CaseError
from . import energy, hulls, panel
from .database import DOFS

LOG = logging.getLogger(__name__)

Formulation = Literal["symmetric", "multibody"]
Side = Literal["port", "starboard"]

IMAGE_SIGN = {"Surge": 1.0, "Sway": -1.0, "Heave": 1.0, "Roll": -1.0, "Pitch": 1.0,
              "Yaw": -1.0}
REAL = "ship__"  # prefix of the modes that live on the ship's panels only


def wall_position(wall_distance: float, side: Side = "port") -> float:
    """``y_w`` of the wall plane [m] from its distance to the centreline."""
    if not (np.isfinite(wall_distance) and wall_distance > 0):
        raise CaseError(f"wall_distance must be finite and > 0, got {wall_distance}")
    if side not in ("port", "starboard"):
        raise CaseError(f"side must be 'port' or 'starboard', got {side!r}")
    return float(wall_distance) if side == "port" else -float(wall_distance)


def mirror_point(point, wall_y: float) -> np.ndarray:
    p = np.array(point, dtype=float)
    p[1] = 2.0 * wall_y - p[1]
    return p


def image_mesh(mesh: AbstractMesh, wall_y: float) -> cpt.Mesh:
    """The mirror image of ``mesh`` about the plane ``y = wall_y`` (normals kept
    pointing out of the image)."""
    m = hulls.merged(mesh)
    verts = m.vertices.copy()
    verts[:, 1] = 2.0 * wall_y - verts[:, 1]
    return cpt.Mesh(verts, [f[::-1] for f in m._faces], name=f"image_of_{m.name}",
                    auto_clean=False, auto_check=False)


def _check_clearance(prep: panel.Body, wall_y: float) -> float:
    meshes = [hulls.merged(prep.hull)] + ([hulls.merged(prep.lid)] if prep.lid is not None
                                          else [])
    ys = np.concatenate([m.vertices[:, 1] for m in meshes])
    gap = (wall_y - ys.max()) if wall_y > 0 else (ys.min() - wall_y)
    if gap <= 0:
        raise CaseError(f"the hull crosses the quay wall: wall at y = {wall_y:.4g} m, hull "
                        f"from y = {ys.min():.4g} to {ys.max():.4g} m (gap {gap:.4g} m)")
    return float(gap)


# --------------------------------------------------------------------------- formulation (a)


def _fore_aft_form(mesh: AbstractMesh) -> AbstractMesh:
    """The mesh with at most a ``yOz`` (x -> -x) symmetry, which survives a shift in y."""
    rsm = cpt.ReflectionSymmetricMesh
    if isinstance(mesh, rsm):
        if mesh.plane == "yOz":
            return rsm(hulls.merged(mesh.half), plane="yOz")
        if isinstance(mesh.half, rsm) and mesh.half.plane == "yOz":
            quarter = hulls.merged(mesh.half.half)
            return rsm(quarter.join_meshes(quarter.mirrored("xOz")), plane="yOz")
    return hulls.merged(mesh)


def _shifted(mesh: AbstractMesh, dy: float) -> AbstractMesh:
    if isinstance(mesh, cpt.ReflectionSymmetricMesh):  # plane yOz: translation keeps it
        return cpt.ReflectionSymmetricMesh(_shifted(mesh.half, dy), plane=mesh.plane)
    return mesh.translated((0.0, dy, 0.0))


def _symmetric_body(prep: panel.Body, wall_y: float) -> cpt.FloatingBody:
    """Ship + image about the wall as one body with reflection symmetry, in the frame
    where the wall is y = 0; modes: generalised (``Surge``...) and ship-only (``ship__``)."""
    hull = cpt.ReflectionSymmetricMesh(_shifted(_fore_aft_form(prep.hull), -wall_y),
                                       plane="xOz", name="ship+image")
    lid = None
    if prep.lid is not None:
        lid = cpt.ReflectionSymmetricMesh(_shifted(_fore_aft_form(prep.lid), -wall_y),
                                          plane="xOz")
    centres = hull.faces_centers
    real = (centres[:, 1] < 0.0) if wall_y > 0 else (centres[:, 1] > 0.0)
    ref = prep.reference_point - np.array([0.0, wall_y, 0.0])
    ref_image = mirror_point(ref, 0.0)
    ship_modes = cpt.rigid_body_dofs(rotation_center=ref)
    image_modes = cpt.rigid_body_dofs(rotation_center=ref_image)
    dofs = {}
    for name in DOFS:
        motion = np.where(real[:, None], ship_modes[name].evaluate_motion_at_points(centres),
                          IMAGE_SIGN[name] * image_modes[name].evaluate_motion_at_points(centres))
        dofs[name] = motion
        dofs[REAL + name] = np.where(real[:, None], motion, 0.0)
    return cpt.FloatingBody(mesh=hull, lid_mesh=lid, dofs=dofs, name="ship+image")


def _solve_symmetric(solver, body: cpt.FloatingBody, freq: panel.Frequency, beta: np.ndarray,
                     wall_y: float, rho: float, g: float):
    n = len(DOFS)
    added, damping = np.zeros((n, n)), np.zeros((n, n))
    far = np.full(n, np.nan)
    field = panel.far_field(solver, body, freq, rho, g)
    for j, dof in enumerate(DOFS):
        pb = cpt.RadiationProblem(body=body, omega=freq.omega, radiating_dof=dof,
                                  water_depth=freq.depth, rho=rho, g=g)
        res = panel.run_problem(solver, pb, freq, keep_details=field is not None)
        added[j] = [res.added_mass[REAL + d] for d in DOFS]
        damping[j] = [res.radiation_damping[REAL + d] for d in DOFS]
        if field is not None:  # the pair radiates twice the ship's energy (energy.py)
            far[j] = 0.5 * field.damping(res.sources)
    fk = np.full((beta.size, n), np.nan + 0j)
    diff = np.full((beta.size, n), np.nan + 0j)
    if 0.0 < freq.omega < np.inf:
        wanted = _headings_needed(beta)
        forces = {}
        for heading in wanted:
            pb = cpt.DiffractionProblem(body=body, omega=freq.omega, wave_direction=heading,
                                        water_depth=freq.depth, rho=rho, g=g)
            res = panel.run_problem(solver, pb, freq)
            f = froude_krylov_force(pb)
            forces[heading] = (np.array([f[REAL + d] for d in DOFS]),
                               np.array([res.forces[REAL + d] for d in DOFS]))
        k = pb.wavenumber
        for b, heading in enumerate(beta):
            s = np.sin(heading)
            back = np.exp(1j * k * wall_y * s)  # wall frame -> body frame
            fk_b, diff_b = forces[float(heading)]
            if abs(s) > 1e-12:
                fk_m, diff_m = forces[float(-heading)]
                fk_b, diff_b = fk_b + fk_m, diff_b + diff_m
            fk[b], diff[b] = back * fk_b, back * diff_b
    return added, damping, fk, diff, far


def _headings_needed(beta: np.ndarray) -> list[float]:
    out = []
    for heading in beta:
        for h in (float(heading), float(-heading)):
            if h not in out and (h == float(heading) or abs(np.sin(heading)) > 1e-12):
                out.append(h)
    return out


# --------------------------------------------------------------------------- formulation (b)


def _multibody(prep: panel.Body, wall_y: float) -> cpt.Multibody:
    hull = hulls.merged(prep.hull)
    lid = hulls.merged(prep.lid) if prep.lid is not None else None
    ship = cpt.FloatingBody(mesh=hull, lid_mesh=lid, name="ship",
                            dofs=cpt.rigid_body_dofs(rotation_center=prep.reference_point))
    image = cpt.FloatingBody(
        mesh=image_mesh(hull, wall_y), name="image",
        lid_mesh=image_mesh(lid, wall_y) if lid is not None else None,
        dofs=cpt.rigid_body_dofs(rotation_center=mirror_point(prep.reference_point, wall_y)))
    return cpt.Multibody([ship, image])


def _solve_multibody(solver, body: cpt.Multibody, freq: panel.Frequency, beta: np.ndarray,
                     wall_y: float, rho: float, g: float):
    n = len(DOFS)
    added, damping = np.zeros((n, n)), np.zeros((n, n))
    far = np.full(n, np.nan)
    field = panel.far_field(solver, body, freq, rho, g)
    for j, dof in enumerate(DOFS):
        sources = 0.0
        for who, sign in (("ship__", 1.0), ("image__", IMAGE_SIGN[dof])):
            pb = cpt.RadiationProblem(body=body, omega=freq.omega, radiating_dof=who + dof,
                                      water_depth=freq.depth, rho=rho, g=g)
            res = panel.run_problem(solver, pb, freq, keep_details=field is not None)
            added[j] += sign * np.array([res.added_mass["ship__" + d] for d in DOFS])
            damping[j] += sign * np.array([res.radiation_damping["ship__" + d] for d in DOFS])
            if field is not None:  # the mirrored pair: the two problems' sources summed
                sources = sources + sign * np.asarray(res.sources)
        if field is not None:
            far[j] = 0.5 * field.damping(sources)
    fk = np.full((beta.size, n), np.nan + 0j)
    diff = np.full((beta.size, n), np.nan + 0j)
    if 0.0 < freq.omega < np.inf:
        forces = {}
        for heading in _headings_needed(beta):
            pb = cpt.DiffractionProblem(body=body, omega=freq.omega, wave_direction=heading,
                                        water_depth=freq.depth, rho=rho, g=g)
            res = panel.run_problem(solver, pb, freq)
            f = froude_krylov_force(pb)
            forces[heading] = (np.array([f["ship__" + d] for d in DOFS]),
                               np.array([res.forces["ship__" + d] for d in DOFS]))
        k = pb.wavenumber
        for b, heading in enumerate(beta):
            s = np.sin(heading)
            fk_b, diff_b = forces[float(heading)]
            if abs(s) > 1e-12:
                phase = np.exp(2j * k * wall_y * s)  # reflected wave, body frame
                fk_m, diff_m = forces[float(-heading)]
                fk_b, diff_b = fk_b + phase * fk_m, diff_b + phase * diff_m
            fk[b], diff[b] = fk_b, diff_b
    return added, damping, fk, diff, far


# --------------------------------------------------------------------------- entry point


def solve_quay(mesh_or_body, omega, wave_direction=0.0, wall_distance: float = 50.0,
               water_depth: float = np.inf, rho: float = 1025.0, g: float = 9.81, *,
               side: Side = "port", formulation: Formulation = "symmetric",
               reference_point=None, center_of_mass=None, mass: float | None = None,
               lid=None, green_function: panel.GreenFunctionChoice = "auto",
               low_kh: float = panel.LOW_KH, deep_water_kh: float | None = None,
               method: Literal["indirect", "direct"] = "indirect", fingreen_roots: int = 200,
               check: bool = True, cache: bool = True, cache_dir: str | Path | None = None,
               progress: panel.Progress | None = None) -> xr.Dataset:
    """Radiation-diffraction database of a hull beside a vertical quay wall parallel to
    its centreline at ``wall_distance`` [m] on ``side``, by the image method (module
    docstring). Arguments and output as :func:`moorsim.hydro.panel.solve`; attrs add
    ``wall_distance``, ``wall_y``, ``side`` and ``formulation``; the variable
    ``damping_check`` (omega) is False where a diagonal damping is negative or far from
    ``far_field_damping`` (:func:`moorsim.hydro.energy.check_damping`; a warning is
    logged). The hydrostatic stiffness is the
    open-water one (the wall does not change it)."""
    if formulation not in ("symmetric", "multibody"):
        raise CaseError(f"formulation must be 'symmetric' or 'multibody', got {formulation!r}")
    wall_y = wall_position(wall_distance, side)
    panel._check_physics(rho, g, water_depth)
    w, beta = panel.frequencies_and_headings(omega, wave_direction)
    options = panel.SolverOptions(green_function, low_kh, deep_water_kh, method,
                                  fingreen_roots)
    finite = w[np.isfinite(w) & (w > 0)]
    prep = panel.prepare_body(mesh_or_body, water_depth=water_depth, lid=lid,
                              reference_point=reference_point, center_of_mass=center_of_mass,
                              mass=mass, omega_max=float(finite.max()) if finite.size else None,
                              g=g)
    gap = _check_clearance(prep, wall_y)
    plan = panel.plan_frequencies(w, water_depth, g, options,
                                  panel.clearance_ratio(prep.hull, water_depth))
    key = panel.cache_key("quay", prep, w, beta, water_depth, rho, g, options,
                          wall_y=float(wall_y).hex(), formulation=formulation)

    def compute() -> xr.Dataset:
        if check:
            panel.check_body(prep, w, water_depth, g)
        if formulation == "symmetric":
            body = _symmetric_body(prep, wall_y)

            def one(solver, freq):
                return _solve_symmetric(solver, body, freq, beta, wall_y, rho, g)
        else:
            body = _multibody(prep, wall_y)

            def one(solver, freq):
                return _solve_multibody(solver, body, freq, beta, wall_y, rho, g)
        t0 = time.perf_counter()
        results = panel.run_frequencies(plan, panel.Solvers(options), one, progress)
        return panel.assemble(
            plan, beta, results, prep, rho, g, water_depth, options,
            source=f"capytaine {cpt.__version__} (moorsim.hydro.quay.solve_quay, image "
                   f"method, {formulation})",
            solve_seconds=time.perf_counter() - t0, wall_distance=float(wall_distance),
            wall_y=wall_y, wall_gap=gap, side=side, formulation=formulation)

    return energy.check_damping(panel.cached(key, cache, cache_dir, compute))
