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

#: method name -> short description (adaptive ones error-controlled by rtol/atol)
METHODS: dict[str, str] = {
    "DOP853": "explicit Runge-Kutta of order 8(5,3), Dormand-Prince (non-stiff)",
    "Radau": "implicit Runge-Kutta Radau IIA of order 5 (stiff)",
    "LSODA": "Adams/BDF with automatic stiffness switching (ODEPACK)",
    "RK45": "explicit Runge-Kutta of order 5(4), Dormand-Prince (non-stiff)",
    "RK4": "classical Runge-Kutta of order 4, fixed step (with the convolution memory "
           "of the radiation force where the system has one)",
    "ABM4": "Adams-Bashforth-Moulton predictor-corrector of order 4, fixed step (PECE, "
            "started by RK4; with the convolution memory where the system has one)",
}
#: methods with a fixed step (given by ``step``), not error-controlled
FIXED = ("RK4", "ABM4")


@dataclass(frozen=True)
class Integration:
    """Outcome of :func:`integrate`: output times [s], states (n_out, n), event times per
    event function, solver status (0 done, 1 stopped by a terminal event, -1 failed),
    solver message, the dense solution (when asked for) and, after a terminal event,
    ``stop`` = (index of the event, time [s], state) where the run stopped (adaptive: at
    the event; fixed step: at the step after the sign change)."""

    t: np.ndarray
    y: np.ndarray
    t_events: list[np.ndarray]
    status: int
    message: str
    dense: object | None = None
    stop: tuple[int, float, np.ndarray] | None = None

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
              events: Sequence[Callable] | None = None, dense: bool = False,
              step: float | None = None, memory=None, stepper=None) -> Integration:
    """Integrate ``dy/dt = rhs(t, y)`` over ``t_span`` [s] from ``y0``.

    ``t_eval``: output times (default: the solver's own steps); ``events``: functions
    ``g(t, y)`` whose zeros are located (a ``terminal`` attribute stops the run). Floating
    point warnings of rejected trial steps are silenced; the caller checks
    :attr:`Integration.finite` and ``status``. A fixed-step method (:data:`FIXED`) takes
    steps of at most ``step`` [s] that land on every output time, locates events between
    steps by linear interpolation, and with ``memory`` (a
    :class:`moorsim.numerics.memory.Memory`, carried from call to call) passes the
    convolution force as ``rhs(t, y, mu)``. ``stepper(t0, y0, h, n)`` -> states (n, m):
    a compiled sweep of the same scheme that replaces the Python one (with ``memory``:
    ``stepper(t0, y0, h, n, memory)``, which carries the history on).
    """
    check_method(method)
    if method in FIXED:
        return _fixed(rhs, t_span, y0, t_eval, events, step, memory, method, stepper)
    with np.errstate(over="ignore", invalid="ignore"):
        sol = solve_ivp(rhs, t_span, np.asarray(y0, float), method=method, t_eval=t_eval,
                        rtol=rtol, atol=atol, events=events, dense_output=dense)
    t_events = list(sol.t_events) if sol.t_events is not None else []
    t = np.asarray(sol.t, float)  # a terminal event before the first of t_eval: scipy
    y = np.asarray(sol.y, float).reshape(len(y0), t.size)  # gives empty lists
    return Integration(t, y.T, t_events, int(sol.status), str(sol.message),
                       sol.sol if dense else None, _adaptive_stop(sol, events))


def _adaptive_stop(sol, events) -> tuple[int, float, np.ndarray] | None:
    """The terminal event that stopped ``solve_ivp`` (the latest event time among the
    terminal ones), its time and state."""
    if sol.status != 1 or not events:
        return None
    last = [(float(te[-1]), i) for i, (e, te) in enumerate(zip(events, sol.t_events,
                                                                strict=True))
            if te.size and getattr(e, "terminal", False)]
    if not last:
        return None
    t, i = max(last)
    return i, t, np.asarray(sol.y_events[i][-1], float)


def _fixed(rhs, t_span, y0, t_eval, events, step, memory, method, stepper=None
           ) -> Integration:
    """A fixed-step scheme over the span: in one sweep of equal steps where the output
    times are equally spaced from the start (a multistep scheme then keeps its history),
    else output interval by output interval; events located between steps."""
    from .memory import abm4, rk4

    scheme = {"RK4": rk4, "ABM4": abm4}[method]
    if stepper is not None:
        def scheme(f, t, y, h, n, mem):  # noqa: ARG001 - the compiled sweep
            return stepper(t, y, h, n) if mem is None else stepper(t, y, h, n, mem)
    if step is None or not step > 0:
        raise CaseError(f"integrator {method}: a step > 0 s is needed (got {step!r})")
    t0, t1 = float(t_span[0]), float(t_span[1])
    outs = np.asarray(t_eval if t_eval is not None else [t1], float)
    gaps = np.diff(np.concatenate([[t0], outs]))
    if outs.size and np.allclose(gaps, gaps[0], rtol=1e-9, atol=0.0):
        per = max(1, int(np.ceil(gaps[0] / step - 1e-9)))
        h = gaps[0] / per
        with np.errstate(over="ignore", invalid="ignore"):
            states = scheme(rhs, t0, y0, h, per * outs.size, memory)
        times = t0 + h * np.arange(1, per * outs.size + 1)
        times[per - 1::per] = outs  # the output times themselves, not t0 + k h rounded
        return _collect(times, states, per, y0, t0, events)
    pieces_t, pieces_y = [], []
    t, y = t0, np.asarray(y0, float)
    for target in outs:
        n = max(1, int(np.ceil((target - t) / step - 1e-9)))
        h = (target - t) / n
        with np.errstate(over="ignore", invalid="ignore"):
            pieces_y.append(scheme(rhs, t, y, h, n, memory))
        pieces_t.append(t + h * np.arange(1, n + 1))
        t, y = target, pieces_y[-1][-1]
    times, states = np.concatenate(pieces_t), np.concatenate(pieces_y)
    keep = np.isin(times, outs)
    return _collect(times, states, None, y0, t0, events, keep)


