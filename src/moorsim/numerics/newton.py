"""One Newton solver for every equilibrium in moorsim.

Solves ``F(x) = 0`` with a user Jacobian. Each step is the minimum-norm least-squares
solution of ``J dx = -F`` (so a singular Jacobian, a slack line or a symmetric branch,
gives the step that leaves the undetermined direction alone), optionally damped by a
backtracking line search on the weighted residual norm.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..errors import ConvergenceError


@dataclass(frozen=True)
class NewtonResult:
    """Root ``x``, residual there, Newton steps taken."""

    x: np.ndarray
    residual: np.ndarray
    iterations: int


def _step(jac: np.ndarray, res: np.ndarray) -> np.ndarray:
    """Newton step: a plain solve where J is regular, least squares where it is not."""
    try:
        step = np.linalg.solve(jac, -res)
        if np.all(np.isfinite(step)):
            return step
    except np.linalg.LinAlgError:
        pass
    return np.linalg.lstsq(jac, -res, rcond=1e-13)[0]


def newton(f: Callable[[np.ndarray], np.ndarray], jac: Callable[[np.ndarray], np.ndarray],
           x0, scales=None, tol: float = 1e-12, max_iter: int = 50,
           line_search: bool = False, weights=None, what: str = "equilibrium",
           minimum_norm: bool = False, res_tol: float | None = None,
           accept_tol: float | None = None) -> NewtonResult:
    """Newton iteration from ``x0``; converged when every ``|dx| / scales < tol`` or,
    with ``res_tol``, every ``|F / weights| <= res_tol``.

    ``line_search`` halves a step until the norm of ``F / weights`` decreases (at most
    to 1/1024 of the step). ``minimum_norm`` always takes least-squares steps (keeps a
    symmetric state symmetric where J is singular). After ``max_iter`` steps a root with
    every ``|F / weights| <= accept_tol`` is accepted. Raises :class:`ConvergenceError`
    naming ``what`` and the last residual when ``max_iter`` steps do not converge or a
    residual is not finite.
    """
    x = np.array(x0, dtype=float)
    scales = np.ones_like(x) if scales is None else np.asarray(scales, float)
    weights = np.ones_like(x) if weights is None else np.asarray(weights, float)
    res = np.real(np.asarray(f(x)))
    def small(r, level):
        return level is not None and bool(np.all(np.abs(r / weights) <= level))

    for it in range(1, max_iter + 1):
        if not np.all(np.isfinite(res)):
            break
        if small(res, res_tol):
            return NewtonResult(x, res, it - 1)
        j = np.real(np.asarray(jac(x)))
        step = (np.linalg.lstsq(j, -res, rcond=1e-13)[0] if minimum_norm
                else _step(j, res))
        lam = 1.0
        trial = x + step
        new = np.real(np.asarray(f(trial)))
        if line_search:
            norm = np.linalg.norm(res / weights)
            while not (np.linalg.norm(new / weights) < norm) and lam > 1e-3:
                lam *= 0.5
                trial = x + lam * step
                new = np.real(np.asarray(f(trial)))
        x, res = trial, new
        if np.all(np.abs(lam * step) / scales < tol) and np.all(np.isfinite(res)):
            return NewtonResult(x, res, it)
    if np.all(np.isfinite(res)) and small(res, accept_tol):
        return NewtonResult(x, res, max_iter)
    raise ConvergenceError(f"{what}: Newton did not converge in {max_iter} steps from "
                           f"{np.array2string(np.asarray(x0, float), precision=6)} "
                           f"(last residual {np.array2string(res, precision=3)})")
