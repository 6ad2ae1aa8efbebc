"""Mooring loads: catenary legs in 6 DOF (single- and multi-segment lines with buoys and
clumps), their quasi-static drag, the linear spring, the steady load (with the ballast
trim of the lines at rest and a held load such as MoorDyn's lines), and the jetty lines
and fenders with friction.

Each computes its load in earth axes about the reference point and turns it into body
axes by the heading (:func:`moorsim.physics.kinematics.to_body`).
"""

from __future__ import annotations

import hashlib
from typing import NamedTuple

import numba
import numpy as np

from ...lines.drag import line_drag6
from ...lines.drag_kernel import drag6
from ...lines.lines6 import lines6 as _lines6
from ...lines.loads6_kernel import Lines6, guess6, load6
from ...lines.statics6 import fairlead_tensions6, mooring_load6
from ...physics.kinematics import to_body, turn_to_body
from ...physics.shore import (
    GEOMETRY,
    friction_energy,
    geometry,
    shore_loads,
    shore_samples,
)
from ..base import Output
from ..failure import over_all
from .base import Term, f64


def _no_lines() -> Lines6:
    z1, z3, i1 = np.zeros(0), np.zeros((0, 3)), np.zeros(1, np.int64)
    return Lines6(np.zeros(0, np.int64), z3, z3.copy(), z1, z1, z1, z1, z1, z1, z1, z1, z1,
                  i1, z1, z1, z1, i1.copy(), z1, np.zeros(3), np.ones(1), np.ones(1))


_NONE = _no_lines()


def lines6(mooring):
    """The compiled arrays of every line of ``mooring`` (none for None)."""
    if mooring is None:
        return _NONE
    return _lines6(mooring)


# -- catenary lines ---------------------------------------------------------------------
class LinesData(NamedTuple):
    lines: object          # moorsim.lines.loads6_kernel.Lines6
    guess: np.ndarray      # the lines' warm start (reset before every sweep)
    e: np.ndarray          # (6,) scratch: the earth load


@numba.njit(cache=True, inline="always")
def lines_kernel(t, y, dy, d, f) -> int:
    """The lines' 6-DOF load, turned into body axes, added to ``f`` (< 0: a line that
    the kernel cannot solve)."""
    if d.lines.L.size == 0:
        return 1
    code = load6(y[:6], d.lines, d.e, d.guess)
    if code < 0:
        return code
    turn_to_body(d.e, y[5], f)
    return 1


class CatenaryLines(Term):
    """The quasi-static catenary lines (:func:`moorsim.lines.statics6.mooring_load6`;
    multi-segment lines warm-started along a run). ``names_all``, ``mbl_all``: every
    line of the intact mooring (a broken line's tension is reported as 0)."""

    name = "catenary lines"
    kernel = lines_kernel

    def __init__(self, mooring, names_all: tuple[str, ...], mbl_all: np.ndarray) -> None:
        self.mooring = mooring
        self.names_all, self.mbl_all = names_all, np.asarray(mbl_all, float)
        self.warm: dict[int, np.ndarray] = {}  # multi-segment connectors of the last solve

    def earth(self, pos: np.ndarray) -> np.ndarray:
        """The lines' load (6,) [N, N m] in earth axes at the position ``pos``."""
        return mooring_load6(self.mooring, np.asarray(pos[:6], float), self.warm)

    def force(self, t, y, pv, mu):
        return to_body(self.earth(y[:6]), y[5])

    def data(self, pv) -> LinesData:
        d = lines6(self.mooring)
        return LinesData(d, guess6(d), np.zeros(6))

    @classmethod
    def empty(cls) -> LinesData:
        d = lines6(None)
        return LinesData(d, guess6(d), np.zeros(6))

    def before_sweep(self, d, memory, n_steps):
        d.guess[:] = 0.0  # cold at the start of every sweep: a resumed run repeats itself
        return d

    def tensions(self, y: np.ndarray) -> np.ndarray:
        """Fairlead tension (n_lines_now, ...) [N] at the states ``y`` (6 + ..., ...)."""
        names = self.mooring.arrays()["names"]
        return fairlead_tensions6(self.mooring, y[:6].reshape(6, -1)).reshape(
            (len(names),) + y.shape[1:])

    def outputs(self, y, pv) -> dict[str, Output]:
        names = self.mooring.arrays()["names"]
        ten = over_all(self.names_all, names, self.tensions(y))
        util = ten / self.mbl_all.reshape((-1,) + (1,) * (ten.ndim - 1))
        return {"fairlead_tension": Output(ten, "N", "fairlead tension of each line",
                                           "line"),
                "line_utilisation": Output(util, "1", "fairlead tension / MBL of each "
                                                      "line", "line"),
                "tension": Output(ten.max(axis=0), "N", "largest fairlead tension"),
                "utilisation": Output(util.max(axis=0), "1",
                                      "largest fairlead tension / MBL")}


