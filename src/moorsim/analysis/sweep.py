"""Sweeps over case fields: every grid point an analysis, filled point by point on disk,
resumable, run locally or on a Dask distributed cluster.

Each finished point is written atomically as one JSON record in ``<output>.points/``; a
rerun (after a crash, Ctrl-C or a lost worker) computes only the points not yet on disk,
and the dataset is assembled from the records. A point that fails records its status and
message with NaN values; it never stops the sweep. With a scheduler, tasks go through
``distributed``, which reruns the tasks of a worker that dies.
"""

from __future__ import annotations

import itertools
import json
import math
import os
from collections.abc import Callable
from pathlib import Path

import numpy as np
import xarray as xr

from ..errors import CaseError, MoorsimError
from ..results.provenance import provenance

FIELDS = ("n_equilibria", "n_stable", "psi_1", "tension_1", "unstable_1", "period_s")


def parse_range(spec: str) -> tuple[str, np.ndarray]:
    """``dotted.key=start:stop:n`` to the key and its values."""
    key, _, rng = spec.partition("=")
    parts = rng.split(":")
    try:
        start, stop, n = float(parts[0]), float(parts[1]), int(parts[2])
    except (IndexError, ValueError):
        raise CaseError(f"--param {spec!r}: expected dotted.key=start:stop:n") from None
    if n < 1 or len(parts) != 3 or not key:
        raise CaseError(f"--param {spec!r}: expected dotted.key=start:stop:n with n >= 1")
    return key.strip(), np.linspace(start, stop, n)


def run_point(case: str, overrides: list[str], analysis: str) -> dict:
    """One grid point: the analysis at the case with ``overrides``; a plain record."""
    from .. import api
    from .simulate import simulate
    from .stability import stability

    rec = {k: math.nan for k in FIELDS} | {"status": "ok", "message": "", "pid": os.getpid()}
    try:
        loaded = api.load(case, overrides)
        stab = stability(loaded.system)
        stable = stab.stable.values if stab.sizes["equilibrium"] else np.array([])
        rec.update(n_equilibria=int(stab.sizes["equilibrium"]), n_stable=int(stable.sum()))
        if stab.sizes["equilibrium"]:
            rec.update(psi_1=float(stab.psi[0]), tension_1=float(stab.tension[0]),
                       unstable_1=int(stab.unstable_count[0]))
        if analysis == "simulate":
            ds = simulate(loaded.system, stab=stab)
            rec["message"] = str(ds.attrs["verdict_message"])
            rec["period_s"] = float(ds.attrs.get("limit_cycle_period_s", math.nan))
    except MoorsimError as err:
        rec.update(status="error", message=str(err))
    return rec


def _store(output: Path) -> Path:
    path = output.with_name(output.name + ".points")
    path.mkdir(parents=True, exist_ok=True)
    return path


def _write(store: Path, index: int, record: dict) -> None:
    tmp = store / f"{index:07d}.json.tmp"
    tmp.write_text(json.dumps(record))
    os.replace(tmp, store / f"{index:07d}.json")


def sweep(case: str, params: dict[str, np.ndarray], output: Path, analysis: str = "stability",
          scheduler=None, progress: Callable[[int, int], None] | None = None,
          base_overrides: list[str] | None = None, point_function=None) -> xr.Dataset:
    """Run the analysis at every point of the grid spanned by ``params`` (case keys to
    values) and return the dataset (also written to ``output``). ``point_function`` (same
    signature as :func:`run_point`) replaces the per-point job, e.g. in tests."""
    job = point_function or run_point
    if analysis not in ("stability", "simulate"):
        raise CaseError(f"sweep analysis {analysis!r} unknown; allowed: stability, simulate")
    from .. import api

    api.load(case, base_overrides)  # fail fast on a bad case
    keys = list(params)
    for key in keys:  # fail fast on a key that is not a case field
        api.load(case, [*(base_overrides or []), f"{key}={float(params[key][0])!r}"])
    combos = list(itertools.product(*(params[k] for k in keys)))
    store = _store(Path(output))
    done = {int(p.stem) for p in store.glob("*.json")}
    todo = [i for i in range(len(combos)) if i not in done]

    def args(i):
        return [*(base_overrides or []), *(f"{k}={float(v)!r}" for k, v in
                                             zip(keys, combos[i], strict=True))]

    count = len(done)
    if scheduler is None:
        for i in todo:
            _write(store, i, job(case, args(i), analysis))
            count += 1
            if progress:
                progress(count, len(combos))
    else:
        from distributed import Client, as_completed

        client = scheduler if isinstance(scheduler, Client) else Client(scheduler)
        futures = {client.submit(job, case, args(i), analysis, pure=False,
                                 key=f"moorsim-point-{i}-{os.getpid()}"): i for i in todo}
        for fut in as_completed(futures):
            _write(store, futures[fut], fut.result())
            count += 1
            if progress:
                progress(count, len(combos))
    return _assemble(case, keys, params, combos, store, Path(output), analysis)


def _assemble(case, keys, params, combos, store, output, analysis) -> xr.Dataset:
    shape = tuple(len(params[k]) for k in keys)
    recs = [json.loads((store / f"{i:07d}.json").read_text()) for i in range(len(combos))]
    data = {f: (keys, np.array([r[f] for r in recs], float).reshape(shape)) for f in FIELDS}
    data["status"] = (keys, np.array([r["status"] for r in recs], dtype=object).reshape(shape))
    data["message"] = (keys, np.array([r["message"] for r in recs], dtype=object).reshape(shape))
    coords = {k: (k, np.asarray(params[k], float)) for k in keys}
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update(provenance("sweep", case, "", point_analysis=analysis, parameters=keys))
    from ..io.results import write_dataset

    write_dataset(ds, output)
    return ds
