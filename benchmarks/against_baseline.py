"""Chart, continuation and sweep throughput of this checkout against an earlier revision
(default ``0e6f594``, the last commit before the one-System consolidation), in the same
run: the revision is checked out in a temporary git worktree and each measurement runs
in a fresh interpreter with that tree's ``src`` first on the path, alternating between
the two trees.

    .venv/bin/python benchmarks/against_baseline.py [revision] [n_grid] [n_sweep]
    .venv/bin/python benchmarks/against_baseline.py --smoke

Prints, per tree: the FPSO loci continuation time, the ``n_grid`` x ``n_grid`` region
grid time, and the points/s of an ``n_sweep`` x ``n_sweep`` SPM stability sweep
in-process and on 1 and 2 Dask workers, with the parallel efficiency on 2 workers; each
the best of three runs (the grid of two).

``--smoke``: no worktree (this checkout stands in for the baseline, so the ratios are
1 by construction), the loci of a small box with the pitchfork alone, each timed once,
a 3 x 3 grid and sweep, Dask workers as threads of the child.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from _timing import smoke_args

ROOT = Path(__file__).resolve().parents[1]

# Runs inside the child interpreter; speaks both APIs (before: case names; now: Systems).
CHILD = r'''
import json, sys, tempfile, time
from pathlib import Path
import numpy as np
n_grid, n_sweep, smoke = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3] == "smoke"
CASE, KEYS, BOX = "garzarios1997-fpso", ("turret.x_L", "depth_m"), ((0.30, 0.50), (400.0, 2000.0))
if smoke:
    BOX = ((0.34, 0.36), (1200.0, 2000.0))  # the pitchfork locus only
REPEAT = 1 if smoke else 3
xs, hs = np.linspace(*BOX[0], n_grid), np.linspace(*BOX[1], n_grid)
from moorsim.analysis import sweep as sw
try:
    from moorsim import api
    from moorsim.analysis.bifurcation_loci import loci
    from moorsim.analysis.chart import chart_grid
    fpso, spm = api.load(CASE).system, api.load("bernitsas1986-spm1").system
    run_loci = lambda: loci(fpso, KEYS, BOX)
    run_grid = lambda: chart_grid(fpso, KEYS, xs, hs)
    run_sweep = lambda p, out, **kw: sw.sweep(spm, p, out, **kw)
except ImportError:  # the revision before the System interface
    from moorsim.analysis.bifurcation_loci import case_loci
    from moorsim.analysis.regions import case_region_grid
    run_loci = lambda: case_loci(CASE, KEYS, BOX, [])
    run_grid = lambda: case_region_grid(CASE, KEYS, xs, hs, [])
    run_sweep = lambda p, out, **kw: sw.sweep("bernitsas1986-spm1", p, out, **kw)
def timed(f, repeat=REPEAT):
    best = float("inf")
    for _ in range(repeat):  # best of: the machine's other work only ever adds time
        t0 = time.perf_counter(); f(); best = min(best, time.perf_counter() - t0)
    return best
if not smoke:
    run_loci()  # warm
out = {"loci_s": timed(run_loci), "grid_s": timed(run_grid, min(REPEAT, 2))}
from distributed import Client, LocalCluster
params = {"current.speed_kn": np.linspace(1.0, 3.0, n_sweep),
          "vessel.fairlead_x_m": np.linspace(20.0, 35.0, n_sweep)}
warm = {"current.speed_kn": np.array([1.0, 2.0]), "vessel.fairlead_x_m": np.array([25.0])}
points = n_sweep * n_sweep
import itertools
fresh = itertools.count()
with tempfile.TemporaryDirectory() as tmp:
    out["local_pts"] = points / timed(
        lambda: run_sweep(params, Path(tmp) / f"l{next(fresh)}.nc"))
    for w in (1, 2):
        with LocalCluster(n_workers=w, threads_per_worker=1, processes=not smoke,
                          dashboard_address=None) as c, Client(c) as client:
            run_sweep(warm, Path(tmp) / f"w{w}.nc", scheduler=client)
            out[f"dask{w}_pts"] = points / timed(
                lambda: run_sweep(params, Path(tmp) / f"d{next(fresh)}.nc",
                                  scheduler=client))
print("RESULT " + json.dumps(out))
'''


def measure(src: Path, n_grid: int, n_sweep: int, smoke: bool = False) -> dict:
    """One child run with ``src`` first on the path: the timings as a dict."""
    env = dict(os.environ, PYTHONPATH=str(src), OMP_NUM_THREADS="1")
    done = subprocess.run([sys.executable, "-c", CHILD, str(n_grid), str(n_sweep),
                           "smoke" if smoke else "full"],
                          env=env, capture_output=True, text=True)
    if done.returncode:  # the child's own error, not only its exit status
        sys.exit(f"the measurement with {src} failed:\n{done.stderr[-4000:]}")
    line = next(x for x in done.stdout.splitlines() if x.startswith("RESULT "))
    return json.loads(line[len("RESULT "):])


def report(label: str, r: dict, n_grid: int, n_sweep: int) -> None:
    """Print one tree's numbers."""
    eff = r["dask2_pts"] / (2 * r["dask1_pts"])
    print(f"{label}: loci {r['loci_s']:.2f} s; {n_grid}x{n_grid} grid {r['grid_s']:.2f} s; "
          f"sweep of {n_sweep * n_sweep} points: in-process {r['local_pts']:.1f}, 1 worker "
          f"{r['dask1_pts']:.1f}, 2 workers {r['dask2_pts']:.1f} points/s; efficiency on "
          f"2 workers {eff:.0%}")


def main(revision: str, n_grid: int, n_sweep: int, smoke: bool = False) -> int:
    if smoke:
        base = now = measure(ROOT / "src", n_grid, n_sweep, smoke=True)
        revision = "(smoke: this checkout)"
    else:
        base, now = _both(revision, n_grid, n_sweep)
    report(f"baseline {revision}", base, n_grid, n_sweep)
    report("this checkout", now, n_grid, n_sweep)
    print(f"speed-up over the baseline: loci {base['loci_s'] / now['loci_s']:.2f}x, grid "
          f"{base['grid_s'] / now['grid_s']:.2f}x, sweep in-process "
          f"{now['local_pts'] / base['local_pts']:.2f}x, on 2 workers "
          f"{now['dask2_pts'] / base['dask2_pts']:.2f}x (target >= 1)")
    return 0


def _both(revision: str, n_grid: int, n_sweep: int) -> tuple[dict, dict]:
    """The baseline's and this checkout's timings, the baseline in a temporary worktree."""
    with tempfile.TemporaryDirectory() as tmp:
        old = Path(tmp) / "baseline"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q", str(old),
                        revision], check=True)
        try:
            base = measure(old / "src", n_grid, n_sweep)
            now = measure(ROOT / "src", n_grid, n_sweep)
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force",
                            str(old)], check=False)
    return base, now


if __name__ == "__main__":
    smoke, a = smoke_args()
    sys.exit(main("", 3, 3, smoke=True) if smoke else
             main(a[0] if a else "0e6f594", int(a[1]) if len(a) > 1 else 40,
                  int(a[2]) if len(a) > 2 else 20))
