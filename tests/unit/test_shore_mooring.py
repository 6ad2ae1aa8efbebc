"""Jetty lines and fenders (physics/shore.py, model/shore.py) on their own, in the
vessel's reference right-hand side and in the compiled sweep (system/vessel_kernel.py).

The body of the system tests is the IEA-15 semi of ``iea15-semi-decay`` with made-up
chocks, bollards and fenders (its sway side at y = 35-40 m, a jetty at y = 40.5-80 m):
it exercises the code, it is no physical jetty."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from moorsim import api
from moorsim.analysis.equilibria import find_equilibria
from moorsim.io import casefile
from moorsim.model.shore import Fender, JettyLine, LoadCurve, shore_arrays
from moorsim.numerics.memory import rk4
from moorsim.physics.shore import (
    branch_tension,
    friction_energy,
    geometry,
    rotation,
    shore_loads,
)
from moorsim.system.terms.moorings import ShoreLines
from moorsim.system.vessel import VesselSystem

WIRE = {"table": [[0.005, 2e5], [0.01, 6e5], [0.02, 2e6]], "of": "strain"}
TAIL = {"length_m": 11.0, "curve": {"polynomial_N": [2e6, 8e6]}}
K_FENDER = 1575 * 9806.65  # the thesis's stiff fenders, 1575 tf/m [N/m]


def semi_jetty() -> dict:
    """``iea15-semi-decay`` with two jetty lines (wire + tail, two parallel) and two
    fenders (linear and tabulated, friction 0.3)."""
    raw = casefile.read_raw("iea15-semi-decay")
    raw["name"] = "semi-jetty"
    line = {"n_parallel": 2, "mbl_N": 2e6, "wire": WIRE, "tail": TAIL, "pretension_N": 2e5}
    raw["mooring"]["jetty_lines"] = [
        {"name": "J1", "role": "spring", "chock_m": [40, 35, 10], "bollard_m": [60, 80, 5],
         **line},
        {"name": "J2", "role": "breast", "chock_m": [-40, 35, 10],
         "bollard_m": [-60, 80, 5], **line}]
    face = {"panel_normal": [0, -1, 0], "friction": 0.3}
    raw["mooring"]["fenders"] = [
        {"name": "F1", "contact_m": [30, 40, 0], "panel_point_m": [30, 40.5, 0],
         "stiffness_Npm": K_FENDER, **face},
        {"name": "F2", "contact_m": [-30, 40, 0], "panel_point_m": [-30, 40.5, 0],
         "table": [[0.1, 1e6], [0.5, 8e6], [1.0, 3e7]], **face}]
    raw["body"]["linear_damping"] = {"surge": 2e6, "sway": 2e6, "yaw": 2e9, "roll": 5e9,
                                     "pitch": 5e9}
    return raw


@pytest.fixture(scope="module")
def loaded(tmp_path_factory):
    from moorsim.io.vessel_case import base_dir

    raw = semi_jetty()
    raw["hydro"]["wamit"] = str(base_dir("iea15-semi-decay") / raw["hydro"]["wamit"])
    path = tmp_path_factory.mktemp("jetty") / "semi-jetty.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    return api.load(str(path))


def _bank(*curves: LoadCurve) -> dict:
    """Curves as one bank (jetty lines of 1 m elements, so strain = elongation)."""
    lines = [JettyLine(f"c{k}", (0, 0, 0), (5, 0, 0), 1.0, c, 1e6)
             for k, c in enumerate(curves)]
    return shore_arrays(lines, ())


def test_tension_is_continuous_across_slack():
    # no jump at e = 0 for a table, a polynomial and a wire + tail in series: the
    # tension just above slack is bounded by the steepest slope times the elongation
    table = LoadCurve(x=(0.0, 0.01, 0.05), tension_N=(0.0, 1e5, 2e6))
    poly = LoadCurve(coefficients=(3e7, 1e9))
    a = _bank(table, poly)
    for e in (-1e-3, -1e-12, 0.0):
        assert branch_tension(a, 0, 1, e)[0] == 0.0
    e = np.logspace(-12, -4, 9)
    t = np.array([branch_tension(a, 0, 1, x)[0] for x in e])
    assert np.all(t > 0) and np.all(t <= 1e7 * e * (1 + 1e-9))  # table slope 1e7 N/m
    t_poly = np.array([branch_tension(a, 1, -1, x)[0] for x in e])
    assert np.all(t_poly <= (3e7 + 2e9 * e) * e)


def test_series_of_linear_elements_is_k1_k2_over_their_sum():
    # hand calculation: springs in series, k = k1 k2 / (k1 + k2); split e_w = e k2/(k1+k2)
    k1, k2 = 9e7, 4.8e6
    a = _bank(LoadCurve(coefficients=(k1,)), LoadCurve(coefficients=(k2,)))
    for e in (1e-3, 0.1, 2.0):
        t, ew = branch_tension(a, 0, 1, e)
        assert t == pytest.approx(k1 * k2 / (k1 + k2) * e, rel=1e-12)
        assert ew == pytest.approx(e * k2 / (k1 + k2), rel=1e-12)


def test_closed_form_split_of_a_wire_and_a_convex_tail_equals_the_root():
    # the jetty case's pair, a linear wire 9e7 N and a tail 4.8e6 s + 4.8e6 s^2 over 11 m
    # (as elongation: a = 4.36e5 N/m, b = 3.97e4 N/m^2), solved in closed form, against
    # brentq on T_w(e_w) = T_t(e - e_w); measured 3e-16 relative
    from scipy.optimize import brentq

    k, a, b = 9e7, 4.8e6 / 11.0, 4.8e6 / 121.0
    bank = _bank(LoadCurve(coefficients=(k,)), LoadCurve(coefficients=(a, b)))
    for e in (1e-6, 0.05, 0.8, 3.0):
        t, ew = branch_tension(bank, 0, 1, e)
        root = brentq(lambda x, e=e: k * x - (a * (e - x) + b * (e - x) ** 2), 0.0, e,
                      xtol=1e-16 * e, rtol=1e-15)
        assert ew == pytest.approx(root, rel=1e-12)
        assert t == pytest.approx(k * root, rel=1e-12)
        assert t == pytest.approx(a * (e - ew) + b * (e - ew) ** 2, rel=1e-12)


def test_parallel_branches_carry_n_times_one_at_the_same_split():
    # a line of n branches: n x the tension of one branch at its elongation, and the
    # split makes wire and tail tensions equal (bisection to 1e-15 e: tolerance 1e-9)
    wire = LoadCurve(x=(0.0, 0.005, 0.01, 0.02), tension_N=(0.0, 2e5, 6e5, 2e6))
    tail = LoadCurve(coefficients=(2e6, 8e6))
    one = JettyLine("one", (0.0, 0.0, 0.0), (50.0, 0.0, 0.0), 48.0, wire, 2e6, 1, tail, 11.0)
    three = dataclasses.replace(one, n_parallel=3)
    a1, a3 = shore_arrays((one,), ()), shore_arrays((three,), ())
    t1, t3 = np.empty(1), np.empty(1)
    y = np.zeros(12)
    shore_loads(y, 0.0, 0.0, *geometry(a1), np.empty(6), t1, np.empty(0), np.empty(0))
    shore_loads(y, 0.0, 0.0, *geometry(a3), np.empty(6), t3, np.empty(0), np.empty(0))
    t, ew = branch_tension(a1, 0, 1, 2.0)
    assert t3[0] == pytest.approx(3 * t1[0], rel=1e-14) and t1[0] == pytest.approx(t)
    assert 0 < ew < 2.0
    w = LoadCurve(x=wire.x, tension_N=wire.tension_N).in_elongation(37.0)  # wire 48 - 11
    tw = np.interp(ew, w[1], w[2])
    tt = 2e6 * (2.0 - ew) / 11.0 + 8e6 * ((2.0 - ew) / 11.0) ** 2
    assert tw == pytest.approx(tt, rel=1e-9) and tw == pytest.approx(t, rel=1e-9)


def _fender_arrays(mu=0.3):
    f = Fender("F", (0.0, 10.0, 0.0), (0.0, 10.5, 0.0), (0.0, -1.0, 0.0),
               LoadCurve(coefficients=(K_FENDER,), of="elongation"), mu, 0.01)
    return shore_arrays((), (f,))


def test_a_fender_never_pulls():
    # random states: the normal force is >= 0, zero when separated (contact point in
    # front of the face), and the load along the normal never pulls the hull in
    a = _fender_arrays()
    rng = np.random.default_rng(1)
    out, fn, pw = np.empty(6), np.empty(1), np.empty(1)
    seen = {True: 0, False: 0}
    for _ in range(2000):
        y = np.concatenate([rng.normal(0, 0.6, 3), rng.normal(0, 0.02, 3),
                            rng.normal(0, 0.5, 6)])
        shore_loads(y, 0.3, 0.5, *geometry(a), out, np.empty(0), fn, pw)
        rot_y = y[1] + 10.0 * np.cos(y[3]) * np.cos(y[5])  # ~ contact y (small angles)
        assert fn[0] >= 0.0 and pw[0] >= 0.0
        assert -out[1] >= -1e-9 * abs(fn[0]) or fn[0] > 0  # pushes towards -y (out)
        assert out[1] <= 1e-6 + 0.3 * fn[0]  # only friction may act the other way
        seen[fn[0] > 0] += 1
        if rot_y < 10.3:  # well clear of the face at 10.5 m: separated
            assert fn[0] == 0.0 and np.all(out == 0.0)
    assert min(seen.values()) > 100


def test_friction_energy_is_never_negative():
    # trapezoids of a power >= 0: the total never falls, the per-contact sum holds
    # each impact and is zero while separated
    t = np.linspace(0.0, 10.0, 101)
    force = np.maximum(np.sin(t), 0.0)[None, :]
    power = 2.0 * force
    total, impact = friction_energy(t, power, force > 0)
    assert np.all(np.diff(total[0]) >= 0) and np.all(impact >= 0)
    assert total[0, -1] == pytest.approx(2.0 * np.trapezoid(force[0], t), rel=1e-12)
    ends = np.flatnonzero((force[0, :-1] > 0) & (force[0, 1:] == 0)) + 1
    assert impact[0, ends].sum() == pytest.approx(total[0, -1], rel=1e-12)


def _moving(system, seed=2) -> np.ndarray:
    """A state on the fenders and moving along their faces (friction active)."""
    rng = np.random.default_rng(seed)
    y = np.zeros(len(system.state_names))
    y[:6] = [0.3, 0.55, 0.1, 0.004, -0.003, 0.002]
    y[6:12] = [0.2, 0.05, 0.05, 0.001, 0.002, 0.001]
    y[12:] = 1e3 * rng.standard_normal(y.size - 12)
    return y


def test_compiled_sweep_is_the_reference(loaded):
    # same equation, same scheme: rounding only (as tests/unit/test_vessel_kernel.py);
    # tolerance relative 1e-9
    system = loaded.system
    y0 = _moving(system)
    shore = system.terms.find(ShoreLines)
    assert np.any(shore.samples(y0[:, None], system.params())[1] > 0)  # on a fender
    ref = rk4(system.rhs, 0.0, y0, 0.05, 80)
    fast = system.stepper("RK4")(0.0, y0, 0.05, 80)
    scale = np.maximum(np.abs(ref).max(axis=0), 1e-12)
    assert float(np.max(np.abs(fast - ref) / scale)) < 1e-9


def _settle(case, steps=10000) -> tuple[np.ndarray, np.ndarray]:
    """(the 6-DOF equilibrium of the residual, the mean of the last 100 s of a compiled
    run of ``steps`` x 0.1 s from rest)."""
    system = VesselSystem(case)
    eq = find_equilibria(system)[0][0]
    shore = system.terms.find(ShoreLines)
    assert np.all(shore.samples(eq[:, None], system.params())[1] > 0)  # on both fenders
    y = system.stepper("RK4")(0.0, np.zeros(len(system.state_names)), 0.1, steps)
    return eq[:6], y[-1000:, :6].mean(axis=0)


def test_run_settles_on_the_statics_under_a_steady_load(loaded):
    # a steady load pressing the semi onto its fenders (and along them): the compiled
    # run from the rest position ends at the 6-DOF equilibrium of the residual (moorsim
    # statics); frictionless faces (see below); tolerance 1 mm and 1e-6 rad after 1000 s
    # (measured 1.3e-4 m in heave, 3e-8 rad)
    shore = loaded.case.shore
    smooth = dataclasses.replace(shore, fenders=tuple(
        dataclasses.replace(f, friction=0.0) for f in shore.fenders))
    eq, tail = _settle(dataclasses.replace(loaded.case, steady_load=(3e5, 2e6, 0.0),
                                           shore=smooth))
    assert np.allclose(tail[:3], eq[:3], atol=1e-3)
    assert np.allclose(tail[3:6], eq[3:6], atol=1e-6)


def test_regularised_friction_creeps_towards_the_frictionless_statics(loaded):
    # with friction the statics (no velocity: no friction) is the frictionless rest
    # point; the regularised friction is a damper mu F_n / v_eps (0.3 x 1.1e6 N / 0.01
    # m/s per fender here) that the surge load slides against: after 1000 s the surge
    # is still short of it, heading the same way (a true Coulomb contact would stick)
    eq, tail = _settle(dataclasses.replace(loaded.case, steady_load=(3e5, 2e6, 0.0)))
    assert 0.0 < tail[0] < eq[0] - 0.05
    # measured 1.88 m against 2.08 m
    assert abs(tail[1] - eq[1]) < 2e-3  # the normal direction has no friction (8e-4 m)


def test_outputs_and_coordinates(loaded):
    system = loaded.system
    y = np.stack([np.zeros(len(system.state_names)), _moving(system)], axis=1)
    out = system.outputs(y)
    assert out["jetty_tension"].values.shape == (2, 2)
    assert out["jetty_tension"].values[:, 0] == pytest.approx([2e5, 2e5], rel=1e-9)
    assert out["fender_force"].values.shape == (2, 2)
    assert system.output_coords()["jetty_line_role"] == ("jetty_line",
                                                         ["spring", "breast"])


# -- verification (issue 12): continuity, a fender never pulls, friction dissipates ----
def _sway_path(system, step: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Jetty tensions (nj, n) [N], fender forces (nf, n) [N] and the earth load (6, n)
    [N, N m] along the sway y = -1 ... 2 m at rest in ``step`` [m]: across slack of the
    jetty lines (taut at y = 0, slack towards the jetty) and the fenders' contact onset
    (at y = 0.5 m)."""
    sway = np.arange(-1.0, 2.0 + 1e-12, step)
    ten, fn, load = [], [], []
    for s in sway:
        y = np.zeros(len(system.state_names))
        y[1] = s
        out, t, f, _ = system.terms.find(ShoreLines).earth(y, 0.0, 0.0)
        ten.append(t)
        fn.append(f)
        load.append(out)
    return np.array(ten).T, np.array(fn).T, np.array(load).T


