"""Point function of the same-seed sweep test, importable by Dask workers: a digest of
the simulated record instead of the sweep's summary fields."""

from __future__ import annotations

import hashlib
import os

import numpy as np

T_END_S = 60.0
CHANNELS = ("time", "x", "y", "z", "roll", "pitch", "psi", "u", "w", "q", "wave_elevation")


def digest(ds) -> str:
    """SHA-256 of the record's bytes (float64, in order)."""
    h = hashlib.sha256()
    for name in CHANNELS:
        h.update(np.ascontiguousarray(ds[name].values, dtype=np.float64).tobytes())
    return h.hexdigest()


def record_digest(system, values: dict, analysis: str) -> dict:
    """A sweep point: simulate ``T_END_S`` with ``values`` set; the digest as message."""
    from moorsim.analysis.simulate import simulate

    ds = simulate(system.with_params(values), t_end_s=T_END_S)
    return {"status": "ok", "message": digest(ds), "pid": os.getpid()}
