"""Multi-segment lines: segments of different types joined at connectors (clump weights,
buoys), solved quasi-statically in the vertical plane through the anchor and fairlead.

Unknowns are the connector positions (horizontal distance from the anchor along the plane,
height); each segment is an exact elastic catenary (:func:`moorsim.catenary`) between its
end points, with the seabed below its lower end (friction at the seabed). The net weight
of a connector is ``(m - rho V) g`` (negative for a buoy). Newton with a finite-difference
Jacobian and a line search; a connector that would sink below the seabed rests on it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import CaseError, ConvergenceError
from ..physics.catenary import catenary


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


def _segment_forces(types, lengths, pts, depth, friction, rho, g):
    """End forces of every segment between consecutive points (s, z)."""
    out = []
    for k, (lt, L) in enumerate(zip(types, lengths, strict=True)):
        (sa, za), (sb, zb) = pts[k], pts[k + 1]
        h = za + depth
        cb = friction if h <= 1e-9 else -h
        dx = sb - sa
        res = catenary(abs(dx), zb - za, L, lt.ea, lt.weight_in_water(rho, g), cb)
        out.append((res, 1.0 if dx >= 0 else -1.0))
    return out


class _Problem:
    def __init__(self, segs, conns, depth, friction, rho, g, xf, z_anchor, z_fair):
        self.types = [s.line_type for s in segs]
        self.lengths = [s.length for s in segs]
        self.weights = np.array([c.net_weight(rho, g) for c in conns])
        self.depth, self.friction, self.rho, self.g = depth, friction, rho, g
        self.ends = ((0.0, z_anchor), (xf, z_fair))
        self.scale = max(sum(abs(t.weight_in_water(rho, g)) * L for t, L in
                             zip(self.types, self.lengths, strict=True)), 1.0)

    def points(self, u):
        nodes = u.reshape(-1, 2)
        return [self.ends[0], *map(tuple, nodes), self.ends[1]]

    def residual(self, u, grounded):
        pts = self.points(u)
        segs = _segment_forces(self.types, self.lengths, pts, self.depth, self.friction,
                               self.rho, self.g)
        r = np.zeros((len(pts) - 2, 2))
        for j in range(len(pts) - 2):
            below, sgn_b = segs[j]
            above, sgn_a = segs[j + 1]
            r[j, 0] = -float(below.HF) * sgn_b + float(above.HA) * sgn_a
            r[j, 1] = -float(below.VF) + float(above.VA) - self.weights[j]
        r[grounded, 1] = 0.0  # the seabed carries the vertical balance
        return r.ravel() / self.scale, segs


def _initial(p: _Problem, n_nodes: int) -> np.ndarray:
    total = sum(p.lengths)
    frac = np.cumsum(p.lengths)[:-1] / total
    (s0, z0), (s1, z1) = p.ends
    u = np.column_stack([s0 + frac * (s1 - s0), z0 + frac * (z1 - z0)])
    return u.ravel()


def _newton(p: _Problem, u, grounded, tol=1e-12, max_iter=80):
    r, _ = p.residual(u, grounded)
    for _ in range(max_iter):
        if np.max(np.abs(r)) <= tol:
            return u, True
        n = u.size
        jac = np.empty((n, n))
        h = 1e-7 * max(p.ends[1][0], 1.0)
        for k in range(n):
            du = np.zeros(n)
            du[k] = h
            if k % 2 == 1 and u[k] - h < -p.depth:  # at the seabed: difference upwards
                jac[:, k] = (p.residual(u + du, grounded)[0] - r) / h
            else:
                jac[:, k] = (p.residual(u + du, grounded)[0]
                             - p.residual(u - du, grounded)[0]) / (2 * h)
        for j in np.flatnonzero(grounded):  # a grounded node keeps z at the seabed
            jac[2 * j + 1, :] = 0.0
            jac[2 * j + 1, 2 * j + 1] = 1.0
        step = np.linalg.lstsq(jac, -r, rcond=1e-14)[0]
        lam, norm = 1.0, np.max(np.abs(r))
        while lam > 1e-6:
            trial = u + lam * step
            trial_z = trial.reshape(-1, 2)[:, 1]
            trial.reshape(-1, 2)[:, 1] = np.maximum(trial_z, -p.depth)
            try:
                rt, _ = p.residual(trial, grounded)
            except CaseError:  # a trial point outside the physical domain
                lam *= 0.5
                continue
            if np.max(np.abs(rt)) < norm:
                u, r = trial, rt
                break
            lam *= 0.5
        else:
            return u, np.max(np.abs(r)) <= 1e3 * tol
    return u, np.max(np.abs(r)) <= 1e3 * tol


def solve_multisegment(segments, connectors, xf: float, z_anchor: float, z_fair: float,
                       depth: float, friction: float = 0.0, rho: float = 1025.0,
                       g: float = 9.80665, guess=None, name: str = "line"
                       ) -> MultiSegmentResult:
    """Solve a line of ``segments`` joined by ``connectors`` from an anchor at height
    ``z_anchor`` to a fairlead ``xf`` away horizontally at height ``z_fair`` [m]."""
    if len(connectors) != len(segments) - 1:
        raise CaseError(f"line {name!r}: {len(segments)} segments need "
                        f"{len(segments) - 1} connectors, got {len(connectors)}")
    p = _Problem(segments, connectors, depth, friction, rho, g, xf, z_anchor, z_fair)
    n_nodes = len(connectors)
    u = _initial(p, n_nodes) if guess is None else np.asarray(guess, float).ravel()
    grounded = np.zeros(n_nodes, bool)
    for _ in range(2 * n_nodes + 2):  # active set of connectors resting on the seabed
        u, ok = _newton(p, u, grounded)
        z = u.reshape(-1, 2)[:, 1]
        _, segs = p.residual(u, np.zeros(n_nodes, bool))
        reaction = np.array([float(segs[j][0].VF) - float(segs[j + 1][0].VA) + p.weights[j]
                             for j in range(n_nodes)])
        on_seabed = z <= -depth + 1e-9
        new = (on_seabed & (reaction > 0.0)) | (on_seabed & ~ok)
        if ok and np.array_equal(new, grounded):
            break
        if not ok and np.array_equal(new, grounded):
            raise ConvergenceError(f"line {name!r}: the multi-segment solve did not converge "
                                   "(Newton with line search from the straight chord, "
                                   "connectors on the seabed held there)")
        grounded = new
    _, segs = p.residual(u, grounded)
    first, last = segs[0][0], segs[-1][0]
    res = MultiSegmentResult(float(last.HF), float(last.VF), float(first.HA),
                             float(first.VA), u.reshape(-1, 2).copy(), [s for s, _ in segs],
                             np.zeros((2, 2)), grounded)
    return res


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
