"""A turret case's legs as the catenary lines of a vessel case: the ``--set`` overrides
that put a ``kind: vessel`` case's lines where a ``kind: turret`` case anchors its legs
(fairleads on the hull at the turret: a locked turret), so a 6-DOF run in waves uses the
slow-motion case's mooring (``garzarios1997-fpso-waves``)."""

from __future__ import annotations

import numpy as np

from ..errors import CaseError
from ..model.moored import MooredCase


def leg_points(case: MooredCase) -> tuple[np.ndarray, np.ndarray]:
    """Anchors (n, 3) in earth axes and fairleads (n, 3) in body axes [m] of the turret
    case's legs with the vessel at the origin, heading 0 (fairleads at the turret centre
    plus the turret circle)."""
    ms = case.mooring
    if ms.turret is None:
        raise CaseError(f"case {case.name!r} has no turret")
    a = ms.arrays()
    fair = np.array(a["fair"], float)
    fair[:, :2] += np.asarray(ms.turret.position, float)
    return np.array(a["anchor"], float), fair


def leg_overrides(case: MooredCase) -> list[str]:
    """``mooring.lines.<i>.anchor_m.<k>=...`` and ``fairlead_m`` overrides (one per
    coordinate) for a vessel case with the same number of lines."""
    anchor, fair = leg_points(case)
    out = []
    for i in range(anchor.shape[0]):
        for k in range(3):
            out += [f"mooring.lines.{i}.anchor_m.{k}={float(anchor[i, k])!r}",
                    f"mooring.lines.{i}.fairlead_m.{k}={float(fair[i, k])!r}"]
    return out
