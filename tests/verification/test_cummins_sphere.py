"""The 6-DOF Cummins time domain on the IEA OES Task 10 floating sphere (bundled case
``oes-sphere-decay``, WAMIT data from WEC-Sim): free decay and regular waves against
the frequency-domain solution of the same database, and against the published
multi-code results (Wendt et al. 2017, redistributed by HydroChrono; tests/data/oes_sphere).

What each comparison proves:
* time domain vs frequency domain of the same database (an oracle: the inverse transform
  of the linear transfer function, and the RAO): the convolution, the state-space fit,
  the integrator and the excitation are right -- PREDICTED, nothing was tuned;
* moorsim vs the other codes: the WAMIT data and the model agree with what OES Task 10
  participants computed -- PREDICTED; the spread between the codes themselves is the
  yardstick.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from moorsim import api
from moorsim.analysis.frequency import decay, rao
from moorsim.analysis.simulate import simulate
from moorsim.model.case import InitialCondition
from moorsim.physics.waves import regular
from moorsim.system.vessel import VesselSystem

OES = Path(__file__).resolve().parents[1] / "data" / "oes_sphere"  # see its SOURCE.md
pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def sphere():
    return api.load("oes-sphere-decay")


def _system(case, **changes) -> VesselSystem:
    return VesselSystem(dataclasses.replace(case, **changes))


@pytest.mark.parametrize("method", ["RK4", "ABM4"])
@pytest.mark.parametrize("radiation", ["state-space", "convolution"])
@pytest.mark.parametrize("dt", [0.05, 0.02])
def test_heave_decay_matches_the_frequency_domain(sphere, radiation, dt, method):
    # Issue 11: heave decay within 1 % of the initial amplitude over 60 s, both radiation
    # models, two time steps, both fixed-step schemes. Measured, x0 = 1 m: state space
    # 2.0e-3 m (RK4 and ABM4, both steps; the fit of the heave K(t) is the limit),
    # convolution 7.8e-4 m (0.05 s) and 6.9e-4/7.0e-4 m (0.02 s, RK4/ABM4).
    settings = dataclasses.replace(sphere.case.simulation, time_step_s=dt)
    system = _system(sphere.case, radiation=radiation, simulation=settings, method=method)
    ds = simulate(system, t_end_s=60.0, output_step_s=0.1,
                  initial=InitialCondition(from_equilibrium=1, dz_m=1.0))
    t = ds.time.values
    oracle = decay(system, [0, 0, 1.0, 0, 0, 0], t)[:, 2]
    assert np.max(np.abs(ds.z.values - oracle)) < 0.01


def test_decay_time_step_is_the_one_asked(sphere):
    # the fixed step really is the case's: halving it changes the answer (RK4 with the
    # convolution: O(h^2) from the trapezoids), so the parametrised test above compares
    # two different integrations
    runs = []
    for dt in (0.1, 0.05):
        system = _system(sphere.case, radiation="convolution", simulation=dataclasses.replace(
            sphere.case.simulation, time_step_s=dt))
        runs.append(simulate(system, t_end_s=20.0, output_step_s=0.1).z.values)
    assert 1e-7 < np.max(np.abs(runs[0] - runs[1])) < 1e-2


def test_heave_decay_against_the_oes_codes(sphere):
    # PREDICTED. OES Task 10 heave decay from 1 m (normalised), InWave+H (Lin) and the
    # median of the four linear codes (ProteusDS, InWave, WavEC, InWave+H), 0-40 s.
    # Measured: moorsim - InWave+H at most 0.0092 m, moorsim - linear median 0.020 m; the
    # frequency-domain oracle of the same WAMIT files differs from InWave+H by 0.0085 m
    # (SOURCE.md says 0.0085), from the linear median by 0.019 m. Tolerances: 0.015 m and
    # 0.03 m.
    ref = np.loadtxt(OES / "sphere_decay_ref_data.txt", skiprows=1)
    ds = simulate(VesselSystem(sphere.case), t_end_s=40.0, output_step_s=0.05)
    z = np.interp(ref[:, 0], ds.time.values, ds.z.values)
    assert np.max(np.abs(z - ref[:, 6])) < 0.015
    linear = np.median(ref[:, [1, 2, 5, 6]], axis=1)
    assert np.max(np.abs(z - linear)) < 0.03


def _steady_state(ds, dof: str, omega: float, periods: int, amplitude: float) -> complex:
    """Complex amplitude per unit wave amplitude of the last ``periods`` periods
    (``Re(xi exp(-i omega t))``), by least squares on cos, sin and a mean."""
    t = ds.time.values
    last = t >= t[-1] - periods * 2 * np.pi / omega
    basis = np.column_stack([np.cos(omega * t[last]), np.sin(omega * t[last]),
                             np.ones(last.sum())])
    c = np.linalg.lstsq(basis, ds[dof].values[last], rcond=None)[0]
    return (c[0] + 1j * c[1]) / amplitude


PERIODS = [3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0, 15.0, 18.0, 20.0]


@pytest.mark.parametrize("moored", [False, True])
def test_regular_waves_match_the_rao(sphere, moored):
    # Issue 11: steady-state amplitude within 1 % and phase within 2 deg of the RAO of
    # the same database, ten periods 3-20 s, with and without mooring stiffness (surge
    # free on a 5e4 N/m spring with 6e4 N s/m linear damping, so the surge transient at
    # its 18 s natural period dies out). Measured on 3, 8, 20 s: heave within 0.06 % and
    # 0.04 deg, surge within 0.25 % and 0.07 deg.
    fixed = (not moored, True, False, True, True, True)
    body = dataclasses.replace(sphere.case.body, fixed=fixed,
                               linear_damping=np.diag([6e4 if moored else 0.0, 0, 0, 0, 0, 0]))
    spring = np.diag([5e4 if moored else 0.0, 0, 0, 0, 0, 0])
    worst = [0.0, 0.0]
    for period in PERIODS:
        omega = 2 * np.pi / period
        waves = regular(0.2, period, 0.0, 0.0, 50.0, 9.81, ramp_s=2 * period)
        system = _system(sphere.case, body=body, waves=waves, mooring_stiffness=spring)
        step = min(0.05, period / 100)
        ds = simulate(system, t_end_s=30 * period, output_step_s=step)
        expected = rao(system, omega, 0.0)[0]
        for dof, k in (("z", 2), ("x", 0)) if moored else (("z", 2),):
            got = _steady_state(ds, dof, omega, 5, 0.1)
            worst[0] = max(worst[0], abs(abs(got) / abs(expected[k]) - 1))
            worst[1] = max(worst[1], abs(np.degrees(np.angle(got / expected[k]))))
    assert worst[0] < 0.01 and worst[1] < 2.0, worst


def test_long_waves_heave_with_the_surface(sphere):
    # a phase check of the excitation convention at the file boundary: in a 30 s wave
    # the sphere follows the surface, |RAO| -> 1 and in phase with the elevation at the
    # body (WAMIT's exp(+i omega t) conjugated on reading); a wrong sign flips the phase.
    system = _system(sphere.case)
    r = rao(system, 2 * np.pi / 30.0, 0.0)[0, 2]
    assert abs(r) == pytest.approx(1.0, abs=0.01)
    assert abs(np.degrees(np.angle(r))) < 1.0


def test_heave_rao_against_the_oes_codes(sphere):
    # PREDICTED. OES Task 10 heave RAO, no PTO, steepness 0.01 (RAO_noPTO_S0p01.csv),
    # InWave (Lin): moorsim's frequency-domain RAO of the WAMIT files differs by at most
    # 2.5 % (measured; SOURCE.md gives 2.5 % from the raw files). Tolerance 4 %.
    table = np.loadtxt(OES / "RAO_noPTO_S0p01.csv", delimiter=",", skiprows=1)
    system = _system(sphere.case)
    r = np.abs(rao(system, 2 * np.pi / table[:, 0], 0.0)[:, 2])
    assert np.max(np.abs(r / table[:, 2] - 1)) < 0.04


def test_irregular_sea_matches_the_frequency_domain(sphere):
    # Issue 11: the response spectrum against |RAO|^2 S, and sigma within 5 % over a
    # 3-hour record. JONSWAP Hs 2 m, Tp 7 s (DNV gamma), 400 equal-area components
    # 0.3-4 rad/s, seed 5, 60 s left out for the ramp. Measured: sigma(heave) time domain
    # / frequency domain = 1.0015; wave elevation sigma 0.49999 m for 0.5 m.
    # The spectrum: the sea is a sum of components of fixed amplitude and random phase,
    # one or none in each Welch bin (bins 0.0026 rad/s, components ~0.009 rad/s apart),
    # so a bin-by-bin chi-square band does not apply (87 % of the bins fall in the
    # nu = 15 band with a median ratio of 1.000); the energy in each of ten bands of
    # equal response energy is the test instead: measured within 8 %, tolerance 15 %.
    from moorsim.analysis.frequency import response
    from moorsim.physics.waves import irregular, jonswap

    def spectrum(x):
        return jonswap(x, 2.0, 7.0)

    waves = irregular(spectrum, 400, 0.3, 4.0, seed=5, depth=50.0, g=9.81, ramp_s=30.0)
    settings = dataclasses.replace(sphere.case.simulation, statistics_skip_s=60.0)
    system = _system(sphere.case, waves=waves, simulation=settings)
    ds = simulate(system, t_end_s=3 * 3600.0 + 60.0, output_step_s=0.1)
    omega = np.linspace(0.3, 4.0, 3701)
    fd = response(system, omega, spectrum(omega), 0.0)
    sigma = float(ds.statistics.sel(channel="z", statistic="std"))
    assert sigma == pytest.approx(float(fd["std"][2]), rel=0.05)
    # the run reports the linear response of its own components beside it (measured
    # 0.585343 m against 0.585344 m of the continuous spectrum; the run 0.586230 m)
    assert sigma == pytest.approx(float(ds.std_linear.sel(channel="z")), rel=0.02)
    s_fd = fd.response_spectrum.values[:, 2]
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (s_fd[1:] + s_fd[:-1]) * np.diff(omega))])
    edges = np.interp(np.linspace(0.0, cum[-1], 11), cum, omega)
    w, s_td = ds.omega_welch.values, ds.spectrum.sel(channel="z").values
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        td, fdm = (w >= a) & (w < b), (omega >= a) & (omega < b)
        ratio = np.trapezoid(s_td[td], w[td]) / np.trapezoid(s_fd[fdm], omega[fdm])
        assert ratio == pytest.approx(1.0, abs=0.15), (a, b, ratio)


def test_quadratic_damping_against_its_stochastic_linearisation(sphere):
    # Quadratic heave damping 4e5 N s^2/m^2 in the 3-hour JONSWAP sea above: the time
    # domain (the damping exactly, B_q |w| w) against the frequency domain with the
    # damping linearised for the sea state (B_eq = sqrt(8/pi) sigma_v B_q, iterated;
    # Gaussian response). Measured: B_eq 2.41e5 N s/m; sigma 0.3934 m (time domain)
    # against 0.3827 m (linearised), 2.7 %; without the damping 0.585 m. Tolerance 5 %
    # (the linearisation's own error for a response this damped is a few per cent).
    from moorsim.analysis.frequency import response
    from moorsim.physics.waves import irregular, jonswap

    def spectrum(x):
        return jonswap(x, 2.0, 7.0)

    waves = irregular(spectrum, 400, 0.3, 4.0, seed=5, depth=50.0, g=9.81, ramp_s=30.0)
    body = dataclasses.replace(sphere.case.body,
                               quadratic_damping=np.array([0, 0, 4e5, 0, 0, 0]))
    settings = dataclasses.replace(sphere.case.simulation, statistics_skip_s=60.0)
    system = _system(sphere.case, body=body, waves=waves, simulation=settings)
    omega = np.linspace(0.3, 4.0, 3701)
    fd = response(system, omega, spectrum(omega))
    assert float(fd.equivalent_damping.sel(dof="heave")) == pytest.approx(2.41e5, rel=0.01)
    ds = simulate(system, t_end_s=3 * 3600.0 + 60.0, output_step_s=0.1)
    sigma = float(ds.statistics.sel(channel="z", statistic="std"))
    assert sigma == pytest.approx(float(fd["std"][2]), rel=0.05)
