"""System layer: the only place where model objects become arrays."""

from .spm import LineState, SPMSystem, assemble

__all__ = ["LineState", "SPMSystem", "assemble"]
