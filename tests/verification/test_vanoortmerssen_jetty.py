"""The van Oortmerssen tanker at the jetty in waves (seeds 003/004; the bundled case
``vanoortmerssen-tanker-jetty``, data in shared/data/vanoortmerssen/tanker_data.json).

What is compared, and how far it can be trusted:

* Everything here is **predicted**: no setting of the case was chosen to meet these
  tables. But most of the case is ESTIMATED (the thesis's Fig. 5-7 did not survive the
  OCR): the jetty layout, the line load-elongation curves (wire with a nylon tail from
  public rope data), the radii of gyration, the hull (moorsim's parametric ship with the
  thesis's L, B, T, C_B, fore-aft symmetric) and the spectrum's shape (Pierson-Moskowitz
  at the thesis's Hs 2.6 m and mean period 8.9 s). The thesis's own computed-versus-
  measured differences (about 20 %, more for the fender forces) are the yardstick.
* The irregular seas use the thesis's discretisation: 15 components in constant-width
  bands, 0.425-1.125 rad/s, random phases (``waves.discretisation: equal-width``), 2500 s
  with the first 400 s dropped. The thesis's "F1/3" is the significant double amplitude
  of the record (the ``h13`` statistic; for the non-Gaussian fender force it is not 4
  sigma). The thesis's four lines are not identified with moorsim's (its layout is
  lost): the most loaded line is compared with the thesis's most loaded line, the most
  loaded fender with its most loaded fender.
* Signs: the thesis's sway x2 is negative away from the jetty, moorsim's y positive.

Measured (moorsim / thesis computed, unless said):

* Table 5.2, beam sea, first order only (thesis column 2; moorsim has no extra roll
  damping either): the mean sway away from the jetty that the stiff fenders' asymmetry
  rectifies out of a zero-mean first-order load, 0.636 m against 0.85 (-25 %; measured
  0.23); sway sigma 0.557 against 0.79 (-30 %; measured 0.47, +18 %); the largest
  excursion away 2.61 against 3.2 m (-18 %); the most loaded line sigma 44.4 tf against
  46 (-3 %), F1/3 137 against 152 (-10 %), max 239 against 214 (+12 %). NOT reproduced:
  the fender forces are about half the thesis's (sigma 124 tf against 257, F1/3 681
  against 1180, max 942 against 1709; also half the measured) and surge and yaw are next
  to zero (1e-4 m, 1e-7 rad against 0.17 m and 0.06 deg): the parametric hull is
  fore-aft symmetric, so a beam sea neither surges nor yaws it.
* Table 5.5, beam sea with drift (its columns "variant A/B" read as constant and slowly
  varying drift, low confidence): mean sway 1.34 and 1.53 m against 1.63 and 1.67 (-18,
  -8 %); sway sigma 0.99 and 1.18 against 0.87 and 0.95 (+14, +24 %); the most loaded
  line's max 370 and 372 tf against 331 and 386 (+12, -4 %). The fender max is again
  less than half (821 and 963 tf against 1981 and 2328).
* Table 5.4, head sea: first-order surge sigma 0.076 m against 0.07 (+9 %). NOT
  reproduced: the constant drift's mean surge -0.052 m against -0.43 and the slowly
  varying drift's surge sigma 0.083 against 0.36: the parametric hull's head-sea drift
  coefficient (-4e4 to -4e5 N/m^2) is several times too small for a full tanker bow.
* Table 5.3, bow-quartering sea: surge sigma 0.061 m against 0.07 (-13 %), sway sigma
  0.065 against 0.08 (-19 %); the most loaded line sigma 19 tf against 11, fender sigma
  63 tf against 82.
* The modern discretisation beside the thesis's (200 equal-energy components over
  0.3-1.2 rad/s, 10 400 s): sway sigma 0.81 m, 45 % more than the thesis's comb, whose
  bands start at 0.4 rad/s and drop the spectrum's low-frequency energy, where the sway
  response is largest; the fender F1/3 1093 tf against the comb's 681.
* Regular beam waves (height 0.9 m, 2000 s): sub-harmonic sway at omega/3 or omega/2
  near the 0.07 rad/s sway natural frequency for wave frequencies up to 0.217 rad/s,
  building at 0.224 and absent (below a quarter of the first-order amplitude) from
  0.233 up: the thesis's threshold, about 0.21 rad/s, is reproduced within 0.01-0.02
  rad/s. (The 1-DOF harmonic balance of tests/verification/test_harmonic_balance.py
  finds stable sub-harmonic branches up to 0.28 rad/s; which one a run settles on
  depends on its start.)
* Beside a closed quay (the bundled quay database, wall 16.5 m from the ship's side,
  first order): sway sigma 1.43 m against 0.56 at the open jetty (x 2.6), fender sigma
  269 tf against 124 (x 2.2), the standing wave before the wall.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest

from moorsim import api
from moorsim.analysis.simulate import simulate

pytestmark = pytest.mark.slow
TF = 9806.65  # N per tonne-force
CASE = "vanoortmerssen-tanker-jetty"
QUAY = ["hydro.database=data/vanoortmerssen-tanker-quay.nc", "hydro.kernel_t_max_s=150"]


@functools.cache
def irregular(direction: float, drift: str, *extra: str):
    """The statistics of the thesis's irregular sea from ``direction`` [deg]."""
    ov = [f"waves.direction_deg={direction}", f"waves.drift={drift}", *extra]
    return simulate(api.load(CASE, ov).system).statistics


