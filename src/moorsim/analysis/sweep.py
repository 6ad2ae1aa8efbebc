"""Sweeps over case fields: every grid point an analysis, filled point by point on disk,
resumable, run locally or on a Dask distributed cluster.

The result dataset lives on disk as a Zarr store (format 3) at ``<output>.zarr``, next to
the NetCDF ``output`` (``out/x_sweep.nc`` gives ``out/x_sweep.nc.zarr``; see
:func:`store_path`), created NaN-filled on the first run and holding:

* one float64 array per field of :func:`fields` (the system's: equilibria counts, the
  first equilibrium's positions and scalar outputs, the limit-cycle period), ``status`` and
  ``message`` (variable-length
  UTF-8 strings) and ``done`` (int8, 1 once the point is complete), all over the grid
  dimensions (the case keys, in the order given), in blocks of up to :data:`BLOCK`
  points along the last dimension (one chunk file per block and array), so a flush
  writes few files;
* one float64 coordinate array per key (its values); the provenance and, in the attribute
  ``sweep_identity`` (JSON), what the store was made for: case, case hash (with the base
  overrides applied), analysis, keys, values and fields.

Finished points are held in memory and flushed together (after each Dask batch, at
least every :data:`FLUSH_S` seconds, and on the way out of an error or Ctrl-C): their
values first (zarr writes every chunk file atomically), their ``done`` flags last, so a
point cut off mid-write is recomputed; a hard kill of this process loses at most the
last :data:`FLUSH_S` seconds of points. A rerun (after a crash,
Ctrl-C or a lost worker) computes only the points not done; a rerun of a different sweep
on the same ``output`` is refused with :class:`~moorsim.errors.CaseError`. The store opens
as the dataset with ``xr.open_zarr(path, consolidated=False)``; at the end the dataset is
also written to ``output`` as NetCDF and returned (``status`` and ``message`` as object
arrays of ``str``). A point that fails records its status and message with NaN values; it
never stops the sweep. With a scheduler, points go in batches (tasks sized so that each
worker gets about four; the system is sent to the workers once) through ``distributed``,
which reruns the tasks of a worker that dies; results come back to this process, the
only writer, and each finished batch is written point by point.
"""

from __future__ import annotations

import itertools
import json
import math
import os
import shutil
import time
import uuid
from collections.abc import Callable
from pathlib import Path

import numpy as np
import xarray as xr
import zarr

from ..errors import CaseError, MoorsimError
from ..results.provenance import provenance

TEXTS = ("status", "message")
_IDENTITY_LABELS = {"case": "case", "case_hash": "case file contents", "analysis": "analysis",
                    "keys": "parameters", "values": "parameter values", "fields": "fields"}
ANALYSES = ("stability", "simulate")
BLOCK = 256  # points per value chunk along the last grid dimension
FLUSH_S = 0.5  # seconds between flushes of finished points to the store


def fields(system) -> tuple[str, ...]:
    """The sweep's float fields for a system: equilibria counts, the first equilibrium's
    unstable count, positions and scalar outputs (suffix ``_1``) and the limit-cycle
    period of a simulation."""
    scalar = [n for n, o in system.outputs(system.rest_state(np.zeros(len(
        system.positions())))[:, None]).items() if o.dim is None]
    return ("n_equilibria", "n_stable", "unstable_1",
            *(f"{s}_1" for s in system.positions()), *(f"{n}_1" for n in scalar), "period_s")


def run_point(system, values: dict[str, float], analysis: str) -> dict:
    """One grid point: the analysis of ``system`` with ``values`` (parameters or case
    fields) set; a plain record. A model error becomes ``status`` 'error'."""
    from .simulate import simulate
    from .stability import stability

    rec: dict = {"status": "ok", "message": "", "pid": os.getpid()}
    try:
        member = _check_point(system, values)
        stab = stability(member)
        n = stab.sizes["equilibrium"]
        rec.update(n_equilibria=n, n_stable=int(stab.stable.values.sum()) if n else 0)
        if n:
            first = stab.isel(equilibrium=0)
            rec["unstable_1"] = int(first.unstable_count)
            for name, var in stab.data_vars.items():  # positions and scalar outputs
                if var.dims == ("equilibrium",) and np.issubdtype(var.dtype, np.floating):
                    rec[f"{name}_1"] = float(first[name])
        if stab.attrs.get("region"):
            rec["message"] = f"region {stab.attrs['region']}"
        if analysis == "simulate":
            ds = simulate(member, stab=stab)
            rec["message"] = "; ".join(filter(None, [rec["message"],
                                                     str(ds.attrs["verdict_message"])]))
            rec["period_s"] = float(ds.attrs.get("limit_cycle_period_s", math.nan))
    except MoorsimError as err:
        rec.update(status="error", message=str(err))
    return rec


