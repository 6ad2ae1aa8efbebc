"""The compiled current, wind and gust kernels of :mod:`moorsim.physics.hull_kernels`
against their Python reference models (``loads``, ``coefficients``, ``Gusts.at``), for
every model kind a case file can build, on the bundled cases where they have one.

Tolerance: 1e-12 relative, with an absolute floor for values near zero of 1e-12 times a
thousandth of the state's load scale (current: ``rho/2 (|w| + |r| L/2)^2`` on L T and
L^2 T, or the sum of the terms' moduli of an expansion, or the damping's own terms; wind:
``rho_air/2 V^2`` on A_x, A_L and A_L L); gusts 1e-12 of sum|a|. Measured on 20 000 random
states each: at most 4.6e-16 relative and 1.1e-17 of the load scale (current; the
expansions and the linear damping bit for bit), 3.4e-16 relative and 1.9e-16 of the load
scale (Blendermann; OCIMF bit for bit), 2.2e-16 of sum|a| (gusts).
"""

from __future__ import annotations

import dataclasses
import math
from functools import cache

import numba
import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from moorsim import api
from moorsim.errors import CaseError
from moorsim.io.turret_case import current_model_of, wind_model
from moorsim.io.turret_schema import CurrentModelSpec, TurretWindSpec
from moorsim.physics import hull_kernels as hk
from moorsim.physics.current_loads import LeiteCurrentModel
from moorsim.physics.current_models import CrossFlowStripModel, DerivativeCurrentModel
from moorsim.physics.hull_damping import LinearDamping
from moorsim.physics.wind import gusts
from moorsim.physics.wind_coefficients import (
    BlendermannWindModel,
    OcimfWindModel,
    blendermann_preset,
)

RTOL = 1e-12
NEAR_ZERO = 1e-3  # of the load scale: the absolute floor is RTOL NEAR_ZERO scale


@cache
def _wang():
    return api.load("wang2007-spm-waves").case


@cache
def current_model(name: str):
    """The current models under test, by name (cached: built once per process)."""
    leite = _wang().hull_loads
    if name == "none":
        return None
    if name == "leite-wang2007":
        return leite
    if name == "leite-garzarios1997":
        return api.load("garzarios1997-fpso-waves").case.hull_loads
    if name == "strip-lift-hoerner":  # the case-file path, C_D from Hoerner's curve
        return current_model_of(leite, CurrentModelSpec(
            model="crossflow-strip", wetted_area_m2=leite.wetted_area_m2), 1025.0)
    if name == "strip-no-lift":
        return current_model_of(leite, CurrentModelSpec(
            model="crossflow-strip", wetted_area_m2=leite.wetted_area_m2,
            cross_flow_cy=0.8, lift=False), 1025.0)
    if name == "derivatives-bernitsas1986-spm1":  # the SPM 1 tanker's hull expansions
        vessel = api.load("bernitsas1986-spm1").case.vessel
        man = vessel.manoeuvring
        return DerivativeCurrentModel(vessel.length_m, man.X, man.Y, man.N)
    if name == "derivatives-all-factors":  # every factor, constant and rudder terms
        return current_model_of(leite, CurrentModelSpec(
            model="derivatives",
            X={"0": 1.0e4, "u": -2.0e5, "u|u|": -3.0e5, "d": 5.0e5, "ud": 2.0e5,
               "vv": -4.0e4},
            Y={"v|v|": -1.0e6, "vvv": 3.0e6, "r|r|": 7.0e9, "|u|v": 1.0e5, "|r|": 2.0e7},
            N={"uvr": 1.0e9, "|r|r": -1.0e12, "rrr": 2.0e13, "|v|r": 3.0e8, "|v|": 4.0e6,
               "v": -5.0e6}), 1025.0)
    if name == "linear-damping":
        return LinearDamping(2.0e5, 5.0e5, 3.0e9)
    raise KeyError(name)


