"""Point functions and store readers for the sweep tests, importable by Dask workers
(PYTHONPATH)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import zarr

from moorsim.analysis.sweep import run_point, store_path


def die_once(system, values, analysis):
    """Kill the worker process the first time it meets the marked point."""
    marker = Path(os.environ["MOORSIM_TEST_MARKER"])
    if values.get("current.speed_kn") == 1.5 and not marker.exists():
        marker.write_text("killed")
        os._exit(1)
    return run_point(system, values, analysis)


def done_mask(output: Path) -> np.ndarray:
    """The ``done`` flags (1: complete) of the Zarr store of the sweep at ``output``."""
    return zarr.open_group(store_path(output), mode="r")["done"][...]


def done_chunks(output: Path) -> dict[int, tuple]:
    """The points marked done in the Zarr store of the sweep at ``output``: flat index to
    what is stored for it (every float field and the status), to tell a point that was
    kept from one that was computed again (a rerun writes NaN-free values afresh only
    for the points it computes)."""
    group = zarr.open_group(store_path(output), mode="r")
    done = np.asarray(group["done"][...]).ravel() == 1
    names = [k for k in group.array_keys() if k not in ("done", "message")
             and group[k].ndim == group["done"].ndim]
    values = {k: np.asarray(group[k][...]).ravel() for k in names}
    return {int(i): tuple(str(values[k][i]) for k in sorted(values))
            for i in np.flatnonzero(done)}
