"""Multi-segment lines with connectors (clump weights, buoys)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from moorsim import api
from moorsim.lines.linetypes import LineType, line_type
from moorsim.lines.multiseg import solve_multisegment
from moorsim.lines.system import MooringLine, MooringSystem, line_loads
from moorsim.model.lines import Connector, Segment

REF = json.loads((Path(__file__).parents[1] / "regression" /
                  "peer_catenary_cases.json").read_text())["moorpy_multiseg"]
CHAIN = LineType("chain", 0.12, REF["d_vol"], REF["mass_kgpm"], REF["ea"], 13.64e6)


@pytest.mark.parametrize("split", [(630.0, 230.0), (100.0, 100.0, 660.0)])
def test_moorpy_multiseg_split_line_equals_whole(split):
    # MoorPy test_multiseg / test_multiseg_seabed: splitting a line at massless free points
    # (here two of them resting on the seabed) changes nothing.
    segs = [Segment(CHAIN, s) for s in split]
    res = solve_multisegment(segs, [Connector()] * (len(split) - 1), REF["xf"], -REF["depth"],
                             0.0, REF["depth"], g=REF["g"])
    assert res.HA == pytest.approx(REF["anchor_H"], abs=0.01)
    assert res.VF == pytest.approx(REF["fairlead_V"], abs=0.01)
    assert np.hypot(res.HF, res.VF) == pytest.approx(REF["fairlead_T"], abs=0.01)
    assert res.LBot == pytest.approx(REF["LBot"], abs=1e-3)
    if len(split) == 3:
        assert res.grounded.all()  # both connectors rest on the seabed


def test_buoy_force_balance_and_lift():
    seabed = line_type("chain", 0.06)
    rope = line_type("polyester", 0.12)
    buoy = Connector(mass_kg=2000.0, volume_m3=12.0)  # 10 t net buoyancy
    plain = solve_multisegment([Segment(seabed, 150.0), Segment(rope, 120.0)], [Connector()],
                               220.0, -80.0, -5.0, 80.0)
    lifted = solve_multisegment([Segment(seabed, 150.0), Segment(rope, 120.0)], [buoy],
                                220.0, -80.0, -5.0, 80.0)
    assert lifted.nodes[0, 1] > plain.nodes[0, 1] + 1.0  # the buoy lifts the joint
    below, above = lifted.segments
    lift = -buoy.net_weight(1025.0, 9.80665)
    assert float(below.VF) - float(above.VA) == pytest.approx(lift, rel=1e-8)  # buoy holds up
    assert float(above.HA) == pytest.approx(float(below.HF), rel=1e-8)


def test_multisegment_line_inside_a_system_matches_single_line():
    chain = line_type("chain", 0.12)
    anc, fair = (800.0, 0.0, -200.0), (20.0, 0.0, -10.0)
    split = MooringSystem(200.0, (MooringLine.multisegment(
        "M", [Segment(chain, 400.0), Segment(chain, 450.0)], [Connector()], anc, fair),))
    whole = MooringSystem(200.0, (MooringLine("M", chain, 850.0, anc, fair),))
    q = np.array([3.0, 1.0, 0.02])
    a, b = line_loads(split, q), line_loads(whole, q)
    assert np.allclose(a.total, b.total, rtol=1e-9)
    assert np.allclose(a.jacobian, b.jacobian, rtol=1e-4, atol=1e-6 * np.abs(b.jacobian).max())


def test_wang2007_case_a_tension_holds_the_fitted_axial_stiffness():
    mooring = api.load("wang2007-spm-buoy-line").case
    (line,) = mooring.mooring.lines
    assert [s.length for s in line.segments] == [72.0, 90.0]
    assert line.connectors[0].net_weight(1025.0, 9.80665) == pytest.approx(
        (1500.0 - 1025.0 * 3.5) * 9.80665)
    loads = line_loads(mooring.mooring, [5.62, 0.0, 0.0])
    # FITTED, not a reproduction: Wang et al. (2007) give no axial stiffness, and EA was
    # chosen so that the fairlead tension at the Table 3 load case A offset (X = 5.62 m) is
    # their 1288 kN; this holds the fit (measured 1288.23 kN; the print is to 1 kN, so
    # +-0.5 kN; was 1288.2 +- 1.0). Load cases B and C need the wave drift of the
    # time-domain work (the moorings-in-waves issue) and are not tested here.
    assert np.hypot(*loads.catenary.HF[:1], loads.catenary.VF[0]) / 1e3 == pytest.approx(
        1288.0, abs=0.5)