CURRENT_KINDS = {"none": 0, "leite-wang2007": 1, "leite-garzarios1997": 1,
                 "strip-lift-hoerner": 2, "strip-no-lift": 2,
                 "derivatives-bernitsas1986-spm1": 3, "derivatives-all-factors": 3,
                 "linear-damping": 4}


@cache
def wind(name: str):
    """The wind models under test, by name."""
    if name == "none":
        return None
    if name == "ocimf-loaded-wang2007":
        return _wang().wind_model
    if name == "ocimf-ballast":
        return OcimfWindModel("ballast", 900.0, 3000.0, 250.0)
    if name == "blendermann-tanker-loaded":
        return blendermann_preset("tanker-loaded", 1100.0, 3900.0, 289.0, 10.0)
    if name == "blendermann-car-carrier":  # the case-file path, lever aft
        return wind_model(TurretWindSpec(
            model="blendermann1994", preset="car-carrier", speed_mps=20.0,
            frontal_area_m2=800.0, lateral_area_m2=5000.0, lever_m=-12.0), 200.0)
    raise KeyError(name)


WIND_KINDS = {"none": 0, "ocimf-loaded-wang2007": 1, "ocimf-ballast": 1,
              "blendermann-tanker-loaded": 2, "blendermann-car-carrier": 2}


def _assert_close(got, ref, scale, what):
    err = np.abs(np.asarray(got) - np.asarray(ref))
    tol = RTOL * np.maximum(np.abs(ref), NEAR_ZERO * np.asarray(scale))
    assert np.all(err <= tol), f"{what}: kernel {got} reference {ref} error {err} > {tol}"


def _current_scale(model, wx, wy, r) -> np.ndarray:
    """Load scale of X, Y, N at the state (see the module docstring)."""
    if model is None:
        return np.zeros(3)
    if isinstance(model, LinearDamping):
        return np.abs([model.surge_Nspm * wx, model.sway_Nspm * wy, model.yaw_Nmsprad * r])
    if isinstance(model, DerivativeCurrentModel):
        u, v = -wx, -wy
        plain = (u, v, r, 0.0, abs(u), abs(v), abs(r))
        return np.array([sum(abs(t.coefficient / t.factorial)
                             * math.prod(abs(f) ** p for f, p in zip(plain, t.powers,
                                                                     strict=True))
                             for t in exp.terms) for exp in (model.X, model.Y, model.N)])
    big_l, t = model.length_m, model.draft_m
    speed = math.hypot(wx, wy) + abs(r) * 0.5 * big_l
    f = 0.5 * model.water_density_kgpm3 * speed**2 * big_l * t
    return np.array([f, f, f * big_l])


velocity = st.one_of(st.sampled_from([0.0, -0.0]),
                     st.floats(-5.0, 5.0, allow_nan=False, allow_infinity=False))
# |r| below ~1e-154 (r^2 underflows to 0) with a sign change along the hull (then
# |v| < |r| L/2) makes the reference strip integral 0/0 = NaN (the kernel too): left out
yaw_rate = st.one_of(st.just(0.0),
                     st.floats(-0.05, 0.05, allow_nan=False, allow_infinity=False)
                     .filter(lambda x: x == 0.0 or abs(x) > 1e-150))


@pytest.mark.parametrize("name", list(CURRENT_KINDS))
@settings(max_examples=200, deadline=None)
@given(wx=velocity, wy=velocity, r=yaw_rate)
@example(wx=0.0, wy=0.0, r=0.0)
@example(wx=0.0, wy=0.0, r=0.03)
@example(wx=-0.0, wy=0.0, r=-0.05)
@example(wx=-1.0, wy=0.0, r=0.0)
@example(wx=0.0, wy=2.0, r=0.0)
@example(wx=3.0, wy=-0.5, r=0.05)
def test_current_kernel_equals_the_reference(name, wx, wy, r):
    model = current_model(name)
    data = hk.current_data(model)
    assert data.kind == CURRENT_KINDS[name]
    out = np.full(3, np.nan)
    hk.current_loads(data, wx, wy, r, out)
    ref = np.zeros(3) if model is None else np.array([float(v) for v in
                                                      model.loads(wx, wy, r)])
    assert np.all(np.isfinite(out))
    _assert_close(out, ref, _current_scale(model, wx, wy, r), f"{name} at {(wx, wy, r)}")


