"""The compiled 6-DOF line loads, tensions and drag of every kind of line
(:func:`moorsim.lines.loads6_kernel.load6`, :func:`~moorsim.lines.loads6_kernel.line_tensions6`,
:func:`moorsim.lines.drag_kernel.drag6` on :func:`moorsim.lines.lines6.lines6`) against
the Python references (:func:`moorsim.lines.statics6._mooring_load6_reference`,
:func:`~moorsim.lines.statics6._tensions_reference`, :func:`moorsim.lines.drag.line_drag6`),
and the one rotation of :mod:`moorsim.physics.kinematics`.

Systems: the bundled cases' moorings (the wang2007 SPM's buoyed two-segment line, the
IEA-15 semi's three chains, the Garza-Rios FPSO's four legs), the semi's chains on a
turret offset from the reference point, the semi with one line of three segments joined
by two clump weights, and a system without lines."""

from __future__ import annotations

import numba
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from moorsim import api
from moorsim.errors import CaseError, ConvergenceError
from moorsim.lines.drag import line_drag6
from moorsim.lines.drag_kernel import drag6
from moorsim.lines.lines6 import lines6
from moorsim.lines.loads6_kernel import MULTI, guess6, line_tensions6, load6
from moorsim.lines.statics6 import (
    _mooring_load6_reference,
    _tensions_reference,
    fairlead_tensions6,
    mooring_load6,
)
from moorsim.model.lines import Connector, MooringLine, MooringSystem, Segment, Turret
from moorsim.physics import kinematics

REFUSED = (CaseError, ConvergenceError)  # how the references refuse a state


def _systems() -> dict:
    wang = api.load("wang2007-spm-waves").case.mooring
    iea = api.load("iea15-semi-jonswap").case.mooring
    garza = api.load("garzarios1997-fpso-waves").case.mooring
    turret = MooringSystem(iea.depth, iea.lines, Turret((10.0, -5.0), locked=True),
                           iea.rho, iea.g)
    first = iea.lines[0]
    chain = first.line_type
    clumped = MooringLine.multisegment(
        "L1 clumped", [Segment(chain, 200.0), Segment(chain, 300.0), Segment(chain, 350.0)],
        [Connector(30000.0, 0.5), Connector(10000.0, 0.0)], first.anchor, first.fairlead)
    clump = MooringSystem(iea.depth, (clumped, *iea.lines[1:]), None, iea.rho, iea.g)
    return {"wang2007": wang, "iea15": iea, "garzarios1997": garza, "turret": turret,
            "clump": clump}


SYSTEMS = _systems()
NAMES = sorted(SYSTEMS)

states = st.tuples(st.floats(-30, 30), st.floats(-30, 30), st.floats(-3, 3),
                   st.floats(-0.1, 0.1), st.floats(-0.1, 0.1), st.floats(-np.pi, np.pi))
velocities = st.tuples(*[st.floats(-3, 3)] * 3, *[st.floats(-0.2, 0.2)] * 3)


def _close(got, ref, rel=1e-10) -> bool:
    """Every component within ``rel`` of the largest reference component."""
    return bool(np.all(np.abs(np.asarray(got) - ref) <= rel * np.abs(ref).max()))


def test_the_systems_have_what_the_tests_need():
    # the buoyed line is multi-segment with a buoy, the clumped line has two clumps, the
    # turret offsets the fairleads: otherwise the tests below would check less
    d = {name: lines6(ms) for name, ms in SYSTEMS.items()}
    assert list(d["wang2007"].kind) == [MULTI] and d["wang2007"].con_w[0] < 0
    assert d["clump"].kind[0] == MULTI and np.all(d["clump"].con_w > 0)
    assert list(np.diff(d["clump"].con0)) == [2, 0, 0]
    assert np.all(d["iea15"].kind == 0) and np.all(d["iea15"].offset == 0)
    assert list(d["turret"].offset) == [10.0, -5.0, 0.0]


def test_lines6_has_one_numba_type_for_every_system():
    # the kernels compile once: a system with or without multi-segment lines, a turret,
    # or any line at all gives the same numba type (the empty arrays too)
    empty = MooringSystem(100.0, ())
    types = {name: numba.typeof(lines6(ms)) for name, ms in SYSTEMS.items()}
    types["empty"] = numba.typeof(lines6(empty))
    assert len(set(types.values())) == 1, types
    out = np.full(6, np.nan)
    d = lines6(empty)
    assert load6(np.zeros(6), d, out, guess6(d)) >= 0 and np.all(out == 0.0)
    assert mooring_load6(empty, np.zeros(6)).tolist() == [0.0] * 6
    assert fairlead_tensions6(empty, np.zeros((6, 3))).shape == (0, 3)


