"""A MoorDyn v2 input file from moorsim's own line definitions: the catenary lines
(single or multi-segment, with their connectors) from a fixed anchor to a coupled
fairlead point, and the jetty lines (wire and tail in series, ``n_parallel`` branches as
one line of n times the stiffness and mass) from a fixed bollard to a coupled chock
point. Fenders stay in moorsim.

MoorDyn 2.3's nonlinear stiffness tables cannot be used: its curve reader fills the
tension column with the strain column (2.3.8, ``read_curve``), so a curve file gives
no stiffness. A nonlinear jetty element is therefore linearised at the rest tension:
the MoorDyn element gets the tangent stiffness k = dT/de of the moorsim curve there and
the unstretched length ``l - T0 / k`` (``l`` its stretched length at rest), so that it
carries the same tension at rest and has the same stiffness about it (exact for a
linear element).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model.line_dynamics import LineDynamics
from ..model.lines import MooringSystem, Segment
from ..model.shore import ShoreMooring
from ..physics.shore import branch_tension, curve_tension

#: MoorDyn's tangential added-mass coefficient (moorsim's line types have none): 0.5 as
#: in MoorDyn's examples; with 0, MoorDyn 2.3.8's initial-condition relaxation of the
#: IEA semi's chains stops after 3 s, 18 % short of the catenary's vertical load
CA_AXIAL = 0.5
HEAD = "--------------------- MoorDyn Input File ------------------------------------"


@dataclass(frozen=True)
class MoorDynInput:
    """The input file ``text``; ``points`` (nc, 3) the coupled points in body axes [m]
    in MoorDyn's order of coupled DOFs; ``catenary_point`` and ``jetty_point`` the index
    of each catenary (mooring order) and jetty line's coupled point; ``notes`` what was
    linearised (one line each)."""

    text: str
    points: np.ndarray
    catenary_point: tuple[int, ...]
    jetty_point: tuple[int, ...]
    notes: tuple[str, ...]


class _Builder:
    """The sections of the file, filled line by line."""

    def __init__(self) -> None:
        self.types: list[str] = []
        self.points: list[str] = []
        self.lines: list[str] = []
        self.coupled: list[tuple[float, float, float]] = []

    def point(self, kind: str, xyz, mass: float = 0.0, volume: float = 0.0) -> int:
        """A point (its MoorDyn ID returned): a connector's mass [kg] and volume [m^3],
        no drag area or added mass (moorsim's connectors have none)."""
        pid = len(self.points) + 1
        x, y, z = (float(v) for v in xyz)
        self.points.append(f"{pid}  {kind}  {x!r}  {y!r}  {z!r}  {float(mass)!r}  "
                           f"{float(volume)!r}  0  0")
        if kind == "Coupled":
            self.coupled.append((x, y, z))
        return pid

    def line_type(self, name: str, diameter: float, mass: float, ea: float, zeta: float,
                  cd: float, ca: float, cd_ax: float) -> str:
        d, m, k, ba, c1, c2, c3 = (float(v) for v in (diameter, mass, ea, -zeta, cd, ca,
                                                         cd_ax))
        self.types.append(f"{name}  {d!r}  {m!r}  {k!r}  {ba!r}  0.0  {c1!r}  {c2!r}  "
                          f"{c3!r}  {CA_AXIAL!r}")
        return name

    def line(self, type_name: str, a: int, b: int, length: float, n: int) -> None:
        self.lines.append(f"{len(self.lines) + 1}  {type_name}  {a}  {b}  "
                          f"{float(length)!r}  {int(n)}  -")


def moordyn_input(mooring: MooringSystem | None, shore: ShoreMooring | None,
                  settings: LineDynamics, depth_m: float, rho: float, g: float
                  ) -> MoorDynInput:
    """The MoorDyn v2 input of the catenary lines ``mooring`` and the jetty lines of
    ``shore`` (either may be None) in water ``depth_m`` [m] of density ``rho``
    [kg/m^3], gravity ``g`` [m/s^2]; coupled points at the fairleads and chocks at rest
    (body axes = earth at rest)."""
    b = _Builder()
    cat = tuple(_catenary(b, ln, settings) for ln in (mooring.lines if mooring else ()))
    notes: list[str] = []
    jet = tuple(_jetty(b, k, ln, shore, settings, notes)
                for k, ln in enumerate(shore.lines if shore else ()))
    text = "\n".join([
        HEAD, "moorsim vessel lines (written by moorsim.lines.moordyn_input)",
        "----------------------- LINE TYPES ------------------------------------------",
        "TypeName  Diam  Mass/m  EA  BA/-zeta  EI  Cd  Ca  CdAx  CaAx",
        "(name)  (m)  (kg/m)  (N)  (N-s/-)  (N-m^2)  (-)  (-)  (-)  (-)", *b.types,
        "---------------------- POINTS --------------------------------",
        "ID  Attachment  X  Y  Z  M  V  CdA  CA",
        "(#)  (-)  (m)  (m)  (m)  (kg)  (m^3)  (m^2)  (-)", *b.points,
        "---------------------- LINES --------------------------------------",
        "ID  LineType  AttachA  AttachB  UnstrLen  NumSegs  Outputs",
        "(#)  (name)  (#)  (#)  (m)  (-)  (-)", *b.lines,
        "---------------------- OPTIONS -----------------------------------------",
        f"{depth_m!r}  WtrDpth", f"{rho!r}  rhoW", f"{g!r}  g",
        f"{settings.time_step_s!r}  dtM", f"{settings.ic_time_s!r}  TmaxIC",
        "------------------------- need this line -------------------------------", ""])
    return MoorDynInput(text, np.array(b.coupled, float).reshape(-1, 3), cat, jet,
                        tuple(notes))


def _catenary(b: _Builder, ln, s: LineDynamics) -> int:
    """One catenary line: anchor, connectors (free points), coupled fairlead; returns
    the fairlead's index among the coupled points."""
    segs = ln.segments or (Segment(ln.line_type, ln.length),)
    prev = b.point("Fixed", ln.anchor)
    anchor, fair = np.asarray(ln.anchor, float), np.asarray(ln.fairlead, float)
    along = np.cumsum([seg.length for seg in segs]) / sum(seg.length for seg in segs)
    for k, seg in enumerate(segs):
        lt = seg.line_type
        name = b.line_type(f"c{len(b.types) + 1}", lt.d_vol, lt.mass_per_m, lt.ea,
                           s.damping_ratio, lt.cd_normal, lt.ca_normal, lt.cd_axial)
        if k < len(segs) - 1:
            c = ln.connectors[k]
            nxt = b.point("Free", anchor + along[k] * (fair - anchor), c.mass_kg,
                          c.volume_m3)  # a first guess: on the chord
        else:
            nxt = b.point("Coupled", ln.fairlead)
        b.line(name, prev, nxt, seg.length, s.segments)
        prev = nxt
    return len(b.coupled) - 1


def _jetty(b: _Builder, k: int, ln, shore: ShoreMooring, s: LineDynamics,
           notes: list[str]) -> int:
    """One jetty line: bollard (fixed), wire, junction (free), tail, chock (coupled),
    each element linearised at the rest tension; returns the chock's coupled index."""
    a = shore.arrays()
    chock, bollard = np.asarray(ln.chock_m, float), np.asarray(ln.bollard_m, float)
    dist = float(np.linalg.norm(bollard - chock))
    e = dist - ln.length_m
    t0, e_w = branch_tension(a, a["wire"][k], a["tail"][k], e) if e > 0 else (0.0, 0.0)
    n = float(ln.n_parallel)
    elements = [(a["wire"][k], ln.length_m - ln.tail_length_m, e_w, "wire")]
    if ln.tail is not None:
        elements.append((a["tail"][k], ln.tail_length_m, e - e_w if e > 0 else 0.0,
                         "tail"))
    prev = b.point("Fixed", bollard)
    for i, (curve, length, elong, what) in enumerate(elements):
        kt = _tangent(a, curve, max(elong, 0.0), length)
        l_md = length + max(elong, 0.0) - t0 / kt
        notes.append(f"jetty line {ln.name!r} {what}: EA {kt * l_md:.4g} N per branch "
                     f"(tangent at the rest tension {t0:.4g} N), unstretched length "
                     f"{l_md:.6g} m (moorsim {length:.6g} m)")
        name = b.line_type(f"j{k + 1}{what[0]}", s.jetty_diameter_m * np.sqrt(n),
                           s.jetty_mass_kgpm * n, n * kt * l_md, s.damping_ratio,
                           0.0, 0.0, 0.0)
        last = i == len(elements) - 1
        nxt = b.point("Coupled", chock) if last else b.point(
            "Free", bollard + (chock - bollard) * (length / ln.length_m))
        b.line(name, prev, nxt, l_md, s.jetty_segments)
        prev = nxt
    return len(b.coupled) - 1


def _tangent(a: dict, curve: int, elong: float, length: float) -> float:
    """dT/de [N/m] of bank curve ``curve`` at elongation ``elong`` [m] of an element of
    unstretched ``length`` [m] (central difference, one-sided at slack)."""
    h = 1e-6 * length
    args = (a["ckind"], a["cx"], a["ct"], a["cn"], a["cc"])
    lo = max(elong - h, 0.0)
    return (curve_tension(elong + h, int(curve), *args)
            - curve_tension(lo, int(curve), *args)) / (elong + h - lo)
