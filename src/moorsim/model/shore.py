"""Frozen model of a vessel's shore moorings: jetty and quay lines from ship chocks to
shore bollards, and fenders against panels fixed in earth (SI units).

A jetty line is ``n_parallel`` identical branches, each a wire in series with an
optional synthetic tail; every element has a load-elongation curve (:class:`LoadCurve`,
tension of one branch against the element's strain or elongation). A fender pushes a
contact point of the hull (body axes) out of a panel plane fixed in earth (a point on
it and its outward normal, the side the ship lies on). Force laws:
:mod:`moorsim.physics.shore`; the whole model: docs/wave-time-domain.md, "Jetty lines
and fenders".
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

ROLES = ("breast", "spring", "head", "stern")  # OCIMF MEG layout names
CURVE_POLYNOMIAL, CURVE_TABLE = 0, 1


@dataclass(frozen=True)
class LoadCurve:
    """Tension [N] of one element against its strain [-] (``of = "strain"``) or its
    elongation [m] (``"elongation"``): a table ``x`` -> ``tension_N`` (piecewise linear,
    starting at (0, 0), linear beyond its last point) or a polynomial ``sum_k c_k x^k``,
    k = 1.. (``coefficients``, no constant: no jump at slack). Zero below x = 0."""

    x: tuple[float, ...] = ()
    tension_N: tuple[float, ...] = ()
    coefficients: tuple[float, ...] = ()
    of: str = "strain"

    def in_elongation(self, length_m: float) -> tuple[int, np.ndarray, np.ndarray,
                                                      np.ndarray]:
        """(kind, x [m], tension [N], coefficients in elongation [N/m^k]) of the curve of
        an element of unstretched length ``length_m`` [m]."""
        scale = length_m if self.of == "strain" else 1.0
        if self.coefficients:
            c = np.asarray(self.coefficients, float)
            return (CURVE_POLYNOMIAL, np.zeros(0), np.zeros(0),
                    c / scale ** np.arange(1, c.size + 1))
        return (CURVE_TABLE, np.asarray(self.x, float) * scale,
                np.asarray(self.tension_N, float), np.zeros(0))


@dataclass(frozen=True)
class JettyLine:
    """A jetty or quay line: ``chock_m`` (3,) body axes, ``bollard_m`` (3,) earth [m];
    ``n_parallel`` identical branches, each a ``wire`` in series with a ``tail`` (None:
    the wire alone) of unstretched length ``tail_length_m``; ``length_m`` the branch's
    whole unstretched length [m] (wire = length - tail); ``mbl_N`` the breaking load of
    one branch [N]; ``role`` (:data:`ROLES`, informational); ``pretension_N`` the
    line's tension at rest when the length was set from it (None: given)."""

    name: str
    chock_m: tuple[float, float, float]
    bollard_m: tuple[float, float, float]
    length_m: float
    wire: LoadCurve
    mbl_N: float
    n_parallel: int = 1
    tail: LoadCurve | None = None
    tail_length_m: float = 0.0
    role: str = "breast"
    pretension_N: float | None = None


@dataclass(frozen=True)
class Fender:
    """A fender: ``contact_m`` (3,) a point of the hull, body axes; the panel through
    ``panel_point_m`` (3,) earth with unit outward ``normal`` (3,) (towards the ship);
    ``curve`` its load-deflection (``of = "elongation"``: deflection [m] -> force [N]);
    Coulomb ``friction`` [-] regularised over ``slip_velocity_mps`` [m/s]."""

    name: str
    contact_m: tuple[float, float, float]
    panel_point_m: tuple[float, float, float]
    normal: tuple[float, float, float]
    curve: LoadCurve
    friction: float = 0.0
    slip_velocity_mps: float = 0.01


@dataclass(frozen=True)
class ShoreMooring:
    """The jetty lines and fenders of a vessel case."""

    lines: tuple[JettyLine, ...] = ()
    fenders: tuple[Fender, ...] = ()
    _arrays: dict = field(default_factory=dict, init=False, compare=False, repr=False)

    def __post_init__(self) -> None:
        self._arrays.update(shore_arrays(self.lines, self.fenders))

    def arrays(self) -> dict[str, np.ndarray]:
        """The flat arrays of :func:`moorsim.physics.shore.shore_loads` (see
        :func:`shore_arrays`)."""
        return self._arrays


def _bank(curves: list[tuple[int, np.ndarray, np.ndarray, np.ndarray]]) -> dict:
    """Curves stacked, padded: kind (nc,), x, tension (nc, P), points (nc,), coef (nc, D)."""
    nc = len(curves)
    p = max([c[1].size for c in curves] + [1])
    d = max([c[3].size for c in curves] + [1])
    out = {"ckind": np.zeros(nc, np.int64), "cx": np.zeros((nc, p)),
           "ct": np.zeros((nc, p)), "cn": np.zeros(nc, np.int64), "cc": np.zeros((nc, d))}
    for i, (kind, x, t, c) in enumerate(curves):
        out["ckind"][i], out["cn"][i] = kind, x.size
        out["cx"][i, :x.size], out["ct"][i, :t.size], out["cc"][i, :c.size] = x, t, c
    return out


def shore_arrays(lines, fenders) -> dict[str, np.ndarray]:
    """Per line: ``chock`` (nj, 3), ``bollard`` (nj, 3), ``length`` [m], ``n_par``,
    ``wire`` and ``tail`` (curve indices, -1: no tail), ``mbl`` (line MBL: n x branch)
    [N]; per fender: ``contact``, ``panel``, ``normal`` (nf, 3), ``fcurve``, ``mu``,
    ``veps`` [m/s]; the curve bank (:func:`_bank`, elongation [m] -> tension [N])."""
    curves, wire, tail = [], [], []
    for ln in lines:
        wire.append(len(curves))
        curves.append(ln.wire.in_elongation(ln.length_m - ln.tail_length_m))
        if ln.tail is None:
            tail.append(-1)
        else:
            tail.append(len(curves))
            curves.append(ln.tail.in_elongation(ln.tail_length_m))
    fcurve = []
    for fd in fenders:
        fcurve.append(len(curves))
        curves.append(fd.curve.in_elongation(1.0))

    def rows(items, attr):
        return np.array([getattr(i, attr) for i in items], float).reshape(-1, 3)

    return {"chock": rows(lines, "chock_m"), "bollard": rows(lines, "bollard_m"),
            "length": np.array([ln.length_m for ln in lines], float),
            "n_par": np.array([ln.n_parallel for ln in lines], float),
            "wire": np.array(wire, np.int64), "tail": np.array(tail, np.int64),
            "mbl": np.array([ln.n_parallel * ln.mbl_N for ln in lines], float),
            "contact": rows(fenders, "contact_m"), "panel": rows(fenders, "panel_point_m"),
            "normal": rows(fenders, "normal"), "fcurve": np.array(fcurve, np.int64),
            "mu": np.array([f.friction for f in fenders], float),
            "veps": np.array([f.slip_velocity_mps for f in fenders], float),
            **_bank(curves)}
