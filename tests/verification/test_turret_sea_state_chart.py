"""Which sea states make the turret position unstable: the catastrophe chart of the
Garza-Rios & Bernitsas (1997) FPSO (bundled ``garzarios1997-fpso``, P_H 2.5 % ABS, the
paper's region I at x_T 0.40 L, 1000 m in calm water) with the mean wave drift of a
JONSWAP sea (Tp 10 s, gamma 3.3; the hull's panel drift table) among the slow-motion
loads, over (Hs, wave direction; the current flows towards 180 deg, so 180 deg is waves
with the current) and over (turret position, Hs).

The numbers are moorsim's own (REGRESSION SNAPSHOTS; the paper has no waves): the drift
yaw moment turns a tanker beam-on to the waves, against the turret's weathervaning, so a
sea destabilises the aligned heading: a Hopf (region III) from Hs 1.3 m in head seas and
from under 1 m in oblique seas; aft of the static limit (x_T 0.344 L) the pitchfork pair
B/B' loses its stability too (region II to V)."""

from __future__ import annotations

import pytest
from scipy.optimize import brentq

from moorsim import api, cli
from moorsim.analysis.chart import chart_grid
from moorsim.analysis.stability import stability
from moorsim.errors import CaseError

CASE = "garzarios1997-fpso"
HS_STAR = 1.315  # [m] the Hopf boundary in head seas (measured 1.3148 m)


@pytest.fixture(scope="module")
def system():
    return api.load(CASE, ["legs.pretension.percent_mbl=2.5"]).system


def _growth(system, hs: float, direction: float = 180.0) -> float:
    """Largest real part of the aligned equilibrium's eigenvalues [1/s]."""
    st = stability(system.with_params({"waves.hs_m": hs, "waves.direction_deg": direction}))
    return float(st.eigenvalue_real.values[0].max())


def test_chart_over_hs_and_wave_direction(system):
    ds = chart_grid(system, ("waves.hs_m", "waves.direction_deg"), [0.0, 1.0, 2.0],
                    [180.0, 135.0])
    # calm: region I; Hs 1 m: still I with the current, Hopf 45 deg off it; Hs 2 m: Hopf
    assert ds.region.values.tolist() == [["I", "I"], ["I", "III"], ["III", "III"]]
    assert (ds.n_equilibria.values == 1).all()


def test_the_hopf_boundary_in_head_seas(system):
    # the region boundary crossed where A's slow yaw pair crosses the axis: measured
    # Hs* = 1.315 m (regression snapshot; 0.97 m 15 deg off the current, 0.63 m at
    # 30 deg, 0.48 m at 45 deg); below it region I, above it region III
    hs = brentq(lambda h: _growth(system, h), 0.5, 2.0, xtol=1e-4)
    assert hs == pytest.approx(HS_STAR, abs=0.01)
    below = stability(system.with_params({"waves.hs_m": hs - 0.05}))
    above = stability(system.with_params({"waves.hs_m": hs + 0.05}))
    assert below.attrs["region"] == "I" and above.attrs["region"] == "III"


def test_continuation_in_hs_finds_the_same_hopf_point(system):
    # the continuation's Hopf test function on the branch of A, against the bisection of
    # the eigenvalue above (measured 1.31482 m); started at Hs 1 m (the step scale is the
    # start value: from Hs 0 the steps are 1e-3 small)
    from moorsim.analysis.branches import continuation

    ds = continuation(system.with_params({"waves.hs_m": 1.0}), "waves.hs_m", (0.0, 3.0))
    hopf = ds.special_mu.values[ds.special_kind.values == "hopf"]
    assert hopf.size == 1 and hopf[0] == pytest.approx(HS_STAR, abs=0.01)


def test_chart_over_turret_position_and_hs(system):
    ds = chart_grid(system, ("turret.x_L", "waves.hs_m"), [0.30, 0.35, 0.45], [0.0, 2.0])
    # aft of the static limit: II in calm water, V in Hs 2 m (B/B' unstable too); just
    # forward of it: I to IV; well forward: I to III
    assert ds.region.values.tolist() == [["II", "V"], ["I", "IV"], ["I", "III"]]


def test_a_chart_beyond_the_field_range_is_refused(system):
    with pytest.raises(CaseError, match="waves.hs_m"):
        chart_grid(system, ("waves.hs_m", "waves.direction_deg"), [-1.0, 1.0], [180.0])


def test_cli_chart_bad_range_exits_2(monkeypatch, capsys):
    monkeypatch.setattr("sys.argv", ["moorsim", "chart", CASE, "--param",
                                     "waves.hs_m=-1:2:3", "--param",
                                     "waves.direction_deg=90:180:3", "--no-loci"])
    with pytest.raises(SystemExit) as exit_:
        cli.main()
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert "waves.hs_m" in err and len(err.strip().splitlines()) == 1
