"""A vessel case's list of load terms: the one place a case's loads become terms.

Order: radiation, the hull's loads, the moorings, the waves (the compiled path sums
them in :data:`moorsim.system.terms.KINDS` order; the sum is the same to rounding).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ...hydro.transfer import radiation_state_space
from ...lines.statics6 import mooring_load6
from ...model.floating import VesselCase
from .base import Term
from .hull import CurrentLoads, Hydrostatics, RigidBody, ViscousDamping, Wind
from .moorings import CatenaryLines, LinearSpring, LineDrag, ShoreLines, SteadyLoad
from .radiation import ConvolutionRadiation, StateSpaceRadiation
from .waves import wave_terms


class VesselTerms(NamedTuple):
    """What :func:`vessel_terms` builds: the terms and the excitation table (None in
    calm water) that the equilibria's heading check uses."""

    terms: list[Term]
    table: object | None


def radiation_term(case: VesselCase) -> Term | None:
    """The radiation memory of ``case.radiation``: state space, convolution or none."""
    if case.radiation == "state-space":
        body = case.body
        return StateSpaceRadiation(radiation_state_space(body.database, dofs=body.free))
    if case.radiation == "convolution":
        return ConvolutionRadiation(case.body.database, case.kernel_t_max_s,
                                    case.body.fixed)
    return None


def vessel_terms(case: VesselCase, line_drag: bool = False,
                 trim: np.ndarray | None = None) -> VesselTerms:
    """Every load of ``case`` as a term (``line_drag``: with the lines' drag; ``trim``:
    the ballast of the intact mooring, kept after a line breaks; else computed)."""
    body = case.body
    terms: list[Term] = []
    rad = radiation_term(case)
    if rad is not None:
        terms.append(rad)
    terms += [Hydrostatics(body.hydrostatics),
              ViscousDamping(body.linear_damping, body.quadratic_damping),
              RigidBody(body.mass_kg)]
    if case.hull_loads is not None:
        terms.append(CurrentLoads(case.hull_loads))
    if case.wind_model is not None:
        terms.append(Wind(case.wind_model, case.gusts))
    terms += mooring_terms(case, line_drag)
    steady = SteadyLoad(ballast_trim(case, terms) if trim is None else trim)
    terms.append(steady)
    table, waves = wave_terms(case)
    return VesselTerms(terms + waves, table)


def mooring_terms(case: VesselCase, line_drag: bool = False,
                  names_all: tuple[str, ...] | None = None,
                  mbl_all: np.ndarray | None = None) -> list[Term]:
    """The catenary lines (and their drag), the linear spring, the jetty lines and
    fenders of ``case``."""
    out: list[Term] = []
    ms = case.mooring
    if ms is not None:
        a = ms.arrays()
        out.append(CatenaryLines(ms, tuple(str(n) for n in a["names"]) if names_all is None
                                 else names_all,
                                 a["mbl"].copy() if mbl_all is None else mbl_all))
        if line_drag:
            out.append(LineDrag(ms))
    if np.any(np.asarray(case.mooring_stiffness) != 0.0):
        out.append(LinearSpring(case.mooring_stiffness))
    if case.shore is not None:
        out.append(ShoreLines(case.shore))
    return out


def ballast_trim(case: VesselCase, terms: list[Term]) -> np.ndarray:
    """The ballast (6,) earth [N, N m] that balances the lines' and jetty lines' vertical
    load and roll and pitch moments at rest (``case.trim``), so the body floats at rest
    where the database was computed; zeros without trim."""
    trim = np.zeros(6)
    if not case.trim:
        return trim
    for term in terms:
        if isinstance(term, CatenaryLines):
            trim[2:5] -= mooring_load6(term.mooring, np.zeros(6))[2:5]
        elif isinstance(term, ShoreLines):
            trim[2:5] -= term.earth(np.zeros(12), 0.0, 0.0)[0][2:5]
    return trim
