"""Every analysis command of the CLI on every case kind, through the same code path (the
one loader and the one System): stability, simulate, continue, chart and sweep on an SPM
case, a turret case and a spread mooring case, each result read back and drawn by
``moorsim plot``."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from moorsim.io.results import read_dataset

KINDS = {  # case, simulate options, continuation parameter, two chart/sweep keys
    "spm": ("bernitsas1986-spm1", ["--t-end-nd", "2", "--initial", "dpsi_deg=3"],
            "current_speed:0.5:1.5", ("current.speed_kn=1:3:3", "vessel.fairlead_x_m=20:35:3")),
    "turret": ("garzarios1997-fpso", ["--t-end-nd", "2", "--initial", "dpsi_deg=3"],
               "turret.x_L:0.30:0.40", ("turret.x_L=0.30:0.40:3", "depth_m=400:2000:3")),
    "mooring": ("spread3-chain-200m", ["--t-end", "300", "--initial", "dx_m=10"],
                "steady_fx:1e5:4e5", ("steady_fx=1e5:3e5:3", "steady_fy=0:1e5:3")),
}


def run(*args: str, cwd=None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "moorsim", *args], capture_output=True,
                          text=True, timeout=300, cwd=cwd)


def plotted(path) -> list:
    """``moorsim plot`` of a result: the PNG files it wrote (non-empty)."""
    res = run("plot", str(path))
    assert res.returncode == 0, res.stderr
    pngs = sorted(path.parent.glob(path.stem + "_*.png"))
    assert pngs and all(p.stat().st_size > 1000 for p in pngs)
    return pngs


@pytest.mark.parametrize("kind", KINDS)
def test_stability(kind):
    case = KINDS[kind][0]
    res = run("stability", case, "--format", "json")
    assert res.returncode == 0, res.stderr
    doc = json.loads(res.stdout)
    assert doc["equilibria"]
    assert all(len(e["eigenvalues_nd"]) == len(e["eigenvalues_per_s"])
               for e in doc["equilibria"])


@pytest.mark.parametrize("kind", KINDS)
def test_simulate_and_plot(kind, tmp_path):
    case, options = KINDS[kind][:2]
    out = tmp_path / "sim.nc"
    res = run("simulate", case, *options, "-o", str(out), "--no-plot")
    assert res.returncode == 0, res.stderr
    ds = read_dataset(out)
    assert ds.attrs["analysis"] == "simulate" and ds.sizes["time"] > 10
    assert all(np.isfinite(ds[s].values).all() for s in ("x", "y", "psi"))
    assert ds.psi.values[0] != pytest.approx(ds.psi.values[-1], abs=1e-9) or kind == "mooring"
    plotted(out)


@pytest.mark.parametrize("kind", KINDS)
def test_continue_and_plot(kind, tmp_path):
    case, _, param, _ = KINDS[kind]
    out = tmp_path / "cont.nc"
    res = run("continue", case, "--param", param, "-o", str(out))
    assert res.returncode == 0, res.stderr
    ds = read_dataset(out)
    name, start, stop = param.split(":")
    assert ds.attrs["analysis"] == "continuation" and ds.attrs["parameter"] == name
    assert ds.mu.attrs["long_name"] == name
    # the branches span the asked range (in the parameter's own units)
    assert np.nanmin(ds.mu.values) <= float(start) and np.nanmax(ds.mu.values) >= float(stop)
    plotted(out)


@pytest.mark.parametrize("kind", KINDS)
def test_chart_and_plot(kind, tmp_path):
    case, keys = KINDS[kind][0], KINDS[kind][3]
    out = tmp_path / "chart.nc"
    res = run("chart", case, "--param", keys[0], "--param", keys[1], "--no-loci",
              "-o", str(out))
    assert res.returncode == 0, res.stderr
    ds = read_dataset(out)
    assert ds.attrs["analysis"] == "chart" and ds.n_equilibria.shape == (3, 3)
    assert np.isfinite(ds.n_equilibria.values).all() and (ds.n_equilibria.values >= 1).all()
    plotted(out)


@pytest.mark.parametrize("kind", KINDS)
def test_sweep_and_plot(kind, tmp_path):
    case, keys = KINDS[kind][0], KINDS[kind][3]
    out = tmp_path / "sweep.nc"
    res = run("sweep", case, "--param", keys[0], "--param", keys[1], "-o", str(out))
    assert res.returncode == 0, res.stderr
    ds = read_dataset(out)
    assert ds.attrs["analysis"] == "sweep" and (ds.status.values == "ok").all()
    assert len(ds.attrs["case_hash"]) == 16
    # the sweep's fields come from the system's outputs, for every kind
    assert np.isfinite(ds.tension_1.values).all() and (ds.tension_1.values > 0).all()
    chart = run("chart", case, "--param", keys[0], "--param", keys[1], "--no-loci",
                "-o", str(tmp_path / "chart.nc"))
    assert chart.returncode == 0, chart.stderr
    # the same counts as the chart of the same grid (one code path)
    np.testing.assert_array_equal(ds.n_equilibria.values,
                                  read_dataset(tmp_path / "chart.nc").n_equilibria.values)
    plotted(out)


def test_vessel_in_waves_through_the_same_commands(tmp_path):
    # the vessel kind on the same loader and commands: stability (eigenvalues with the
    # radiation states), simulate (fixed-step RK4, statistics in waves), rao, plot
    case = "oes-sphere-decay"
    res = run("stability", case, "--format", "json")
    assert res.returncode == 0, res.stderr
    eq = json.loads(res.stdout)["equilibria"][0]
    # the five fixed DOFs give zero eigenvalues (non-hyperbolic); heave and its radiation
    # states (2 + the fitted order) are damped
    assert eq["type"] == "non-hyperbolic" and len(eq["eigenvalues_per_s"]) > 12
    out = tmp_path / "decay.nc"
    res = run("simulate", case, "--t-end", "20", "-o", str(out))
    assert res.returncode == 0, res.stderr
    ds = read_dataset(out)
    assert ds.z.attrs["units"] == "m" and ds.z.values[0] == pytest.approx(1.0)
    assert abs(ds.z.values).max() <= 1.0 + 1e-9  # a decay never exceeds its start
    assert json.loads(ds.attrs["settings"])["method"] == "RK4"
    plotted(out)
    rao = tmp_path / "rao.nc"
    res = run("rao", case, "--omega", "0.2:3.0:15", "-o", str(rao))
    assert res.returncode == 0, res.stderr
    assert "heave" in res.stdout
    r = read_dataset(rao)
    assert r.attrs["analysis"] == "rao" and r.rao_amplitude.sel(dof="heave").max() > 1.0
    plotted(rao)
    bad = run("rao", case, "--omega", "0:3:15")
    assert bad.returncode == 2 and "--omega" in bad.stderr
    wrong = run("rao", "bernitsas1986-spm1")
    assert wrong.returncode == 2 and "vessel" in wrong.stderr
