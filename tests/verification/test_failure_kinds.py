"""Line failure on every System that has lines (issue 12), beside the catenaries of the
vessel in waves (``test_line_failure.py``): jetty lines of a vessel (the made-up jetty
on the IEA semi of ``tests/unit/test_shore_mooring.py``), the legs of a spread mooring
(``spread3-chain-200m``, kind ``mooring``) and of a turret (``garzarios1997-fpso``, kind
``turret``) and the hawser of an SPM (``bernitsas1986-spm1``). Each breaks at a time and
at a tension (a limit or its MBL); the run goes on, records when and why, and the broken
part carries no load afterwards. Expected values come from the physics or from the same
run without the failure."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml
from resume_helpers import interrupted_and_resumed

from moorsim import api
from moorsim.analysis.simulate import simulate
from moorsim.io import casefile
from moorsim.model.case import InitialCondition
from moorsim.numerics.memory import rk4
from moorsim.system.terms.moorings import ShoreLines

CASES = Path(casefile.__file__).parents[1] / "cases"


def load(tmp_path: Path, raw: dict, failures: list[dict]) -> api.Loaded:
    """The case ``raw`` with ``failures`` (case-file entries), loaded from a file."""
    raw = {**raw, "failures": failures}
    path = tmp_path / f"case-{len(list(tmp_path.iterdir()))}.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    return api.load(str(path))


def bundled(name: str) -> dict:
    """The bundled case ``name`` as a mapping, its database path made absolute (it is
    written elsewhere)."""
    raw = casefile.read_raw(name)
    db = (raw.get("hydro") or {}).get("database")
    if db is not None:
        raw["hydro"] = {**raw["hydro"], "database": str(CASES / db)}
    return raw


def record(ds) -> list[tuple[str, float, str]]:
    """(component, time [s], reason) of each failure of a run."""
    return [(r["component"], r["time_s"], r["reason"]) for r in json.loads(ds.attrs["failures"])]


def crossing(t: np.ndarray, values: np.ndarray, limit: float) -> float:
    """First upward crossing of ``limit``, linear between samples [s]."""
    k = int(np.flatnonzero(values >= limit)[0])
    return float(t[k - 1] + (t[k] - t[k - 1]) * (limit - values[k - 1])
                 / (values[k] - values[k - 1]))


# -- jetty lines (VesselSystem) --------------------------------------------------------
AT_REST = InitialCondition(x_m=0.0, y_m=0.0, psi_rad=0.0)


def pulled(tmp_path, raw: dict, failures: list[dict]):
    """The system of ``raw`` under a steady 2 MN towards -y (off the jetty: its lines
    take it), released at rest at the origin (the lines at their pretension)."""
    return load(tmp_path, raw, failures).system.with_params({"steady_fy": -2e6})


def jetty(**changes) -> dict:
    """The semi on its catenaries and the made-up jetty (two lines J1, J2 of two 2 MN
    branches, 2e5 N pretension; two fenders), 60 s in steps of 0.1 s."""
    from tests.unit.test_shore_mooring import semi_jetty

    from moorsim.io.vessel_case import base_dir

    raw = semi_jetty()
    raw["hydro"]["wamit"] = str(base_dir("iea15-semi-decay") / raw["hydro"]["wamit"])
    raw["simulation"] = {"t_end_s": 60.0, "output_step_s": 0.1, "method": "RK4"}
    for key, value in changes.items():
        raw["mooring"]["jetty_lines"][0][key] = value
    return raw


def test_a_jetty_line_breaks_at_a_time_and_carries_nothing_after(tmp_path):
    intact = simulate(pulled(tmp_path, jetty(), []), initial=AT_REST)
    ds = simulate(pulled(tmp_path, jetty(), [{"line": "J1", "at_s": 20.0}]), initial=AT_REST)
    assert list(ds.event_kind.values) == ["break_J1"] and float(ds.event_time[0]) == 20.0
    assert record(ds) == [("J1", 20.0, "at 20 s")]
    after = ds.time.values > 20.0
    j1 = ds.jetty_tension.sel(jetty_line="J1").values
    assert np.all(j1[after] == 0.0) and j1[~after].min() > 1e5
    assert np.all(ds.jetty_utilisation.sel(jetty_line="J1").values[after] == 0.0)
    # up to the break the run is the intact one (the same steps); after it J2 takes more
    # of the load (measured: J2 1.15 MN intact at 60 s, 1.73 MN after J1 broke)
    np.testing.assert_array_equal(ds.x.values[~after], intact.x.values[~after])
    j2, j2_intact = (d.jetty_tension.sel(jetty_line="J2").values[-1] for d in (ds, intact))
    assert j2 > 1.2 * j2_intact
    assert list(ds.jetty_line.values) == ["J1", "J2"]


def test_a_jetty_line_breaks_at_its_mbl(tmp_path):
    # J1's branches of MBL 1.5e5 N (the line's 3e5 N): the steady load pulls it from its
    # 2e5 N pretension past 3e5 N (measured crossing of the intact run at 3.30 s)
    raw = jetty(mbl_N=1.5e5)
    intact = simulate(pulled(tmp_path, raw, []), initial=AT_REST)
    t_cross = crossing(intact.time.values, intact.jetty_tension.sel(jetty_line="J1").values,
                       3e5)
    ds = simulate(pulled(tmp_path, raw, [{"line": "J1", "when": "mbl"}]), initial=AT_REST)
    ((name, t_break, reason),) = record(ds)
    assert name == "J1" and reason.endswith("reached MBL 3e+05 N")
    assert abs(t_break - t_cross) <= 0.1  # within one step (measured: 4e-16 s)
    util = ds.jetty_utilisation.sel(jetty_line="J1").values
    (rec,) = json.loads(ds.attrs["failures"])
    before = ds.time.values <= rec["switch_time_s"] + 1e-9
    assert util[before][:-1].max() < 1.0 <= util[before][-1] < 1.01
    assert util[~before].max() == 0.0


def test_the_switched_jetty_sweep_has_no_broken_line(tmp_path):
    system = pulled(tmp_path, jetty(), [])
    broken = system.without_line("J1")
    assert broken.terms.data_of(ShoreLines, broken.params()).length.size == 1
    assert system.terms.data_of(ShoreLines, system.params()).length.size == 2
    y0 = np.zeros(len(system.state_names))
    y0[1] = -0.5  # off the jetty: J2 taut
    # the compiled RK4 sweep of the switched system against its reference rhs (10 steps
    # of 0.1 s, measured agreement 1e-15 m): both without J1, the trim kept
    np.testing.assert_allclose(broken.stepper("RK4")(0.0, y0, 0.1, 10),
                               rk4(broken.rhs, 0.0, y0, 0.1, 10), rtol=0, atol=1e-9)
    np.testing.assert_array_equal(broken.trim, system.trim)
    assert not np.allclose(broken.rhs(0.0, y0), system.rhs(0.0, y0))
    assert broken.line_mbl("J2") == system.line_mbl("J2") == 4e6


# -- spread mooring (kind mooring) -----------------------------------------------------
def spread(tmp_path, failures):
    return load(tmp_path, bundled("spread3-chain-200m"), failures).system


OFFSET = InitialCondition(from_equilibrium=1, dx_m=15.0)  # L1 swings 686 kN - 1.02 MN


def test_a_spread_leg_breaks_at_a_time(tmp_path):
    ds = simulate(spread(tmp_path, [{"line": "L1", "at_s": 50.0}]), t_end_s=200.0,
                  output_step_s=1.0)
    assert record(ds) == [("L1", 50.0, "at 50 s")] and float(ds.event_time[0]) == 50.0
    after = ds.time.values > 50.0
    l1 = ds.fairlead_tension.sel(line="L1").values
    assert np.all(l1[after] == 0.0) and np.all(l1[~after] > 8e5)  # 814 kN at rest
    assert np.all(ds.line_utilisation.sel(line="L1").values[after] == 0.0)
    # at rest before; then the steady 203 kN towards +x and L2, L3 (anchors at -x) pull
    # the hull off towards -x (measured: x -2.5 m at rest, -158 m at 200 s)
    x = ds.x.values
    assert np.ptp(x[~after]) < 1e-6 and x[-1] < x[0] - 100.0
    np.testing.assert_allclose(ds.utilisation.values, ds.line_utilisation.max("line"))


def test_a_spread_leg_breaks_at_a_tension_limit(tmp_path):
    # released 15 m off its equilibrium: L1 rises from 686 kN to 1.02 MN; a 950 kN limit
    # (the intact run's crossing at 0.1 s samples: measured 38.87 s)
    limit = 9.5e5
    ref = simulate(spread(tmp_path, []), t_end_s=60.0, output_step_s=0.1, initial=OFFSET)
    t_cross = crossing(ref.time.values, ref.fairlead_tension.sel(line="L1").values, limit)
    ds = simulate(spread(tmp_path, [{"line": "L1", "tension_N": limit}]), t_end_s=100.0,
                  output_step_s=1.0, initial=OFFSET)
    ((name, t_break, reason),) = record(ds)
    reached = float(reason.split()[1])
    assert name == "L1" and reason == f"tension {reached:.6g} N reached the limit 9.5e+05 N"
    # DOP853 locates the event's root: the tension there is the limit to the solver's
    # tolerance (printed to 6 digits: 950000 N), the time the crossing's to the 0.1 s
    # sampling of the reference (measured 4.5e-5 s)
    assert reached == pytest.approx(limit, rel=1e-6)
    assert abs(t_break - t_cross) < 0.01
    l1 = ds.fairlead_tension.sel(line="L1").values
    assert np.all(l1[ds.time.values > t_break] == 0.0) and l1.max() < limit


def test_resume_after_a_leg_broke_gives_the_same_record(tmp_path):
    system = spread(tmp_path, [{"line": "L1", "at_s": 50.0}])
    full = simulate(system, t_end_s=150.0, output_step_s=1.0)
    resumed, seen = interrupted_and_resumed(  # stopped after the break at 1/3
        lambda **kw: simulate(system, t_end_s=150.0, output_step_s=1.0, **kw),
        tmp_path / "run.ckpt.npz")
    assert min(seen) > 0.6  # the break was not integrated again
    assert resumed.attrs["failures"] == full.attrs["failures"]
    # the same integration from the same checkpointed state (measured: identical)
    np.testing.assert_allclose(resumed.x.values, full.x.values, rtol=0, atol=1e-9)
    assert np.all(resumed.fairlead_tension.sel(line="L1").values[resumed.time > 50] == 0)


# -- turret (kind turret) --------------------------------------------------------------
def test_a_turret_leg_breaks_at_a_time_and_the_next_at_its_limit(tmp_path):
    # the FPSO at rest in 2 kn from 180 deg: legs 1, 4 carry 1.545 MN, legs 2, 3 1.530 MN;
    # leg1 breaks at 200 s, then leg2 rises (to 1.5428 MN at 1000 s without a limit) and
    # breaks at a 1.535 MN limit (measured at 548.6 s): a cascade
    raw = bundled("garzarios1997-fpso")
    system = load(tmp_path, raw, [{"line": "leg1", "at_s": 200.0},
                                  {"line": "leg2", "tension_N": 1.535e6}]).system
    ds = simulate(system, t_end_s=1000.0)
    rec = record(ds)
    assert [r[0] for r in rec] == ["leg1", "leg2"] and rec[0][1:] == (200.0, "at 200 s")
    assert 200.0 < rec[1][1] < 1000.0 and "reached the limit 1.535e+06 N" in rec[1][2]
    assert float(rec[1][2].split()[1]) == pytest.approx(1.535e6, rel=1e-6)
    t = ds.time.values
    ten = ds.fairlead_tension
    assert np.all(ten.sel(line="leg1").values[t > 200.0] == 0.0)
    assert np.all(ten.sel(line="leg2").values[t > rec[1][1]] == 0.0)
    assert ten.sel(line="leg2").values[t <= rec[1][1]].max() < 1.535e6
    assert ds.line_utilisation.sel(line="leg3").values[-1] > 0.0
    assert list(ds.event_kind.values) == ["break_leg1", "break_leg2"]


# -- SPM hawser ------------------------------------------------------------------------
def test_the_hawser_breaks_and_the_tanker_drifts_off(tmp_path):
    # Bernitsas SPM 1 released near its unstable critical point: the hawser jerks
    # between 1.6 and 14 kN; it breaks at 100 s; the tanker then drifts with the current
    # (towards -x, as the current) and its relative velocity decays
    raw = bundled("bernitsas1986-spm1")
    ds = simulate(load(tmp_path, raw, [{"line": "hawser", "at_s": 100.0}]).system,
                  t_end_s=600.0)
    assert record(ds) == [("hawser", 100.0, "at 100 s")]
    after = ds.time.values > 100.0
    assert np.all(ds.tension.values[after] == 0.0) and ds.tension.values[~after].max() > 1e3
    assert np.all(ds.utilisation.values[after] == 0.0)
    lw = raw["hawser"]["working_length_m"]
    # measured: 236 m off the terminal at 300 s, 700 m at 600 s
    assert ds.line_length.values[-1] > 5 * lw
    # its speed through the water decays (measured: 1.35 m/s after the break, 0.71 at
    # 600 s) and it moves away all along
    assert abs(float(ds.u.values[-1])) < 0.7 * abs(float(ds.u.values[after][0]))
    assert np.all(np.diff(ds.line_length.values[after]) > 0.0)


def test_the_hawser_breaks_at_a_tension_limit(tmp_path):
    raw = bundled("bernitsas1986-spm1")
    ref = simulate(load(tmp_path, raw, []).system, t_end_s=400.0)
    limit = 0.9 * float(ref.tension.max())  # the run's first jerk above it
    t_cross = crossing(ref.time.values, ref.tension.values, limit)
    ds = simulate(load(tmp_path, raw, [{"line": "hawser", "tension_N": limit}]).system,
                  t_end_s=400.0)
    ((name, t_break, reason),) = record(ds)
    # the reason gives the tension to 6 digits
    assert name == "hawser" and float(reason.split()[1]) == pytest.approx(limit, rel=1e-5)
    # the root of the event against the reference's linear crossing between its output
    # samples (L/(20 Uc) = 2.27 s apart: measured 0.46 s)
    assert abs(t_break - t_cross) < 1.0
    assert np.all(ds.tension.values[ds.time.values > t_break] == 0.0)
    assert "break_hawser" in list(ds.event_kind.values)
    sb = raw["hawser"]["breaking_strength_N"]
    np.testing.assert_allclose(ref.utilisation.values, ref.tension.values / sb, rtol=1e-14)


def test_the_hawser_mbl_is_its_breaking_strength(tmp_path):
    # when: mbl on the hawser: the event 1 - T / Sb with Sb the hawser's breaking
    # strength (3.03 MN here, far above the run's 15 kN: the event is checked, not run);
    # none once the hawser broke
    raw = bundled("bernitsas1986-spm1")
    system = load(tmp_path, raw, [{"line": "hawser", "when": "mbl"}]).system
    (event,) = [e for e in system.events() if e.__name__ == "break_hawser"]
    y = system.rest_state([-90.0, 5.0, 0.1])
    ten = system.hawser_tension("hawser", y)
    assert ten > 0 and system.hawser_mbl("hawser") == raw["hawser"]["breaking_strength_N"]
    assert event(0.0, y) == pytest.approx(1.0 - ten / 3027571.0, rel=1e-15)
    broken, info = event.switch(0.0, y)
    assert info == {"component": "hawser", "reason": f"tension {ten:.6g} N reached MBL "
                                                     "3.028e+06 N"}
    assert broken.events() == [] and broken.hawser_tension("hawser", y) == 0.0
    assert np.all(broken.rhs(0.0, y)[3:] != system.rhs(0.0, y)[3:])
