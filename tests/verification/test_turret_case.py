"""The bundled turret FPSO case file and continuation in any of its fields."""

from __future__ import annotations

import numpy as np
import pytest

from moorsim import api
from moorsim.analysis.branches import continuation
from moorsim.errors import CaseError
from moorsim.io.presets import CURRENT, fpso_case, hopf_test
from moorsim.numerics.newton import newton
from moorsim.system.moored import MooredSystem


def _equilibrium(s: MooredSystem, q0, p=None) -> np.ndarray:
    """Equilibrium near the rest state at position q0 = (x, y, psi, theta)."""
    return newton(lambda z: s.residual(z, p), lambda z: s.jacobian(z, p),
                  s.rest_state(np.asarray(q0, float), p), **s.newton_options(p)).x


def case_continuation(case, param, rng, overrides=None, step=0.01):
    """Continuation of a bundled case in ``param`` (a parameter or case field)."""
    loaded = api.load(case, overrides)
    return continuation(loaded.system, param, rng, step, case_hash=loaded.case_hash)


def test_case_file_builds_the_paper_fpso():
    loaded = api.load("garzarios1997-fpso")
    ref = MooredSystem(fpso_case(1000.0, 1.0, 0.40))
    a = _equilibrium(ref, [0.0, 0.0, 0.0, 0.0])
    y = a + np.array([1.0, 2.0, 0.01, 0.02, 0.01, 0.02, 1e-4, 2e-4])
    np.testing.assert_allclose(loaded.system.rhs(0, y), ref.rhs(0, y), rtol=1e-12, atol=0)


def test_pretension_as_a_multiple_of_the_resistance():
    speed = 2.0 * 1852 / 3600
    resistance = abs(float(CURRENT.loads(-speed, 0.0)[0]))
    loaded = api.load("garzarios1997-fpso", [
        "legs.pretension.percent_mbl=null", "legs.pretension.resistance_multiple=3.0"])
    a = _equilibrium(loaded.system, [0.0, 0.0, 0.0, 0.0])
    # at rest in no current each leg carries P_H; check through the anchor placement
    from moorsim.lines.system import line_loads

    still = api.load("garzarios1997-fpso", [
        "legs.pretension.percent_mbl=null", "legs.pretension.resistance_multiple=3.0",
        "current.speed_kn=2.0"]).system
    hf = line_loads(still.case.mooring, (0.0, 0.0, 0.0, 0.0)).catenary.HF
    np.testing.assert_allclose(hf, 3.0 * resistance, rtol=1e-9)
    assert a[0] < 0  # the current pushes the vessel aft


def test_continuation_in_turret_position_finds_pitchfork_hopf_and_the_b_branches():
    ds = case_continuation("garzarios1997-fpso", "turret.x_L", (0.30, 0.45), step=0.02)
    kinds = list(ds.special_kind.values)
    bp = ds.special_mu.values[kinds.index("branch point")]
    # closed form of the current model: N_eps/Y_eps = 0.344036 (data notes: 0.3440)
    assert bp == pytest.approx(CURRENT.static_turret_limit(), abs=1e-7)
    hopf_a = [m for k, m, p in zip(kinds, ds.special_mu.values, ds.special_psi.values,
                                   strict=True) if k == "hopf" and abs(p) < 1e-9]
    assert len(hopf_a) == 1
    assert abs(hopf_test(hopf_a[0], 1000.0, 1.0)) < 1e-9  # A's pair on the axis there
    # branch switching at the pitchfork gives the mirror pair B, B'
    off = [b for b in range(ds.sizes["branch"])
           if np.max(np.abs(ds.psi.values[ds.branch.values == b])) > 0.01]
    assert len(off) == 2
    at = []
    for b in off:  # headings at D_cc = 0.31 L, interpolated along each branch
        m = ds.branch.values == b
        order = np.argsort(ds.mu.values[m])
        at.append(np.interp(0.31, ds.mu.values[m][order], ds.psi.values[m][order]))
    assert at[0] == pytest.approx(-at[1], rel=2e-3)  # linear interpolation error
    assert abs(at[0]) > 0.03
    # measured: B and B' lose stability by Hopf at 0.32987 L (region V above, II below)
    hopf_b = [m for k, m, p in zip(kinds, ds.special_mu.values, ds.special_psi.values,
                                   strict=True) if k == "hopf" and abs(p) > 1e-3]
    assert len(hopf_b) == 2 and hopf_b[0] == pytest.approx(hopf_b[1], abs=1e-6)
    assert 0.30 < hopf_b[0] < bp


