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


def test_all_five_regions_appear_at_the_lowest_pretension(grids):
    found = {r.rstrip("?") for r in grids[1.0].region.values.ravel()}
    assert found == {"I", "II", "III", "IV", "V"}


def test_pretension_stabilises_deep_water(grids):
    # the paper: "stability in deep water can be achieved by increasing the pretension"
    counts = [int(np.sum(grids[ph].region.values == "III")) for ph in (1.0, 1.5, 2.0, 2.5)]
    assert counts == sorted(counts, reverse=True) and counts[-1] < counts[0]
    assert grids[2.5].region.sel({"turret.x_L": 0.40, "depth_m": 1000.0}).item() == "I"


def test_paper_example_points():
    # Fig. 6: D_cc/L = 0.40, h = 1000 m, P_H1 -> region III (Hopf, limit cycle about A)
    assert classify_point(1000.0, 1.0, 0.40)[0] == "III"
    # shallow water: A is stable forward of the static limit
    assert classify_point(400.0, 1.0, 0.40)[0] == "I"
    # Region II example (Fig. 5, about 0.35 L at 600 m): stable off-axis B, B'
    label, heading = classify_point(600.0, 1.0, 0.33)
    assert label == "II" and abs(heading) > 0.01
