"""Multi-segment lines: segments of different types joined at connectors (clump weights,
buoys), solved quasi-statically in the vertical plane through the anchor and fairlead.

Unknowns are the connector positions (horizontal distance from the anchor along the plane,
height); each segment is an exact elastic catenary (:func:`moorsim.catenary`) between its
end points, with the seabed below its lower end (friction at the seabed). The net weight
of a connector is ``(m - rho V) g`` (negative for a buoy). Newton with a finite-difference
Jacobian and a line search, compiled (:mod:`moorsim.lines.multiseg_kernel`); a connector
that would sink below the seabed rests on it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import CaseError, ConvergenceError
from ..physics.catenary import catenary
from . import multiseg_kernel as kernel


@dataclass(frozen=True)
class MultiSegmentResult:
    """Solved line: fairlead HF, VF and anchor HA, VA [N], connector positions (s, z)
    [m] in the plane (s from the anchor horizontally, z earth), per-segment catenaries,
    the fairlead stiffness d(HF, VF)/d(xf, zf) [N/m], which connectors rest on the seabed."""

    HF: float
    VF: float
    HA: float
    VA: float
    nodes: np.ndarray
    segments: list
    stiffness: np.ndarray
    grounded: np.ndarray

    @property
    def LBot(self) -> float:
        """Total length on the seabed [m]."""
        return float(sum(float(s.LBot) for s in self.segments))


def _segment_forces(p: _Problem, u: np.ndarray) -> list:
    """End forces of every segment at connector positions ``u`` (2 n): one vectorised
    :func:`catenary` call for all segments, as (result of segment k, sign of its span)."""
    pts = np.array([p.ends[0], *map(tuple, u.reshape(-1, 2)), p.ends[1]], float)
    dx = np.diff(pts[:, 0])
    h = pts[:-1, 1] + p.depth
    cb = np.where(h <= 1e-9, p.friction, -h)
    res = catenary(np.abs(dx), np.diff(pts[:, 1]), p.lengths, p.ea, p.w, cb)
    sign = np.where(dx >= 0, 1.0, -1.0)
    return [(_Segment(res, k), float(sign[k])) for k in range(dx.size)]


class _Segment:
    """One segment's view of a vectorised :class:`CatenaryResult` (HF, VF, HA, VA, LBot
    [N, m], profile code); ``result`` the full result, ``index`` the segment."""

    __slots__ = ("HF", "HA", "LBot", "VA", "VF", "index", "profile", "result")

    def __init__(self, result, k: int):
        self.result, self.index = result, k
        self.HF, self.VF = float(result.HF[k]), float(result.VF[k])
        self.HA, self.VA = float(result.HA[k]), float(result.VA[k])
        self.LBot = float(result.LBot[k])
        self.profile = int(result.profile[k])


class _Problem:
    """A line's arrays: per segment unstretched length [m], EA [N], weight in water
    [N/m]; per connector its net weight [N]; the ends (s, z) [m] and the force scale."""

    def __init__(self, segs, conns, depth, friction, rho, g, xf, z_anchor, z_fair):
        self.lengths = np.array([s.length for s in segs], float)
        self.ea = np.array([s.line_type.ea for s in segs], float)
        self.w = np.array([s.line_type.weight_in_water(rho, g) for s in segs], float)
        self.weights = np.array([c.net_weight(rho, g) for c in conns], float)
        self.depth, self.friction = depth, friction
        self.ends = ((0.0, z_anchor), (xf, z_fair))
        self.scale = max(float(np.sum(np.abs(self.w) * self.lengths)), 1.0)


def _initial(p: _Problem, n_nodes: int) -> np.ndarray:
    frac = np.cumsum(p.lengths)[:-1] / np.sum(p.lengths)
    (s0, z0), (s1, z1) = p.ends
    u = np.column_stack([s0 + frac * (s1 - s0), z0 + frac * (z1 - z0)])
    return u.ravel()


def solve_multisegment(segments, connectors, xf: float, z_anchor: float, z_fair: float,
                       depth: float, friction: float = 0.0, rho: float = 1025.0,
                       g: float = 9.80665, guess=None, name: str = "line"
                       ) -> MultiSegmentResult:
    """Solve a line of ``segments`` joined by ``connectors`` from an anchor at height
    ``z_anchor`` to a fairlead ``xf`` away horizontally at height ``z_fair`` [m]
    (compiled: :func:`moorsim.lines.multiseg_kernel.solve`); ``guess``: connector
    positions (n, 2) of a nearby solution to start from (cold again if that fails)."""
    if len(connectors) != len(segments) - 1:
        raise CaseError(f"line {name!r}: {len(segments)} segments need "
                        f"{len(segments) - 1} connectors, got {len(connectors)}")
    p = _Problem(segments, connectors, depth, friction, rho, g, xf, z_anchor, z_fair)
    starts = [] if guess is None else [np.asarray(guess, float).ravel().copy()]
    for u in (*starts, _initial(p, len(connectors))):
        grounded = np.zeros(p.weights.size, bool)
        seg = np.empty((len(segments), 5))
        if _kernel_solve(p, u, grounded, seg) == 0:
            return _result(p, u, grounded)
    raise ConvergenceError(f"line {name!r}: the multi-segment solve did not converge "
                           "(Newton with line search from the straight chord, "
                           "connectors on the seabed held there)")


def _kernel_solve(p: _Problem, u: np.ndarray, grounded: np.ndarray, seg: np.ndarray) -> int:
    """:func:`moorsim.lines.multiseg_kernel.solve` on the problem's arrays."""
    (sa, za), (sb, zb) = p.ends
    return kernel.solve(u, np.array([sa, za, sb, zb], float), p.lengths, p.ea, p.w,
                        p.weights, float(p.depth), float(p.friction), float(p.scale),
                        grounded, seg)


def _result(p: _Problem, u: np.ndarray, grounded: np.ndarray) -> MultiSegmentResult:
    """The solved line: the segments' catenaries at the connector positions ``u``."""
    segs = _segment_forces(p, u)
    first, last = segs[0][0], segs[-1][0]
    return MultiSegmentResult(float(last.HF), float(last.VF), float(first.HA),
                              float(first.VA), u.reshape(-1, 2).copy(),
                              [s for s, _ in segs], np.zeros((2, 2)), grounded)


def multisegment_stiffness(segments, connectors, xf, z_anchor, z_fair, depth, friction=0.0,
                           rho=1025.0, g=9.80665, base: MultiSegmentResult | None = None,
                           h: float = 1e-4) -> np.ndarray:
    """Fairlead stiffness d(HF, VF)/d(xf, zf) by central differences of warm-started solves."""
    if base is None:
        base = solve_multisegment(segments, connectors, xf, z_anchor, z_fair, depth, friction,
                                  rho, g)
    k = np.zeros((2, 2))
    for j, (dx, dz) in enumerate(((h, 0.0), (0.0, h))):
        plus = solve_multisegment(segments, connectors, xf + dx, z_anchor, z_fair + dz, depth,
                                  friction, rho, g, guess=base.nodes)
        minus = solve_multisegment(segments, connectors, xf - dx, z_anchor, z_fair - dz,
                                   depth, friction, rho, g, guess=base.nodes)
        k[0, j] = (plus.HF - minus.HF) / (2 * h)
        k[1, j] = (plus.VF - minus.VF) / (2 * h)
    return k
