"""Switch events: a terminal event after which a simulation goes on with another System.

An event function ``g(t, y)`` (as in :func:`moorsim.numerics.integrate.integrate`) with a
``switch`` attribute is terminal; when it fires, :func:`moorsim.analysis.simulate.run`
calls ``switch(t, y)`` -> ``(system, record)`` and continues from the event state with the
new system (same state vector layout), recording the event. ``at_s`` [s] (not None) marks
an event at a known time: the run is split there exactly rather than searched for a sign
change. A component failure is such an event: a line that breaks at a time, or when its
tension first reaches a limit (its MBL or a given tension); the switched system no longer
has the line. Components are named, so any System with named parts (catenary lines, jetty
lines, fenders) builds its failures with :func:`failure_events`.
"""

from __future__ import annotations

import copy
from collections.abc import Callable, Iterable
from typing import Any

import numpy as np

from ..model.case import Failure

#: ``switch(t, y)`` -> the new system and what happened (``reason`` and the component)
Switch = Callable[[float, np.ndarray], tuple[Any, dict]]


def switch_event(name: str, g: Callable[[float, np.ndarray], float], switch: Switch,
                 at_s: float | None = None) -> Callable[[float, np.ndarray], float]:
    """Mark ``g`` as a terminal switch event called ``name`` (its ``event_kind``)."""
    g.__name__ = name
    g.terminal = True
    g.switch = switch
    g.at_s = at_s
    return g


def failure_events(failures: Iterable[Failure], broken: Iterable[str],
                   tension: Callable[[str, np.ndarray], float],
                   mbl: Callable[[str], float],
                   without: Callable[[str], Any]) -> list:
    """Switch events ``break_<component>`` of the failures of components not yet
    ``broken``: ``tension(name, y)`` [N] at state ``y``, ``mbl(name)`` [N], and
    ``without(name)`` the system with the component removed."""
    gone = set(broken)
    return [_failure_event(f, tension, mbl, without) for f in failures
            if f.component not in gone]


def _failure_event(f: Failure, tension, mbl, without):
    name = f.component
    if f.at_s is not None:
        at = float(f.at_s)

        def at_time(t, y):
            return float(t) - at

        def switch(t, y):
            return without(name), {"component": name, "reason": f"at {at:g} s"}

        return switch_event(f"break_{name}", at_time, switch, at)
    limit = float(mbl(name)) if f.mbl else float(f.tension_N)
    what = f"MBL {limit:.4g} N" if f.mbl else f"the limit {limit:.4g} N"

    def overload(t, y):
        return 1.0 - tension(name, y) / limit

    def switch_tension(t, y):
        reason = f"tension {tension(name, y):.6g} N reached {what}"
        return without(name), {"component": name, "reason": reason}

    return switch_event(f"break_{name}", overload, switch_tension)


def over_all(names_all: tuple[str, ...], names_now, values: np.ndarray) -> np.ndarray:
    """``values`` (n_now, ...) of the intact components ``names_now`` spread over every
    component ``names_all`` (n_all, ...), 0 for the broken ones (a broken line carries no
    load)."""
    values = np.asarray(values, float)
    out = np.zeros((len(names_all),) + values.shape[1:])
    out[[names_all.index(str(n)) for n in names_now]] = values
    return out


def broken_copy(system: Any, name: str) -> Any:
    """A shallow copy of ``system`` with ``name`` added to its ``_broken`` components and
    no memo of the intact system's Jacobians; the caller then removes the part."""
    new = copy.copy(system)
    new.__dict__.pop("_jacobians", None)
    new._broken = (*getattr(system, "_broken", ()), name)
    return new
