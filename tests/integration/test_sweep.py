"""Sweeps: local and Dask give identical datasets; the Zarr store is the result dataset,
filled point by point; resume after Ctrl-C (here or on a cluster by address), after a point
cut off mid-write and after a worker dies, every point computed once and none lost; a
different sweep on the same store is refused."""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import zarr
from sweep_helpers import done_chunks, done_mask

from moorsim import CaseError, api
from moorsim.analysis.sweep import run_point, store_path
from moorsim.analysis.sweep import sweep as run_sweep

PARAMS = {"vessel.fairlead_x_m": np.array([20.0, 29.4857, 35.0]),
          "current.speed_kn": np.array([1.0, 1.5, 2.5])}
CASE = "bernitsas1986-spm1"
VARS = ("n_equilibria", "n_stable", "psi_1", "tension_1", "unstable_1")


def _same(a, b) -> bool:
    return all(np.array_equal(a[v].values, b[v].values, equal_nan=True) for v in VARS) and \
        (a.status.values == b.status.values).all()


def sweep(case, params, out, overrides=None, **kwargs):
    """The sweep of a case loaded with ``overrides`` (its hash identifies the store)."""
    loaded = api.load(case, overrides)
    return run_sweep(loaded.system, params, out, case_hash=loaded.case_hash, **kwargs)


def _overrides(params) -> list[list[tuple[str, float]]]:
    """The point values of a grid, in the sweep's (C) order."""
    return [sorted((k, float(v)) for k, v in zip(params, combo, strict=True))
            for combo in itertools.product(*params.values())]


def _counting(calls: list, fail_after: int | None = None):
    """A point function that logs its values (and raises after ``fail_after`` calls)."""
    def job(system, values, analysis):
        if fail_after is not None and len(calls) == fail_after:
            raise KeyboardInterrupt
        calls.append(sorted(values.items()))
        return run_point(system, values, analysis)
    return job