def test_line_and_fender_forces_are_continuous_through_slack_and_contact(loaded):
    # a jump J would leave a step of at least J however fine the sampling; continuous
    # forces (no constant term in any curve) give steps that shrink with the sampling:
    # the largest step at 1 mm is within 0.11 of that at 1 cm (measured 0.1000-0.1001
    # for every quantity: the forces are piecewise smooth; slack at y = 0.622 m, contact
    # at 0.501 m), and no step exceeds the steepest slope times the step (fender F1
    # 1.545e7 N/m, F2's table 4.4e7 N/m on its last segment)
    system = loaded.system
    coarse, fine = _sway_path(system, 1e-2), _sway_path(system, 1e-3)
    for c, f in zip(coarse, fine, strict=True):
        big_c, big_f = (np.abs(np.diff(a, axis=1)).max(axis=1) for a in (c, f))
        assert np.all(big_f <= 0.11 * big_c + 1e-6), (big_f / big_c)
    ten, fn, _ = fine
    assert np.any(ten[:, 0] > 0) and np.any(ten[:, -1] == 0)  # through slack
    assert np.any(fn[:, 0] == 0) and np.any(fn[:, -1] > 0)  # through contact
    assert np.abs(np.diff(fn[0])).max() <= K_FENDER * 1e-3 * (1 + 1e-9)
    assert np.abs(np.diff(fn[1])).max() <= (3e7 - 8e6) / 0.5 * 1e-3 * (1 + 1e-9)


