"""Load ``kind: mooring`` case files into :class:`moorsim.lines.system.MooringSystem`."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from pydantic import ValidationError

from ..errors import CaseError
from ..lines.linetypes import LineType, line_type
from ..lines.multiseg import Connector, Segment
from ..lines.system import MooringLine, MooringSystem, Turret
from .casefile import _format_error
from .mooring_schema import LineTypeSpec, MooringCaseSpec


@dataclass(frozen=True)
class MooringCase:
    """A validated mooring case: the system and its steady load (Fx, Fy, Mz)."""

    name: str
    system: MooringSystem
    load: tuple[float, float, float]
    spec: MooringCaseSpec


def _line_type(name: str, spec: LineTypeSpec) -> LineType:
    if spec.material == "custom":
        return LineType(name, spec.diameter_m, spec.diameter_m, spec.mass_kgpm, spec.ea_N,
                        spec.mbl_N)
    return line_type(spec.material, spec.diameter_m, spec.grade, name=name)


def _line(ln, types: dict[str, LineType]) -> MooringLine:
    if ln.segments is None:
        return MooringLine(ln.name, types[ln.type], ln.length_m, tuple(ln.anchor_m),
                           tuple(ln.fairlead_m), ln.friction)
    segs = [Segment(types[sg.type], sg.length_m) for sg in ln.segments]
    conns = [Connector(cn.mass_kg, cn.volume_m3) for cn in ln.connectors]
    return MooringLine.multisegment(ln.name, segs, conns, ln.anchor_m, ln.fairlead_m,
                                    ln.friction)


def validate_mooring(raw: dict[str, Any], source: str) -> MooringCaseSpec:
    """Validate a raw ``kind: mooring`` mapping; one-line :class:`CaseError`."""
    try:
        return MooringCaseSpec.model_validate(raw)
    except ValidationError as err:
        raise CaseError(_format_error(err, source, MooringCaseSpec)) from None


def to_mooring(spec: MooringCaseSpec) -> MooringCase:
    """The frozen mooring system of a validated case."""
    types = {k: _line_type(k, v) for k, v in spec.line_types.items()}
    lines = tuple(_line(ln, types) for ln in spec.lines)
    turret = None if spec.turret is None else Turret((spec.turret.x_m, spec.turret.y_m),
                                                     spec.turret.locked)
    system = MooringSystem(spec.depth_m, lines, turret, spec.water_density_kgpm3,
                           spec.gravity_mps2)
    parts = spec.loads if isinstance(spec.loads, list) else [spec.loads]
    load = tuple(float(sum(v)) for v in zip(*(
        (p.force_N * math.cos(math.radians(p.direction_deg)),
         p.force_N * math.sin(math.radians(p.direction_deg)), p.moment_Nm) for p in parts),
        strict=True)) if parts else (0.0, 0.0, 0.0)
    return MooringCase(spec.name, system, load, spec)