@pytest.fixture(scope="module")
def local_out(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("local") / "sweep.nc"


@pytest.fixture(scope="module")
def local(local_out):
    return sweep(CASE, PARAMS, local_out)


def test_local_sweep_values(local):
    # the bundled case itself (xp = 29.4857 m, 2.5 kn) has the three Table 1 points
    assert int(local.n_equilibria.sel({"vessel.fairlead_x_m": 29.4857,
                                       "current.speed_kn": 2.5})) == 3
    assert (local.status.values == "ok").all()
    assert all(local[v].dtype == np.float64 for v in VARS)
    assert local.status.dtype == object and local.message.dtype == object
    assert all(type(s) is str for s in local.status.values.ravel())


def test_store_is_the_result_dataset(local, local_out):
    assert store_path(local_out) == local_out.with_name("sweep.nc.zarr")
    with xr.open_zarr(store_path(local_out), consolidated=False) as ds:
        ds = ds.load()
    assert _same(ds, local) and (ds.message.values == local.message.values).all()
    assert (ds.done.values == 1).all()
    # values and done flags in blocks along the last key (few files per flush)
    assert ds.done.encoding["chunks"] == (1, 3) and ds.psi_1.encoding["chunks"] == (1, 3)


def test_resume_after_interruption(tmp_path, local):
    out = tmp_path / "sweep.nc"

    class Stop(Exception):
        pass

    def stop_after_four(done, total):
        if done == 4:
            raise Stop

    with pytest.raises(Stop):
        sweep(CASE, PARAMS, out, progress=stop_after_four)
    assert int(done_mask(out).sum()) == 4
    first = done_chunks(out)
    calls = []
    ds = sweep(CASE, PARAMS, out, point_function=_counting(calls))
    points = _overrides(PARAMS)
    assert sorted(calls) == sorted(points[4:])  # only the points not done
    after = done_chunks(out)
    assert len(after) == 9 and all(after[k] == v for k, v in first.items())  # not redone
    assert _same(ds, local)


def test_point_cut_off_mid_write_is_redone(tmp_path, local):
    out = tmp_path / "sweep.nc"
    with pytest.raises(KeyboardInterrupt):  # Ctrl-C in the third point
        sweep(CASE, PARAMS, out, point_function=_counting([], fail_after=2))
    assert done_mask(out).ravel().tolist() == [1, 1] + [0] * 7
    group = zarr.open_group(store_path(out), mode="r+")
    group["psi_1"][0, 2] = 999.0  # the values of point 2 written, its done flag not
    group["status"][0, 2] = "ok"
    calls = []
    ds = sweep(CASE, PARAMS, out, point_function=_counting(calls))
    assert sorted(calls) == sorted(_overrides(PARAMS)[2:])
    assert _same(ds, local)


def test_rerun_of_a_different_sweep_is_refused(tmp_path):
    out = tmp_path / "s.nc"
    params = {"current.speed_kn": np.array([1.0, 2.5])}
    sweep(CASE, params, out)
    others = [({"current.speed_kn": np.array([1.0, 2.0])}, {}, "parameter values"),
              ({"vessel.fairlead_x_m": np.array([1.0, 2.5])}, {}, "parameters"),
              (params, {"analysis": "simulate"}, "analysis"),
              (params, {"overrides": ["hawser.working_length_m=60.0"]},
               "case file contents")]
    for other, kwargs, what in others:
        with pytest.raises(CaseError, match=f"holds a sweep with different {what}") as err:
            sweep(CASE, other, out, point_function=_counting([], fail_after=0), **kwargs)
        assert "\n" not in str(err.value) and "-o" in str(err.value)
    calls = []
    sweep(CASE, params, out, point_function=_counting(calls))
    assert calls == []  # the store was left as it was
    (tmp_path / "x.nc.zarr").mkdir()
    with pytest.raises(CaseError, match="not a moorsim sweep store"):
        sweep(CASE, params, tmp_path / "x.nc")


def test_failed_point_is_recorded_not_fatal(tmp_path):
    params = {"hawser.working_length_m": np.array([-5.0, 58.3875])}
    with pytest.raises(CaseError):  # a key that exists, but the first value is invalid
        sweep(CASE, params, tmp_path / "s.nc")
    assert not store_path(tmp_path / "s.nc").exists()  # refused before making a store
    # the first point is valid (the sweep starts), the middle one fails inside run_point
    # (its case field is refused at the point), the last one must still be computed
    out = tmp_path / "t.nc"
    lengths = np.array([58.3875, -5.0, 60.0])
    ds = sweep(CASE, {"hawser.working_length_m": lengths}, out)
    assert ds.status.values.tolist() == ["ok", "error", "ok"]
    message = str(ds.message.values[1])
    assert "hawser.working_length_m" in message and "-5.0" in message
    assert "\n" not in message
    assert ds.message.values[0] == "" and ds.message.values[2] == ""
    for v in VARS:  # a failed point holds NaN in every field; its neighbours hold values
        assert np.isnan(ds[v].values[1]), v
        assert np.isfinite(ds[v].values[[0, 2]]).all(), v
    assert ds.n_equilibria.values[[0, 2]].tolist() == [3.0, 3.0]
    # the point after the failure is the same as in a sweep without the failed point
    good = sweep(CASE, {"hawser.working_length_m": lengths[[0, 2]]}, tmp_path / "g.nc")
    for v in VARS:
        assert np.array_equal(ds[v].values[[0, 2]], good[v].values)
    # the failure is stored as a finished point: a rerun recomputes nothing
    assert done_mask(out).tolist() == [1, 1, 1]
    calls = []
    again = sweep(CASE, {"hawser.working_length_m": lengths}, out,
                  point_function=_counting(calls))
    assert calls == [] and again.status.values.tolist() == ["ok", "error", "ok"]
    assert str(again.message.values[1]) == message


@pytest.mark.slow
def test_dask_cluster_matches_local_and_survives_a_killed_worker(tmp_path, local, monkeypatch):
    distributed = pytest.importorskip("distributed")
    monkeypatch.setenv("PYTHONPATH", str(Path(__file__).parent))
    monkeypatch.setenv("MOORSIM_TEST_MARKER", str(tmp_path / "killed.txt"))
    from sweep_helpers import die_once

    resumed = tmp_path / "resumed.nc"
    with pytest.raises(KeyboardInterrupt):  # stopped here, resumed on the cluster
        sweep(CASE, PARAMS, resumed, point_function=_counting([], fail_after=4))
    first = done_chunks(resumed)
    group = zarr.open_group(store_path(resumed), mode="r+")
    kept = np.flatnonzero(np.asarray(group["done"][...]).ravel() == 1)
    for i in kept:  # a mark a recomputed point would overwrite
        group["message"][np.unravel_index(i, group["done"].shape)] = "kept"
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        ds = sweep(CASE, PARAMS, tmp_path / "dask.nc", scheduler=client)
        assert _same(ds, local)
        killed = sweep(CASE, PARAMS, tmp_path / "killed.nc", scheduler=client,
                       point_function=die_once)
        by_address = sweep(CASE, PARAMS, resumed, scheduler=cluster.scheduler_address)
    after = done_chunks(resumed)
    assert len(after) == 9 and all(after[k] == v for k, v in first.items())
    assert len(kept) == 4 and all(by_address.message.values.ravel()[i] == "kept"
                                  for i in kept)  # the points done before were not redone
    assert _same(by_address, local)
    assert (tmp_path / "killed.txt").exists()  # a worker really died mid-sweep
    assert _same(killed, local)
    out = tmp_path / "killed.nc"
    assert (done_mask(out) == 1).all() and len(done_chunks(out)) == 9  # each point once
    assert not list(store_path(out).rglob("*.partial"))  # no write left half done
    assert (killed.status.values == "ok").all()