_F = _fender_arrays()
_N = np.array([0.0, -1.0, 0.0])
finite = st.floats(-1.0, 1.0, allow_nan=False)


@settings(max_examples=300, deadline=None)
@given(pos=st.tuples(st.floats(-2, 2), st.floats(-2, 2), st.floats(-2, 2), finite, finite,
                     st.floats(-np.pi, np.pi)),
       vel=st.tuples(*[st.floats(-3, 3)] * 6), current=st.floats(0, 2))
def test_a_fender_never_pulls_in_any_state(pos, vel, current):
    # property (hypothesis): the normal force is >= 0, the load along the panel's
    # normal is that force (friction lies in the panel plane; rounding 1e-9 of it), it
    # pushes the hull out of the panel, and a separated contact carries nothing
    y = np.array([*pos, *vel], float)
    out, fn, pw = np.empty(6), np.empty(1), np.empty(1)
    shore_loads(y, current, 0.7, *geometry(_F), out, np.empty(0), fn, pw)
    rot = rotation(y[3], y[4], y[5])
    delta = float((_F["panel"][0] - y[:3] - rot @ _F["contact"][0]) @ _N)
    assert fn[0] >= 0.0 and pw[0] >= 0.0
    assert float(out[:3] @ _N) == pytest.approx(fn[0], rel=1e-9, abs=1e-6)
    if delta <= 0.0:
        assert fn[0] == 0.0 and np.all(out == 0.0) and pw[0] == 0.0
    else:
        assert fn[0] == pytest.approx(K_FENDER * delta, rel=1e-12)