# -- line drag --------------------------------------------------------------------------
class DragData(NamedTuple):
    lines: object          # moorsim.lines.loads6_kernel.Lines6
    e: np.ndarray          # (6,) scratch


@numba.njit(cache=True, inline="always")
def drag_kernel(t, y, dy, d, f) -> int:
    """The lines' drag, turned into body axes, added to ``f``."""
    if d.lines.L.size == 0:
        return 1
    code = drag6(y[:6], y[6:12], d.lines, d.e)
    if code < 0:
        return code
    turn_to_body(d.e, y[5], f)
    return 1


class LineDrag(Term):
    """Quasi-static drag of the catenary lines, each fairlead at its own velocity
    through the water (:func:`moorsim.lines.drag.line_drag6`)."""

    name = "line drag"
    kernel = drag_kernel

    def __init__(self, mooring) -> None:
        self.mooring = mooring

    def force(self, t, y, pv, mu):
        return to_body(line_drag6(self.mooring, y[:6], y[6:12]), y[5])

    def data(self, pv) -> DragData:
        return DragData(lines6(self.mooring), np.zeros(6))

    @classmethod
    def empty(cls) -> DragData:
        return DragData(lines6(None), np.zeros(6))


# -- the linear spring and the steady load ----------------------------------------------
class SpringData(NamedTuple):
    k: np.ndarray          # (6, 6) [N/m ...] about the earth origin
    e: np.ndarray          # (6,) scratch


@numba.njit(cache=True, inline="always")
def spring_kernel(t, y, dy, d, f) -> int:
    """``-K pos`` (earth), turned into body axes, added to ``f``."""
    if d.k.shape[0] == 0:
        return 1
    for a in range(6):
        acc = 0.0
        for b in range(6):
            acc -= d.k[a, b] * y[b]
        d.e[a] = acc
    turn_to_body(d.e, y[5], f)
    return 1


class LinearSpring(Term):
    """A linear mooring spring ``-K pos`` (6, 6) about the earth origin (heave, roll and
    pitch about rest), earth axes."""

    name = "linear spring"
    kernel = spring_kernel

    def __init__(self, k: np.ndarray) -> None:
        self.k = f64(k, 2)

    def force(self, t, y, pv, mu):
        return to_body(-self.k @ y[:6], y[5])

    def data(self, pv) -> SpringData:
        return SpringData(self.k, np.zeros(6))

    @classmethod
    def empty(cls) -> SpringData:
        return SpringData(np.zeros((0, 6)), np.zeros(6))


class SteadyData(NamedTuple):
    load: np.ndarray       # (6,) the steady load and trim, earth axes [N, N m]
    held: np.ndarray       # (6,) a held load (shared with the term: updated in place)
    e: np.ndarray          # (6,) scratch


@numba.njit(cache=True, inline="always")
def steady_kernel(t, y, dy, d, f) -> int:
    """The steady, trim and held loads (earth), turned into body axes, added to ``f``."""
    for a in range(6):
        d.e[a] = d.load[a] + d.held[a]
    turn_to_body(d.e, y[5], f)
    return 1


class SteadyLoad(Term):
    """The steady load (parameters ``steady_fx``, ``steady_fy`` earth [N] and
    ``steady_mz`` [N m]), the ballast ``trim`` (6,) that balances the lines' vertical
    load and roll and pitch moments at rest, and a ``held`` load (6,) set by a coupling
    (:meth:`hold`; MoorDyn's lines), all in earth axes."""

    name = "steady load"
    kernel = steady_kernel

    def __init__(self, trim: np.ndarray) -> None:
        self.trim = f64(trim)
        self.held = np.zeros(6)

    def hold(self, load: np.ndarray) -> None:
        """Set the held load (6,) [N, N m] earth axes, in place (both paths see it)."""
        self.held[:] = load

    def _earth(self, pv) -> np.ndarray:
        out = self.trim.copy()
        out[[0, 1, 5]] += [pv["steady_fx"], pv["steady_fy"], pv["steady_mz"]]
        return out

    def force(self, t, y, pv, mu):
        return to_body(self._earth(pv) + self.held, y[5])

    def data(self, pv) -> SteadyData:
        return SteadyData(self._earth(pv), self.held, np.zeros(6))

    @classmethod
    def empty(cls) -> SteadyData:
        return SteadyData(np.zeros(6), np.zeros(6), np.zeros(6))