def quantities(st) -> dict[str, float]:
    """The tables' quantities: motions [m], the most loaded line and fender [tf]."""
    lines = [c for c in st.channel.values if str(c).startswith("jetty_tension")]
    fenders = [c for c in st.channel.values if str(c).startswith("fender_force")]

    def most(names, stat):
        return max(float(st.sel(channel=c, statistic=stat)) for c in names) / TF

    out = {f"{m}_{s}": float(st.sel(channel=c, statistic=s))
           for m, c in (("surge", "x"), ("sway", "y")) for s in ("mean", "std", "max", "min")}
    out.update({f"line_{s}": most(lines, s) for s in ("std", "h13", "max")})
    out.update({f"fender_{s}": most(fenders, s) for s in ("std", "h13", "max")})
    return out


#: condition -> (arguments of :func:`irregular`, the moorsim REGRESSION SNAPSHOT)
SNAPSHOT = {
    "5.2 beam first order": ((90.0, "none"), {
        "sway_mean": 0.6356, "sway_std": 0.5568, "sway_max": 2.608, "sway_min": -0.5982,
        "line_std": 44.43, "line_h13": 137.1, "line_max": 239.2,
        "fender_std": 124.1, "fender_h13": 680.7, "fender_max": 941.9}),
    "5.5 beam constant drift": ((90.0, "mean"), {
        "sway_mean": 1.340, "sway_std": 0.9941, "line_max": 369.9, "fender_max": 820.9}),
    "5.5 beam slowly varying drift": ((90.0, "newman"), {
        "sway_mean": 1.530, "sway_std": 1.177, "line_max": 372.4, "fender_max": 963.0}),
    "5.3 bow quartering": ((135.0, "none"), {
        "surge_std": 0.06092, "sway_std": 0.06477, "line_std": 19.25, "fender_std": 63.21}),
    "5.4 head first order": ((180.0, "none"), {"surge_std": 0.07607}),
    "5.4 head constant drift": ((180.0, "mean"), {"surge_mean": -0.05204}),
    "5.4 head slowly varying drift": ((180.0, "newman"), {"surge_std": 0.08328}),
}


@pytest.mark.parametrize("condition", sorted(SNAPSHOT))
def test_tables_5_2_to_5_5_regression_snapshot(condition):
    args, snapshot = SNAPSHOT[condition]
    got = quantities(irregular(*args))
    for name, value in snapshot.items():
        # 1 %: the runs are deterministic (seeded), the margin for other CPUs' round-off
        # through the stiff fender contacts
        assert got[name] == pytest.approx(value, rel=1e-2, abs=1e-4), name


#: (condition, quantity, the thesis's computed value with moorsim's sign, tolerance on
#: moorsim / thesis - 1: about twice the measured difference, in the comment)
AGREES = [
    ("5.2 beam first order", "sway_mean", 0.85, 0.5),       # -25 %
    ("5.2 beam first order", "sway_std", 0.79, 0.6),        # -30 %
    ("5.2 beam first order", "sway_max", 3.2, 0.4),         # -18 %
    ("5.2 beam first order", "line_std", 46.0, 0.1),        # -3 %
    ("5.2 beam first order", "line_h13", 152.0, 0.2),       # -10 %
    ("5.2 beam first order", "line_max", 214.0, 0.25),      # +12 %
    ("5.5 beam constant drift", "sway_mean", 1.63, 0.36),   # -18 %
    ("5.5 beam slowly varying drift", "sway_mean", 1.67, 0.16),  # -8 %
    ("5.5 beam constant drift", "sway_std", 0.87, 0.3),     # +14 %
    ("5.5 beam slowly varying drift", "sway_std", 0.95, 0.5),  # +24 %
    ("5.5 beam constant drift", "line_max", 331.0, 0.25),   # +12 %
    ("5.5 beam slowly varying drift", "line_max", 386.0, 0.1),  # -4 %
    ("5.4 head first order", "surge_std", 0.07, 0.2),       # +9 %
    ("5.3 bow quartering", "surge_std", 0.07, 0.3),         # -13 %
    ("5.3 bow quartering", "sway_std", 0.08, 0.4),          # -19 %
]


@pytest.mark.parametrize(("condition", "name", "thesis", "tol"), AGREES)
def test_what_agrees_with_the_thesis(condition, name, thesis, tol):
    got = quantities(irregular(*SNAPSHOT[condition][0]))[name]
    assert got / thesis - 1.0 == pytest.approx(0.0, abs=tol)


