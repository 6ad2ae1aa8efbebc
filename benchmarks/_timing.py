"""Shared helpers of the benchmark scripts: timing, the ``--smoke`` flag, optional peers.

Every script accepts ``--smoke`` (anywhere among its arguments): the same code at a
tiny size, a few seconds, so that ``tests/integration/test_benchmarks_smoke.py`` runs
each one and none rots unseen. Smoke numbers are not measurements.
"""

from __future__ import annotations

import importlib
import statistics
import sys
import time

SMOKE_FLAG = "--smoke"
PEER_MISSING = 3  # exit status of a script whose optional peer is not installed


def median_time(job, repeat: int) -> float:
    """Median wall time [s] of ``repeat`` calls of ``job()``."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        job()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def smoke_args(argv: list[str] | None = None) -> tuple[bool, list[str]]:
    """(whether ``--smoke`` was given, the other arguments) of ``argv`` (default: the
    script's command line without its name)."""
    args = list(sys.argv[1:] if argv is None else argv)
    return SMOKE_FLAG in args, [a for a in args if a != SMOKE_FLAG]


def require_peer(module: str, what: str, install: str):
    """The peer's module, imported; if it is not installed, one line on stderr saying so
    and exit status :data:`PEER_MISSING`."""
    try:
        return importlib.import_module(module)
    except ImportError:
        print(f"peer missing: {what} is not installed: {install}", file=sys.stderr)
        sys.exit(PEER_MISSING)
