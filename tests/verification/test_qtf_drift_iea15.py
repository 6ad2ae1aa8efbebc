"""The full difference-frequency QTF drift (``waves.drift: qtf``) on the IEA 15 MW
VolturnUS-S semi on its three catenaries (bundled case ``iea15-semi-jonswap``) with the
platform's real WAMIT ``.12d`` (tests/data/iea15_wamit, 0 deg heading only): over an
irregular head sea the slowly varying surge force averages to the mean drift.
PREDICTED: nothing tuned."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from moorsim import api
from moorsim.analysis.simulate import simulate
from moorsim.io.wamit_drift import add_second_order
from moorsim.physics.waves import irregular, jonswap
from moorsim.system.vessel import VesselSystem

pytestmark = pytest.mark.slow

QTF = (Path(__file__).resolve().parents[1] / "data" / "iea15_wamit"
       / "IEA-15-240-RWT-UMaineSemi.12d")


@pytest.fixture(scope="module")
def semi():
    case = api.load("iea15-semi-jonswap").case
    db = add_second_order(case.body.database.copy(), {"12d": QTF}, "period", 1025.0,
                          9.80665, 1.0)
    return dataclasses.replace(case, body=dataclasses.replace(case.body, database=db))


@pytest.mark.skipif(not QTF.is_file(), reason="IEA-15 .12d file absent")
def test_the_qtf_surge_force_averages_to_the_mean_drift(semi):
    # JONSWAP Hs 6 m, Tp 10 s from ahead, 100 components in the QTF's 0.25-2.5 rad/s,
    # 60 s ramp then 1200 s (RK4 0.2 s, state-space radiation, catenaries). The record
    # mean of the surge drift along the simulated motion (the off-diagonal terms average
    # out over the record, the diagonal is the mean drift sum_j a_j^2 T_jj) within 5 % of
    # the mean drift (measured -1.0 %; the slow force's standard deviation is 2.6 times
    # its mean, and the semi sits 1.9 m down-wave on average). The 5 % covers the
    # difference-frequency periods up to ~1000 s that a 1200 s record cannot average.
    waves = irregular(lambda w: jonswap(w, 6.0, 10.0), 100, 0.25, 2.5, 1, 0.0, depth=200.0,
                      g=9.80665, ramp_s=60.0)
    settings = dataclasses.replace(semi.simulation, time_step_s=0.2)
    system = VesselSystem(dataclasses.replace(semi, waves=waves, drift="qtf",
                                              simulation=settings))
    ds = simulate(system, t_end_s=1260.0, output_step_s=0.5)
    keep = ds.time.values >= 60.0
    states = zip(ds.time.values[keep], ds.x.values[keep], ds.y.values[keep],
                 ds.psi.values[keep], strict=True)
    surge = np.array([system.drift_force(t, x, y, psi)[0] for t, x, y, psi in states])
    mean = system.mean_drift(np.zeros(6))[0]
    assert mean > 0  # head seas push the semi down-wave
    assert surge.mean() == pytest.approx(mean, rel=0.05)
    assert surge.std() > mean  # a slowly varying force, not a steady one
    assert ds.x.values[keep].mean() > 0.0
