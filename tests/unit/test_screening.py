"""Frequency-domain screening (analysis/screening.py) against the one-sea-state
response of analysis/frequency.py: the same linearisation, RAOs and moments, batched.
The agreement is that of two orders of summation: relative 1e-10 (measured 1e-15)."""

from __future__ import annotations

import dataclasses
import subprocess
import sys

import numpy as np
import pytest

from moorsim import api
from moorsim.analysis.frequency import response
from moorsim.analysis.screening import screen
from moorsim.physics.waves import jonswap
from moorsim.system.vessel import VesselSystem

W = np.linspace(0.05, 3.5, 300)


@pytest.fixture(scope="module")
def semi():
    return api.load("iea15-semi-jonswap").system


def _one(system, hs, tp, heading, gamma=None):
    return response(system, W, jonswap(W, hs, tp, gamma), heading).significant.values


def test_each_sea_state_is_its_own_response(semi):
    hs = np.array([2.0, 6.0, 11.0, 4.5])
    tp = np.array([6.0, 10.0, 16.0, 8.0])
    heading = np.radians([0.0, 30.0, 90.0, 30.0])
    ds = screen(semi, hs, tp, heading, omega=W)
    for i in range(hs.size):
        ref = _one(semi, hs[i], tp[i], heading[i])
        assert np.allclose(ds.significant.values[i], ref, rtol=1e-10, atol=1e-14)
    assert np.all(ds.significant.values[2] > ds.significant.values[0])  # a bigger sea


def test_quadratic_damping_is_linearised_per_sea_state(semi):
    body = dataclasses.replace(semi.case.body,
                               quadratic_damping=np.array([0, 0, 4e6, 0, 0, 0.0]))
    system = VesselSystem(dataclasses.replace(semi.case, body=body))
    ds = screen(system, [3.0, 9.0], [9.0, 14.0], 0.0, gamma=2.0, omega=W)
    for i, (hs, tp) in enumerate(((3.0, 9.0), (9.0, 14.0))):
        assert np.allclose(ds.significant.values[i], _one(system, hs, tp, 0.0, 2.0),
                           rtol=1e-10, atol=1e-14)
    plain = screen(semi, [9.0], [14.0], 0.0, gamma=2.0, omega=W)
    assert ds.significant.values[1, 2] < plain.significant.values[0, 2]  # damped heave


def test_the_cli_screens_a_grid_and_names_the_worst(tmp_path):
    def run(*args):
        return subprocess.run([sys.executable, "-m", "moorsim", "screen",
                               "iea15-semi-jonswap", *args], capture_output=True, text=True)

    path = tmp_path / "screen.nc"
    res = run("--hs", "2:10:5", "--tp", "6:16:6", "--heading-deg", "0,90", "-o", str(path))
    assert res.returncode == 0, res.stderr
    assert "60 sea states" in res.stdout and "worst sea state" in res.stdout
    assert path.is_file()
    bad = run("--heading-deg", "x")
    assert bad.returncode == 2 and "--heading-deg" in bad.stderr
    assert len(bad.stderr.strip().splitlines()) == 1