def _collect(times, states, per, y0, t0, events, keep=None) -> Integration:
    """The output states of a fixed-step sweep (every ``per``-th step, or ``keep``),
    cut at the first terminal event or non-finite state. Events are evaluated at the
    output samples and, where one changes sign between two samples, at every step in
    between (a sign change that reverts between two output samples is not seen)."""
    events = list(events or [])
    hits = [[] for _ in events]
    g_old = [float(e(t0, np.asarray(y0, float))) for e in events]
    mask = np.zeros(times.size, bool)
    if keep is not None:
        mask[keep] = True
    else:
        mask[per - 1::per] = True
    bad = np.flatnonzero(~np.all(np.isfinite(states), axis=1))
    good = bad[0] if bad.size else times.size  # steps before the first non-finite one
    status, message, end = 0, "fixed-step run finished", times.size
    found = _scan_events(events, g_old, hits, times, states, mask, good, t0)
    stop = None
    if found is not None:
        stop_at, which = found
        status, message, end = 1, "a terminal event", stop_at + 1
        mask[stop_at] = True
        stop = (which, float(times[stop_at]), states[stop_at])
    elif bad.size:
        status, message, end = -1, "non-finite state", good + 1
        mask[good] = True
    mask[end:] = False
    return Integration(times[mask], states[mask], [np.array(h_) for h_ in hits], status,
                       message, stop=stop)


def _quiet_samples(events, g_old, times, states, samples) -> int:
    """How many leading samples no event changes sign over, where every event can be
    evaluated on many samples at once (``e.many(t, y)``); ``g_old`` is moved to the last
    of them. 0 when an event cannot."""
    if not all(hasattr(e, "many") for e in events) or samples.size == 0:
        return 0
    g = np.column_stack([e.many(times[samples], states[samples]) for e in events])
    prev = np.vstack([np.asarray(g_old, float)[None, :], g[:-1]])
    change = np.any((np.sign(g) != np.sign(prev)) & (prev != 0.0), axis=1)
    quiet = int(np.argmax(change)) if change.any() else samples.size
    if quiet:
        g_old[:] = list(g[quiet - 1])
    return quiet


def _scan_events(events, g_old, hits, times, states, mask, good, t0
                 ) -> tuple[int, int] | None:
    """Walk the output samples among the first ``good`` steps; refine to the steps of an
    interval over which an event changes sign. Returns the step of a terminal event and
    the index of that event."""
    if not events or good == 0:
        return None
    samples = np.flatnonzero(mask[:good])
    if samples.size == 0 or samples[-1] != good - 1:
        samples = np.append(samples, good - 1)
    prev, t_prev = -1, t0
    skip = _quiet_samples(events, g_old, times, states, samples)
    if skip:  # no sign change before sample ``skip``: start the walk there
        prev, t_prev = samples[skip - 1], times[samples[skip - 1]]
        samples = samples[skip:]
    for k in samples:
        g = [float(e(times[k], states[k])) for e in events]
        if any(np.sign(a) != np.sign(b) and b != 0.0 for a, b in zip(g, g_old,
                                                                       strict=True)):
            for j in range(prev + 1, k + 1):
                which = _events(events, g_old, hits, t_prev, times[j], states[j])
                if which >= 0:
                    return j, which
                t_prev = times[j]
        else:
            g_old[:] = g
        prev, t_prev = k, times[k]
    return None


def _events(events, g_old, hits, ta, tb, yb) -> int:
    """Record sign changes of the event functions over ``[ta, tb]`` (the time by linear
    interpolation); the index of the first terminal one that fired, else -1."""
    stop = -1
    for i, e in enumerate(events):
        g = float(e(tb, yb))
        if np.sign(g) != np.sign(g_old[i]) and g_old[i] != 0.0:
            hits[i].append(ta + (tb - ta) * g_old[i] / (g_old[i] - g))
            if stop < 0 and getattr(e, "terminal", False):
                stop = i
        g_old[i] = g
    return stop
