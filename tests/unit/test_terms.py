"""Every load term's compiled kernel against its Python force (system/terms/), for every
bundled vessel case and the IEA semi with line drag, over random states, headings and
times (hypothesis): the same load to 1e-10 relative of the term's largest component
(measured over 150 states a case: catenary lines 1.9e-12, radiation 9e-15, excitation
7e-15, line drag 6e-15, drift 1e-15, wind 9e-16, the others exact), the state-space
rates too, and the whole compiled right-hand side against the Python one. A kernel may
decline a state (a multi-segment line stretched past where Newton converges from the
straight chord) only where the reference, started cold too, cannot solve it either. A term without
a kernel, or of a kind the compiled right-hand side does not know, makes the compiled
run refuse, naming it.
"""

from __future__ import annotations

import copy

import numba
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from moorsim import api
from moorsim.analysis.simulate import simulate
from moorsim.errors import CaseError, ConvergenceError
from moorsim.io.casefile import bundled_cases
from moorsim.numerics.memory import Memory
from moorsim.system.terms import KINDS
from moorsim.system.terms.base import Term
from moorsim.system.terms.compiled import module
from moorsim.system.terms.hull import Hydrostatics
from moorsim.system.terms.radiation import ConvolutionRadiation, StateSpaceRadiation

VESSELS = ("garzarios1997-fpso-waves", "iea15-semi-decay", "iea15-semi-jonswap",
           "oes-sphere-decay", "vanoortmerssen-tanker-free", "vanoortmerssen-tanker-jetty",
           "wang2007-spm-waves")
TOL = 1e-10


def _system(name: str):
    if name == "iea15-semi-jonswap --drag":
        return api.load("iea15-semi-jonswap").system.with_line_drag()
    return api.load(name).system


@pytest.fixture(scope="module", params=(*VESSELS, "iea15-semi-jonswap --drag"))
def system(request):
    return _system(request.param)


def test_the_bundled_vessel_cases_are_all_here():
    listed = {name for name in bundled_cases() if api.case_kind(name) == "vessel"}
    assert listed == set(VESSELS)


states = st.tuples(
    st.floats(-15.0, 15.0), st.floats(-15.0, 15.0), st.floats(-1.0, 1.0),  # x, y, z
    st.floats(-0.05, 0.05), st.floats(-0.05, 0.05), st.floats(-np.pi, np.pi),  # angles
    st.lists(st.floats(-1.0, 1.0), min_size=6, max_size=6),  # velocities, scaled below
    st.floats(0.0, 4000.0),  # time [s]
    st.integers(0, 2**31 - 1),  # radiation states
    st.sampled_from([1.0, 0.0]))  # wave_scale: in waves, or the calm-water residual


def _state(system, draw) -> tuple[np.ndarray, float, dict]:
    x, y, z, roll, pitch, psi, vel, t, seed, scale = draw
    if system.case.shore is not None:  # at a jetty: near the berth, small yaw
        x, y, psi = 0.1 * x, 0.1 * y, 0.05 * psi
    out = np.zeros(len(system.state_names))
    out[:6] = x, y, z, roll, pitch, psi
    out[6:12] = np.array(vel) * [1.0, 1.0, 0.5, 0.02, 0.02, 0.01]
    out[12:] = 1e4 * np.random.default_rng(seed).standard_normal(out.size - 12)
    return out, t, {**system.params(), "wave_scale": scale}


def _kernel(term: Term, t: float, y: np.ndarray, pv) -> tuple[np.ndarray, np.ndarray]:
    """The kernel's load and rates (the radiation states in the fitted coordinates)."""
    d = term.data(pv)
    yk = y.copy()
    term.to_kernel(yk, d)
    f, dy = np.zeros(6), np.zeros_like(y)
    if type(term).kernel(t, yk, dy, d, f) < 0:
        return None, None
    rates = dy[None, :].copy()
    term.from_kernel(rates, d)
    return f, rates[0]


def _close(got: np.ndarray, want: np.ndarray) -> float:
    scale = max(float(np.max(np.abs(want))), 1e-300)
    return float(np.max(np.abs(got - want))) / scale


@settings(max_examples=25, deadline=None, suppress_health_check=list(HealthCheck))
@given(draw=states)
def test_every_kernel_equals_its_python_force(system, draw):
    y, t, pv = _state(system, draw)
    for term in system.terms:
        if isinstance(term, ConvolutionRadiation):
            continue  # needs the history: test_convolution_kernel_equals_the_memory
        got, rates = _kernel(term, t, y, pv)
        if got is None:  # only where the reference, started cold too, cannot either
            cold = copy.copy(term)
            cold.warm = {}
            with pytest.raises((CaseError, ConvergenceError)):
                cold.force(t, y, pv, None)
            continue
        want = term.force(t, y, pv, None)
        assert _close(got, want) <= TOL, term.name
        if isinstance(term, StateSpaceRadiation):
            ref = np.zeros_like(y)
            term.rates(t, y, pv, ref)
            assert _close(rates[12:], ref[12:]) <= TOL