def _check_point(system, values: dict[str, float]):
    """The system at a point, its case fields validated (also those that are system
    parameters); CaseError for an invalid value."""
    fields = {k: v for k, v in values.items() if k not in system.param_names}
    if fields and getattr(system, "rebuilder", None) is not None:
        system.rebuilder.validate(fields)
    return system.with_params(values)


def run_batch(job: Callable, system, batch: list[tuple[int, dict]], analysis: str
              ) -> list[tuple[int, dict]]:
    """Points of one task: (grid index, record) for each (index, values) of ``batch``."""
    return [(i, job(system, values, analysis)) for i, values in batch]


def store_path(output: str | Path) -> Path:
    """The Zarr store of the sweep whose NetCDF result is ``output``: ``<output>.zarr``."""
    output = Path(output)
    return output.with_name(output.name + ".zarr")


# -- the store ---------------------------------------------------------------------------
def _identity(case: str, case_hash: str, analysis: str, params: dict[str, np.ndarray],
              names: tuple[str, ...]) -> dict:
    """What a store was made for, as JSON-ready values (a rerun must match all of it), in
    the order a difference is reported (the hash last: it follows the overrides)."""
    return {"case": case, "analysis": analysis, "keys": list(params),
            "values": [[float(v) for v in params[k]] for k in params],
            "case_hash": case_hash, "fields": list(names)}


def _create(path: Path, params: dict[str, np.ndarray], attrs: dict[str, str],
            names: tuple[str, ...]) -> None:
    """Make the NaN-filled store at ``path``: built aside, then renamed into place, so a
    crash while creating leaves no half-made store."""
    tmp = path.with_name(path.name + ".partial")
    shutil.rmtree(tmp, ignore_errors=True)
    group = zarr.open_group(tmp, mode="w-", zarr_format=3, attributes=attrs)
    dims = list(params)
    for key in dims:
        coord = group.create_array(key, shape=(len(params[key]),), dtype="float64",
                                   dimension_names=[key], fill_value=np.nan)
        coord[...] = np.asarray(params[key], float)
    shape = tuple(len(params[k]) for k in dims)
    grid = {"shape": shape, "dimension_names": dims,
            "chunks": (1,) * (len(dims) - 1) + (min(shape[-1], BLOCK),)}
    for name in names:
        group.create_array(name, dtype="float64", fill_value=np.nan, compressors=None,
                           **grid)
    for name in TEXTS:
        group.create_array(name, dtype=str, fill_value="", **grid)
    group.create_array("done", dtype="int8", fill_value=0, compressors=None, **grid)
    os.replace(tmp, path)


def _check(path: Path, group: zarr.Group, identity: dict) -> None:
    """:class:`CaseError` unless the store at ``path`` was made for this very sweep."""
    try:
        stored = json.loads(group.attrs["sweep_identity"])
    except (KeyError, TypeError, ValueError):
        raise CaseError(f"{str(path)!r} is not a moorsim sweep store; delete it or choose "
                        "another -o/--output") from None
    for item, value in identity.items():
        if json.dumps(stored.get(item), sort_keys=True) != json.dumps(value, sort_keys=True):
            raise CaseError(f"{str(path)!r} holds a sweep with different "
                            f"{_IDENTITY_LABELS[item]}; delete it to start afresh or choose "
                            "another -o/--output")


def _open(path: Path, params: dict[str, np.ndarray], identity: dict,
          attrs: dict[str, str]) -> zarr.Group:
    """The store at ``path`` for this sweep, created if missing, checked if not."""
    if not path.exists():
        _create(path, params, attrs | {"sweep_identity": json.dumps(identity)},
                tuple(identity["fields"]))
    try:
        group = zarr.open_group(path, mode="r+", zarr_format=3)
    except (OSError, ValueError):
        raise CaseError(f"{str(path)!r} is not a moorsim sweep store; delete it or choose "
                        "another -o/--output") from None
    _check(path, group, identity)
    return group


class _Writer:
    """Writes finished points into the open store in flushes, the ``done`` flags last."""

    def __init__(self, group: zarr.Group, shape: tuple[int, ...], names: tuple[str, ...]):
        self.names = names
        self.arrays = {name: group[name] for name in (*names, *TEXTS, "done")}
        self.shape = shape
        self.pending: list[tuple[int, dict]] = []
        self.flushed = time.monotonic()

    def done_mask(self) -> np.ndarray:
        """Flat (C order) boolean mask of the points already complete."""
        return np.asarray(self.arrays["done"][...]).ravel() == 1

    def write(self, index: int, record: dict) -> None:
        """Hold the record of point ``index`` (flat, C order); flush when due."""
        self.pending.append((index, record))
        if time.monotonic() - self.flushed >= FLUSH_S:
            self.flush()

    def flush(self) -> None:
        """Store the held points: values and texts, then their done flags."""
        if self.pending:
            at = np.unravel_index([i for i, _ in self.pending], self.shape)
            records = [r for _, r in self.pending]
            for f in self.names:
                self.arrays[f].set_coordinate_selection(
                    at, np.array([float(r.get(f, math.nan)) for r in records]))
            for t in TEXTS:
                self.arrays[t].set_coordinate_selection(
                    at, np.array([str(r[t]) for r in records], dtype=object))
            # last: a point interrupted before this is redone
            self.arrays["done"].set_coordinate_selection(at, np.ones(len(records), np.int8))
            self.pending = []
        self.flushed = time.monotonic()

    def dataset(self, params: dict[str, np.ndarray]) -> dict[str, tuple]:
        """The data variables, read back: fields float, texts as object arrays of str."""
        dims = list(params)
        data = {f: (dims, np.asarray(self.arrays[f][...], float)) for f in self.names}
        for name in TEXTS:
            data[name] = (dims, np.asarray(self.arrays[name][...]).astype(object))
        return data


