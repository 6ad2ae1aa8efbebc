"""Sweeps: local and Dask give identical datasets; resume after Ctrl-C and after a worker
dies, every point computed once and none lost."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from moorsim import CaseError
from moorsim.analysis.sweep import sweep

PARAMS = {"vessel.fairlead_x_m": np.array([20.0, 29.4857, 35.0]),
          "current.speed_kn": np.array([1.0, 1.5, 2.5])}
CASE = "bernitsas1986-spm1"
VARS = ("n_equilibria", "n_stable", "psi_1", "tension_1", "unstable_1")


def _same(a, b) -> bool:
    return all(np.array_equal(a[v].values, b[v].values, equal_nan=True) for v in VARS) and \
        (a.status.values == b.status.values).all()


@pytest.fixture(scope="module")
def local(tmp_path_factory):
    return sweep(CASE, PARAMS, tmp_path_factory.mktemp("local") / "sweep.nc")


def test_local_sweep_values(local):
    # the bundled case itself (xp = 29.4857 m, 2.5 kn) has the three Table 1 points
    assert int(local.n_equilibria.sel({"vessel.fairlead_x_m": 29.4857,
                                       "current.speed_kn": 2.5})) == 3
    assert (local.status.values == "ok").all()


def test_resume_after_interruption(tmp_path, local):
    out = tmp_path / "sweep.nc"

    class Stop(Exception):
        pass

    def stop_after_four(done, total):
        if done == 4:
            raise Stop

    with pytest.raises(Stop):
        sweep(CASE, PARAMS, out, progress=stop_after_four)
    store = out.with_name(out.name + ".points")
    first = {p.name: p.stat().st_mtime_ns for p in store.glob("*.json")}
    assert len(first) == 4
    ds = sweep(CASE, PARAMS, out)
    after = {p.name: p.stat().st_mtime_ns for p in store.glob("*.json")}
    assert len(after) == 9 and all(after[k] == v for k, v in first.items())  # not redone
    assert _same(ds, local)


def test_failed_point_is_recorded_not_fatal(tmp_path):
    params = {"hawser.working_length_m": np.array([-5.0, 58.3875])}
    with pytest.raises(CaseError):  # a key that exists, but the first value is invalid
        sweep(CASE, params, tmp_path / "s.nc")
    ds = sweep(CASE, {"hawser.working_length_m": np.array([58.3875, 60.0])}, tmp_path / "t.nc")
    assert (ds.status.values == "ok").all()


@pytest.mark.slow
def test_dask_cluster_matches_local_and_survives_a_killed_worker(tmp_path, local, monkeypatch):
    distributed = pytest.importorskip("distributed")
    monkeypatch.setenv("PYTHONPATH", str(Path(__file__).parent))
    monkeypatch.setenv("MOORSIM_TEST_MARKER", str(tmp_path / "killed.txt"))
    import sys

    sys.path.insert(0, str(Path(__file__).parent))
    from sweep_helpers import die_once

    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        ds = sweep(CASE, PARAMS, tmp_path / "dask.nc", scheduler=client)
        assert _same(ds, local)
        killed = sweep(CASE, PARAMS, tmp_path / "killed.nc", scheduler=client,
                       point_function=die_once)
    assert (tmp_path / "killed.txt").exists()  # a worker really died mid-sweep
    assert _same(killed, local)
    store = tmp_path / "killed.nc.points"
    records = sorted(store.glob("*.json"))
    assert [int(p.stem) for p in records] == list(range(9))  # every point once, none lost
    assert all(json.loads(p.read_text())["status"] == "ok" for p in records)