# -- jetty lines and fenders ------------------------------------------------------------
class ShoreData(NamedTuple):
    chock: np.ndarray      # (nj, 3) jetty line chocks, body axes [m]
    bollard: np.ndarray    # (nj, 3) their bollards, earth [m]
    length: np.ndarray     # (nj,) unstretched branch length [m]
    n_par: np.ndarray      # (nj,) parallel branches
    wire: np.ndarray       # (nj,) int: the wire's curve in the bank
    tail: np.ndarray       # (nj,) int: the tail's (-1: none)
    contact: np.ndarray    # (nf, 3) fender contact points, body axes [m]
    panel: np.ndarray      # (nf, 3) a point of each panel, earth [m]
    normal: np.ndarray     # (nf, 3) its outward unit normal
    fcurve: np.ndarray     # (nf,) int: the fender's curve
    mu: np.ndarray         # (nf,) friction coefficient
    veps: np.ndarray       # (nf,) friction regularisation velocity [m/s]
    ckind: np.ndarray      # (nc,) int: 0 polynomial, 1 table
    cx: np.ndarray         # (nc, P) table elongation [m]
    ct: np.ndarray         # (nc, P) table tension [N]
    cn: np.ndarray         # (nc,) int: table points
    cc: np.ndarray         # (nc, D) polynomial coefficients [N/m^k]
    current_speed: float   # [m/s]
    current_direction: float  # [rad]
    e: np.ndarray          # (6,) scratch
    scratch: np.ndarray    # (3, max(nj, nf, 1)) tensions, forces, powers


@numba.njit(cache=True, inline="always")
def shore_kernel(t, y, dy, d, f) -> int:
    """Jetty lines and fenders (earth), turned into body axes, added to ``f``."""
    nj, nf = d.length.size, d.fcurve.size
    if nj == 0 and nf == 0:
        return 1
    shore_loads(y, d.current_speed, d.current_direction, d.chock, d.bollard, d.length,
                d.n_par, d.wire, d.tail, d.contact, d.panel, d.normal, d.fcurve, d.mu,
                d.veps, d.ckind, d.cx, d.ct, d.cn, d.cc, d.e, d.scratch[0, :nj],
                d.scratch[1, :nf], d.scratch[2, :nf])
    turn_to_body(d.e, y[5], f)
    return 1