# -- running -----------------------------------------------------------------------------
def _run_local(job: Callable, system, analysis: str, todo: list[tuple[int, dict]],
               finish: Callable[[int, dict], None]) -> None:
    """Compute the points ``todo`` one after the other in this process."""
    for i, values in todo:
        finish(i, job(system, values, analysis))


def _batches(todo: list, workers: int, per_worker: int = 4) -> list[list]:
    """``todo`` in consecutive batches, about ``per_worker`` per worker."""
    size = max(1, math.ceil(len(todo) / (per_worker * max(workers, 1))))
    return [todo[k:k + size] for k in range(0, len(todo), size)]


def _run_dask(scheduler, job: Callable, system, analysis: str, todo: list[tuple[int, dict]],
              finish: Callable[[int, dict], None], flush: Callable[[], None]) -> None:
    """Compute the points ``todo`` on a Dask cluster (a Client or a scheduler address) in
    batches; each finished batch is handed to ``finish`` point by point, then flushed. A
    client made here is closed here."""
    from distributed import Client, as_completed

    own = not isinstance(scheduler, Client)
    client = Client(scheduler) if own else scheduler
    token = uuid.uuid4().hex  # keys unique to this call, even on a shared client
    try:
        workers = len(client.scheduler_info().get("workers", {})) or 1
        shared = client.scatter(system, broadcast=True)
        futures = [client.submit(run_batch, job, shared, batch, analysis, pure=False,
                                 key=f"moorsim-batch-{k}-{token}")
                   for k, batch in enumerate(_batches(todo, workers))]
        for fut in as_completed(futures):
            for i, record in fut.result():
                finish(i, record)
            flush()
    finally:
        if own:
            client.close()


def sweep(system, params: dict[str, np.ndarray], output: Path, analysis: str = "stability",
          scheduler=None, progress: Callable[[int, int], None] | None = None,
          point_function=None, case_hash: str = "") -> xr.Dataset:
    """Run the analysis at every point of the grid spanned by ``params`` (parameters or
    case fields of ``system``, to values) and return the dataset. Points are stored as
    they finish in the Zarr store :func:`store_path` (``output``), and a rerun computes
    only those not done. ``scheduler``: a Dask Client or scheduler address (None: run
    here); ``progress(done, total)`` is called after each point (counts of points);
    ``point_function`` (same signature as :func:`run_point`) replaces the per-point job,
    e.g. in tests."""
    if analysis not in ANALYSES:
        raise CaseError(f"sweep analysis {analysis!r} unknown; allowed: {', '.join(ANALYSES)}")
    for key in params:  # fail fast on a key that is neither a parameter nor a field
        system.field_value(key)
    _check_point(system, {k: float(np.asarray(v)[0]) for k, v in params.items()})
    job = point_function or run_point
    keys = list(params)
    combos = list(itertools.product(*(params[k] for k in keys)))
    shape = tuple(len(params[k]) for k in keys)
    attrs = provenance("sweep", system.name, case_hash, point_analysis=analysis,
                       parameters=keys)
    identity = _identity(system.name, case_hash, analysis, params, fields(system))
    writer = _Writer(_open(store_path(output), params, identity, attrs), shape,
                     tuple(identity["fields"]))
    done = writer.done_mask()
    todo = [(i, {k: float(v) for k, v in zip(keys, combos[i], strict=True)})
            for i in range(len(combos)) if not done[i]]
    count = int(done.sum())

    def finish(i: int, record: dict) -> None:
        nonlocal count
        writer.write(i, record)
        count += 1
        if progress:
            progress(count, len(combos))

    try:
        if scheduler is None:
            _run_local(job, system, analysis, todo, finish)
        else:
            _run_dask(scheduler, job, system, analysis, todo, finish, writer.flush)
    finally:
        writer.flush()  # also on an error or Ctrl-C: finished points are kept
    coords = {k: (k, np.asarray(params[k], float)) for k in keys}
    ds = xr.Dataset(writer.dataset(params), coords=coords)
    ds.attrs.update(provenance("sweep", system.name, case_hash, point_analysis=analysis,
                               parameters=keys))
    return ds
