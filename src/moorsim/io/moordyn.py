"""MoorDyn input files: read line types, points and lines into a moorsim mooring system,
and write a system back (MoorDyn v2 layout; v1 section names are read too).

Mapping: a line from a ``Fixed`` point to a ``Vessel``/``Coupled`` point is one mooring
line; a chain of lines through ``Free`` points (with their mass and volume) is one
multi-segment line with connectors. Water depth, density and gravity come from OPTIONS.
MoorDyn line types carry no breaking load: read lines get MBL = inf unless the type name
is followed by a moorsim comment ``# MBL=<N>``; written files carry that comment.
Bridles (a free point joining more than two lines) are not supported. MoorDyn has no
turret: a turret system is written with its fairleads in hull axes as moored (the
turret centre added), and reads back as a spread mooring.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

from ..errors import CaseError, Unsupported
from ..model.lines import Connector, LineType, MooringLine, MooringSystem, Segment
from .casefile import read_text

SECTION = re.compile(r"^-+\s*(.*?)\s*-*$")
FIXED = {"fixed", "fix", "anchor"}
VESSEL = {"vessel", "coupled", "coupledpinned"}
FREE = {"free", "connect", "con", "point"}


@dataclass(frozen=True)
class _Point:
    id: int
    kind: str
    xyz: tuple[float, float, float]
    mass: float
    volume: float


def _sections(text: str) -> dict[str, list[list[str]]]:
    out: dict[str, list[list[str]]] = {}
    current = None
    for raw in text.splitlines():
        line = raw.strip()
        m = SECTION.match(line)
        if m and line.startswith("---"):
            name = m.group(1).upper()
            current = ("TYPES" if "TYPE" in name or "DICTIONARY" in name else
                       "POINTS" if "POINT" in name or "NODE" in name or "CONNECTION" in name
                       else "LINES" if "LINE" in name else
                       "OPTIONS" if "OPTION" in name else name)
            out.setdefault(current, [])
            continue
        if current and line and not line.upper().startswith("END"):
            body, _, comment = line.partition("#")
            out[current].append(body.split() + (["# " + comment.strip()] if comment else []))
    return out


def _rows(rows: list[list[str]]) -> list[list[str]]:
    """Data rows: skip the header and the units rows (those in parentheses)."""
    data = [r for r in rows if r and not r[0].startswith("(")]
    return data[1:] if data and _is_header(data[0]) else data


def _is_header(row: list[str]) -> bool:
    return not _is_number(row[0]) and not _is_number(row[1] if len(row) > 1 else "")


def _header(rows: list[list[str]]) -> list[str]:
    data = [r for r in rows if r and not r[0].startswith("(")]
    return [h.lower() for h in data[0]] if data and _is_header(data[0]) else []


def _col(header: list[str], names: tuple[str, ...], default: int) -> int:
    for i, h in enumerate(header):
        if h in names:
            return i
    return default


def _is_number(text: str) -> bool:
    try:
        float(text)
        return True
    except ValueError:
        return False


def _options(rows) -> dict[str, float]:
    opts = {}
    for r in rows:
        if len(r) >= 2 and _is_number(r[0]):
            opts[r[1].lower()] = float(r[0])
    return opts


def _line_types(rows, rho: float) -> dict[str, LineType]:
    types = {}
    head = _header(rows)  # v2: ... EI Cd Ca CdAx CaAx; v1: ... Can Cat Cdn Cdt
    icd, ica, icdax = (_col(head, ("cd", "cdn"), 6), _col(head, ("ca", "can"), 7),
                       _col(head, ("cdax", "cdt"), 8))
    for r in _rows(rows):
        mbl = math.inf
        comment = next((c for c in r if c.startswith("#")), "")
        r = [c for c in r if not c.startswith("#")]
        m = re.search(r"MBL=([0-9.eE+-]+)", comment)
        if m:
            mbl = float(m.group(1))
        d, mass, ea = float(r[1]), float(r[2]), float(r[3])
        m = re.search(r"dnom=([0-9.eE+-]+)", comment)
        d_nom = float(m.group(1)) if m else d
        def num(i, default, r=r):
            return float(r[i]) if len(r) > i and _is_number(r[i]) else default

        cd, ca, cdax = num(icd, 1.2), num(ica, 1.0), num(icdax, 0.0)
        types[r[0]] = LineType(r[0], d_nom, d, mass, ea, mbl, cd, cdax, ca)
    return types


def _points(rows) -> dict[int, _Point]:
    pts = {}
    for r in _rows(rows):
        kind = r[1].lower()
        num = [float(v) for v in r[2:7]] + [0.0] * 5
        pts[int(r[0])] = _Point(int(r[0]), kind, (num[0], num[1], num[2]), num[3], num[4])
    return pts


def read_moordyn(path: str | Path) -> MooringSystem:
    """A mooring system from a MoorDyn input file."""
    path = Path(path)
    if not path.is_file():
        raise CaseError(f"MoorDyn file {str(path)!r} not found")
    sec = _sections(read_text(path, "MoorDyn file"))
    for need in ("TYPES", "POINTS", "LINES"):
        if need not in sec:
            raise CaseError(f"MoorDyn file {path.name!r}: no {need} section found")
    opts = _options(sec.get("OPTIONS", []))
    depth = opts.get("wtrdpth", opts.get("depth"))
    if depth is None:
        raise CaseError(f"MoorDyn file {path.name!r}: OPTIONS has no WtrDpth (water depth)")
    rho, g = opts.get("wtrdnsty", opts.get("rhow", 1025.0)), opts.get("g", 9.80665)
    types, pts = _line_types(sec["TYPES"], rho), _points(sec["POINTS"])
    head = _header(sec["LINES"])  # v2: ID LineType AttachA AttachB UnstrLen; v1: ... NodeFair
    ia = _col(head, ("attacha", "nodeanch", "anchid"), 2)
    ib = _col(head, ("attachb", "nodefair", "fairid"), 3)
    il = _col(head, ("unstrlen", "length"), 4)
    raw = [(int(r[0]), r[1], int(r[ia]), int(r[ib]), float(r[il]),  # id type A B L name
            next((c.split("name=", 1)[1].strip() for c in r if c.startswith("#")
                  and "name=" in c), ""))
           for r in _rows(sec["LINES"])]
    for lid, tname, a, b, _, _ in raw:
        if tname not in types:
            raise CaseError(f"MoorDyn file {path.name!r}: line {lid} uses unknown type "
                            f"{tname!r}; types: {', '.join(types)}")
        for p in (a, b):
            if p not in pts:
                raise CaseError(f"MoorDyn file {path.name!r}: line {lid} attaches to "
                                f"point {p}, which is not defined")
    return MooringSystem(depth, tuple(_chains(raw, pts, types, path.name)), rho=rho, g=g)


def _chains(raw, pts, types, fname):
    """Group lines into anchor-to-vessel chains through free points."""
    by_point: dict[int, list] = {}
    for ln in raw:
        for p in (ln[2], ln[3]):
            by_point.setdefault(p, []).append(ln)
    for p, lns in by_point.items():
        if pts[p].kind in FREE and len(lns) != 2:
            raise Unsupported(f"MoorDyn file {fname!r}: free point {p} joins {len(lns)} "
                              "lines (a bridle); moorsim reads chains of lines only")
    out = []
    for start in (p for p in pts.values() if p.kind in FIXED and p.id in by_point):
        seq, conns, here, used = [], [], start.id, set()
        while True:
            nxt = [ln for ln in by_point[here] if ln[0] not in used]
            if not nxt:
                raise CaseError(f"MoorDyn file {fname!r}: the chain from point {start.id} "
                                "ends at a free point")
            ln = nxt[0]
            used.add(ln[0])
            seq.append(Segment(types[ln[1]], ln[4]))
            here = ln[3] if ln[2] == here else ln[2]
            if pts[here].kind in VESSEL:
                break
            if pts[here].kind not in FREE:
                raise Unsupported(f"MoorDyn file {fname!r}: point {here} of kind "
                                  f"{pts[here].kind!r} is not supported (Fixed, Free, Vessel)")
            conns.append(Connector(pts[here].mass, pts[here].volume))
        named = [ln[5] for ln in raw if ln[0] in used and ln[5]]
        name = named[0] if named else f"line{'-'.join(str(i) for i in sorted(used))}"
        anchor, fair = start.xyz, pts[here].xyz
        if len(seq) == 1:
            out.append(MooringLine(name, seq[0].line_type, seq[0].length, anchor, fair))
        else:
            out.append(MooringLine.multisegment(name, seq, conns, anchor, fair))
    return out


def write_moordyn(ms: MooringSystem, path: str | Path, title: str = "moorsim export",
                  segments_per_line: int = 20) -> Path:
    """Write a mooring system as a MoorDyn v2 input file."""
    types: dict[str, LineType] = {}
    for ln in ms.lines:
        for seg in ln.segments or (Segment(ln.line_type, ln.length),):
            types[seg.line_type.name] = seg.line_type
    out = ["--------------------- MoorDyn Input File ------------------------------------",
           f"{title} (written by moorsim)",
           "----------------------- LINE TYPES ------------------------------------------",
           "TypeName  Diam  Mass/m  EA  BA/-zeta  EI  Cd  Ca  CdAx  CaAx",
           "(name)  (m)  (kg/m)  (N)  (N-s/-)  (N-m^2)  (-)  (-)  (-)  (-)"]
    for lt in types.values():
        mbl = f"  # dnom={lt.d_nom!r}" + (f" MBL={lt.mbl!r}" if math.isfinite(lt.mbl) else "")
        out.append(f"{lt.name}  {lt.d_vol!r}  {lt.mass_per_m!r}  {lt.ea!r}  -1.0  0.0  "
                   f"{lt.cd_normal!r}  {lt.ca_normal!r}  {lt.cd_axial!r}  0.5{mbl}")
    out += ["---------------------- POINTS --------------------------------",
            "ID  Attachment  X  Y  Z  M  V  CdA  CA",
            "(#)  (-)  (m)  (m)  (m)  (kg)  (m^3)  (m^2)  (-)"]
    pts, lines, pid, lid = [], [], 0, 0
    for ln in ms.lines:
        pid += 1
        ax, ay, az = ln.anchor
        pts.append(f"{pid}  Fixed  {ax!r}  {ay!r}  {az!r}  0  0  0  0")
        segs = ln.segments or (Segment(ln.line_type, ln.length),)
        prev = pid
        for k, seg in enumerate(segs):
            pid += 1
            if k < len(segs) - 1:
                c = ln.connectors[k]
                pts.append(f"{pid}  Free  0.0  0.0  0.0  {c.mass_kg!r}  {c.volume_m3!r}  0  0")
            else:
                f = list(ln.fairlead)
                if ms.turret is not None:  # MoorDyn has no turret: hull axes, as moored
                    f[0] += ms.turret.position[0]
                    f[1] += ms.turret.position[1]
                pts.append(f"{pid}  Vessel  {f[0]!r}  {f[1]!r}  {f[2]!r}  0  0  0  0")
            lid += 1
            lines.append(f"{lid}  {seg.line_type.name}  {prev}  {pid}  {seg.length!r}  "
                         f"{segments_per_line}  -  # name={ln.name}")
            prev = pid
    out += pts
    out += ["---------------------- LINES --------------------------------------",
            "ID  LineType  AttachA  AttachB  UnstrLen  NumSegs  Outputs",
            "(#)  (name)  (#)  (#)  (m)  (-)  (-)", *lines,
            "---------------------- OPTIONS -----------------------------------------",
            f"{ms.depth!r}  WtrDpth", f"{ms.rho!r}  WtrDnsty", f"{ms.g!r}  g",
            "---------------------- OUTPUTS -----------------------------------------",
            "END", "------------------------- need this line -------------------------------"]
    path = Path(path)
    path.write_text("\n".join(out) + "\n")
    return path
