"""The compiled RK4 sweep of the vessel in waves (system/vessel_kernel.py) against the
reference: the Python right-hand side ``VesselSystem.rhs`` stepped by the Python RK4 of
numerics/memory.py. Same equation, same scheme: they may differ only by rounding (the
radiation states are stepped in modal coordinates, the catenaries warm-started), so the
tolerances are relative 1e-9 (measured 3e-14 to 3e-11)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from moorsim import api
from moorsim.errors import CaseError, SimulationError
from moorsim.numerics.memory import rk4
from moorsim.physics.waves import irregular, jonswap, regular
from moorsim.system.terms.modal import modal_radiation
from moorsim.system.terms.radiation import StateSpaceRadiation
from moorsim.system.terms.waves import DriftDamping
from moorsim.system.vessel import VesselSystem


@pytest.fixture(scope="module")
def semi():
    return api.load("iea15-semi-jonswap").system


@pytest.fixture(scope="module")
def sphere():
    return api.load("oes-sphere-decay").case


def _start(system, seed=3) -> np.ndarray:
    """A state with every velocity and some radiation memory (moving, mid-record)."""
    rng = np.random.default_rng(seed)
    y = np.zeros(len(system.state_names))
    y[:6] = [3.0, -2.0, 0.4, 0.02, -0.03, 0.1]
    y[6:12] = [0.4, -0.3, 0.2, 0.01, 0.015, 0.004]
    y[12:] = 1e3 * rng.standard_normal(y.size - 12)
    return y


def _compare(system, y0, t0=120.0, h=0.1, n=60) -> float:
    ref = rk4(system.rhs, t0, y0, h, n)
    fast = system.stepper("RK4")(t0, y0, h, n)
    scale = np.maximum(np.abs(ref).max(axis=0), 1e-12)
    return float(np.max(np.abs(fast - ref) / scale))


def _with_drift(case):
    """The case with made-up mean drift coefficients of mixed sign [N/m^2] (the bundled
    WAMIT set has none): exercises the drift path, not a physical value."""
    db = case.body.database
    drift = 0.05 * db.excitation_force.real
    body = dataclasses.replace(case.body, database=db.assign(drift_force=drift))
    return dataclasses.replace(case, body=body)


def test_semi_in_a_jonswap_sea_on_its_lines(semi):
    # 3 catenaries, 300 components at one heading, state space of order 170;
    # measured 3.6e-11
    assert _compare(semi, _start(semi)) < 1e-9


def test_newman_drift_current_and_a_steady_load(semi):
    case = dataclasses.replace(_with_drift(semi.case), drift="newman", current_speed_mps=0.8,
                               current_direction_rad=0.6, steady_load=(2e5, -1e5, 3e6))
    system = VesselSystem(case)
    assert system.stepper("RK4") is not None
    assert _compare(system, _start(system)) < 1e-9


def test_short_crested_sea_at_a_turned_heading(semi):
    waves = irregular(lambda w: jonswap(w, 4.0, 9.0), 40, 0.3, 2.5, seed=5,
                      direction=0.7, spreading_s=4.0, n_directions=5, depth=200.0)
    system = VesselSystem(dataclasses.replace(_with_drift(semi.case), waves=waves))
    assert np.ptp(waves.direction) > 0.5  # many headings: the per-component brackets
    assert _compare(system, _start(system)) < 1e-9


def test_axisymmetric_body_turned_onto_the_wave_heading_with_held_dofs(sphere):
    waves = regular(1.0, 7.0, direction=0.9)
    system = VesselSystem(dataclasses.replace(sphere, waves=waves))
    y0 = _start(system)
    y0[[0, 1, 3, 4, 5, 6, 7, 9, 10, 11]] = 0.0  # the held DOFs at rest
    fast = system.stepper("RK4")(10.0, y0, 0.05, 80)
    assert np.all(fast[:, [0, 1, 3, 4, 5]] == 0.0)
    assert _compare(system, y0, t0=10.0, h=0.05, n=80) < 1e-9


def test_modal_radiation_is_the_fitted_state_space(semi):
    # the modal form is a similarity transform of each block: same input-output map
    ss = semi.terms.find(StateSpaceRadiation).ss
    modal = modal_radiation(ss)
    for _i, _j, s0, m in ss.blocks:
        sl = slice(s0, s0 + m)
        t = modal["ss_t"][sl, :m]
        back = t @ np.diag(modal["ss_diag"][sl]) @ np.linalg.inv(t)
        off = np.zeros((m, m))
        part = modal["ss_partner"][sl] - s0
        off[np.arange(m), part] = modal["ss_off"][sl]
        back += t @ off @ np.linalg.inv(t)
        assert np.allclose(back, ss.A[sl, sl], atol=1e-10 * np.abs(ss.A[sl, sl]).max())


def test_a_line_the_compiled_catenary_cannot_take_goes_to_the_reference(semi):
    y0 = _start(semi)
    y0[2] = -400.0  # fairleads under the seabed: the reference names the line
    with pytest.raises((CaseError, SimulationError), match="L1|L2|L3|line"):
        semi.stepper("RK4")(0.0, y0, 0.1, 5)


def test_what_the_compiled_path_cannot_take_is_refused_not_dropped(semi):
    # issue 22: this test held the old coverage list (convolution and wind fell back to
    # the reference). The convolution is now compiled (tests/unit/test_terms.py); a
    # wind model the kernels do not know makes the compiled run refuse, naming it.
    assert semi.stepper("ABM4") is None
    conv = VesselSystem(dataclasses.replace(semi.case, radiation="convolution"))
    assert conv.stepper("RK4") is not None
    wind = VesselSystem(dataclasses.replace(semi.case, wind_model=object(),
                                            wind_speed_mps=10.0))
    with pytest.raises(CaseError, match="object"):
        wind.stepper("RK4")


def test_full_qtf_drift(semi):
    # the IEA-15 .12d (tests/data/iea15_wamit, 0 deg): the compiled sweep calls the same
    # qtf_drift kernel as the reference; 30 components in the QTF's range
    from pathlib import Path

    from moorsim.io.wamit_drift import add_second_order

    qtf = (Path(__file__).resolve().parents[1] / "data" / "iea15_wamit"
           / "IEA-15-240-RWT-UMaineSemi.12d")
    case = semi.case
    db = add_second_order(case.body.database.copy(), {"12d": qtf}, "period", 1025.0,
                          9.80665, 1.0)
    waves = irregular(lambda w: jonswap(w, 6.0, 10.0), 30, 0.3, 2.4, seed=2, depth=200.0)
    system = VesselSystem(dataclasses.replace(
        case, waves=waves, drift="qtf", body=dataclasses.replace(case.body, database=db)))
    assert system.stepper("RK4") is not None
    assert _compare(system, _start(system)) < 1e-9


def test_without_radiation(semi):
    system = VesselSystem(dataclasses.replace(semi.case, radiation="none"))
    assert len(system.state_names) == 12
    assert _compare(system, _start(system)) < 1e-9


def test_wave_drift_damping(semi):
    case = dataclasses.replace(_with_drift(semi.case), drift="newman", drift_damping=True,
                               current_speed_mps=0.5)
    system = VesselSystem(case)
    assert system.stepper("RK4") is not None and system.terms.find(DriftDamping) is not None
    assert _compare(system, _start(system)) < 1e-9


def test_a_long_fixed_step_record_keeps_every_sample(sphere):
    # 3 hours at 0.1 s: every output sample is kept on the uniform grid (a run once lost
    # whole chunks when the steps' accumulated rounding missed the output times)
    from moorsim.analysis.simulate import simulate

    ds = simulate(VesselSystem(sphere), t_end_s=3 * 3600.0 + 60.0, output_step_s=0.1)
    assert ds.time.size == 108601
    assert np.allclose(np.diff(ds.time.values), 0.1, rtol=1e-9, atol=1e-9)