def test_continuation_out_of_the_model_stops_with_the_reason_and_keeps_points():
    ds = case_continuation("garzarios1997-fpso", "depth_m", (10.0, 1100.0), step=0.02)
    why = " ".join(ds.branch_stopped.values)
    assert "must exceed the hull draft 16.13 m" in why
    assert ds.mu.values.min() < 17.0  # the branch got as close as the model allows
    assert ds.sizes["point"] > 20


def test_unknown_parameter_is_named():
    with pytest.raises(CaseError, match="parameter nope: the case has no field 'nope'"):
        case_continuation("garzarios1997-fpso", "nope", (0.0, 1.0))


WIND = ["wind.model=ocimf1977-loaded", "wind.speed_mps=20", "wind.frontal_area_m2=1000",
        "wind.lateral_area_m2=4000"]


@pytest.mark.parametrize("model", ["ocimf1977-loaded", "blendermann1994"])
def test_wind_weathervanes_the_fpso_between_current_and_wind(model):
    calm = api.load("garzarios1997-fpso").system
    a0 = _equilibrium(calm, [0.0, 0.0, 0.0, 0.0])
    head = api.load("garzarios1997-fpso", WIND + [f"wind.model={model}"]).system
    a1 = _equilibrium(head, [0.0, 0.0, 0.0, 0.0])
    assert abs(a1[2]) < 1e-12 and a1[0] < a0[0] - 50.0  # head wind: aligned, pushed aft
    # wind blowing towards 150 deg comes from -30 deg: the bow turns towards it, part way
    oblique = api.load("garzarios1997-fpso", WIND + [f"wind.model={model}",
                                                            "wind.direction_deg=150"])
    a2 = _equilibrium(oblique.system, [0.0, 0.0, 0.0, 0.0])
    assert -np.radians(30.0) < a2[2] < -np.radians(2.0)
    assert np.max(np.abs(oblique.system.residual(a2))) < 1e-9


def test_line_drag_damps_the_slow_motion():
    # quasi-static leg drag (moorsim.lines.drag) adds damping: the least stable pair of A
    # moves left (region III point: A's pair unstable without drag)
    def least_stable(sets):
        system = api.load("garzarios1997-fpso", sets).system
        a = _equilibrium(system, [0.0, 0.0, 0.0, 0.0])
        lam = np.linalg.eigvals(system.jacobian(a))
        return lam[np.argmax(lam.real)].real, a

    bare, a0 = least_stable([])
    damped, a1 = least_stable(["legs.drag=true"])
    assert damped < bare
    assert abs(a1[2]) < 1e-9  # head current: still aligned; the current drags the legs aft
    assert a1[0] < a0[0]


def test_sweep_over_turret_fields_records_the_regions(tmp_path):
    from moorsim.analysis.sweep import sweep

    ds = sweep(api.load("garzarios1997-fpso").system, {"turret.x_L": np.array([0.32, 0.40]),
                                      "depth_m": np.array([400.0, 1000.0])},
               tmp_path / "s.nc")
    assert ds.message.values.tolist() == [["region II", "region II"],
                                          ["region I", "region III"]]
    assert ds.n_equilibria.values.tolist() == [[3.0, 3.0], [1.0, 1.0]]
