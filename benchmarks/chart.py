"""The catastrophe set of the turret FPSO (Garza-Rios & Bernitsas 1997, Fig. 3 plane) by
two-parameter continuation of its bifurcation loci against a brute-force grid
classification (equilibria and eigenvalues at every point), in the same run, both
through the bundled case file and the same code the ``moorsim chart`` command runs.

Targets (issue 5): the boundaries agree within one grid spacing; continuation at least
10x faster than the 100 x 100 grid. Also prints the sweep throughput on 1 and 2 Dask
workers for a small grid.

    .venv/bin/python benchmarks/chart.py [n_grid] [pretension_%ABS]

``--smoke``: a small box with the pitchfork locus alone (not warmed), a 4 x 4 grid, a
3 x 3 sweep and Dask workers in this process (threads).
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from _timing import smoke_args

from moorsim import api
from moorsim.analysis.bifurcation_loci import loci as trace_loci
from moorsim.analysis.chart import chart_grid

CASE = "garzarios1997-fpso"
KEYS = ("turret.x_L", "depth_m")
BOX = ((0.30, 0.50), (400.0, 2000.0))
SMOKE_BOX = ((0.34, 0.36), (1200.0, 2000.0))  # the pitchfork locus only


def _segment_distance(q: np.ndarray, pts: np.ndarray) -> float:
    """Distance from q to a polyline (unit-box coordinates)."""
    if len(pts) == 1:
        return float(np.hypot(*(pts[0] - q)))
    d = np.diff(pts, axis=0)
    s = np.clip(np.sum((q - pts[:-1]) * d, axis=1) / np.maximum(np.sum(d * d, axis=1),
                                                                1e-300), 0.0, 1.0)
    return float(np.min(np.hypot(*(pts[:-1] + s[:, None] * d - q).T)))


def agreement(grid, loci, n: int, box=BOX) -> tuple[float, float, int]:
    """Worst distance, in grid spacings, from each label change of the grid (midpoint of
    two neighbouring cells with different regions) to the nearest locus, and from each
    locus point inside the box to the nearest label change; and the number of changes."""
    lo, span = np.array([box[0][0], box[1][0]]), np.array([box[0][1] - box[0][0],
                                                           box[1][1] - box[1][0]])
    curves = [(lc.points - lo) / span for lc in loci]
    xs = (grid[KEYS[0]].values - lo[0]) / span[0]
    hs = (grid[KEYS[1]].values - lo[1]) / span[1]
    lab = grid.region.values
    mids = []
    for i in range(len(xs)):
        for j in range(len(hs)):
            if i + 1 < len(xs) and lab[i, j] != lab[i + 1, j]:
                mids.append(((xs[i] + xs[i + 1]) / 2, hs[j]))
            if j + 1 < len(hs) and lab[i, j] != lab[i, j + 1]:
                mids.append((xs[i], (hs[j] + hs[j + 1]) / 2))
    mids = np.array(mids)
    spacing = 1.0 / (n - 1)
    to_locus = max(min(_segment_distance(m, c) for c in curves) for m in mids)
    pts = np.concatenate([c[np.all((c >= 0) & (c <= 1), axis=1)] for c in curves])
    to_grid = max(float(np.min(np.hypot(*(mids - p).T))) for p in pts)
    return to_locus / spacing, to_grid / spacing, len(mids)


def main(n: int, pretension: float, box=BOX, n_sweep: int = 20, smoke: bool = False) -> int:
    system = api.load(CASE, [f"legs.pretension.percent_mbl={pretension!r}"]).system
    if not smoke:
        trace_loci(system, KEYS, box)  # warm the compiled kernels and imports
    t0 = time.perf_counter()
    loci = trace_loci(system, KEYS, box)
    t_cont = time.perf_counter() - t0
    t0 = time.perf_counter()
    grid = chart_grid(system, KEYS, np.linspace(*box[0], n), np.linspace(*box[1], n))
    t_grid = time.perf_counter() - t0
    worst_grid, worst_locus, changes = agreement(grid, loci, n, box)
    kinds = ", ".join(f"{lc.kind} ({len(lc.points)} points)" for lc in loci)
    found = ", ".join(sorted({str(r) for r in grid.region.values.ravel()}))
    print(f"pretension {pretension:g} % ABS: loci {kinds}; grid regions {found}")
    print(f"continuation {t_cont:.2f} s; {n}x{n} grid {t_grid:.2f} s; speed-up "
          f"{t_grid / t_cont:.1f}x (target >= 10x)")
    print(f"boundary agreement: {changes} grid label changes, worst {worst_grid:.2f} grid "
          f"spacings from a locus; locus points at most {worst_locus:.2f} spacings from a "
          "label change (target <= 1)")
    sweep_throughput(n_sweep, processes=not smoke)
    return 0


def sweep_throughput(n: int = 20, processes: bool = True) -> None:
    """Points per second of a sweep in-process and on 1 and 2 Dask workers (the workers
    warmed by a first small sweep; worker processes, or threads of this process), and the
    parallel efficiency on 2."""
    from distributed import Client, LocalCluster

    from moorsim.analysis.sweep import sweep

    system = api.load("bernitsas1986-spm1").system
    params = {"current.speed_kn": np.linspace(1.0, 3.0, n),
              "vessel.fairlead_x_m": np.linspace(20.0, 35.0, n)}
    warm = {"current.speed_kn": np.array([1.0, 2.0]), "vessel.fairlead_x_m": np.array([25.0])}
    points = n * n
    rates = {}
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        sweep(system, params, Path(tmp) / "local.nc")
        rates[0] = points / (time.perf_counter() - t0)
        for workers in (1, 2):
            with LocalCluster(n_workers=workers, threads_per_worker=1, processes=processes,
                              dashboard_address=None) as cluster, Client(cluster) as client:
                sweep(system, warm, Path(tmp) / f"warm{workers}.nc", scheduler=client)
                t0 = time.perf_counter()
                sweep(system, params, Path(tmp) / f"dask{workers}.nc", scheduler=client)
                rates[workers] = points / (time.perf_counter() - t0)
            print(f"sweep {points} points on {workers} Dask worker(s): "
                  f"{rates[workers]:.1f} points/s (in-process: {rates[0]:.1f} points/s)")
    print(f"parallel efficiency on 2 workers: {rates[2] / (2 * rates[1]):.0%} (target >= 80 %)")


if __name__ == "__main__":
    smoke, args = smoke_args()
    pretension = float(args[1]) if len(args) > 1 else 1.0
    sys.exit(main(4, pretension, SMOKE_BOX, 3, smoke=True) if smoke else
             main(int(args[0]) if args else 100, pretension))
