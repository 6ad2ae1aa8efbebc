"""A vessel's loads as terms (:mod:`moorsim.system.terms.base`), summed by one list in
both the Python and the compiled path (:mod:`moorsim.system.terms.assembly`).

:data:`KINDS` is the registry the compiled right-hand side is generated from
(:mod:`moorsim.system.terms.compiled`): a new load is a term class in one file, listed
here, and the builder in :func:`moorsim.system.terms.build.vessel_terms` that puts it in a
case's list. A term whose class is not listed makes a compiled run refuse, naming it.
"""

from __future__ import annotations

from .hull import CurrentLoads, Hydrostatics, RigidBody, ViscousDamping, Wind
from .moorings import CatenaryLines, LinearSpring, LineDrag, ShoreLines, SteadyLoad
from .radiation import ConvolutionRadiation, StateSpaceRadiation
from .waves import DriftDamping, WaveDrift, WaveExcitation

#: Every kind of load term, in the order the compiled right-hand side sums them.
KINDS: tuple[type, ...] = (
    StateSpaceRadiation, ConvolutionRadiation, Hydrostatics, ViscousDamping, RigidBody,
    CurrentLoads, Wind, CatenaryLines, LineDrag, LinearSpring, SteadyLoad, ShoreLines,
    WaveExcitation, WaveDrift, DriftDamping,
)

__all__ = ["KINDS"]
