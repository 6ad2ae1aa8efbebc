"""Energy checks of the radiation damping: the far-field (Kochin) damping and the sign.

The wave energy a body radiates in mode ``j`` leaves through a cylinder at infinity, so
the diagonal damping is also ``B_jj = c int_0^2pi |H_j(theta)|^2 d theta``, ``H_j``
Capytaine's Kochin function of the radiation problem (per unit motion) and

    c = (4 pi rho m / omega) * m / ((m^2 - nu^2) h + nu)        (finite depth h)
    c = 4 pi rho m / omega                                      (deep water)

with ``m`` the wavenumber and ``nu = omega^2 / g`` (derived from the far field of the
finite-depth source; the second factor tends to 1 as ``m h`` grows). The far-field value
is >= 0 by construction and does not depend on integrating the pressure on the hull, so
it catches Green-function and mesh failures: it reproduces the pressure-integrated
damping to 0.2-4 % on a box barge in deep water and at kh 0.88 and 2.33
(``tests/hydro/test_drift.py``), and showed FinGreen3D's failure near the seabed
(:mod:`moorsim.hydro.panel`).

Beside a quay wall (:mod:`moorsim.hydro.quay`) the ship and its image radiate together
into open water; their waves on the wall side are the ship's reflected waves, so the
energy the ship radiates into the half plane is half that of the pair: ``B_jj = c / 2 int
|H_pair,j|^2``.

:func:`check_damping` adds the boolean ``damping_check`` (omega): False where some
``B_jj < -tolerance max_omega |B_jj|`` (negative radiated energy) or where the pressure
and far-field dampings differ by more than ``far_field_tolerance`` times the mode's
largest damping (or ``0.05 omega |A_jj|`` if larger).
A mode is judged only where its damping is significant against its physical scale,
``SIGNIFICANCE omega S_i`` with ``S_i = rho V`` (translation) or ``rho V L^2`` (rotation)
of :mod:`moorsim.hydro.scales`: the yaw damping of a hemisphere, rounding noise of about
+-1e-25 (or 1.6e-7 of ``omega S_i`` on a 17-sided mesh), never fails a frequency for the
other modes, while the smallest real damping met so far, a 310 m tanker's roll at 0.2
rad/s in shallow water (8e-5 of ``omega S_i``), is still judged.
Those rows are numerical failures; :func:`moorsim.hydro.pipeline.derive` leaves them out
of the retardation functions.
"""

from __future__ import annotations

import logging

import numpy as np
import xarray as xr

from .database import DOFS
from .scales import mode_scales

LOG = logging.getLogger(__name__)

THETA = np.linspace(0.0, 2 * np.pi, 361)  # Kochin directions for the energy flux [rad]
DAMPING_TOLERANCE = 1e-5  # negative B_jj allowed, relative to the mode's largest |B_jj|
FAR_FIELD_TOLERANCE = 0.1  # |B - B_far| allowed, relative to _far_field_scale
DYNAMIC_FLOOR = 0.05  # omega |A_jj| times this is a floor of that scale
SIGNIFICANCE = 1e-6  # a mode is judged where its damping exceeds this x omega S_i


def far_field_coefficient(omega: float, wavenumber: float, depth: float, rho: float,
                          g: float) -> float:
    """``c`` of the module docstring [kg s^-1 per unit Kochin function squared]."""
    m = wavenumber
    c = 4.0 * np.pi * rho * m / omega
    if np.isfinite(depth) and m * depth < 20.0:  # Capytaine's Kochin is deep beyond
        nu = omega**2 / g
        c *= m / ((m * m - nu * nu) * depth + nu)
    return float(c)


def kochin_scale(wavenumber: float, depth: float) -> float:
    """``1 / tanh(m h)``: the factor on Capytaine 3.0's finite-depth Kochin functions that
    makes its far-field mean drift formula conserve energy (:mod:`moorsim.hydro.drift`);
    1 in deep water."""
    kh = wavenumber * depth
    return 1.0 if not np.isfinite(kh) else float(1.0 / np.tanh(kh))


class FarField:
    """The map from panel source strengths to the Kochin function on :data:`THETA` for
    one body and frequency (Capytaine's definition: ``H(theta) = 1/(4 pi) sum_f
    sigma_f S_f Z(z_f) exp(-i k (x_f cos theta + y_f sin theta))``, ``S_f`` the panel
    area, ``Z`` the depth factor ``cosh k (z + h) / cosh k h``, ``exp(k z)`` from kh 20),
    built once so that the six radiation problems cost a matrix product each."""

    def __init__(self, body, omega: float, wavenumber: float, depth: float, rho: float,
                 g: float):
        mesh = body.mesh_including_lid
        centres, areas = mesh.faces_centers, mesh.faces_areas
        k = wavenumber
        if np.isfinite(depth) and k * depth < 20.0:
            z = np.cosh(k * (centres[:, 2] + depth)) / np.cosh(k * depth)
        else:
            z = np.exp(k * centres[:, 2])
        phase = centres[:, :2] @ np.stack([np.cos(THETA), np.sin(THETA)])  # (faces, theta)
        self.matrix = (np.exp(-1j * k * phase.T) * (z * areas)[None, :]) / (4.0 * np.pi)
        self.coefficient = far_field_coefficient(omega, wavenumber, depth, rho, g)

    def kochin(self, sources: np.ndarray) -> np.ndarray:
        """The Kochin function (theta) of panel sources (faces, incl. lid)."""
        return self.matrix @ np.asarray(sources)

    def damping(self, sources: np.ndarray) -> float:
        """``c int |H|^2 d theta`` [kg/s, kg m/s, kg m^2/s] of panel sources."""
        flux = np.trapezoid(np.abs(self.kochin(sources)) ** 2, THETA)
        return self.coefficient * float(flux)


