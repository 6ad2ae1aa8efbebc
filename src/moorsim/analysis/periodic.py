"""Periodic orbits (limit cycles) by single shooting, with Floquet multipliers.

Unknowns are a point ``y0`` of the orbit and its period ``T``; equations are the return
condition ``phi_T(y0) - y0 = 0`` and a phase condition fixing the orbit's crossing of a
section ``y[k] = c``. Newton uses the monodromy matrix ``M = d phi_T/d y0`` from the
variational equations integrated alongside the orbit (DOP853). The eigenvalues of ``M`` are
the Floquet multipliers: one equals 1 (the direction along the orbit); the orbit is stable
when all others lie inside the unit circle.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ConvergenceError
from ..numerics.integrate import integrate


@dataclass(frozen=True)
class PeriodicOrbit:
    """A periodic orbit: a point on it, the period [s], the Floquet multipliers (sorted by
    modulus, largest first), stability, and the orbit sampled over one period."""

    y0: np.ndarray
    period: float
    multipliers: np.ndarray
    stable: bool
    times: np.ndarray
    states: np.ndarray
    iterations: int

    def amplitude(self, k: int) -> float:
        """Half the peak-to-peak range of state k over the orbit."""
        return float(0.5 * np.ptp(self.states[:, k]))


def flow_with_monodromy(rhs, jac, y0, period, rtol=1e-10, atol=None, n_out: int = 0):
    """phi_T(y0), the monodromy matrix and (optionally) n_out samples of the orbit.
    ConvergenceError for a period <= 0 or a non-finite f(y0) (scipy's DOP853 loops
    forever on a NaN first derivative)."""
    n = y0.size
    f0 = np.asarray(rhs(0.0, y0), float)
    if not (period > 0.0 and np.all(np.isfinite(f0)) and np.all(np.isfinite(y0))):
        raise ConvergenceError(f"orbit integration refused: period {period:.6g} must be > 0 "
                               f"and y0, f(y0) finite (finite: "
                               f"{bool(np.all(np.isfinite(y0)))}, "
                               f"{bool(np.all(np.isfinite(f0)))})")

    def aug(t, z):
        y = z[:n]
        m = z[n:].reshape(n, n)
        return np.concatenate([rhs(t, y), (jac(y) @ m).ravel()])

    z0 = np.concatenate([y0, np.eye(n).ravel()])
    t_eval = np.linspace(0.0, period, n_out) if n_out else None
    atol_z = None if atol is None else np.concatenate([atol, np.full(n * n, 1e-10)])
    sol = integrate(aug, (0.0, period), z0, "DOP853", t_eval, rtol,
                    atol_z if atol_z is not None else 1e-12)
    if sol.status != 0 or not sol.finite:
        raise ConvergenceError(f"orbit integration failed: {sol.message}")
    end = sol.y[-1]
    return end[:n], end[n:].reshape(n, n), sol.t, sol.y[:, :n]


def shoot(rhs, jac, y0, period0: float, section: int, scales=None, tol: float = 1e-9,
          max_iter: int = 30, rtol: float = 1e-10) -> PeriodicOrbit:
    """Periodic orbit through the section ``y[section] = y0[section]`` near (y0, period0)."""
    y = np.asarray(y0, float).copy()
    n = y.size
    scales = np.ones(n) if scales is None else np.asarray(scales, float)
    c = y[section]
    period = float(period0)
    atol = rtol * scales
    for it in range(1, max_iter + 1):
        end, mono, _, _ = flow_with_monodromy(rhs, jac, y, period, rtol, atol)
        res = np.concatenate([end - y, [y[section] - c]])
        a = np.zeros((n + 1, n + 1))
        a[:n, :n] = mono - np.eye(n)
        a[:n, n] = rhs(period, end)
        a[n, section] = 1.0
        step = np.linalg.lstsq(a, -res, rcond=1e-14)[0]
        y, period = y + step[:n], period + step[n]
        if np.max(np.abs(step[:n]) / scales) < tol and abs(step[n]) < tol * period:
            end, mono, times, states = flow_with_monodromy(rhs, jac, y, period, rtol, atol,
                                                           n_out=400)
            mult = np.linalg.eigvals(mono)
            mult = mult[np.argsort(-np.abs(mult))]
            trivial = int(np.argmin(np.abs(mult - 1.0)))
            others = np.delete(mult, trivial)
            return PeriodicOrbit(y, period, mult, bool(np.all(np.abs(others) < 1.0)), times,
                                 states, it)
    raise ConvergenceError(f"shooting did not converge in {max_iter} Newton steps "
                           f"(last period {period:.6g}, return residual {np.abs(res).max():.2e})")
