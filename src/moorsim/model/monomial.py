"""Monomials of the slow-motion Taylor expansion: keys such as ``"vvr"`` or ``"u|u|"``.

A key is a sequence of factors from ``u``, ``v``, ``r`` (relative surge, sway velocity and
yaw rate), ``d`` (rudder angle) and the moduli ``|u|``, ``|v|``, ``|r|``. The empty key or
``"0"`` is the constant term. Following Abkowitz (and eqs. 54-57 of Bernitsas & Papoulias
1986) a coefficient multiplies its monomial divided by the factorials of the repeated plain
factors: ``Y_vvr`` contributes ``Y_vvr v^2 r / 2!``, ``Y_vvv`` contributes ``Y_vvv v^3 / 3!``.
Modulus factors carry no factorial (``X_u|u|`` contributes ``X_u|u| u |u|``).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from ..errors import CaseError

FACTORS: tuple[str, ...] = ("u", "v", "r", "d", "|u|", "|v|", "|r|")
_TOKEN = re.compile(r"\|[uvr]\||[uvrd]")


@dataclass(frozen=True)
class Monomial:
    """Exponents of (u, v, r, d, |u|, |v|, |r|) and the SI coefficient of one term."""

    powers: tuple[int, int, int, int, int, int, int]
    coefficient: float

    @property
    def factorial(self) -> float:
        """Product of factorials of the plain-factor exponents (the Taylor divisor)."""
        return float(math.prod(math.factorial(k) for k in self.powers[:4]))

    @property
    def n_velocity(self) -> int:
        """Number of linear-velocity factors (u, v and their moduli)."""
        p = self.powers
        return p[0] + p[1] + p[4] + p[5]

    @property
    def n_yaw_rate(self) -> int:
        """Number of yaw-rate factors (r and |r|)."""
        return self.powers[2] + self.powers[6]

    @property
    def key(self) -> str:
        """Canonical key, e.g. ``vvr`` or ``u|u|``."""
        return "".join(f * k for f, k in zip(FACTORS, self.powers, strict=True)) or "0"


def parse_key(key: str, field: str) -> tuple[int, ...]:
    """Exponents of a monomial key; raises :class:`CaseError` naming ``field`` if invalid."""
    text = str(key).strip()
    if text in ("", "0"):
        return (0,) * len(FACTORS)
    tokens = _TOKEN.findall(text)
    if "".join(tokens) != text:
        raise CaseError(
            f"{field}: monomial key {key!r} is not valid; use factors u, v, r, d, |u|, |v|, |r| "
            "(e.g. 'v', 'vvr', 'u|u|') or '0' for the constant term"
        )
    return tuple(tokens.count(f) for f in FACTORS)
