"""Build ``kind: mooring`` case files into :class:`moorsim.model.moored.MooredCase`: the
lines (:class:`moorsim.model.lines.MooringSystem`), the hull and its linear damping, the
summed steady load."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from pydantic import ValidationError

from ..errors import CaseError
from ..lines.linetypes import line_type
from ..model.hull import HullInertia
from ..model.lines import Connector, LineType, MooringLine, MooringSystem, Segment, Turret
from ..model.moored import MooredCase
from ..physics.hull_damping import LinearDamping
from .casefile import _format_error
from .mooring_schema import LineTypeSpec, MooringCaseSpec
from .schema import failures_of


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


def _steady(spec: MooringCaseSpec) -> tuple[float, float, float]:
    """The summed steady load (Fx, Fy [N] earth, Mz [N m])."""
    parts = spec.loads if isinstance(spec.loads, list) else [spec.loads]
    if not parts:
        return (0.0, 0.0, 0.0)
    return tuple(float(sum(v)) for v in zip(*(
        (p.force_N * math.cos(math.radians(p.direction_deg)),
         p.force_N * math.sin(math.radians(p.direction_deg)), p.moment_Nm) for p in parts),
        strict=True))


def mooring_lines(depth_m: float, line_types: dict, lines: list, turret=None,
                  rho: float = 1025.0, g: float = 9.80665) -> MooringSystem:
    """The catenary lines of a case (line-type and line specs of
    :mod:`moorsim.io.mooring_schema`) as a :class:`MooringSystem`."""
    types = {k: _line_type(k, v) for k, v in line_types.items()}
    built = tuple(_line(ln, types) for ln in lines)
    t = turret
    tur = None if t is None else Turret((t.x_m, t.y_m), t.locked, t.inertia_kgm2,
                                        t.damping_Nmsprad)
    return MooringSystem(depth_m, built, tur, rho, g)


def to_mooring(spec: MooringCaseSpec) -> MooredCase:
    """The frozen model of a validated mooring case."""
    system = mooring_lines(spec.depth_m, spec.line_types, spec.lines, spec.turret,
                           spec.water_density_kgpm3, spec.gravity_mps2)
    hull = damping = None
    if spec.hull is not None:
        hull = HullInertia(**spec.hull.model_dump())
        damping = LinearDamping(hull.damping_surge_Nspm, hull.damping_sway_Nspm,
                                hull.damping_yaw_Nmsprad)
    return MooredCase(spec.name, hull, system, damping, steady_load=_steady(spec),
                      description=spec.description, spec=spec,
                      hydrostatics=_hydrostatics(spec), failures=failures_of(spec.failures))


def _hydrostatics(spec: MooringCaseSpec):
    """The 6x6 hydrostatic restoring matrix of the case's ``hydrostatics`` block."""
    hs = spec.hydrostatics
    if hs is None:
        return None
    c = np.zeros((6, 6))
    c[2, 2], c[3, 3], c[4, 4] = hs.c33_Npm, hs.c44_Nmprad, hs.c55_Nmprad
    c[2, 4] = c[4, 2] = hs.c35_Nprad
    return c