def test_strip_kernel_covers_both_branches_exactly():
    # the strip integral's two branches (sign change along the hull or not), at states
    # either side of the switch w = 0 at the bow (r L/2 = v): the kernel follows each
    model = current_model("strip-no-lift")
    data = hk.current_data(model)
    out = np.zeros(3)
    r = 0.02
    for wy in (-r * 0.5 * model.length_m * (1 + 1e-9), -r * 0.5 * model.length_m * (1 - 1e-9),
               0.3, -0.3, 0.0):
        hk.current_loads(data, 0.1, wy, r, out)
        ref = np.array([float(v) for v in model.loads(0.1, wy, r)])
        _assert_close(out, ref, _current_scale(model, 0.1, wy, r), f"strip at wy={wy}")


speed = st.one_of(st.just(0.0), st.floats(0.0, 40.0, allow_nan=False, allow_infinity=False))
angle = st.floats(-10.0, 10.0, allow_nan=False, allow_infinity=False)


@pytest.mark.parametrize("name", list(WIND_KINDS))
@settings(max_examples=200, deadline=None)
@given(v=speed, direction=angle, heading=angle)
@example(v=0.0, direction=1.0, heading=0.2)
@example(v=20.0, direction=math.pi, heading=0.0)  # head wind, alpha = 0 exactly
@example(v=20.0, direction=0.0, heading=0.0)  # stern wind
@example(v=20.0, direction=-0.5 * math.pi, heading=0.0)  # beam wind
@example(v=35.0, direction=-10.0, heading=10.0)
def test_wind_kernel_equals_the_reference(name, v, direction, heading):
    model = wind(name)
    data = hk.wind_data(model)
    assert data.kind == WIND_KINDS[name]
    out = np.full(3, np.nan)
    hk.wind_loads(data, v, direction, heading, out)
    if model is None:
        ref, scale = np.zeros(3), np.zeros(3)
    else:
        ref = np.array([float(x) for x in model.loads(v, direction, heading)])
        rho, a_x, a_l, length = model._scales()
        q = 0.5 * rho * v * v
        scale = q * np.array([a_x, a_l, a_l * length])
    assert np.all(np.isfinite(out))
    _assert_close(out, ref, scale, f"{name} at {(v, direction, heading)}")


@pytest.mark.parametrize("name", ["ocimf-loaded-wang2007", "ocimf-ballast"])
def test_table_coefficients_at_the_knots_and_the_wrap(name):
    # alpha at every knot (and 2 pi), just below 0 (np.mod gives 2 pi - tiny or 2 pi),
    # many turns away: the interval rule and both periodic maps of the reference
    model = wind(name)
    data = hk.wind_data(model)
    knots = data.knots
    alphas = np.concatenate([knots, knots - 2.0 * math.pi, knots + 6.0 * math.pi,
                             [-1e-17, -1e-15, -4.4e-16, np.nextafter(2.0 * math.pi, 0.0),
                              np.nextafter(0.0, 1.0), -1000.0, 1000.0]])
    out = np.zeros(3)
    for a in alphas:
        hk._table_coefficients(data.knots, data.c, a, out)
        ref = np.array([float(c) for c in model.coefficients(a)])
        _assert_close(out, ref, 1.0, f"{name} coefficients at alpha={a!r}")


gust_time = st.floats(0.0, 1.0e4, allow_nan=False, allow_infinity=False)


