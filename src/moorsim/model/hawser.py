"""Elastic hawsers between the terminal and the fairlead (frozen, SI)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class PowerLawHawser:
    """Synthetic rope with ``T = Sb p eps^q`` for ``eps > 0``, slack (``T = 0``) otherwise.

    ``eps = (l - lw)/lw`` is the strain of the working length ``lw`` [m]; ``Sb`` [N] the
    breaking strength; ``p``, ``q`` empirical constants (McKenna & Wong 1979).
    """

    working_length_m: float
    breaking_strength_N: float
    p: float
    q: float


@dataclass(frozen=True)
class TabulatedHawser:
    """Load-elongation curve: tension [N] at strain points, monotone cubic in between.

    The first point must be ``(0, 0)``; beyond the last point the curve continues with its
    end slope. ``breaking_strength_N`` is optional and only used for utilisation.
    """

    working_length_m: float
    strain: tuple[float, ...]
    tension_N: tuple[float, ...]
    breaking_strength_N: float | None = None


Hawser = PowerLawHawser | TabulatedHawser
