"""The MoorDyn coupling's pieces (issue 12): the input written from moorsim's lines, the
rest loads MoorDyn finds from it against the quasi-static ones, and the refusals of
what a run with MoorDyn's lines cannot do."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from moorsim import api
from moorsim.analysis.simulate import run
from moorsim.errors import CaseError, SimulationError
from moorsim.lines.moordyn_input import moordyn_input
from moorsim.lines.statics6 import mooring_load6
from moorsim.model.line_dynamics import LineDynamics
from moorsim.model.shore import JettyLine, LoadCurve, ShoreMooring
from moorsim.physics.shore import branch_tension
from moorsim.system.moordyn_lines import MoorDynLines, _quiet

SEMI = "iea15-semi-decay"
DYNAMIC = ["mooring.line_dynamics=moordyn"]


def _jetty(tail: LoadCurve) -> ShoreMooring:
    """One line of two branches: a linear wire (9e7 N on strain) and an 11 m tail,
    50 m chock to bollard, 0.1 m of elongation at rest."""
    wire = LoadCurve(coefficients=(9e7,))
    line = JettyLine("J1", (0.0, 0.0, 5.0), (50.0, 0.0, 5.0), 49.9, wire, 1.2e6, 2, tail,
                     11.0)
    return ShoreMooring((line,), ())


def _rest_forces(text: str, points: np.ndarray, tmp_path: Path) -> np.ndarray:
    """MoorDyn's forces (nc, 3) on the coupled points at rest."""
    moordyn = pytest.importorskip("moordyn")
    path = tmp_path / "lines.txt"
    path.write_text(text)
    x = points.ravel().tolist()
    with _quiet():
        md = moordyn.Create(str(path))
        moordyn.Init(md, x, [0.0] * len(x))
        f = np.array(moordyn.Step(md, x, [0.0] * len(x), 0.0, 0.0)).reshape(-1, 3)
    moordyn.Close(md)
    return f


def test_linear_jetty_elements_are_written_exactly():
    # a linear wire and tail: EA n x 9e7 and n x 4.8e6 N, the moorsim lengths (to 1e-9)
    sh = _jetty(LoadCurve(coefficients=(4.8e6,)))
    spec = moordyn_input(None, sh, LineDynamics(), 20.0, 1025.0, 9.80665)
    rows = [r.split() for r in spec.text.splitlines() if r.startswith("j1")]
    assert [float(r[3]) for r in rows] == pytest.approx([1.8e8, 9.6e6], rel=1e-9)
    lines = [r.split() for r in spec.text.splitlines() if r[:1].isdigit() and "j1" in r]
    assert [float(r[4]) for r in lines] == pytest.approx([38.9, 11.0], rel=1e-9)
    np.testing.assert_array_equal(spec.points, [[0.0, 0.0, 5.0]])


def test_nonlinear_tail_is_linearised_at_the_rest_tension(tmp_path):
    # the convex tail 4.8e6 s + 4.8e6 s^2: MoorDyn's line carries moorsim's rest
    # tension (measured 0.25 % above it: the weight of MoorDyn's 2 x 5 kg/m line at the
    # chock, which moorsim's massless line has not; tolerance 0.5 %) and
    # the tail's EA is the tangent n (4.8e6 + 9.6e6 s0) at the rest strain s0
    sh = _jetty(LoadCurve(coefficients=(4.8e6, 4.8e6)))
    spec = moordyn_input(None, sh, LineDynamics(), 20.0, 1025.0, 9.80665)
    a = sh.arrays()
    t0, e_w = branch_tension(a, 0, 1, 0.1)
    s0 = (0.1 - e_w) / 11.0
    tail = next(r.split() for r in spec.text.splitlines() if r.startswith("j1t"))
    kt = (4.8e6 + 9.6e6 * s0) / 11.0  # dT/de [N/m] of one branch's tail
    l_md = 11.0 * (1.0 + s0) - t0 / kt  # the stretched tail less the rest elongation
    assert float(tail[3]) == pytest.approx(2 * kt * l_md, rel=1e-6)
    f = _rest_forces(spec.text, spec.points, tmp_path)
    assert np.linalg.norm(f[0]) == pytest.approx(2 * t0, rel=5e-3)
    assert "tangent" in spec.notes[1]


def test_catenaries_at_rest_agree_with_the_line_engine(tmp_path):
    # the semi's three lines at rest, 20 segments each: MoorDyn's total vertical load
    # within 1 % of the catenaries' (measured 0.38 %), horizontal balance kept
    ms = api.load(SEMI).system.case.mooring
    spec = moordyn_input(ms, None, LineDynamics(), ms.depth, ms.rho, ms.g)
    f = _rest_forces(spec.text, spec.points, tmp_path).sum(axis=0)
    ref = mooring_load6(ms, np.zeros(6))
    assert f[2] == pytest.approx(ref[2], rel=0.01)
    assert abs(f[0]) < 1e-4 * abs(ref[2]) and abs(f[1]) < 1e-4 * abs(ref[2])


@pytest.mark.parametrize("sets, field", [
    (["simulation.method=ABM4"], "simulation.method"),
    (["radiation=convolution"], "simulation.method"),
    (['failures=[{line: L1, at_s: 10}]'], "failures"),
])
def test_what_dynamic_lines_refuse(sets, field):
    with pytest.raises(CaseError, match=field):
        api.load(SEMI, overrides=DYNAMIC + sets)


def test_no_checkpoint_and_no_other_integrator(tmp_path):
    system = api.load(SEMI, overrides=DYNAMIC).system
    y0 = np.zeros(len(system.state_names))
    with pytest.raises(CaseError, match="checkpoint"):
        run(system, y0, 1.0, 0.1, 1e-6, [], "RK4", checkpoint=tmp_path / "c.npz")
    with pytest.raises(CaseError, match="simulation.method"):
        run(system, y0, 1.0, 0.1, 1e-6, [], "DOP853")


def test_moordyn_cannot_go_back_in_time():
    pytest.importorskip("moordyn")
    system = api.load(SEMI, overrides=DYNAMIC).system
    step = system.stepper("RK4")
    y0 = system.rest_state(np.zeros(6))
    out = step(0.0, y0, 0.1, 3)
    step(0.3, out[-1], 0.1, 1)  # goes on: fine
    with pytest.raises(SimulationError, match="back in time"):
        step(0.0, y0, 0.1, 1)


def test_missing_package_is_one_clear_line(monkeypatch):
    monkeypatch.setitem(sys.modules, "moordyn", None)  # import fails
    lines = MoorDynLines(moordyn_input(None, _jetty(LoadCurve(coefficients=(4.8e6,))),
                                       LineDynamics(), 20.0, 1025.0, 9.80665), (0.0, 0.0))
    with pytest.raises(CaseError, match=r"pip install 'moorsim\[dynamic\]'") as err:
        lines.start(0.0, np.zeros(12))
    assert "\n" not in str(err.value)
