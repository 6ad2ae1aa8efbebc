"""The SPM of Wang et al. (2007) (seed 001) as a vessel in wind, waves and current
(bundled case ``wang2007-spm-waves``: the 289 m tanker's panel database solved by
moorsim, the buoyed two-segment line of ``wang2007-spm-buoy-line``).

What this shows, honestly: the paper's Table 3 static offsets and tensions are NOT
reproduced. They need a mean load of about 1208 kN on the tanker in load case A (the
load that holds the line's fitted EA at X = 5.62 m, 1288 kN); moorsim's load models,
with the paper's environment and ESTIMATED wind areas and current model (the paper
gives neither, nor its drift), put 312 kN on it: wind 205 kN (OCIMF loaded VLCC,
A_F 1100 m^2), current 13 kN (Leite et al. 1998, following current), mean wave drift
94 kN (far field, moorsim's parametric hull). The numbers below are therefore
REGRESSION SNAPSHOTS of moorsim's own answer (to 1e-3), with the paper's beside them;
closing the gap needs the paper's load coefficients, which it does not give.

The dynamic run (1800 s after a 60 s ramp, the paper's section 3) is **predicted** in
kind: moorsim's stability analysis finds the case A equilibrium unstable, a slow
fishtailing spiral in yaw (eigenvalue 0.00279 +- 0.00602i 1/s, period 1043 s), and the
time domain, started 2 deg off it, fishtails: sway the largest motion (sigma 71.9 m
against surge 30.6 m), yaw sigma 16 deg, the peak fairlead tension 5111 kN (the paper's
peak near the buoy joint 3500 kN: +46 %, with a mean load a quarter of the paper's, see
above). Started exactly on it, the collinear wind, waves and current never seed the
sway (sigma 0.03 m over 1800 s, peak tension 1261 kN)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from moorsim import api
from moorsim.analysis.equilibria import find_equilibria
from moorsim.analysis.simulate import simulate
from moorsim.analysis.stability import stability
from moorsim.lines.statics6 import fairlead_tensions6
from moorsim.system.terms.hull import CurrentLoads, Wind

#: load case: overrides, moorsim (X [m], T [kN]), the paper's Table 3 (X [m], T [kN])
CASES = {"A": ([], (2.372, 332.8), (5.62, 1288.2)),
         "B": (["current.speed_mps=0.0"], (2.322, 318.8), (5.21, 830.9)),
         "C": (["wind.speed_mps=0.0"], (1.446, 113.8), (5.45, 1093.9))}


@pytest.mark.parametrize("case", sorted(CASES))
def test_table3_static_offsets_regression_snapshot(case):
    overrides, ours, paper = CASES[case]
    system = api.load("wang2007-spm-waves", overrides).system
    x = find_equilibria(system)[0][0]
    tension = fairlead_tensions6(system.case.mooring, x[:6].reshape(6, 1))[0, 0] / 1e3
    assert x[0] == pytest.approx(ours[0], rel=1e-3)
    assert tension == pytest.approx(ours[1], rel=1e-3)
    assert x[0] < paper[0] and tension < paper[1]  # the gap stated above, not closed
    # collinear loads: next to no sway or yaw (the panel drift's asymmetric noise: 30 N/m^2
    # of sway drift at 0 deg; measured |y| 0.044 m, |psi| 6e-8 rad)
    assert abs(x[1]) < 0.1 and abs(x[5]) < 1e-3


def test_the_mean_loads_behind_case_a():
    # the breakdown quoted in the module docstring, at the case A equilibrium
    system = api.load("wang2007-spm-waves").system
    x = find_equilibria(system)[0][0]
    drift = system.mean_drift(x[:6])[0] / 1e3
    pv = {**system.params(), "wave_scale": 0.0}
    wind_current = sum(term.force(0.0, x, pv, None)[0] for term in system.terms
                       if isinstance(term, (CurrentLoads, Wind))) / 1e3
    assert drift == pytest.approx(94.2, rel=1e-2)
    assert wind_current == pytest.approx(218.0, rel=1e-2)  # wind 204.8 + current 13.1
    assert np.isfinite(drift + wind_current)


@pytest.mark.slow
def test_the_unstable_spm_fishtails_in_waves():
    # about 90 s here: 9 300 RK4 steps with the compiled multi-segment line solve
    system = api.load("wang2007-spm-waves").system
    stab = stability(system)
    assert not bool(stab.stable[0]) and stab.unstable_behaviour.values[0] == "fishtailing"
    ds = simulate(system, initial=api.parse_initial("from_equilibrium=1,dpsi_deg=2"),
                  stab=stab)
    st = ds.statistics
    sigma = {c: float(st.sel(channel=c, statistic="std")) for c in ("x", "y", "psi")}
    assert sigma["y"] > 1.5 * sigma["x"]  # sway the largest motion: measured 71.9, 30.6 m
    assert math.degrees(sigma["psi"]) > 8.0  # measured 16 deg
    peak = float(st.sel(channel="tension_SPM line", statistic="max")) / 1e3
    # REGRESSION SNAPSHOT of the peak (5111 kN; paper 3500 kN), 15 %: a long run of an
    # unstable spiral, whose peak moves with round-off
    assert peak == pytest.approx(5111.0, rel=0.15)
