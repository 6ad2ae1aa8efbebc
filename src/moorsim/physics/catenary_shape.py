"""Points along solved catenaries (for plots and reports), in the line's vertical plane.

``s`` runs from the anchor end along the unstretched line; returns horizontal distance
from the anchor and height above it [m], with stretch.
"""

from __future__ import annotations

import numpy as np


def _hanging(H, v0, s, ea, w):
    """Span and rise of a suspended stretch starting with vertical tension v0."""
    if H == 0.0:
        return 0.0 * s, s + (v0 * s + 0.5 * w * s * s) / ea
    a0, a1 = v0 / H, (v0 + w * s) / H
    x = H / w * (np.arcsinh(a1) - np.arcsinh(a0)) + H * s / ea
    z = H / w * (np.sqrt(1 + a1 * a1) - np.sqrt(1 + a0 * a0)) + (v0 * s + 0.5 * w * s * s) / ea
    return x, z


def shape(profile: int, hf: float, vf: float, ha: float, va: float, lbot: float, L: float,
          ea: float, w: float, cb: float = 0.0, xf: float | None = None,
          zf: float | None = None, n: int = 60) -> tuple[np.ndarray, np.ndarray]:
    """(x, z) of ``n`` points from anchor to fairlead for one solved line."""
    s = np.linspace(0.0, L, n)
    if profile in (1, 6):
        if w == 0 or (profile == 6 and hf == 0):
            return 0.0 * s, s / L * (zf if zf is not None else L)
        return _hanging(hf, va, s, ea, w)
    if profile in (2, 3, 4):  # seabed part, then hanging from the touchdown point
        x = np.where(s <= lbot, s, 0.0)
        z = np.zeros_like(s)
        hang = s > lbot
        if hf > 0:
            hx, hz = _hanging(hf, 0.0, s[hang] - lbot, ea, w)
        else:
            hx, hz = 0.0 * s[hang], s[hang] - lbot
        seabed = lbot * (1 + ha / ea) if profile != 4 else (xf or lbot)
        x[hang] = seabed + hx
        z[hang] = hz
        return x, z
    if profile in (5, 10):  # hang down from the anchor, along the seabed, up to the fairlead
        s1 = -va / w
        x, z = np.zeros_like(s), np.zeros_like(s)
        down = s <= s1
        dx, dz = _hanging(hf, 0.0, s1 - s[down], ea, w)
        ha_height = -cb
        x[down], z[down] = -dx + _hanging(hf, 0.0, np.array(s1), ea, w)[0], dz - ha_height
        x0 = _hanging(hf, 0.0, np.array(s1), ea, w)[0]
        flat = (s > s1) & (s <= s1 + lbot)
        x[flat] = x0 + (s[flat] - s1) * (1 + hf / ea)
        z[flat] = -ha_height
        up = s > s1 + lbot
        ux, uz = _hanging(hf, 0.0, s[up] - s1 - lbot, ea, w)
        x[up] = x0 + lbot * (1 + hf / ea) + ux
        z[up] = uz - ha_height
        if profile == 5 and xf is not None:
            x = np.minimum(x, xf)
        return x, z
    t = np.hypot(hf, vf)  # straight
    d = L * (1 + t / ea)
    return s / L * d * (hf / t if t else 1.0), s / L * d * (vf / t if t else 0.0)