def test_what_does_not_agree_and_why():
    beam = quantities(irregular(90.0, "none"))
    # fender forces about half the thesis's computed sigma 257, F1/3 1180, max 1709 tf
    # (measured 0.48, 0.58, 0.55 of them)
    for name, thesis in (("fender_std", 257.0), ("fender_h13", 1180.0),
                         ("fender_max", 1709.0)):
        assert 0.35 < beam[name] / thesis < 0.7, name
    # the fore-aft symmetric hull neither surges nor yaws in a beam sea (thesis: surge
    # sigma 0.17 m computed, 0.10 measured); measured 1.4e-4 m
    assert beam["surge_std"] < 0.01
    # head-sea drift several times too small (thesis: mean surge -0.43 m with constant
    # drift, sigma 0.36 m with slowly varying drift); measured -0.052 m and 0.083 m
    assert -0.15 < quantities(irregular(180.0, "mean"))["surge_mean"] < 0.0
    assert quantities(irregular(180.0, "newman"))["surge_std"] < 0.15


def test_the_fenders_rectify_a_zero_mean_load_into_a_mean_sway_away_from_the_jetty():
    # first order only: the wave load has zero mean, yet the ship sits off the jetty,
    # as in the thesis (computed -0.85 m, measured -0.23 m in its sign); and its largest
    # excursion away from the jetty is several times its largest towards the fenders
    beam = quantities(irregular(90.0, "none"))
    assert beam["sway_mean"] > 0.3  # measured 0.636 m
    assert beam["sway_max"] > 3.0 * -beam["sway_min"]  # measured 2.61 and 0.60 m
    # drift adds to it (thesis: -1.63, -1.67 m)
    assert quantities(irregular(90.0, "newman"))["sway_mean"] > 2.0 * beam["sway_mean"]


def test_the_modern_discretisation_beside_the_thesis_comb():
    # 200 equal-energy components over 0.3-1.2 rad/s for 10 400 s: the comb's bands start
    # at 0.4 rad/s and miss the low-frequency energy where sway responds most; measured
    # sway sigma 0.810 m against 0.557 (x 1.45), fender F1/3 1093 tf against 681
    modern = quantities(irregular(90.0, "none", "waves.n_components=200",
                                  "waves.discretisation=equal-area",
                                  "waves.omega_range_radps=[0.3,1.2]",
                                  "simulation.t_end_s=10400"))
    comb = quantities(irregular(90.0, "none"))
    assert modern["sway_std"] / comb["sway_std"] == pytest.approx(1.45, abs=0.1)
    assert modern["fender_h13"] / comb["fender_h13"] == pytest.approx(1.6, abs=0.2)


def test_the_quay_wall_doubles_sway_and_fender_loads():
    # the closed quay 16.5 m from the ship's side (first order; no drift beside a wall):
    # measured sway sigma 1.434 m against 0.557 (x 2.57), fender sigma 269 tf against 124
    # (x 2.16), line max 565 tf against 239
    quay = quantities(irregular(90.0, "none", *QUAY))
    jetty = quantities(irregular(90.0, "none"))
    assert quay["sway_std"] / jetty["sway_std"] == pytest.approx(2.57, rel=0.1)
    assert quay["fender_std"] / jetty["fender_std"] == pytest.approx(2.16, rel=0.1)
    assert quay["line_max"] > 1.5 * jetty["line_max"]


def _sway_harmonics(period: float, t_end: float = 2000.0) -> tuple[float, float, float]:
    """Sway amplitudes [m] at omega, omega/2 and omega/3 over the last 500 s of a run in
    regular beam waves of 0.9 m and ``period`` [s] (Fig. 8's height)."""
    ov = ["waves.spectrum=regular", "waves.height_m=0.9", f"waves.period_s={period}",
          "waves.drift=none", "waves.ramp_s=100", f"simulation.t_end_s={t_end}",
          "simulation.statistics_skip_s=500"]
    ds = simulate(api.load(CASE, ov).system)
    keep = ds.time.values >= t_end - 500.0
    t, y = ds.time.values[keep], ds.y.values[keep]
    w = 2 * math.pi / period
    return tuple(2 * abs(np.mean((y - y.mean()) * np.exp(-1j * f * t)))
                 for f in (w, w / 2, w / 3))


@pytest.mark.parametrize(("period", "expect"), [
    (24.0, None),  # 0.262 rad/s: measured 1.094, 0.041, 0.008 m
    (27.0, None),  # 0.233 rad/s: measured 1.261, 0.291, 0.044 m
    (30.0, 3),     # 0.209 rad/s: measured 1.190, 0.407, 5.405 m (omega/3 = 0.070)
    (41.0, 2),     # 0.153 rad/s: measured 2.232, 3.050, 0.022 m (omega/2 = 0.077)
])
def test_sub_harmonic_sway_only_below_about_0_21_rad_per_s(period, expect):
    first, half, third = _sway_harmonics(period)
    if expect is None:  # absent: below a quarter of the first-order amplitude
        assert max(half, third) < 0.25 * first
    else:  # present and larger than the first-order response
        assert {2: half, 3: third}[expect] > 1.2 * first
