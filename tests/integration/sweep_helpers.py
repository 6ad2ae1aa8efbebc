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


def done_chunks(output: Path) -> dict[str, int]:
    """The ``done`` chunk files of the sweep at ``output``: relative path to mtime (ns)."""
    root = store_path(output) / "done" / "c"
    return {str(p.relative_to(root)): p.stat().st_mtime_ns
            for p in root.rglob("*") if p.is_file()}
