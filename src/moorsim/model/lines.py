"""Frozen models of mooring components (SI): line types, segments and connectors,
lines, the turret, and a vessel's set of lines (:class:`MooringSystem`).

Frames as everywhere in moorsim: earth x, y horizontal, z up (still water level z = 0),
heading psi counter-clockwise. A spread line's fairlead is fixed on the hull (body axes);
a turret sits at ``turret.position`` on the hull and carries its lines' fairleads in its
own frame, rotated by the turret angle ``theta`` (earth), free to turn on its bearing
unless ``turret.locked``: then the turret turns with the hull. Anchors are earth points;
an anchor at the seabed (``z <= -depth``) takes the seabed friction coefficient.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..conventions import G
from ..errors import CaseError


@dataclass(frozen=True)
class LineType:
    """Properties of one line type (SI): ``mass_per_m`` [kg/m] in air, ``ea`` [N],
    ``mbl`` minimum breaking load [N], ``d_vol`` volume-equivalent diameter [m] that sets
    the buoyancy, ``d_nom`` nominal diameter [m]; drag and added-mass coefficients
    (normal, axial) on ``d_vol``."""

    name: str
    d_nom: float
    d_vol: float
    mass_per_m: float
    ea: float
    mbl: float
    cd_normal: float = 1.2
    cd_axial: float = 0.0
    ca_normal: float = 1.0

    def weight_in_water(self, rho: float = 1025.0, g: float = G) -> float:
        """Submerged weight per unit length [N/m] (negative: buoyant)."""
        return (self.mass_per_m - rho * math.pi / 4.0 * self.d_vol**2) * g


@dataclass(frozen=True)
class Segment:
    """One uniform stretch of line: type and unstretched length [m]."""

    line_type: LineType
    length: float


@dataclass(frozen=True)
class Connector:
    """A point between two segments: lumped mass [kg] and displaced volume [m^3]."""

    mass_kg: float = 0.0
    volume_m3: float = 0.0

    def net_weight(self, rho: float, g: float) -> float:
        """Downward force in water [N] (negative: net buoyancy)."""
        return (self.mass_kg - rho * self.volume_m3) * g


@dataclass(frozen=True)
class MooringLine:
    """One line: type, unstretched length [m], earth anchor (x, y, z) [m], fairlead
    (x, y, z) [m] on the hull (body axes) or on the turret (turret axes), seabed friction.

    A multi-segment line gives ``segments`` (anchor to fairlead) and the ``connectors``
    between them; ``line_type`` is then its first segment's type and ``length`` the total.
    """

    name: str
    line_type: LineType
    length: float
    anchor: tuple[float, float, float]
    fairlead: tuple[float, float, float]
    friction: float = 0.0
    segments: tuple[Segment, ...] | None = None
    connectors: tuple[Connector, ...] = ()

    @classmethod
    def multisegment(cls, name, segments, connectors, anchor, fairlead, friction=0.0):
        """A line of several segments joined by connectors (clumps, buoys)."""
        segs = tuple(segments)
        return cls(name, segs[0].line_type, sum(sg.length for sg in segs), tuple(anchor),
                   tuple(fairlead), friction, segs, tuple(connectors))


@dataclass(frozen=True)
class Turret:
    """Turret at body ``position`` (x, y) [m]; free to rotate unless ``locked``; yaw
    inertia of the turret [kg m^2] (needed for dynamics with a free turret) and bearing
    damping tau [N m s/rad] between turret and hull."""

    position: tuple[float, float]
    locked: bool = False
    inertia_kgm2: float | None = None
    damping_Nmsprad: float = 0.0


@dataclass(frozen=True)
class MooringSystem:
    """Lines on one vessel in water of ``depth`` [m], optionally through a turret."""

    depth: float
    lines: tuple[MooringLine, ...]
    turret: Turret | None = None
    rho: float = 1025.0
    g: float = 9.80665
    _arrays: dict = field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self) -> None:
        if not self.depth > 0:
            raise CaseError(f"mooring: depth = {self.depth!r} m must be > 0")
        for ln in self.lines:
            if not ln.length > 0:
                raise CaseError(f"line {ln.name!r}: length = {ln.length!r} m must be > 0")
            if ln.anchor[2] < -self.depth - 1e-9:
                raise CaseError(f"line {ln.name!r}: anchor z = {float(ln.anchor[2])!r} m is below "
                                f"the seabed (depth {self.depth} m)")
        a = self._arrays
        a["anchor"] = np.array([ln.anchor for ln in self.lines], float).reshape(-1, 3)
        a["fair"] = np.array([ln.fairlead for ln in self.lines], float).reshape(-1, 3)
        a["L"] = np.array([ln.length for ln in self.lines])
        a["ea"] = np.array([ln.line_type.ea for ln in self.lines])
        a["w"] = np.array([ln.line_type.weight_in_water(self.rho, self.g) for ln in self.lines])
        a["mbl"] = np.array([ln.line_type.mbl for ln in self.lines])
        height = a["anchor"][:, 2] + self.depth
        a["cb"] = np.where(height <= 1e-9, [ln.friction for ln in self.lines], -height)
        a["names"] = np.array([ln.name for ln in self.lines], dtype=str)
        a["multi"] = np.array([ln.segments is not None for ln in self.lines], bool)
        single = ~a["multi"]
        a["single"] = {k: np.ascontiguousarray(a[k][single]) for k in
                       ("anchor", "fair", "L", "ea", "w", "cb")}  # the compiled kernel's input
        a["mbl"] = np.array([min(sg.line_type.mbl for sg in ln.segments) if ln.segments
                             else ln.line_type.mbl for ln in self.lines], float)
        self._check_reach()

    def _check_reach(self) -> None:
        """A line that cannot reach its fairlead (vessel at the origin, heading 0) even
        stretched to its breaking load is an input error."""
        a = self._arrays
        centre = np.zeros(2) if self.turret is None else np.asarray(self.turret.position)
        fair = a["fair"].copy()
        fair[:, :2] += centre
        chord = np.linalg.norm(fair - a["anchor"], axis=1)
        reach = np.array([sum(sg.length * (1 + sg.line_type.mbl / sg.line_type.ea)
                              for sg in ln.segments) if ln.segments else
                          ln.length * (1 + ln.line_type.mbl / ln.line_type.ea)
                          for ln in self.lines])
        for name, c, r in zip(a["names"], chord, reach, strict=True):
            if c > r:
                raise CaseError(f"line {str(name)!r}: too short: the anchor is {c:.2f} m from its "
                                f"fairlead, but the line reaches only {r:.2f} m stretched to "
                                "its breaking load; lengthen it or move the anchor")

    def without(self, names) -> MooringSystem:
        """The same mooring with the lines named in ``names`` removed (broken lines)."""
        keep = tuple(ln for ln in self.lines if ln.name not in set(names))
        return MooringSystem(self.depth, keep, self.turret, self.rho, self.g)

    @property
    def n_dof(self) -> int:
        """3 (x, y, psi), or 4 with a free turret (theta)."""
        return 4 if self.turret is not None and not self.turret.locked else 3

    def arrays(self) -> dict:
        """Per-line arrays: anchors, fairleads, L, EA, w, MBL, cb, names."""
        return self._arrays