@pytest.mark.parametrize("which", ["wang2007", "npd"])
@settings(max_examples=200, deadline=None)
@given(t=gust_time)
@example(t=0.0)
def test_gust_kernel_equals_the_reference(which, t):
    g = _wang().gusts if which == "wang2007" else _npd_gusts()
    got = hk.gust_at(t, g.omega, g.amplitude, g.phase)
    ref = g.at(t)
    assert abs(got - ref) <= RTOL * float(np.sum(np.abs(g.amplitude))), (got, ref)


@cache
def _npd_gusts():
    return gusts("npd", 15.0, 37, 0.005, 0.2, seed=3)


def test_every_kind_has_one_numba_type_and_one_specialisation():
    current = {n: hk.current_data(current_model(n)) for n in CURRENT_KINDS}
    winds = {n: hk.wind_data(wind(n)) for n in WIND_KINDS}
    assert {d.kind for d in current.values()} == {0, 1, 2, 3, 4}
    assert {d.kind for d in winds.values()} == {0, 1, 2}
    assert len({numba.typeof(d) for d in current.values()}) == 1, \
        {n: numba.typeof(d) for n, d in current.items()}
    assert len({numba.typeof(d) for d in winds.values()}) == 1, \
        {n: numba.typeof(d) for n, d in winds.items()}
    # fresh dispatchers (the module's may hold other callers' specialisations)
    current_loads = numba.njit(hk.current_loads.py_func)
    wind_loads = numba.njit(hk.wind_loads.py_func)
    out = np.zeros(3)
    for d in current.values():
        current_loads(d, 0.5, -0.25, 0.01, out)
    for d in winds.values():
        wind_loads(d, 10.0, 1.0, 0.5, out)
    assert len(current_loads.signatures) == 1, current_loads.signatures
    assert len(wind_loads.signatures) == 1, wind_loads.signatures


class _OtherModel:
    length_m = 100.0

    def loads(self, wx, wy, r=0.0):
        return wx, wy, r


@dataclasses.dataclass(frozen=True)
class _LeiteVariant(LeiteCurrentModel):
    def loads(self, wx, wy, r=0.0):
        return 2.0 * wx, wy, r


@dataclasses.dataclass(frozen=True)
class _BlendermannVariant(BlendermannWindModel):
    pass


def test_an_unknown_model_is_refused_by_name():
    with pytest.raises(CaseError, match="_OtherModel"):
        hk.current_data(_OtherModel())
    with pytest.raises(CaseError, match="_LeiteVariant"):  # a subclass may change loads
        hk.current_data(_LeiteVariant(100.0, 20.0, 8.0, 0.8, 3000.0, 0.7))
    with pytest.raises(CaseError, match="_OtherModel"):
        hk.wind_data(_OtherModel())
    with pytest.raises(CaseError, match="_BlendermannVariant"):
        hk.wind_data(_BlendermannVariant(0.7, 0.9, 0.55, 0.4, 3.1, 1000.0, 4000.0, 300.0))
    with pytest.raises(CaseError, match="LeiteCurrentModel"):  # a current model as wind
        hk.wind_data(current_model("leite-wang2007"))


def test_derivative_data_holds_the_divided_coefficients():
    # Y_vvv enters as Y_vvv v^3 / 3!: the packed coefficient is divided, zero terms dropped
    model = current_model("derivatives-all-factors")
    data = hk.current_data(model)
    n_terms = sum(1 for e in (model.X, model.Y, model.N) for t in e.terms if t.coefficient)
    assert data.coef.shape == (n_terms,) and data.powers.shape == (n_terms, 7)
    vvv = [j for j in range(n_terms) if tuple(data.powers[j]) == (0, 3, 0, 0, 0, 0, 0)]
    assert len(vvv) == 1 and data.row[vvv[0]] == 1
    assert data.coef[vvv[0]] == pytest.approx(3.0e6 / 6.0, rel=1e-15)
    assert isinstance(current_model("strip-no-lift"), CrossFlowStripModel)
