"""The sum of a vessel's load terms, in Python and compiled (the shape of diffrax's
``MultiTerm``).

The equation of motion (body axes, the state of :mod:`moorsim.system.vessel`)

    (M + A_inf) nu' = sum over terms of F_term(t, y)

is summed by :class:`Terms` over one list, the same list in both paths:

* :meth:`Terms.force` -- the Python reference, term by term;
* :meth:`Terms.stepper` -- a compiled RK4 sweep: the numba right-hand side calls every
  kind's kernel (:mod:`moorsim.system.terms.compiled`, generated from the registry
  :data:`moorsim.system.terms.KINDS`), each with its term's data, or with the kind's
  empty data where the case has no such term. A term without a kernel makes it refuse
  in one line that names the term; a term whose kind is not registered likewise.

The position rates (the current carries the body: ``u, v`` are relative to the water)
and the inertia of the free DOFs are :func:`finish`'s, after the loads.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Sequence
from typing import NamedTuple

import numba
import numpy as np

from ...errors import CaseError
from .base import Output, Term, f64, i64


class Core(NamedTuple):
    """The equation's own data: the inverse of (M + A_inf) on the free DOFs, their
    indices, the current [m/s, rad] that carries the body, scratch for the load."""

    minv: np.ndarray          # (nf, nf) [1/kg ...]
    free: np.ndarray          # (nf,) int64
    current_speed: float      # [m/s]
    current_direction: float  # [rad], towards, earth
    f: np.ndarray             # (6,) scratch: the summed load


@numba.njit(cache=True, inline="always")
def finish(core: Core, y: np.ndarray, f: np.ndarray, dy: np.ndarray) -> None:
    """Position rates (earth) of the body velocities plus the current, the free DOFs'
    accelerations ``minv @ f``; held DOFs stay put."""
    psi = y[5]
    c, s = math.cos(psi), math.sin(psi)
    rel = core.current_direction - psi
    u = y[6] + core.current_speed * math.cos(rel)
    v = y[7] + core.current_speed * math.sin(rel)
    dy[0], dy[1] = c * u - s * v, s * u + c * v
    for a in range(2, 6):
        dy[a] = y[6 + a]
    for a in range(6):
        dy[6 + a] = 0.0
        held = True
        for ii in range(core.free.size):
            if core.free[ii] == a:
                held = False
        if held:
            dy[a] = 0.0
    for ii in range(core.free.size):
        acc = 0.0
        for jj in range(core.free.size):
            acc += core.minv[ii, jj] * f[core.free[jj]]
        dy[6 + core.free[ii]] = acc


def position_rates(y: np.ndarray, current_speed: float, current_direction: float
                   ) -> np.ndarray:
    """The earth position rates (6,) of state ``y``: the body velocities turned by the
    heading plus the current (Python, as :func:`finish`)."""
    psi = y[5]
    c, s = np.cos(psi), np.sin(psi)
    rel = current_direction - psi
    u = y[6] + current_speed * np.cos(rel)
    v = y[7] + current_speed * np.sin(rel)
    out = np.array(y[6:12], float)
    out[0], out[1] = c * u - s * v, s * u + c * v
    return out


class Terms:
    """A vessel's load terms (one list for both paths) and its inertia.

    ``mass`` (6, 6): M + A_inf [kg, kg m, kg m^2]; ``free``: indices of the DOFs that
    move (the others are held)."""

    def __init__(self, terms: Sequence[Term], mass: np.ndarray, free: np.ndarray) -> None:
        self.terms = tuple(terms)
        self.free = np.asarray(free, np.int64)
        self.fixed = np.setdiff1d(np.arange(6), self.free)
        self.minv = np.linalg.inv(np.asarray(mass, float)[np.ix_(self.free, self.free)])

    def __iter__(self):
        return iter(self.terms)

    def names(self) -> list[str]:
        """The terms' names, in order."""
        return [t.name for t in self.terms]

    def find(self, kind: type) -> Term | None:
        """The term of class ``kind`` (None: the case has none)."""
        return next((t for t in self.terms if isinstance(t, kind)), None)

    def replaced(self, kind: type, term: Term | None) -> Terms:
        """The same sum with the term of class ``kind`` replaced by ``term`` (added
        when there was none; removed when ``term`` is None)."""
        out = [t for t in self.terms if not isinstance(t, kind)]
        if term is not None:
            at = next((i for i, t in enumerate(self.terms) if isinstance(t, kind)),
                      len(out))
            out.insert(at, term)
        new = copy.copy(self)
        new.terms = tuple(out)
        return new

    # -- the Python reference -----------------------------------------------------------
    def force(self, t: float, y: np.ndarray, pv, mu: np.ndarray | None = None
              ) -> np.ndarray:
        """Every load but inertia (6,) [N, N m], body axes: the sum of the terms'."""
        f = np.zeros(6)
        for term in self.terms:
            f += term.force(t, y, pv, mu)
        return f

    def rhs(self, t: float, y: np.ndarray, pv, mu: np.ndarray | None = None
            ) -> np.ndarray:
        """The state derivative (Python): position rates, accelerations of the free
        DOFs, the terms' internal state rates."""
        y = np.asarray(y, float)
        dy = np.zeros_like(y)
        dy[:6] = position_rates(y, pv["current_speed"], pv["current_direction"])
        dy[6 + self.free] = self.minv @ self.force(t, y, pv, mu)[self.free]
        dy[self.fixed] = 0.0
        for term in self.terms:
            term.rates(t, y, pv, dy)
        return dy

    def outputs(self, y: np.ndarray, pv) -> dict[str, Output]:
        """Every term's outputs at the states ``y`` (n, ...)."""
        out: dict[str, Output] = {}
        for term in self.terms:
            out.update(term.outputs(y, pv))
        return out

    # -- compiled -----------------------------------------------------------------------
    def model(self, pv) -> tuple:
        """The compiled right-hand side's data: (:class:`Core`, then one entry per
        registered kind: the case's term's data or the kind's empty data). Refuses a
        term without a kernel or of an unregistered kind, naming it."""
        from . import KINDS

        data = {}
        for term in self.terms:
            kind = type(term)
            if kind.kernel is None:
                raise CaseError(f"the compiled run has no kernel for the load term "
                                f"{term.name!r} ({kind.__name__}); allowed: run it with "
                                "the reference right-hand side (simulation.method DOP853)")
            if kind not in KINDS:
                raise CaseError(f"the load term {term.name!r} ({kind.__name__}) is not "
                                "registered in moorsim.system.terms.KINDS: the compiled "
                                "run would leave it out")
            if kind in data:
                raise CaseError(f"two load terms of one kind ({kind.__name__}): the "
                                "compiled run takes one of each")
            data[kind] = term.data(pv)
        core = Core(f64(self.minv, 2), i64(self.free), float(pv["current_speed"]),
                    float(pv["current_direction"]), np.zeros(6))
        return (core, *(data[k] if k in data else k.empty() for k in KINDS))

    def data_of(self, kind: type, pv):
        """The compiled data of the term of class ``kind`` (its empty data when the
        case has none)."""
        term = self.find(kind)
        return kind.empty() if term is None else term.data(pv)

    def stepper(self, pv, reference):
        """A compiled RK4 sweep ``step(t0, y0, h, n, memory=None) -> states (n, m)``;
        the steps after one the kernels cannot take (a line not solved) are taken by
        ``reference(t, y)`` (or ``reference(t, y, mu)`` with a convolution ``memory``)
        by :func:`moorsim.numerics.memory.rk4`; a non-finite state ends the sweep (NaN
        after). Raises :class:`CaseError` for a term that cannot be compiled."""
        from . import KINDS
        from .compiled import module

        model = list(self.model(pv))
        sweep = module().sweep
        pairs = [(t, 1 + KINDS.index(type(t))) for t in self.terms]

        def step(t0: float, y0: np.ndarray, h: float, n: int, memory=None) -> np.ndarray:
            y = np.array(y0, float)
            for term, k in pairs:
                model[k] = term.before_sweep(model[k], memory, int(n))
                term.to_kernel(y, model[k])
            out = np.empty((int(n), y.size))
            done = sweep(float(t0), y, float(h), int(n), tuple(model), out)
            for term, k in pairs:
                term.from_kernel(out[:done], model[k])
                term.after_sweep(model[k], memory)
            return _finish_sweep(out, done, y0, t0, h, reference, memory)

        return step


def _finish_sweep(out: np.ndarray, done: int, y0: np.ndarray, t0: float, h: float,
                  reference, memory) -> np.ndarray:
    """The steps after ``done`` by the Python RK4 (or NaN after a non-finite state)."""
    from ...numerics.memory import rk4

    n = out.shape[0]
    if done == n:
        return out
    start = out[done - 1] if done else np.asarray(y0, float)
    if not np.all(np.isfinite(start)):
        out[done:] = np.nan
        return out
    out[done:] = rk4(reference, t0 + done * h, start, h, n - done, memory)
    return out