@pytest.mark.parametrize("name", NAMES)
@settings(max_examples=60, deadline=None)
@given(q=states)
def test_load6_equals_the_reference(name, q):
    # cold starts both: measured 5e-14 relative (0 for the buoyed line: the same
    # compiled solves); a state the reference refuses, the kernel refuses too, and
    # mooring_load6 then raises the reference's error
    ms, q = SYSTEMS[name], np.array(q)
    d = lines6(ms)
    out = np.empty(6)
    code = load6(q, d, out, guess6(d))
    try:
        ref = _mooring_load6_reference(ms, q)
    except REFUSED as err:
        assert code < 0
        with pytest.raises(type(err)):
            mooring_load6(ms, q)
        return
    assert code >= 0
    assert _close(out, ref)
    assert _close(mooring_load6(ms, q), ref)


@pytest.mark.parametrize("name", ["wang2007", "clump", "turret"])
@settings(max_examples=25, deadline=None)
@given(q=states, steps=st.lists(states, min_size=2, max_size=6))
def test_warm_started_loads_follow_the_reference_along_a_path(name, q, steps):
    # a path of small steps: the kernel's guess array, mooring_load6's warm dict and the
    # reference's warm dict carry each line's last solution; the loads agree at every
    # state and mooring_load6 leaves the connector positions the reference leaves
    ms = SYSTEMS[name]
    d = lines6(ms)
    guess, warm, warm_ref = guess6(d), {}, {}
    out = np.empty(6)
    for step in steps:
        q = np.array(q) + 0.02 * np.array(step)
        code = load6(q, d, out, guess)
        try:
            ref = _mooring_load6_reference(ms, q, warm_ref)
        except REFUSED:
            assert code < 0
            return
        assert code >= 0 and _close(out, ref)
        assert _close(mooring_load6(ms, q, warm), ref)
        assert warm.keys() == warm_ref.keys()
        for i in warm:  # the connector positions, held in the guess array and the dict
            assert np.allclose(warm[i], warm_ref[i], rtol=1e-9, atol=1e-9)
            m = warm_ref[i].size
            assert guess[i, 0] > 0
            assert np.allclose(guess[i, 1:1 + m], warm_ref[i].ravel(), rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize("name", ["wang2007", "clump"])
def test_a_useless_warm_start_falls_back_to_the_straight_chord(name):
    # connector positions that cannot be solved from (not finite, or far off): the
    # kernel starts again from the straight chord, as solve_multisegment does
    ms = SYSTEMS[name]
    d = lines6(ms)
    q = np.array([5.0, -3.0, 0.5, 0.02, -0.03, 0.4])
    ref = _mooring_load6_reference(ms, q)
    for bad in (np.nan, 1e9):
        guess = guess6(d)
        i = int(np.flatnonzero(d.kind == MULTI)[0])
        guess[i, 0], guess[i, 1:] = 1.0, bad
        out = np.empty(6)
        assert load6(q, d, out, guess) >= 0 and _close(out, ref)
        assert np.all(np.isfinite(guess[i, 1:1 + 2 * (d.con0[i + 1] - d.con0[i])]))


@pytest.mark.parametrize("name", NAMES)
@settings(max_examples=25, deadline=None)
@given(q=states, steps=st.lists(states, min_size=1, max_size=8))
def test_compiled_tensions_equal_the_reference(name, q, steps):
    # along a path (each state warm-started from the last, in both): measured 3e-14
    ms = SYSTEMS[name]
    path = np.array([np.array(q) + 0.05 * np.array(s) for s in steps]).T.copy()
    d = lines6(ms)
    out = np.empty((d.kind.size, path.shape[1]))
    done = line_tensions6(path, d, out)
    if done < path.shape[1]:  # the reference refuses that state too
        with pytest.raises(REFUSED):
            _tensions_reference(ms, path[:, :done + 1])
    ref = _tensions_reference(ms, path[:, :done])
    assert np.all(np.abs(out[:, :done] - ref) <= 1e-10 * ref)
    if done == path.shape[1]:
        assert np.all(np.abs(fairlead_tensions6(ms, path) - ref) <= 1e-10 * ref)


@pytest.mark.parametrize("name", NAMES)
@settings(max_examples=60, deadline=None)
@given(q=states, nu=velocities)
def test_drag6_equals_line_drag6(name, q, nu):
    # measured 2e-14 relative: the compiled catenary shapes and chords are numpy's
    ms, q, nu = SYSTEMS[name], np.array(q), np.array(nu)
    out = np.empty(6)
    code = drag6(q, nu, lines6(ms), out)
    try:
        ref = line_drag6(ms, q, nu)
    except REFUSED:
        assert code < 0
        return
    assert code >= 0
    if np.abs(ref).max() == 0.0:
        assert np.all(out == 0.0)
    else:
        assert _close(out, ref)


def test_catenary_shapes_of_every_profile_equal_numpy():
    # the compiled shape of each profile the catenary gives against
    # moorsim.physics.catenary_shape.shape (suspended, touchdown, friction holding all,
    # slack L and U, U with the middle on the seabed, vertical, straight)
    from moorsim.lines.drag_kernel import shape_into
    from moorsim.physics.catenary import catenary
    from moorsim.physics.catenary_shape import shape

    cases = [  # xf, zf, L, EA, w, cb
        (800.0, 186.0, 850.0, 3.27e9, 3000.0, 0.0),  # touchdown
        (800.0, 186.0, 850.0, 3.27e9, 3000.0, 0.5),  # touchdown with friction
        (700.0, 186.0, 850.0, 3.27e9, 3000.0, 5.0),  # friction holds all
        (300.0, 50.0, 850.0, 3.27e9, 3000.0, 0.0),   # slack L
        (830.0, 180.0, 850.0, 3.27e9, 3000.0, 0.0),  # suspended
        (100.0, 10.0, 400.0, 1e9, 3000.0, -20.0),    # slack U
        (380.0, 10.0, 400.0, 1e9, 3000.0, -20.0),    # U, middle on the seabed
        (0.0, 300.0, 299.0, 1e9, 3000.0, -10.0),     # vertical
        (300.0, 40.0, 290.0, 1e9, 0.0, 0.0),         # straight (massless)
    ]
    seen = set()
    for xf, zf, L, ea, w, cb in cases:
        cat = catenary(xf, zf, L, ea, w, cb)
        p = int(cat.profile)
        seen.add(p)
        args = (p, float(cat.HF), float(cat.VF), float(cat.HA), float(cat.VA),
                float(cat.LBot), L, ea, w, cb, xf, zf)
        x, z = np.empty(60), np.empty(60)
        shape_into(*args, x, z)
        rx, rz = shape(*args)
        size = max(np.abs(rx).max(), np.abs(rz).max())
        assert np.all(np.abs(x - rx) <= 1e-12 * size), p
        assert np.all(np.abs(z - rz) <= 1e-12 * size), p
    assert seen == {1, 2, 3, 4, 5, 6, 10, 11}


def test_a_line_the_kernel_cannot_solve_is_named_by_the_reference():
    # below the seabed: the compiled paths refuse, mooring_load6 and fairlead_tensions6
    # raise the reference's error naming the line (the drag of a catenary refuses too;
    # that of a multi-segment line, a straight chord, solves nothing and is given)
    deep = np.array([0.0, 0.0, -300.0, 0.0, 0.0, 0.0])
    for name, err, match in (("iea15", CaseError, "below the seabed"),
                             ("wang2007", ConvergenceError, "SPM line")):
        ms = SYSTEMS[name]
        d = lines6(ms)
        assert load6(deep, d, np.empty(6), guess6(d)) < 0
        drag = np.empty(6)
        if name == "iea15":
            assert drag6(deep, np.ones(6), d, drag) < 0
            with pytest.raises(err, match=match):
                line_drag6(ms, deep, np.ones(6))
        else:
            assert drag6(deep, np.ones(6), d, drag) >= 0
            assert _close(drag, line_drag6(ms, deep, np.ones(6)))
        with pytest.raises(err, match=match):
            mooring_load6(ms, deep)
        with pytest.raises(err, match=match):
            fairlead_tensions6(ms, deep[:, None])
    # input the kernel does not take (two segments, no connector): the reference's error
    iea = SYSTEMS["iea15"]
    bad = MooringLine.multisegment("bad", [Segment(iea.lines[0].line_type, 400.0)] * 2, [],
                                   iea.lines[0].anchor, iea.lines[0].fairlead)
    ms = MooringSystem(iea.depth, (bad, *iea.lines[1:]))
    with pytest.raises(CaseError, match="'bad': 2 segments need 1 connectors"):
        mooring_load6(ms, np.zeros(6))


@settings(max_examples=100, deadline=None)
@given(q=states, e=st.tuples(*[st.floats(-1e6, 1e6)] * 6))
def test_the_one_rotation(q, e):
    # proper (R R^T = 1, det 1), vectorised as the arrays of scalars, the compiled one
    # equal to it; Rz(yaw) of zero roll and pitch; the turn of a load into body axes
    # by the heading alone (added to f by turn_to_body, a copy by to_body)
    roll, pitch, yaw = q[3:]
    r = kinematics.rotation(roll, pitch, yaw)
    assert np.allclose(r @ r.T, np.eye(3), atol=1e-14)
    assert np.linalg.det(r) == pytest.approx(1.0, abs=1e-14)
    many = kinematics.rotation(np.array([roll, 0.3]), np.array([pitch, -0.2]),
                               np.array([yaw, 1.0]))
    assert many.shape == (3, 3, 2) and np.array_equal(many[..., 0], r)
    out = np.empty((3, 3))
    kinematics.rotation_into(roll, pitch, yaw, out)
    assert np.allclose(out, r, rtol=0, atol=1e-15)
    c, s = np.cos(yaw), np.sin(yaw)
    assert np.allclose(kinematics.rotation(0.0, 0.0, yaw),
                       [[c, -s, 0], [s, c, 0], [0, 0, 1]], atol=1e-15)
    # the turn into body axes undoes the heading's turn of force and moment
    e = np.array(e)
    rz = kinematics.rotation(0.0, 0.0, yaw)
    body = np.concatenate([rz.T @ e[:3], rz.T @ e[3:]])
    assert np.allclose(kinematics.to_body(e, yaw), body, rtol=0, atol=1e-9)
    f = np.arange(6.0)
    kinematics.turn_to_body(e, yaw, f)
    assert np.allclose(f, np.arange(6.0) + body, rtol=0, atol=1e-9)
