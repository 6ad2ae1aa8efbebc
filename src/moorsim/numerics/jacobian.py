"""Numerical Jacobians of vector functions: complex step and central differences."""

from __future__ import annotations

import numpy as np


def complex_step_jacobian(f, x: np.ndarray, h: float = 1e-30) -> np.ndarray:
    """``df/dx`` by the complex step, all columns in one vectorised call.

    ``f`` maps an array of shape (n, k) column-wise; exact to rounding for analytic ``f``.
    """
    n = x.size
    z = np.repeat(x[:, None].astype(complex), n, axis=1)
    z[np.arange(n), np.arange(n)] += 1j * h
    return np.imag(f(z)) / h


def finite_difference_jacobian(f, x: np.ndarray, scales: np.ndarray,
                               rel_step: float = 1e-6) -> np.ndarray:
    """Central-difference ``df/dx`` with steps ``rel_step * scales`` per variable."""
    n = x.size
    steps = rel_step * np.asarray(scales, dtype=float)
    plus = np.repeat(x[:, None], n, axis=1) + np.diag(steps)
    minus = np.repeat(x[:, None], n, axis=1) - np.diag(steps)
    return (f(plus) - f(minus)) / (2.0 * steps)


def central_jacobian(f, x: np.ndarray, steps: np.ndarray) -> np.ndarray:
    """Central-difference ``df/dx`` one variable at a time, steps ``steps`` [units of x],
    for an ``f`` that takes one point (not a batch of columns)."""
    x = np.asarray(x, float)
    cols = []
    for k in range(x.size):
        dx = np.zeros(x.size)
        dx[k] = steps[k]
        cols.append((np.asarray(f(x + dx)) - np.asarray(f(x - dx))) / (2.0 * steps[k]))
    return np.column_stack(cols)
