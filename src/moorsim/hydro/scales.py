"""Physical scales of a body's radiation coefficients: what tells a mode's damping from
rounding noise.

A body of displaced volume ``V`` and size ``L`` has added mass of order ``rho V`` in
translation and ``rho V L^2`` in rotation, and radiation damping of order ``rho omega V``
and ``rho omega V L^2``. The mass scale ``M = rho V`` is taken as the largest
translational diagonal added mass over the finite frequencies (of the order of the
displaced mass for any body, since the largest of surge, sway and heave radiates) and
``L = (M / rho)^(1/3)``. The scale of mode ``i`` is ``S_i = M L^(2 r_i)`` [kg, kg m^2],
``r_i`` 1 for a rotation (Roll, Pitch, Yaw), 0 for a translation, and that of a pair
``sqrt(S_i S_j)``.

On the real WAMIT sets of ``../shared/data/external/wamit/`` the diagonal damping
integral ``int |B_ii| d omega`` is 1e-4 to 8e-2 of ``S_i omega_max^2 / 2`` for every
radiating mode (the OC3 spar's heave is the smallest) and 1e-20 to 1e-12 for the yaw of
the axisymmetric bodies (rounding noise). :data:`NOISE` = 1e-7 lies between them.
"""

from __future__ import annotations

import numpy as np

from .database import DOFS

NOISE = 1e-7  # a damping below NOISE x its physical scale is rounding noise
ROTATIONS = ("Roll", "Pitch", "Yaw")


def rotation_count(names) -> np.ndarray:
    """1 for each rotational DOF name among ``names``, 0 for a translation."""
    return np.array([1 if str(n) in ROTATIONS else 0 for n in names])


def mode_scales(added_mass, omega, rho: float, names=DOFS) -> np.ndarray:
    """The mass scale ``S_i`` (k,) [kg, kg m^2] of each mode of the module docstring.

    ``added_mass`` (n_omega, k, k) [kg, kg m, kg m^2], ``omega`` (n_omega,) [rad/s] (only
    finite positive rows are used), ``rho`` [kg/m^3], ``names`` the k DOF names. Zeros
    where no translation has a finite added mass (no scale known).
    """
    w = np.asarray(omega, dtype=float)
    a = np.asarray(added_mass, dtype=float)
    rot = rotation_count(names)
    rows = np.isfinite(w) & (w > 0)
    diag = np.abs(np.diagonal(a[rows], axis1=-2, axis2=-1)) if rows.any() else np.empty(0)
    trans = diag[..., rot == 0] if diag.size else diag
    finite = trans[np.isfinite(trans)] if trans.size else trans
    if finite.size == 0 or not float(finite.max()) > 0.0 or not rho > 0.0:
        return np.zeros(rot.size)
    mass = float(finite.max())
    length = (mass / rho) ** (1.0 / 3.0)
    return mass * length ** (2.0 * rot)


def pair_scales(scales: np.ndarray) -> np.ndarray:
    """``sqrt(S_i S_j)`` (k, k) from the mode scales (k,)."""
    s = np.asarray(scales, dtype=float)
    return np.sqrt(np.outer(s, s))


def damping_integral_scale(scales: np.ndarray, omega_max: float) -> np.ndarray:
    """Scale (k, k) of ``int_0^omega_max |B_ij| d omega`` [kg/s^2, ...]: ``sqrt(S_i S_j)
    omega_max^2 / 2`` (the integral of ``omega sqrt(S_i S_j)``)."""
    return pair_scales(scales) * 0.5 * float(omega_max) ** 2


def significant_modes(damping, omega, scales: np.ndarray, noise: float = NOISE
                      ) -> np.ndarray:
    """(k,) True for the modes whose diagonal damping is not rounding noise:
    ``max_omega |B_ii| / omega > noise S_i`` (all True when no scale is known).

    ``damping`` (n_omega, k, k) [kg/s, ...], ``omega`` (n_omega,) [rad/s].
    """
    s = np.asarray(scales, dtype=float)
    if not np.any(s > 0):
        return np.ones(s.size, bool)
    w = np.asarray(omega, dtype=float)
    rows = np.isfinite(w) & (w > 0)
    d = np.abs(np.diagonal(np.asarray(damping, dtype=float)[rows], axis1=-2, axis2=-1))
    per_mass = np.nanmax(d / w[rows, None], axis=0, initial=0.0)
    return per_mass > noise * s
