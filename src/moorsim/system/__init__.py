"""System layer: the only place where model objects become arrays.

Every case kind assembles into a :class:`~moorsim.system.base.System`: the single point
mooring (:class:`SPMSystem`) and a vessel on catenary lines, spread or turret
(:class:`MooredSystem`).
"""

from .base import BaseSystem, Guess, Output, System
from .moored import MooredSystem
from .spm import LineState, SPMSystem, assemble

__all__ = ["BaseSystem", "Guess", "LineState", "MooredSystem", "Output", "SPMSystem",
           "System", "assemble"]
