"""The mean wave drift of a long-crested sea state on a hull, and its wave drift damping,
as functions of the relative wave heading, for the slow-motion models.

For a spectrum ``S(omega)`` [m^2 s/rad] and mean drift coefficients ``D(omega, b)``
[N/m^2, N m/m^2] at relative heading ``b`` (waves towards ``beta``, heading ``psi``,
``b = beta - psi``), the mean drift is

    F(b) = 2 int S(omega) D(omega, b) domega,

taken by the trapezoidal rule on ``n`` frequencies over the table's range (``D`` linear in
frequency between its tabulated values, zero outside them), at each tabulated heading.
The sum is the time domain's own mean drift (:func:`moorsim.physics.wave_loads.drift`)
with one component per quadrature node of amplitude ``a^2 = 2 S w`` (``w`` the
trapezoid weight), and the wave drift damping is its Aranha (1994) damping
(:func:`moorsim.physics.wave_loads.drift_damping`) of the same components: one formula
for the time domain and the slow motions. Between the tabulated headings both are
continued by trigonometric interpolation (:func:`fourier_fit`), smooth in ``b`` (so the
stability analysis has a Jacobian; a linear interpolation has a kink at every tabulated
heading, head seas among them) and exact at the tabulated headings.
"""

from __future__ import annotations

import numpy as np

from .wave_loads import drift, drift_damping


def quadrature(omega_lo: float, omega_hi: float, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Trapezoid nodes [rad/s] and weights [rad/s] of ``n`` even steps on [lo, hi]."""
    w = np.linspace(omega_lo, omega_hi, n)
    weights = np.full(n, (omega_hi - omega_lo) / (n - 1))
    weights[[0, -1]] *= 0.5
    return w, weights


def heading_drift(omega, weights, spectrum, table, heading) -> np.ndarray:
    """Mean drift (n_heading, 6) [N, N m] at each tabulated relative heading [rad]:
    ``sum_j 2 S(omega_j) w_j D(omega_j, b)``; ``table`` (n, n_heading, 6) the drift
    coefficients at the nodes ``omega`` [rad/s], ``spectrum`` S there [m^2 s/rad]."""
    amp, zero = np.sqrt(2.0 * spectrum * weights), np.zeros(omega.size)
    tab = np.ascontiguousarray(table, dtype=float)
    return np.array([drift(0.0, 0.0, 0.0, -b, omega, amp, zero, zero, zero, tab, heading,
                           False, 1.0, False) for b in heading])


def heading_damping(omega, weights, spectrum, tables, heading, g: float) -> np.ndarray:
    """Wave drift damping (n_heading, 6, 2) [N s/m, N m s/m] at each tabulated relative
    heading: the load ``-B (u, v)``; ``tables`` = (D, dD/domega, dD/db) at the nodes."""
    amp, zero = np.sqrt(2.0 * spectrum * weights), np.zeros(omega.size)
    tabs = [np.ascontiguousarray(t, dtype=float) for t in tables]
    out = np.zeros((heading.size, 6, 2))
    for i, b in enumerate(heading):
        drift_damping(-b, omega, amp, zero, *tabs, heading, False, g, out[i])
    return out


def fourier_basis(rel, order: int) -> np.ndarray:
    """(1, cos b, sin b, ..., cos K b, sin K b) stacked first, (2K + 1, *b.shape);
    complex-step safe in ``rel`` [rad]."""
    rel = np.asarray(rel)
    rows = [np.ones_like(rel)]
    for k in range(1, order + 1):
        rows += [np.cos(k * rel), np.sin(k * rel)]
    return np.stack(rows)


def fourier_fit(heading, values) -> np.ndarray:
    """Coefficients (m, 2K + 1) of the trigonometric interpolation of ``values``
    (n_heading, m) at ``heading`` [rad] over the full circle, ``K = n_heading // 2``
    (least squares of least norm: exact at equally spaced headings)."""
    order = heading.size // 2
    basis = fourier_basis(heading, order).T  # (n_heading, 2K + 1)
    coef, *_ = np.linalg.lstsq(basis, np.asarray(values, float), rcond=1e-10)
    return np.ascontiguousarray(coef.T)


def fourier_eval(coef, rel) -> np.ndarray:
    """The series ``coef`` (..., 2K + 1) at ``rel`` [rad]: shape (..., *rel.shape)."""
    order = (coef.shape[-1] - 1) // 2
    return np.tensordot(coef, fourier_basis(rel, order), axes=(-1, 0))