class ShoreLines(Term):
    """Jetty and quay lines and fenders with friction
    (:func:`moorsim.physics.shore.shore_loads`); ``shore`` a
    :class:`moorsim.model.shore.ShoreMooring`; ``names_all``, ``mbl_all``: the intact
    mooring's jetty lines and their MBL [N] (a broken line's tension reported as 0)."""

    name = "jetty lines and fenders"
    kernel = shore_kernel

    def __init__(self, shore, names_all: tuple[str, ...] | None = None,
                 mbl_all: np.ndarray | None = None,
                 roles_all: tuple[str, ...] | None = None) -> None:
        self.shore = shore
        self.geo = geometry(shore.arrays())
        self.names_all = (tuple(ln.name for ln in shore.lines) if names_all is None
                          else names_all)
        self.roles_all = (tuple(ln.role for ln in shore.lines) if roles_all is None
                          else roles_all)
        self.mbl_all = (shore.arrays()["mbl"].copy() if mbl_all is None
                        else np.asarray(mbl_all, float))
        self._last = None  # (key, answer) of the last samples

    def without(self, name: str) -> ShoreLines:
        """The same jetty without line ``name`` (reported over every intact line)."""
        from ...model.shore import ShoreMooring

        sh = self.shore
        return ShoreLines(ShoreMooring(tuple(ln for ln in sh.lines if ln.name != name),
                                       sh.fenders), self.names_all, self.mbl_all,
                          self.roles_all)

    def earth(self, y: np.ndarray, speed: float, direction: float):
        """(load (6,) earth [N, N m], line tensions [N], fender normal forces [N],
        friction power [W]) at state ``y`` in a current ``speed`` [m/s] towards
        ``direction`` [rad]."""
        geo = self.geo
        out = np.empty(6)
        ten, fn, pw = np.empty(geo[2].size), np.empty(geo[9].size), np.empty(geo[9].size)
        shore_loads(np.ascontiguousarray(y[:12], float), float(speed), float(direction),
                    *geo, out, ten, fn, pw)
        return out, ten, fn, pw

    def force(self, t, y, pv, mu):
        return to_body(self.earth(y, pv["current_speed"], pv["current_direction"])[0],
                       y[5])

    def data(self, pv) -> ShoreData:
        return _shore_data(self.geo, pv)

    @classmethod
    def empty(cls) -> ShoreData:
        from ...model.shore import shore_arrays

        return _shore_data(geometry(shore_arrays((), ())),
                           {"current_speed": 0.0, "current_direction": 0.0})

    def samples(self, y: np.ndarray, pv):
        """Jetty line tensions (nj, ...) and fender forces and friction power (nf, ...)
        at the states ``y`` (n, ...) [N, N, W]; the last answer is kept (a run's outputs
        and its friction energy ask for the same record: one pass, not two)."""
        flat = np.ascontiguousarray(y[:12].reshape(12, -1))
        current = (float(pv["current_speed"]), float(pv["current_direction"]))
        key = (hashlib.blake2b(flat.tobytes(), digest_size=16).digest(), current, y.shape)
        if self._last is not None and self._last[0] == key:
            return self._last[1]
        nj, nf = self.geo[2].size, self.geo[9].size
        ten, fn, pw = (np.empty((nj, flat.shape[1])), np.empty((nf, flat.shape[1])),
                       np.empty((nf, flat.shape[1])))
        shore_samples(flat, *current, *self.geo, ten, fn, pw)
        tail = y.shape[1:]
        out = (ten.reshape((nj,) + tail), fn.reshape((nf,) + tail),
               pw.reshape((nf,) + tail))
        self._last = (key, out)
        return out

    def outputs(self, y, pv) -> dict[str, Output]:
        """Each jetty line's tension and utilisation (dim ``jetty_line``; 0 for a broken
        line), each fender's normal force and friction power (dim ``fender``)."""
        ten, fn, pw = self.samples(y, pv)
        out = {}
        if self.names_all:
            ten = over_all(self.names_all, [ln.name for ln in self.shore.lines], ten)
            mbl = self.mbl_all.reshape((-1,) + (1,) * (ten.ndim - 1))
            out.update(jetty_tension=Output(ten, "N", "tension of each jetty line",
                                            "jetty_line"),
                       jetty_utilisation=Output(ten / mbl, "1", "jetty line tension / "
                                                "its MBL (n_parallel x a branch's)",
                                                "jetty_line"))
        if fn.shape[0]:
            out.update(fender_force=Output(fn, "N", "normal force of each fender",
                                           "fender"),
                       fender_friction_power=Output(pw, "W", "power dissipated by each "
                                                    "fender's friction", "fender"))
        return out

    def friction_energy(self, t: np.ndarray, y: np.ndarray, pv) -> dict[str, Output]:
        """The fenders' friction energy along a run [J]: the dissipated power at the
        output samples integrated by trapezoids, in total from the start and since the
        start of the current contact (zero while separated; its value at the end of a
        contact is that impact's energy)."""
        if not self.shore.fenders or len(t) == 0:
            return {}
        _, fn, pw = self.samples(np.asarray(y, float).T, pv)
        total, impact = friction_energy(np.asarray(t, float), pw, fn > 0.0)
        return {"fender_friction_energy": Output(total, "J", "friction energy of each "
                                                 "fender since the start", "fender"),
                "fender_impact_energy": Output(impact, "J", "friction energy of each "
                                               "fender in its current contact", "fender")}


def _shore_data(geo: tuple, pv) -> ShoreData:
    fields = dict(zip(GEOMETRY, geo, strict=True))
    n = max(fields["length"].size, fields["fcurve"].size, 1)
    return ShoreData(**{k: np.ascontiguousarray(v) for k, v in fields.items()},
                     current_speed=float(pv["current_speed"]),
                     current_direction=float(pv["current_direction"]), e=np.zeros(6),
                     scratch=np.zeros((3, n)))