@settings(max_examples=25, deadline=None, suppress_health_check=list(HealthCheck))
@given(draw=states)
def test_the_compiled_right_hand_side_equals_the_python_one(system, draw):
    y, t, pv = _state(system, draw)
    model = system.terms.model(pv)  # a convolution without history: no force in either
    yk = y.copy()
    pairs = [(term, 1 + KINDS.index(type(term))) for term in system.terms]
    for term, k in pairs:
        term.to_kernel(yk, model[k])
    dy = np.zeros_like(y)
    if module().evaluate(t, yk, dy, model) < 0:
        return  # a line declined: test_every_kernel_equals_its_python_force holds it
    rates = dy[None, :]
    for term, k in pairs:
        term.from_kernel(rates, model[k])
    want = system.terms.rhs(t, y, pv)
    scale = system.state_scales()
    assert np.max(np.abs(rates[0] - want) / scale) <= TOL * max(
        1.0, float(np.max(np.abs(want) / scale)))


def test_convolution_kernel_equals_the_memory():
    """The compiled convolution against :class:`moorsim.numerics.memory.Memory` at the
    three RK4 stage times, over a random history (FPSO in waves, the bundled case)."""
    system = api.load("garzarios1997-fpso-waves").system
    term = system.terms.find(ConvolutionRadiation)
    h = 0.5
    rng = np.random.default_rng(7)
    for count in (1, 5, 400):
        memory = Memory(system.memory_kernel(0.5 * h), h, np.arange(6, 12),
                        velocities=system.radiation_velocity)
        for _ in range(count):
            memory.append(rng.standard_normal(6) * [1, 1, 0.5, 0.01, 0.01, 0.005])
        y = system.rest_state(np.zeros(6))
        y[6:12] = rng.standard_normal(6) * 0.3
        d = term.before_sweep(term.data(system.params()), memory, 10)
        d.t_last[0] = 100.0
        for c2 in (0, 1, 2):
            want = -memory.force(c2, system.radiation_velocity(y))
            f = np.zeros(6)
            ConvolutionRadiation.kernel(100.0 + 0.5 * c2 * h, y, np.zeros_like(y), d, f)
            assert _close(f, want) <= TOL, (count, c2)


def test_every_kind_has_one_numba_type_for_every_case():
    """One compiled specialisation serves every case: each kind's data has the type of
    its empty data in every bundled case."""
    for name in (*VESSELS, "iea15-semi-jonswap --drag"):
        system = _system(name)
        for term in system.terms:
            assert numba.typeof(term.data(system.params())) == numba.typeof(
                type(term).empty()), (name, term.name)


class _Unkernelled(Term):
    name = "a load without a kernel"

    def force(self, t, y, pv, mu):
        return np.zeros(6)


class _Unregistered(Hydrostatics):
    name = "an unregistered load"


def test_a_term_without_a_kernel_makes_the_compiled_run_refuse_naming_it():
    system = api.load("oes-sphere-decay").system
    bare = system._with_terms(system.terms.replaced(_Unkernelled, _Unkernelled()))
    with pytest.raises(CaseError, match="no kernel for the load term 'a load without a "
                                        "kernel'"):
        bare.stepper("RK4")
    odd = system._with_terms(system.terms.replaced(_Unregistered,
                                                   _Unregistered(np.zeros((6, 6)))))
    with pytest.raises(CaseError, match="'an unregistered load'.*not registered"):
        odd.stepper("RK4")
    # and the Python path still sums it: nothing is left out of either
    assert np.array_equal(bare.rhs(0.0, bare.rest_state(np.zeros(6))),
                          system.rhs(0.0, system.rest_state(np.zeros(6))))


def test_a_simulation_of_an_unkernelled_term_refuses_in_one_line(tmp_path):
    system = api.load("oes-sphere-decay").system
    bare = system._with_terms(system.terms.replaced(_Unkernelled, _Unkernelled()))
    with pytest.raises(CaseError, match="a load without a kernel"):
        simulate(bare, t_end_s=1.0)


def test_the_registry_holds_every_term_class():
    """Every concrete term class in moorsim.system.terms is registered (a new load that
    is not would be refused by a compiled run)."""
    import moorsim.system.terms.hull as hull
    import moorsim.system.terms.moorings as moorings
    import moorsim.system.terms.radiation as radiation
    import moorsim.system.terms.waves as waves

    found = {obj for mod in (hull, moorings, radiation, waves) for obj in vars(mod).values()
             if isinstance(obj, type) and issubclass(obj, Term) and obj is not Term
             and obj.__module__ == mod.__name__}
    assert found == set(KINDS)


def test_a_broken_line_rebuilds_its_term(system):
    lines = system._lines()
    if lines is None or len(lines.names_all) < 2:
        pytest.skip("no catenary lines to break")
    name = lines.names_all[0]
    broken = system.without_line(name)
    assert name not in broken._lines().mooring.arrays()["names"]
    assert broken.terms.find(type(lines)) is not lines
    assert system._lines().mooring.arrays()["names"][0] == name  # the intact one kept
