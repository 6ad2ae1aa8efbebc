"""The same seed gives the same sea and the same record, bit for bit: the bundled
``iea15-semi-jonswap`` (300 components, state-space radiation, the catenaries) over
60 s, twice here, in another process through the command line, and through a sweep over
``waves.seed`` on Dask clusters of 1 and 2 worker processes; another seed gives another
record. (The phases come from ``numpy.random.default_rng(seed)`` and nothing in a run
depends on the process, its threads or the order of the points.)"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from seed_helpers import T_END_S, digest, record_digest

from moorsim import api
from moorsim.analysis.simulate import simulate
from moorsim.analysis.sweep import sweep
from moorsim.io.results import read_dataset

pytestmark = pytest.mark.slow
CASE = "iea15-semi-jonswap"
HERE = Path(__file__).resolve().parent


@pytest.fixture(scope="module")
def record():
    return simulate(api.load(CASE).system, t_end_s=T_END_S)


def test_same_seed_same_record_here_and_in_another_process(record, tmp_path):
    again = simulate(api.load(CASE).system, t_end_s=T_END_S)
    assert digest(again) == digest(record)
    assert np.ptp(record.z.values) > 0.5  # a real sea state (measured 2.4 m of heave)
    out = tmp_path / "run.nc"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
    res = subprocess.run([sys.executable, "-m", "moorsim", "simulate", CASE, "--t-end",
                          str(T_END_S), "-o", str(out)], capture_output=True, text=True,
                         timeout=300, env=env)
    assert res.returncode == 0, res.stderr[-2000:]
    assert digest(read_dataset(out)) == digest(record)
    other = simulate(api.load(CASE, ["waves.seed=2"]).system, t_end_s=T_END_S)
    assert digest(other) != digest(record)
    assert np.max(np.abs(other.z.values - record.z.values)) > 0.1


@pytest.mark.parametrize("workers", [1, 2])
def test_same_seed_same_record_through_a_dask_sweep(record, tmp_path, monkeypatch, workers):
    distributed = pytest.importorskip("distributed")
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join([str(HERE), *sys.path]))
    system = api.load(CASE).system
    with distributed.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        ds = sweep(system, {"waves.seed": np.array([1.0, 2.0, 1.0])}, tmp_path / "s.nc",
                   scheduler=client, point_function=record_digest)
    first, second, third = (str(m) for m in ds.message.values)
    assert (ds.status.values == "ok").all()
    assert first == third == digest(record) != second
