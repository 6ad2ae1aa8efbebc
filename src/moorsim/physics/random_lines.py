"""Random physical line sets for verification and benchmarks (seeded, reproducible)."""

from __future__ import annotations

import numpy as np


def random_lines(n: int, seed: int = 0) -> dict[str, np.ndarray]:
    """``n`` physical lines: every profile (suspended, touchdown with and without friction,
    slack, taut and stretched up to 2 % strain, buoyant, both ends off the seabed).

    Lengths 10-3000 m, EA 1e6-1e11 N, w -0.5..+3 kN/m (about 15 % buoyant), the chord
    between 2 % and 102 % of the length, fairlead heights from 0 to the whole chord. "Physical"
    means the line's own weight stretches it by at most 5 % (EA >= 20 |w| L), as for any
    real chain, wire or fibre rope.
    """
    rng = np.random.default_rng(seed)
    L = 10.0 ** rng.uniform(1.0, np.log10(3000.0), n)
    ea = 10.0 ** rng.uniform(6.0, 11.0, n)
    w = np.where(rng.random(n) < 0.15, -rng.uniform(1.0, 500.0, n), rng.uniform(1.0, 3000.0, n))
    ea = np.maximum(ea, 20.0 * np.abs(w) * L)
    chord = L * rng.uniform(0.02, 1.0, n)
    taut = rng.random(n) < 0.1
    chord = np.where(taut, L * (1.0 + rng.uniform(0.0, 0.02, n)), chord)
    angle = rng.uniform(0.0, np.pi / 2, n)
    xf, zf = chord * np.cos(angle), chord * np.sin(angle)
    kind = rng.random(n)
    cb = np.where(kind < 0.5, 0.0, np.where(kind < 0.75, rng.uniform(0.05, 1.0, n),
                                             -rng.uniform(0.0, 1.0, n) * L))
    # a buoyant line on the seabed makes no sense: lift its anchor off the seabed
    cb = np.where((w < 0) & (cb >= 0), -rng.uniform(0.0, 1.0, n) * L, cb)
    # with the anchor off the seabed the fairlead may be below it (down to the seabed)
    below = (cb < 0) & (rng.random(n) < 0.3)
    zf = np.where(below, np.maximum(-zf, cb), zf)
    return {"xf": xf, "zf": zf, "length": L, "ea": ea, "w": w, "cb": cb}
