"""Line types: chain, wire and fibre ropes from nominal diameter, or user-defined.

Formulas (nominal diameter d in metres unless stated):

* Chain, studless / studlink, mass 19.9e3 d^2 / 21.9e3 d^2 kg/m, axial stiffness
  0.854e11 d^2 / 1.01e11 d^2 N, volume-equivalent diameter 1.80 d / 1.89 d (steel,
  7850 kg/m^3): Orcina, OrcaFlex documentation, "Line type wizard: chain".
  Minimum breaking load c_g d_mm^2 (44 - 0.08 d_mm) kN with c_g = 0.0211 (ORQ), 0.0223
  (R3), 0.0249 (R3S), 0.0274 (R4), 0.0304 (R4S), 0.0320 (R5): DNV-OS-E302 (2008), Ch.2
  Sec.2, and API RP 2SK.
* Wire rope, six strand with independent wire core / fibre core, and fibre ropes (nylon,
  polyester, polypropylene): mass, axial stiffness and MBL proportional to d^2 as in
  Orcina's "Line type wizard: wire rope" and "... fibre rope" tables (below); buoyancy
  from the material density (steel 7850, fibre-core wire 6810, nylon 1140, polyester
  1380, polypropylene 910 kg/m^3).

These are preliminary-design values; use the maker's data where available.
"""

from __future__ import annotations

import math

from ..errors import CaseError
from ..model.lines import LineType

CHAIN_GRADES = {"ORQ": 0.0211, "R3": 0.0223, "R3S": 0.0249, "R4": 0.0274, "R4S": 0.0304,
                "R5": 0.0320}

# material: (mass kg/m per d^2, EA N per d^2, MBL N per d^2, material density kg/m^3)
ROPES = {
    "wire": (3989.7, 4.04e10, 6.33358e8, 7850.0),  # six strand, wire core (IWRC)
    "wire_fibre_core": (3610.9, 3.67e10, 5.84175e8, 6810.0),
    "nylon": (647.6, 1.18e8, 1.39357e8, 1140.0),  # wet MBL
    "polyester": (797.8, 1.09e9, 1.70466e8, 1380.0),
    "polypropylene": (452.6, 1.06e9, 1.0599e8, 910.0),
}
CHAINS = {  # mass per d^2, EA per d^2, volume-equivalent diameter ratio
    "chain": (19.9e3, 0.854e11, 1.80),  # studless
    "chain_studlink": (21.9e3, 1.01e11, 1.89),
}


def line_type(material: str, d_nom: float, grade: str = "R4", name: str | None = None
              ) -> LineType:
    """A line type from its material and nominal diameter [m] (see the module sources)."""
    if not d_nom > 0:
        raise CaseError(f"line type {material!r}: nominal diameter {d_nom!r} m must be > 0")
    label = name or f"{material}_{d_nom * 1000:.0f}mm"
    if material in CHAINS:
        m2, ea2, dv = CHAINS[material]
        if grade not in CHAIN_GRADES:
            raise CaseError(f"line type {label!r}: chain grade {grade!r} unknown; allowed: "
                            f"{', '.join(CHAIN_GRADES)}")
        dmm = d_nom * 1000.0
        mbl = CHAIN_GRADES[grade] * dmm**2 * (44.0 - 0.08 * dmm) * 1e3
        return LineType(label, d_nom, dv * d_nom, m2 * d_nom**2, ea2 * d_nom**2, mbl,
                        cd_normal=2.4 / dv, cd_axial=1.15 / dv)
    if material in ROPES:
        m2, ea2, mbl2, rho_m = ROPES[material]
        mass = m2 * d_nom**2
        d_vol = math.sqrt(4.0 * mass / (math.pi * rho_m))
        return LineType(label, d_nom, d_vol, mass, ea2 * d_nom**2, mbl2 * d_nom**2)
    raise CaseError(f"line type material {material!r} unknown; allowed: "
                    f"{', '.join([*CHAINS, *ROPES])} (or give mass, EA and MBL)")
