"""Point functions for the sweep tests, importable by Dask workers (PYTHONPATH)."""

from __future__ import annotations

import os
from pathlib import Path

from moorsim.analysis.sweep import run_point


def die_once(case, overrides, analysis):
    """Kill the worker process the first time it meets the marked point."""
    marker = Path(os.environ["MOORSIM_TEST_MARKER"])
    if overrides[-1].endswith("=1.5") and not marker.exists():
        marker.write_text("killed")
        os._exit(1)
    return run_point(case, overrides, analysis)
