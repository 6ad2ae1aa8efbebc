"""Build ``kind: turret`` case files into :class:`moorsim.model.moored.MooredCase`: hull
inertia (Clarke added masses by default), the current model, the legs anchored for their
pretension, wind."""

from __future__ import annotations

import math
from typing import Any

from pydantic import ValidationError

from ..conventions import KNOT
from ..errors import CaseError
from ..lines.legs import spread_legs
from ..model.hull import HullInertia
from ..model.monomial import Monomial, parse_key
from ..model.moored import MooredCase
from ..model.vessel import ForceExpansion
from ..physics.added_mass import clarke_added_masses
from ..physics.current_loads import LeiteCurrentModel
from ..physics.current_models import CrossFlowStripModel, DerivativeCurrentModel
from .casefile import _format_error
from .mooring_case import _line_type
from .schema import failures_of
from .turret_schema import TurretCaseSpec


def validate_turret(raw: dict[str, Any], source: str) -> TurretCaseSpec:
    """Validate a raw ``kind: turret`` mapping; one-line :class:`CaseError`."""
    try:
        return TurretCaseSpec.model_validate(raw)
    except ValidationError as err:
        raise CaseError(_format_error(err, source, TurretCaseSpec)) from None


def _vessel(spec: TurretCaseSpec) -> HullInertia:
    h = spec.hull
    a22, a66 = clarke_added_masses(h.length_m, h.beam_m, h.draft_m, h.block_coefficient,
                                   spec.water_density_kgpm3)
    m = h.displacement_kg
    return HullInertia(
        m, m * (h.yaw_gyradius_L * h.length_m) ** 2,
        0.05 * m if h.added_mass_surge_kg is None else h.added_mass_surge_kg,
        a22 if h.added_mass_sway_kg is None else h.added_mass_sway_kg,
        a66 if h.added_inertia_yaw_kgm2 is None else h.added_inertia_yaw_kgm2)


def _current_model(spec: TurretCaseSpec):
    return current_model_of(spec.hull, spec.current_model, spec.water_density_kgpm3)


def current_model_of(h, c, rho: float):
    """The large-drift current model of ``c`` (a :class:`CurrentModelSpec`) for a hull
    ``h`` with ``length_m``, ``beam_m``, ``draft_m``, ``block_coefficient`` in water of
    density ``rho`` [kg/m^3]."""
    if c.model == "crossflow-strip":
        return CrossFlowStripModel(h.length_m, h.beam_m, h.draft_m, h.block_coefficient,
                                   c.wetted_area_m2, c.cross_flow_cy, c.lift, rho)
    if c.model == "derivatives":
        return DerivativeCurrentModel(h.length_m, *(
            ForceExpansion(tuple(Monomial(parse_key(k, f"current_model.{name}.{k}"), float(v))
                                 for k, v in terms.items()))
            for name, terms in (("X", c.X), ("Y", c.Y), ("N", c.N))))
    return LeiteCurrentModel(h.length_m, h.beam_m, h.draft_m, h.block_coefficient,
                             c.wetted_area_m2, c.cross_flow_cy, c.cross_flow_lever_L, rho)


def _current_speed(spec: TurretCaseSpec) -> float:
    c = spec.current
    return c.speed_mps if c.speed_mps is not None else c.speed_kn * KNOT


def _pretension(spec: TurretCaseSpec, model: LeiteCurrentModel, mbl: float) -> float:
    p = spec.legs.pretension
    if p.force_N is not None:
        return p.force_N
    if p.percent_mbl is not None:
        return p.percent_mbl / 100.0 * mbl
    speed = _current_speed(spec)
    if speed == 0:
        raise CaseError("legs.pretension.resistance_multiple needs a current speed > 0 "
                        "(the resistance is the head-current surge force)")
    resistance = abs(float(model.loads(-speed, 0.0)[0]))
    return p.resistance_multiple * resistance


def wind_model(w, length_m: float):
    """The wind coefficient model of a wind block (OCIMF 1977 or Blendermann 1994) for a
    hull of ``length_m``; None without one."""
    if w is None:
        return None
    from ..physics import wind_coefficients as wc

    if w.model == "blendermann1994":
        return wc.blendermann_preset(w.preset, w.frontal_area_m2, w.lateral_area_m2,
                                     length_m, w.lever_m)
    return wc.OcimfWindModel(w.model.split("-")[1], w.frontal_area_m2, w.lateral_area_m2,
                             length_m)


def _wind(spec: TurretCaseSpec):
    return wind_model(spec.wind, spec.hull.length_m)


def to_turret(spec: TurretCaseSpec, source: str = "") -> MooredCase:
    """The SI turret case of a validated spec (anchors placed for the pretension; the
    sea state's mean drift from the database named relative to ``source``)."""
    from .turret_waves import slow_drift_of

    legs, t = spec.legs, spec.turret
    line = _line_type("leg", legs.line_type)
    model = _current_model(spec)
    if legs.angles_deg is not None:
        angles = [math.radians(a) for a in legs.angles_deg]
    else:
        angles = [math.radians(legs.first_angle_deg) + 2 * math.pi * i / legs.count
                  for i in range(legs.count)]
    length = legs.length_m or legs.length_over_depth * spec.depth_m
    tx = t.x_m if t.x_m is not None else t.x_L * spec.hull.length_m
    fair_z = -spec.hull.draft_m if t.fairlead_z_m is None else t.fairlead_z_m
    mooring = spread_legs(spec.depth_m, angles, length, line,
                          _pretension(spec, model, line.mbl), tx, t.radius_m, fair_z,
                          spec.water_density_kgpm3, spec.gravity_mps2, t.inertia_kgm2,
                          t.damping_Nmsprad)
    wind = spec.wind
    return MooredCase(spec.name, _vessel(spec), mooring, model, _current_speed(spec),
                      math.radians(spec.current.direction_deg), _wind(spec),
                      0.0 if wind is None else wind.speed_mps,
                      math.radians(180.0 if wind is None else wind.direction_deg),
                      line_drag=legs.drag, description=spec.description, spec=spec,
                      wave_drift=slow_drift_of(spec, source),
                      failures=failures_of(spec.failures))
