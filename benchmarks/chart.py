"""Region boundaries of the turret FPSO (Garza-Rios & Bernitsas 1997, Fig. 3 plane) by
two-parameter continuation against a brute-force grid classification, in the same run.

Targets (issue 5): the boundaries agree within one grid spacing; continuation at least
10x faster than the 100 x 100 grid. Also prints the sweep throughput on 1 and 2 Dask
workers for a small grid.

    .venv/bin/python benchmarks/chart.py [n_grid] [pretension_%ABS]
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from moorsim.analysis.fpso_loci import BOX, hopf_locus, hopf_test, static_locus


def grid_boundary(n: int, pretension: float):
    xs, hs = np.linspace(*BOX[0], n), np.linspace(*BOX[1], n)
    sign = np.array([[hopf_test(x, h, pretension) > 0 for h in hs] for x in xs])
    return xs, hs, sign


def _curve_depth(curve: np.ndarray, x: float, pretension: float, dh: float):
    """Depth of the traced locus at turret position x: linear interpolation between the
    traced points, then polished on g(x, h) = 0 (the locus is exact, its sampling is not)."""
    from scipy.optimize import brentq

    best = None
    for (x0, h0), (x1, h1) in zip(curve[:-1], curve[1:], strict=True):
        if (x0 - x) * (x1 - x) <= 0 and x0 != x1:
            h = h0 + (x - x0) / (x1 - x0) * (h1 - h0)
            best = h if best is None or h < best else best
    if best is None:
        return None
    lo, hi = max(best - 3 * dh, BOX[1][0]), min(best + 3 * dh, BOX[1][1])
    g_lo, g_hi = hopf_test(x, lo, pretension), hopf_test(x, hi, pretension)
    if g_lo * g_hi < 0:
        return brentq(lambda h: hopf_test(x, h, pretension), lo, hi, xtol=1e-3)
    return best


def main(n: int, pretension: float) -> int:
    t0 = time.perf_counter()
    curve = hopf_locus(pretension)
    static = static_locus()
    t_cont = time.perf_counter() - t0
    t0 = time.perf_counter()
    xs, hs, sign = grid_boundary(n, pretension)
    t_grid = time.perf_counter() - t0
    dh = hs[1] - hs[0]
    worst, checked = 0.0, 0
    for i, x in enumerate(xs):  # the lowest depth at which A turns oscillatory-unstable
        flips = np.flatnonzero(sign[i, 1:] != sign[i, :-1])
        h_curve = _curve_depth(curve, x, pretension, dh)
        if flips.size == 0 or h_curve is None:
            continue
        h_grid = 0.5 * (hs[flips[0]] + hs[flips[0] + 1])
        worst = max(worst, abs(h_curve - h_grid) / dh)
        checked += 1
    print(f"pretension {pretension:g} % ABS: Hopf locus {len(curve)} points, static limit "
          f"D_cc/L = {static[0, 0]:.6f}")
    print(f"continuation {t_cont:.2f} s; {n}x{n} grid {t_grid:.2f} s; speed-up "
          f"{t_grid / t_cont:.1f}x (target >= 10x)")
    print(f"boundary agreement over {checked} grid columns: worst {worst:.2f} grid spacings "
          f"(target <= 1)")
    sweep_throughput()
    return 0


def sweep_throughput() -> None:
    from distributed import Client, LocalCluster

    from moorsim.analysis.sweep import sweep

    params = {"current.speed_kn": np.linspace(1.0, 3.0, 6),
              "vessel.fairlead_x_m": np.linspace(20.0, 35.0, 6)}
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        sweep("bernitsas1986-spm1", params, Path(tmp) / "local.nc")
        t_local = time.perf_counter() - t0
        for workers in (1, 2):
            with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                              dashboard_address=None) as cluster, Client(cluster) as client:
                client.submit(sum, [1]).result()  # warm
                t0 = time.perf_counter()
                sweep("bernitsas1986-spm1", params, Path(tmp) / f"dask{workers}.nc",
                      scheduler=client)
                dt = time.perf_counter() - t0
            print(f"sweep 36 points on {workers} Dask worker(s): {36 / dt:.1f} points/s "
                  f"(in-process: {36 / t_local:.1f} points/s)")


if __name__ == "__main__":
    args = sys.argv[1:]
    sys.exit(main(int(args[0]) if args else 100, float(args[1]) if len(args) > 1 else 1.0))
