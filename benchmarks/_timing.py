"""Shared timing helper of the benchmark scripts."""

from __future__ import annotations

import statistics
import time


def median_time(job, repeat: int) -> float:
    """Median wall time [s] of ``repeat`` calls of ``job()``."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        job()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)
