"""Dynamic lines through MoorDyn against the quasi-static line engine (issue 12): the
IEA-15 semi (bundled ``iea15-semi-decay``, three catenaries) in free decay with
``mooring.line_dynamics: moordyn``. In a slow surge the dynamic fairlead tensions agree
with the quasi-static ones at the same states; in a fast heave they do not (line
inertia, drag and damping), so the agreement test can fail; the coupling's order."""

from __future__ import annotations

import numpy as np
import pytest

from moorsim import api
from moorsim.analysis.simulate import simulate

pytest.importorskip("moordyn")
CASE = "iea15-semi-decay"


def decay(t_end_s: float, *initial: str, step: str | None = None):
    """The dynamic run of the semi from the offsets ``initial`` (``field=value``)."""
    sets = ["mooring.line_dynamics=moordyn", "simulation.initial.dpitch_deg=0",
            *(f"simulation.initial.{i}" for i in initial)]
    if step is not None:
        sets.append(f"simulation.time_step_s={step}")
    return simulate(api.load(CASE, overrides=sets).system, t_end_s=t_end_s)


def relative(ds) -> tuple[float, float]:
    """(largest, mean) |dynamic - quasi-static| fairlead tension over the largest and the
    mean quasi-static tension."""
    dyn, qs = ds.fairlead_tension.values, ds.fairlead_tension_quasi_static.values
    return float(np.abs(dyn - qs).max() / qs.max()), float(np.abs(dyn - qs).mean() / qs.mean())


@pytest.fixture(scope="module")
def surge():
    return decay(150.0, "dx_m=10.0")


def test_slow_surge_agrees(surge):
    """10 m surge decay (period about 2 min, speed up to 0.47 m/s): measured largest
    difference 1.54 % of the largest tension, mean 0.33 % (MoorDyn at rest is already
    0.4 % below the catenaries' vertical load: 20 segments, seabed contact); tolerances
    3 % and 0.7 %."""
    big, mean = relative(surge)
    assert big < 0.03
    assert mean < 0.007
    assert np.ptp(surge.x.values) > 15.0  # the surge did happen (measured 20.1 m)


def test_fast_heave_differs():
    """3 m heave decay (period about 20 s, fairleads at about 1 m/s): measured largest
    difference 6.1 %, mean 2.2 %: more than twice the slow tolerances (3 %, 0.7 %)."""
    big, mean = relative(decay(60.0, "dz_m=3.0"))
    assert big > 0.045
    assert mean > 0.014


def test_outputs_are_the_dynamic_tensions(surge):
    """The run's ``tension`` is the largest MoorDyn tension, statistics-ready, and the
    utilisation is over the MBL (2.2e7 N)."""
    np.testing.assert_array_equal(surge.tension.values, surge.fairlead_tension.values.max(0))
    np.testing.assert_allclose(surge.line_utilisation.values,
                               surge.fairlead_tension.values / 2.2e7, rtol=1e-12)
    assert "MoorDyn" in surge.fairlead_tension.attrs["long_name"]


def test_coupling_order():
    """First order in the outer step (module docstring of moorsim.system.moordyn_lines):
    5 deg pitch decay over 30 s at h = 0.1, 0.05, 0.025 s; the ratio of successive
    differences of surge and pitch measured 2.08-2.09 (order 1.06); allowed 1.7-2.5 (order
    0.77-1.32): second order (ratio 4) would fail."""
    runs = [decay(30.0, "dpitch_deg=5.0", step=h) for h in ("0.1", "0.05", "0.025")]
    motion = [np.stack([r.x.values, r.pitch.values]) for r in runs]
    e1 = np.abs(motion[0] - motion[1]).max(axis=1)
    e2 = np.abs(motion[1] - motion[2]).max(axis=1)
    assert np.all((e1 / e2 > 1.7) & (e1 / e2 < 2.5))
