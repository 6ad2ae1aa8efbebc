"""Simulated behaviours of Bernitsas & Papoulias (1986), Section III (Figs. 2-12).

The paper gives no numbers for its simulations; these tests assert the verdicts it states:
SPM 1 attracted by its 2nd critical point (Fig. 2), SPM 4/5 galloping for a long time
before settling at their single point (Figs. 8-9), SPM 6 reaching a limit cycle about its
unstable point (Figs. 10-12), whose distance x/L stays inside the axis range of Fig. 11
(-0.70 to -0.42).
"""

from __future__ import annotations

import numpy as np
import pytest

from moorsim.analysis.simulate import simulate
from moorsim.analysis.stability import stability


def _final_state(ds) -> np.ndarray:
    return np.array([float(ds[s][-1]) for s in ("x", "y", "psi", "u", "v", "r")])


@pytest.mark.parametrize("n,k", [(1, 2), (2, 2), (3, 2)])
def test_barge_attracted_by_stable_oblique_point(spm, n, k):
    loaded = spm(n)
    stab = stability(loaded.system)
    ds = simulate(loaded.system, stab=stab)
    assert ds.attrs["verdict"] == "equilibrium"
    assert ds.attrs["verdict_equilibrium"] == k
    assert bool(stab.stable.sel(equilibrium=k))
    # the long simulation ends where `equilibria` put the point
    end = _final_state(ds)
    eq = np.array([float(stab[s].sel(equilibrium=k)) for s in ("x", "y", "psi")])
    assert np.abs(end[:2] - eq[:2]).max() < 2e-3 * loaded.system.length_m
    assert abs(end[2] - eq[2]) < 2e-3


@pytest.mark.parametrize("n", [4, 5])
def test_skeg_barge_gallops_then_settles(spm, n):
    ds = simulate(spm(n).system)
    assert ds.attrs["verdict"] == "equilibrium"
    assert ds.attrs["verdict_equilibrium"] == 1
    # "galloping over a significant period of time": ten or more slow sway cycles
    assert ds.attrs["verdict_slow_cycles"] >= 10


@pytest.mark.slow
def test_tanker_reaches_limit_cycle(spm):
    loaded = spm(6)
    ds = simulate(loaded.system)
    assert ds.attrs["verdict"] == "limit cycle"
    period_nd = ds.attrs["limit_cycle_period_nd"]
    # linear estimate of the period 2 pi / Im(lambda_5,6) = 2 pi / 0.4774 = 13.2 L/Uc;
    # the nonlinear cycle is slower. Measured: 15.67 L/Uc (3959 s), sway amplitude 0.165 L.
    assert 13.2 < period_nd < 18.0
    amp_y = ds.attrs["limit_cycle_amplitude_y"] / loaded.system.length_m
    assert 0.10 < amp_y < 0.25
    last = ds.time_nd >= ds.time_nd[-1] - 2 * period_nd
    assert float(ds.x_L[last].min()) > -0.70 and float(ds.x_L[last].max()) < -0.42
    # the unstable equilibrium is left: the cycle does not pass through it
    assert float(ds.tension[last].max()) > 2 * float(stability(loaded.system).tension[0])


def _state_at_event(ds, system, t: float) -> np.ndarray:
    """The state at event time ``t``: integrated (same method and rtol as the run) from the
    last output sample before it. Interpolating the output grid instead is up to 20 % off
    in tension at a taut-snap event (71.8 kN against 60 kN), too coarse to test a root."""
    import json

    from moorsim.numerics.integrate import integrate

    settings = json.loads(ds.attrs["settings"])
    i = int(np.searchsorted(ds.time.values, t, side="right")) - 1
    y0 = np.array([float(ds[s][i]) for s in system.state_names])
    t0 = float(ds.time[i])
    if t == t0:
        return y0
    sol = integrate(system.rhs, (t0, t), y0, settings["method"], None, settings["rtol"],
                    settings["rtol"] * system.state_scales())
    return sol.y[-1]


def test_slack_and_tension_limit_events(spm):
    from moorsim.model import InitialCondition

    # released 5 m off the unstable point of SPM 1: the hawser snaps taut and goes slack
    loaded = spm(1)
    init = InitialCondition(from_equilibrium=1, dy_m=5.0, dpsi_rad=0.0873)
    ds = simulate(loaded.system, t_end_s=1000.0, initial=init, tension_limit_N=60e3)
    kinds = list(ds.event_kind.values)
    assert "slack" in kinds and "tension_limit" in kinds
    system = loaded.system
    lw = system.case.hawser.working_length_m
    for t, kind in zip(ds.event_time.values, kinds, strict=True):
        line = system.line(_state_at_event(ds, system, float(t)))
        # each event is a root of its event function: measured (rtol 1e-8, 48 events) the
        # slack length is lw within 2.5e-7 m and the tension 60 kN within 2.6e-3 N
        if kind == "slack":
            assert float(line.length_m) == pytest.approx(lw, abs=1e-6)
        else:
            assert kind == "tension_limit"
            assert float(line.tension_N) == pytest.approx(60e3, abs=1e-2)


def test_blowup_stops_with_verdict_not_nan():
    from moorsim import api

    # a strongly anti-damped yaw (positive N_r) makes the barge spin up without bound
    loaded = api.load("bernitsas1986-spm4", ["vessel.manoeuvring.hull.N.r=0.5"])
    ds = simulate(loaded.system, t_end_s=20000.0)
    assert ds.attrs["verdict"] == "diverges"
    for name in ("x", "y", "psi", "u", "v", "r", "tension"):
        assert np.all(np.isfinite(ds[name].values))


def test_checkpoint_resume_gives_the_same_result(spm, tmp_path):
    system = spm(4).system
    ckpt = tmp_path / "run.ckpt.npz"
    full = simulate(system, t_end_s=1000.0)

    class Stop(Exception):
        pass

    def interrupt(frac: float) -> None:
        if frac >= 0.5:
            raise Stop

    with pytest.raises(Stop):
        simulate(system, t_end_s=1000.0, progress=interrupt, checkpoint=ckpt)
    assert ckpt.exists()
    seen: list[float] = []
    resumed = simulate(system, t_end_s=1000.0, progress=seen.append, checkpoint=ckpt)
    assert min(seen) > 0.5  # the first half was not integrated again
    assert not ckpt.exists()
    np.testing.assert_allclose(resumed.y.values, full.y.values, rtol=0, atol=1e-6)


def test_wind_drift_table_example_settles_where_equilibria_says():
    from moorsim import api

    loaded = api.load("example-tanker-wind-drift")
    stab = stability(loaded.system)
    assert stab.sizes["equilibrium"] == 1 and bool(stab.stable[0])
    ds = simulate(loaded.system, stab=stab)
    assert ds.attrs["verdict"] == "equilibrium"
    end = _final_state(ds)
    assert abs(end[2] - float(stab.psi[0])) < 1e-4
    assert np.hypot(end[0] - float(stab.x[0]), end[1] - float(stab.y[0])) < 0.05