def test_friction_energy_of_a_run_is_positive_and_the_power_integral(loaded):
    # a run from a state sliding along the fenders: the dissipated power is >= 0 at
    # every sample, the energy never falls, is positive at the end and is the
    # trapezoidal integral of the power (to rounding, 1e-12)
    from moorsim.analysis.simulate import run

    system = loaded.system.with_params({"steady_fy": 2e6, "steady_fx": 3e5})
    res = run(system, _moving(system), 20.0, 0.1, 1e-8, [], "RK4")
    energy = system.time_outputs(res.t, res.y)["fender_friction_energy"].values
    power = system.outputs(res.y.T)["fender_friction_power"].values
    assert np.all(power >= 0.0) and np.all(np.diff(energy, axis=1) >= 0.0)
    assert np.all(energy[:, -1] > 0.0)
    np.testing.assert_allclose(energy[:, -1], np.trapezoid(power, res.t, axis=1), rtol=1e-12)


def test_jetty_only_rest_is_the_statics_in_the_reference_and_the_sweep(tmp_path):
    # no catenaries: the ballast trim of the jetty lines' vertical load and heel at rest
    # must enter the reference rhs (and so the statics) as it enters the compiled sweep
    # (the reference once left it out without catenaries: the sweep then moved 0.011
    # off the statics in 10 s); both stay at the rest point to rounding
    # (1e-12 m, rad; measured 1e-15)
    from moorsim.io.vessel_case import base_dir

    raw = semi_jetty()
    raw["hydro"]["wamit"] = str(base_dir("iea15-semi-decay") / raw["hydro"]["wamit"])
    raw["mooring"].pop("lines")
    raw["mooring"].pop("line_types", None)
    path = tmp_path / "jetty-only.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    system = api.load(str(path)).system
    assert system.case.mooring is None and np.abs(system.trim).max() > 1e5
    eq = find_equilibria(system)[0][0]  # pulled onto the fenders (y 0.503 m)
    ref = rk4(system.rhs, 0.0, eq, 0.1, 100)[-1]
    fast = system.stepper("RK4")(0.0, eq, 0.1, 100)[-1]
    assert np.abs(ref[:6] - eq[:6]).max() < 1e-12 and np.abs(fast[:6] - eq[:6]).max() < 1e-12
