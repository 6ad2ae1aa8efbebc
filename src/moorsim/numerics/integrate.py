"""Time integration behind one function: the only place moorsim calls ``solve_ivp``.

Methods form a small registry (:data:`METHODS`): the adaptive explicit DOP853 (default,
8th order, for the smooth slow-motion systems), the implicit Radau and LSODA (for stiff
systems, e.g. a light turret bearing mode against slow hull motions). The fixed-step
schemes of the wave time domain join the same registry.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from ..errors import CaseError

#: method name -> short description (all adaptive, error-controlled by rtol/atol)
METHODS: dict[str, str] = {
    "DOP853": "explicit Runge-Kutta of order 8(5,3), Dormand-Prince (non-stiff)",
    "Radau": "implicit Runge-Kutta Radau IIA of order 5 (stiff)",
    "LSODA": "Adams/BDF with automatic stiffness switching (ODEPACK)",
    "RK45": "explicit Runge-Kutta of order 5(4), Dormand-Prince (non-stiff)",
}


@dataclass(frozen=True)
class Integration:
    """Outcome of :func:`integrate`: output times [s], states (n_out, n), event times per
    event function, solver status (0 done, 1 stopped by a terminal event, -1 failed),
    solver message and the dense solution (when asked for)."""

    t: np.ndarray
    y: np.ndarray
    t_events: list[np.ndarray]
    status: int
    message: str
    dense: object | None = None

    @property
    def finite(self) -> bool:
        """True when every output state is finite."""
        return bool(np.all(np.isfinite(self.y)))


def check_method(method: str) -> str:
    """The method name if registered, else a one-line :class:`CaseError`."""
    if method not in METHODS:
        raise CaseError(f"integrator {method!r} is not known; allowed: {', '.join(METHODS)}")
    return method


def integrate(rhs: Callable[[float, np.ndarray], np.ndarray], t_span: tuple[float, float],
              y0, method: str = "DOP853", t_eval=None, rtol: float = 1e-8, atol=1e-10,
              events: Sequence[Callable] | None = None, dense: bool = False) -> Integration:
    """Integrate ``dy/dt = rhs(t, y)`` over ``t_span`` [s] from ``y0``.

    ``t_eval``: output times (default: the solver's own steps); ``events``: functions
    ``g(t, y)`` whose zeros are located (a ``terminal`` attribute stops the run). Floating
    point warnings of rejected trial steps are silenced; the caller checks
    :attr:`Integration.finite` and ``status``.
    """
    check_method(method)
    with np.errstate(over="ignore", invalid="ignore"):
        sol = solve_ivp(rhs, t_span, np.asarray(y0, float), method=method, t_eval=t_eval,
                        rtol=rtol, atol=atol, events=events, dense_output=dense)
    t_events = list(sol.t_events) if sol.t_events is not None else []
    return Integration(sol.t, sol.y.T, t_events, int(sol.status), str(sol.message),
                       sol.sol if dense else None)
