"""Region structure of the Garza-Rios & Bernitsas (1997) Fig. 3 plane with the Leite model.

The paper's regions come from Tanaka's fifth-order derivatives, which are not public; this
test checks the structure the current model gives (measured here) and the paper's
depth-independent static limit and stated pretension trend.
"""

from __future__ import annotations

import numpy as np
import pytest

from moorsim import api
from moorsim.analysis.chart import chart_grid
from moorsim.io.presets import classify_point

XS = np.array([0.30, 0.34, 0.36, 0.40, 0.45, 0.50])
HS = np.array([400.0, 1000.0, 2000.0])


def region_grid(pretension, xs, hs):
    """Regions of the bundled FPSO case over (turret.x_L, depth_m) at one pretension."""
    system = api.load("garzarios1997-fpso",
                      [f"legs.pretension.percent_mbl={float(pretension)!r}"]).system
    return chart_grid(system, ("turret.x_L", "depth_m"), xs, hs)


@pytest.fixture(scope="module")
def grids():
    return {ph: region_grid(ph, XS, HS) for ph in (1.0, 1.5, 2.0, 2.5)}


def test_static_limit_splits_the_plane_at_every_depth(grids):
    for ds in grids.values():
        reg = ds.region.values
        static = np.vectorize(lambda r: r.rstrip("?") in ("II", "IV", "V"))(reg)
        assert static[XS < 0.344].all()  # aft of the limit A is statically unstable
        assert not static[XS > 0.344].any()  # forward of it A never is


def test_regression_snapshot_all_five_regions_at_the_lowest_pretension(grids):
    # REGRESSION SNAPSHOT (moorsim's own grid, not the paper's Fig. 3, whose boundaries
    # need Tanaka's fifth-order derivatives): on this 6 x 3 grid at P_H1 every region
    # appears
    found = {r.rstrip("?") for r in grids[1.0].region.values.ravel()}
    assert found == {"I", "II", "III", "IV", "V"}


def test_pretension_stabilises_deep_water(grids):
    # the paper: "stability in deep water can be achieved by increasing the pretension"
    counts = [int(np.sum(grids[ph].region.values == "III")) for ph in (1.0, 1.5, 2.0, 2.5)]
    assert counts == sorted(counts, reverse=True) and counts[-1] < counts[0]
    assert grids[2.5].region.sel({"turret.x_L": 0.40, "depth_m": 1000.0}).item() == "I"


def _region(overrides: list[str]) -> str:
    from moorsim.analysis.stability import stability

    return stability(api.load("garzarios1997-fpso", overrides).system).attrs["region"]


# The paper's pretension P_H1 = 1 % ABS = 3.96 R (eq. 21, P_H = c R) with its resistance
# R = 13.03 kN; moorsim's current model gives R = 20.67 kN, so the same ratio is 1.59 % ABS
AT_3_96_R = ["legs.pretension.percent_mbl=null", "legs.pretension.resistance_multiple=3.96"]


def test_paper_fig6_region_III_example_predicted():
    # PREDICTED, agrees: Fig. 6, D_cc/L = 0.40, h = 1000 m, P_H1 -> region III (Hopf, limit
    # cycle about A), with P_H1 as 1 % ABS and as 3.96 R alike
    assert classify_point(1000.0, 1.0, 0.40)[0] == "III"
    assert _region(AT_3_96_R) == "III"
    # shallow water: A is stable forward of the static limit
    assert classify_point(400.0, 1.0, 0.40)[0] == "I"


def test_paper_fig4_region_I_example_depends_on_the_pretension_reference():
    # PREDICTED, agrees only with the paper's own pretension reference. Fig. 4: D_cc/L =
    # 0.375 (OCR "OJ75"), h = 600 m, P_H1 -> region I (stable focus at A). With P_H1 taken
    # as 1 % ABS (51.6 kN, the bundled case) moorsim says III: A's Hopf boundary is at
    # h = 592 m at this turret position, 8 m shallower than the point (marginal). The
    # paper defines the pretension as a multiple of the vessel's resistance (P_H1 =
    # 3.96 R); the two readings agree in the paper (R = 13.03 kN) but not in moorsim, whose
    # Leite resistance is 20.67 kN (x 1.59). At 3.96 R (1.59 % ABS) the Hopf boundary
    # moves to 1172 m and the point is region I, as printed.
    point = ["depth_m=600", "turret.x_L=0.375"]
    assert _region(point) == "III"
    assert _region(point + AT_3_96_R) == "I"


def test_paper_fig5_region_II_example_is_region_I_in_moorsim():
    # PREDICTED, differs for a known cause. Fig. 5: D_cc/L = 0.35 (OCR "0.3$"), h = 600 m,
    # P_H1 -> region II (A statically unstable, stable B, B'). moorsim's static limit is
    # 0.344 L (the paper's about 0.36; the cause is in test_turret_fpso.py,
    # test_static_turret_limit_against_the_paper_predicted), so 0.35 L lies forward of it:
    # region I, whatever the pretension reference. Region II proper is tested aft of
    # moorsim's limit, at 0.33 L, where B, B' are 1.19 deg off the axis.
    assert classify_point(600.0, 1.0, 0.35)[0] == "I"
    assert _region(["depth_m=600", "turret.x_L=0.35", *AT_3_96_R]) == "I"
    label, heading = classify_point(600.0, 1.0, 0.33)
    assert label == "II" and abs(heading) == pytest.approx(0.02075, abs=2e-4)