def _far_field_scale(ds: xr.Dataset, peak_b: np.ndarray, far: np.ndarray) -> np.ndarray:
    """(omega, dof): the larger of the mode's largest pressure (``peak_b``) or far-field
    damping and ``DYNAMIC_FLOOR omega |A_jj(omega)|`` (a damping far below the inertia term is
    dynamically irrelevant, and the two estimates of a nearly cancelling mode, e.g. yaw
    of a ship and its image beside a wall, differ by more than it)."""
    peak = np.fmax(peak_b, np.nanmax(np.where(np.isfinite(far), far, 0.0), axis=0))
    a = np.abs(np.einsum("wii->wi", np.asarray(ds["added_mass"].values, dtype=float)))
    w = np.asarray(ds.omega.values, dtype=float)[:, None]
    inertia = np.where(np.isfinite(w), DYNAMIC_FLOOR * w * a, 0.0)
    return np.fmax(peak[None, :], np.nan_to_num(inertia))


def judged(ds: xr.Dataset, b: np.ndarray, far: np.ndarray,
           significance: float = SIGNIFICANCE) -> np.ndarray:
    """(omega, dof) True where a mode's damping is significant against its physical
    scale: ``max(|B_ii|, |B_far,ii|) > significance omega S_i`` (``S_i`` of
    :func:`moorsim.hydro.scales.mode_scales`: ``rho V`` or ``rho V L^2``). Elsewhere the
    damping is rounding noise (a damping ratio below about ``significance / 2``), e.g.
    the yaw of an axisymmetric body, and not judged."""
    w = np.asarray(ds.omega.values, dtype=float)
    names = [str(n) for n in ds.radiating_dof.values]
    scales = mode_scales(ds["added_mass"].values, w, float(ds.attrs.get("rho", 1025.0)),
                         names)
    if not np.any(scales > 0):
        return np.ones_like(b, bool)
    finite = np.where(np.isfinite(w) & (w > 0), w, 0.0)
    floor = significance * finite[:, None] * scales[None, :]
    size = np.fmax(np.abs(np.nan_to_num(b)), np.abs(np.nan_to_num(far)))
    return size > floor


def check_damping(ds: xr.Dataset, tolerance: float = DAMPING_TOLERANCE,
                  far_field_tolerance: float = FAR_FIELD_TOLERANCE,
                  significance: float = SIGNIFICANCE) -> xr.Dataset:
    """``ds`` with the boolean variable ``damping_check`` (omega) of the module
    docstring; a warning names the failed frequencies and modes. Only modes significant
    at a frequency (:func:`judged`) can fail it there."""
    b = np.einsum("wii->wi", np.asarray(ds["radiation_damping"].values, dtype=float))
    far = (np.asarray(ds["far_field_damping"].values, dtype=float)
           if "far_field_damping" in ds else np.full_like(b, np.nan))
    with np.errstate(invalid="ignore"):
        scale = np.nanmax(np.abs(b), axis=0)
        negative = b < -tolerance * scale[None, :]
        off = np.abs(b - far) > far_field_tolerance * _far_field_scale(ds, scale, far)
    off &= np.isfinite(far)
    bad = (negative | off) & judged(ds, b, far, significance)
    ok = ~bad.any(axis=1)
    failed = []
    for n, w in enumerate(ds.omega.values):
        if ok[n]:
            continue
        parts = []
        for i in np.flatnonzero(bad[n]):
            text = f"{DOFS[i]} {b[n, i]:.3g} ({b[n, i] / scale[i]:.2g} of max)"
            if np.isfinite(far[n, i]):
                text += f", far field {far[n, i]:.3g}"
            parts.append(text)
        failed.append(f"{w:.4g} rad/s: " + ", ".join(parts))
    ds["damping_check"] = ("omega", ok)
    ds["damping_check"].attrs.update(
        description="True where every diagonal radiation damping B_ii >= -tolerance x "
                    "max_omega |B_ii| and |B_ii - far_field_damping_ii| <= "
                    "far_field_tolerance x max_omega far_field_damping_ii, for the modes "
                    "whose damping exceeds significance x omega x S_i (moorsim.hydro."
                    "scales)",
        tolerance=float(tolerance), far_field_tolerance=float(far_field_tolerance),
        significance=float(significance),
        failed="; ".join(failed))
    if failed:
        LOG.warning("radiation damping fails the energy check (negative, or far from the "
                    "radiated energy flux: numerical failure, see moorsim.hydro.energy) "
                    "at %s", "; ".join(failed))
    return ds
