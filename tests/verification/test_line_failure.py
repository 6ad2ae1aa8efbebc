"""Line failure in the wave time domain (issue 12): a line of the IEA-15 VolturnUS-S semi
(bundled ``iea15-semi-decay``: three catenaries 120 deg apart, L1 on the -x side) breaks at
a time or when its tension reaches a limit; the run goes on with the transient and records
when and why. Every expected value is from the physics or from the same run without the
failure, not from a stored output."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import yaml
from resume_helpers import interrupted_and_resumed

from moorsim import api
from moorsim.analysis.simulate import simulate
from moorsim.numerics.memory import rk4
from moorsim.system.terms.moorings import CatenaryLines

CASE = Path(api.__file__).parent / "cases" / "iea15-semi-decay.yaml"
REGULAR = {"spectrum": "regular", "height_m": 8.0, "period_s": 10.0, "ramp_s": 30.0}


def semi(tmp_path: Path, failures: list[dict], waves: dict | None = None,
         weak_mbl_N: float | None = None, **simulation) -> api.Loaded:
    """The semi at rest on its lines (no pitch offset), with ``failures`` (case-file
    entries), optional waves, L1 of a weaker type and simulation settings."""
    raw = yaml.safe_load(CASE.read_text())
    if weak_mbl_N is not None:
        types = raw["mooring"]["line_types"]
        types["weak"] = {**types["main"], "mbl_N": weak_mbl_N}
        raw["mooring"]["lines"][0]["type"] = "weak"
    raw["hydro"]["wamit"] = str((CASE.parent / raw["hydro"]["wamit"]).resolve())
    raw["simulation"] = {"t_end_s": 150.0, "output_step_s": 0.1, **simulation}
    raw["failures"] = failures
    if waves:
        raw["waves"] = waves
    path = tmp_path / f"semi-{len(list(tmp_path.iterdir()))}.yaml"
    path.write_text(yaml.safe_dump(raw))
    return api.load(str(path))


def test_time_failure_is_exact_and_the_semi_drifts_off(tmp_path):
    ds = simulate(semi(tmp_path, [{"line": "L1", "at_s": 50.05}]).system)
    # the event time is the given one exactly (the integration is split there)
    assert list(ds.event_kind.values) == ["break_L1"]
    assert float(ds.event_time[0]) == 50.05
    record = json.loads(ds.attrs["failures"])
    assert [(r["component"], r["time_s"], r["reason"]) for r in record] == [
        ("L1", 50.05, "at 50.05 s")]
    # the output grid stays the uniform 0.1 s one (no sample at the break between two)
    np.testing.assert_allclose(np.diff(ds.time.values), 0.1, rtol=1e-9)
    after = ds.time.values > 50.05
    t1 = ds.fairlead_tension.sel(line="L1").values
    assert np.all(t1[after] == 0.0) and np.all(t1[~after] > 2.4e6)  # 2.44 MN at rest
    assert np.all(ds.line_utilisation.sel(line="L1").values[after] == 0.0)
    # the transient: L2 and L3 (anchors at +x) pull the semi away from L1's side, along
    # +x by symmetry (measured: x = 0.0003 m at the break, 44.5 m at 100 s, 139 m at 150 s)
    x, y = ds.x.values, ds.y.values
    assert abs(x[~after][-1]) < 0.01 and x[-1] > 100.0
    assert np.all(np.diff(x[after][:200]) >= -1e-9)  # moving off from the start
    assert np.abs(y).max() < 1e-6 * x[-1]


def test_switched_sweep_has_no_broken_line(tmp_path):
    system = semi(tmp_path, []).system
    broken = system.without_line("L1")
    lines = broken.terms.data_of(CatenaryLines, broken.params()).lines
    assert lines.L.size == 2
    assert system.terms.data_of(CatenaryLines, system.params()).lines.L.size == 3
    y0 = np.zeros(len(system.state_names))
    y0[0] = 5.0
    # the compiled RK4 sweep of the switched system against the reference rhs (10 steps
    # of 0.1 s; measured agreement 3e-11): both without L1, the trim of 3 lines kept
    np.testing.assert_allclose(broken.stepper("RK4")(0.0, y0, 0.1, 10),
                               rk4(broken.rhs, 0.0, y0, 0.1, 10), rtol=0, atol=1e-8)
    np.testing.assert_array_equal(broken.trim, system.trim)
    assert not np.allclose(broken.rhs(0.0, y0), system.rhs(0.0, y0))


def _crossing(t: np.ndarray, tension: np.ndarray, limit: float) -> float:
    """First upward crossing of ``limit`` [N], linear between samples [s]."""
    k = int(np.flatnonzero(tension >= limit)[0])
    return float(t[k - 1] + (t[k] - t[k - 1]) * (limit - tension[k - 1])
                 / (tension[k] - tension[k - 1]))


def test_tension_failure_within_one_step_of_the_crossing(tmp_path):
    # a regular wave from -x ramped up over 30 s: L1's tension grows from 2.44 MN at rest
    # to 2.52 MN; a 2.49 MN limit (measured crossing of the intact run: 31.08 s)
    limit = 2.49e6
    ref = simulate(semi(tmp_path, [], REGULAR, t_end_s=40.0).system)
    t_cross = _crossing(ref.time.values, ref.fairlead_tension.sel(line="L1").values, limit)
    # the failure run outputs every 0.5 s with steps of 0.1 s: the event is refined to
    # the steps (and the steps are the reference's, so its 0.1 s samples are exact)
    ds = simulate(semi(tmp_path, [{"line": "L1", "tension_N": limit}], REGULAR,
                       t_end_s=40.0, output_step_s=0.5, time_step_s=0.1).system)
    assert list(ds.event_kind.values) == ["break_L1"]
    t_break = float(ds.event_time[0])
    assert abs(t_break - t_cross) <= 0.1  # one step (measured: 2.5e-13 s)
    (rec,) = json.loads(ds.attrs["failures"])
    assert rec["component"] == "L1" and rec["time_s"] == t_break
    reached = float(rec["reason"].split()[1])
    assert rec["reason"] == f"tension {reached:.6g} N reached the limit 2.49e+06 N"
    assert limit <= reached < 1.01 * limit  # at the step after the crossing
    t1 = ds.fairlead_tension.sel(line="L1").values
    assert np.all(t1[ds.time.values > t_break + 0.1] == 0.0)
    assert float(ref.fairlead_tension.sel(line="L1")[-1]) > 0.0


def test_mbl_failure_names_the_mbl(tmp_path):
    # L1 of a weak type (MBL 2.49 MN, else as the chain): breaks at its MBL in the same
    # wave as above; the others keep 22 MN
    ds = simulate(semi(tmp_path, [{"line": "L1", "when": "mbl"}], REGULAR, t_end_s=40.0,
                       weak_mbl_N=2.49e6).system)
    (rec,) = json.loads(ds.attrs["failures"])
    assert rec["component"] == "L1" and rec["reason"].endswith("reached MBL 2.49e+06 N")
    # intact to the step after the crossing (where the run switched, on the output grid
    # here: steps of the output step), 0 after
    before = ds.time.values <= rec["switch_time_s"] + 1e-9
    util = ds.line_utilisation.sel(line="L1").values
    assert rec["time_s"] < rec["switch_time_s"] <= rec["time_s"] + 0.1
    assert util[before][:-1].max() < 1.0 <= util[before][-1] < 1.001
    assert util[~before].max() == 0.0
    np.testing.assert_allclose(ds.utilisation.values, ds.line_utilisation.max("line"))
    assert float(ds.line_utilisation.sel(line="L2").max()) < 0.12  # 2.4 MN of 22 MN
    assert "utilisation_L1" in ds.channel.values and "tension_L1" in ds.channel.values


def test_resume_after_a_break_gives_the_same_record(tmp_path):
    system = semi(tmp_path, [{"line": "L1", "at_s": 50.0}]).system
    full = simulate(system)
    resumed, seen = interrupted_and_resumed(  # stopped after the break at 1/3
        lambda **kw: simulate(system, **kw), tmp_path / "run.ckpt.npz")
    assert min(seen) > 0.6  # the break was not integrated again
    assert resumed.attrs["failures"] == full.attrs["failures"]
    np.testing.assert_array_equal(resumed.event_time.values, full.event_time.values)
    # the same to rounding (the resumed sweep's catenaries start cold rather than from
    # the last step's solution: measured 4e-8 N in 1.9 MN, 2e-14)
    np.testing.assert_allclose(resumed.x.values, full.x.values, rtol=0, atol=1e-9)
    np.testing.assert_allclose(resumed.fairlead_tension.values,
                               full.fairlead_tension.values, rtol=1e-12, atol=0)
    assert np.all(resumed.fairlead_tension.sel(line="L1").values[resumed.time > 50.05] == 0)
