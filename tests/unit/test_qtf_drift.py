"""The full difference-frequency QTF drift of the vessel time domain
(:func:`moorsim.physics.wave_loads.qtf_drift`, :class:`moorsim.hydro.transfer.QtfTable`,
``waves.drift: qtf``) against Newman's approximation and the bichromatic closed form."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import xarray as xr

from moorsim import api
from moorsim.errors import CaseError
from moorsim.hydro.database import DOFS
from moorsim.hydro.transfer import QtfTable
from moorsim.model.waves import WaveComponents
from moorsim.physics.wave_loads import drift, qtf_drift
from moorsim.physics.waves import wavenumber
from moorsim.system.terms.waves import WaveDrift
from moorsim.system.vessel import VesselSystem

SIGN = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])  # one sign per DOF, as Newman's


def _sea(n: int, seed: int, beta: float = 0.3):
    rng = np.random.default_rng(seed)
    w = np.sort(rng.uniform(0.3, 1.5, n))
    return (w, rng.uniform(0.05, 0.5, n), wavenumber(w, 200.0, 9.81), np.full(n, beta),
            rng.uniform(0.0, 2 * np.pi, n))


def test_newman_is_the_qtf_built_from_the_diagonal_in_newmans_way():
    # Newman (1974): T_ij = sign sqrt(|T_ii| |T_jj|) makes the double sum
    # sign |sum_j a_j sqrt|T_jj| exp(i theta_j)|^2, which drift(..., newman=True)
    # evaluates. The two kernels must agree to round-off: 1e-10 of the largest force
    # (measured 1.1e-15). The relative heading is a tabulated one (psi = beta): there both
    # interpolate nothing (between headings sqrt(T_i T_j) is not linear in the heading).
    w, amp, k, beta, phase = _sea(40, 3)
    heading = np.radians([-180.0, -90.0, 0.0, 90.0])
    tj = np.random.default_rng(4).uniform(1e3, 5e3, (w.size, heading.size, 6)) * SIGN
    q = (SIGN * np.sqrt(np.abs(tj)[:, None] * np.abs(tj)[None, :])).astype(complex)
    worst = 0.0
    for t, x, y in ((0.0, 0.0, 0.0), (37.3, 12.0, -5.0), (1234.5, -40.0, 80.0)):
        newman = drift(t, x, y, 0.3, w, amp, k, beta, phase, tj, heading, False, 0.7, True)
        full = qtf_drift(t, x, y, 0.3, w, amp, k, beta, phase, q, heading, False, 0.7)
        worst = max(worst, np.max(np.abs(full - newman)) / np.max(np.abs(newman)))
    assert worst < 1e-10


def _bichromatic_closed_form(t, a, w, k, phi, t11, t22, t12, x=0.0):
    """a1^2 T11 + a2^2 T22 + 2 a1 a2 |T12| cos((w1 - w2) t - (phi1 - phi2)
    - (k1 - k2) x - arg T12), per DOF: Re of the double sum with T21 = conj(T12) and
    theta_j = phi_j + k_j x - w_j t (waves towards +x)."""
    slow = ((w[0] - w[1]) * t - (phi[0] - phi[1]) - (k[0] - k[1]) * x)[:, None]
    return (a[0] ** 2 * t11 + a[1] ** 2 * t22
            + 2 * a[0] * a[1] * np.abs(t12) * np.cos(slow - np.angle(t12)))


T11 = np.array([4.0e3, 10.0, 2.0e4, -3.0, 4.0e5, -5.0])
T22 = np.array([7.0e3, -20.0, 1.0e4, 6.0, -2.0e5, 8.0])
T12 = np.array([5.0e3 - 3.0e3j, 15 + 5j, 8e3 + 6e3j, -1 + 2j, 3e5 - 1e5j, 2 - 7j])


def _pair_table(t11=T11, t22=T22, t12=T12) -> np.ndarray:
    q = np.zeros((2, 2, 1, 6), complex)
    q[0, 0, 0], q[1, 1, 0], q[0, 1, 0], q[1, 0, 0] = t11, t22, t12, np.conj(t12)
    return q


def test_a_bichromatic_sea_gives_the_closed_form():
    # the derivation in the helper's docstring; 1e-9 of the largest force (measured 1.7e-14)
    a, w = np.array([0.8, 0.5]), np.array([0.6, 0.75])
    k, phi = wavenumber(w, np.inf, 9.81), np.array([0.4, 2.1])
    t = np.linspace(0.0, 300.0, 601)
    for x in (0.0, 17.0):
        got = np.array([qtf_drift(ti, x, 0.0, 0.0, w, a, k, np.zeros(2), phi, _pair_table(),
                                  np.zeros(1), False, 1.0) for ti in t])
        want = _bichromatic_closed_form(t, a, w, k, phi, T11, T22, T12, x)
        assert np.max(np.abs(got - want)) < 1e-9 * np.max(np.abs(want))


def test_the_table_is_bilinear_hermitian_and_zero_outside():
    omega = np.array([0.5, 1.0, 1.5])
    rng = np.random.default_rng(5)
    v = rng.normal(size=(3, 3, 1, 6)) + 1j * rng.normal(size=(3, 3, 1, 6))
    v = 0.5 * (v + np.conj(np.swapaxes(v, 0, 1)))
    table = QtfTable(omega, np.zeros(1), v)
    at = table.at_components(np.array([0.5, 0.75, 1.5, 2.0]))
    assert np.allclose(at[0, 2], v[0, 2]) and np.allclose(at[2, 0], v[2, 0])
    assert np.allclose(at[1, 2], 0.5 * (v[0, 2] + v[1, 2]))  # halfway in omega_1
    assert np.allclose(at[1, 1], 0.25 * (v[0, 0] + v[0, 1] + v[1, 0] + v[1, 1]))
    assert np.array_equal(at, np.conj(np.swapaxes(at, 0, 1)))
    assert np.all(at[3] == 0) and np.all(at[:, 3] == 0)


@pytest.fixture(scope="module")
def sphere():
    return api.load("oes-sphere-decay").case


def _with_qtf(case, waves: WaveComponents, q: np.ndarray, omega: np.ndarray):
    table = xr.DataArray(q, dims=("omega1", "omega2", "qtf_direction", "influenced_dof"),
                         coords={"omega1": omega, "omega2": omega, "qtf_direction": [0.0],
                                 "influenced_dof": list(DOFS)})
    body = dataclasses.replace(case.body, database=case.body.database.assign(qtf=table))
    return VesselSystem(dataclasses.replace(case, body=body, waves=waves, drift="qtf"))


def test_the_vessel_uses_the_qtf_and_its_diagonal_at_rest(sphere):
    # the sphere's database with a two-frequency QTF: the vessel's drift_force is the
    # closed form (1e-9, measured 1.5e-14); the calm-water residual uses the diagonal
    # a1^2 T11 + a2^2 T22, the mean of the record (1e-12)
    a, w, phi = np.array([0.8, 0.5]), np.array([0.6, 0.75]), np.array([0.4, 2.1])
    k = wavenumber(w, 50.0, 9.81)
    waves = WaveComponents(w, a, k, np.zeros(2), phi)
    s = _with_qtf(sphere, waves, _pair_table(), w)
    t = np.linspace(0.0, 200.0, 101)
    got = np.array([s.drift_force(ti, 3.0, 0.0, 0.0) for ti in t])
    want = _bichromatic_closed_form(t, a, w, k, phi, T11, T22, T12, 3.0)
    assert np.max(np.abs(got - want)) < 1e-9 * np.max(np.abs(want))
    mean = s.mean_drift(np.zeros(6))
    assert np.allclose(mean, a[0] ** 2 * T11 + a[1] ** 2 * T22, rtol=1e-12)
    with pytest.raises(CaseError, match="waves.drift qtf needs the database's"):
        VesselSystem(dataclasses.replace(sphere, waves=waves, drift="qtf"))


def _hermitian(n: int, nh: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    v = (rng.normal(size=(n, n, nh, 6)) + 1j * rng.normal(size=(n, n, nh, 6))) * 1e3
    return 0.5 * (v + np.conj(np.swapaxes(v, 0, 1)))


@pytest.mark.parametrize("axisymmetric", [False, True])
def test_the_long_crested_shortcut_is_the_pairwise_sum(axisymmetric):
    # one relative heading for all: the sums at the bracketing headings, interpolated
    # (or turned) afterwards, equal the pairwise interpolation: 1e-12 (measured 1.4e-15
    # at most)
    from moorsim.physics.wave_loads import _long_crested, _pairs_by_heading

    n = 25
    heading = np.radians([0.0]) if axisymmetric else np.radians([-150.0, -30.0, 60.0, 120.0])
    table = _hermitian(n, heading.size, 6)
    rng = np.random.default_rng(7)
    zr, zi = rng.normal(size=n), rng.normal(size=n)
    for rel in (0.3, -2.9, 2.5):
        fast = _long_crested(table, heading, rel, axisymmetric, zr, zi)
        pairs = _pairs_by_heading(table, heading, np.full(n, rel), axisymmetric, zr, zi)
        assert np.max(np.abs(fast - pairs)) < 1e-12 * np.max(np.abs(pairs))


def test_a_short_crested_pair_takes_the_qtf_at_its_mean_heading():
    # components towards 0 and 90 deg: T11 at 0, T22 at 90, T12 at 45 deg, halfway
    # between the tabulated 0 and 90 (the documented short-crested treatment); the
    # closed form of the bichromatic test with those values, at a body at (5, -8) m
    # where each component's phase has its own k_j (x cos beta_j + y sin beta_j): 1e-9
    # (measured 1.8e-16)
    heading = np.radians([-90.0, 0.0, 90.0, 180.0])
    table = _hermitian(2, 4, 8)
    a, w, phi = np.array([0.6, 0.9]), np.array([0.7, 0.55]), np.array([1.0, -0.4])
    k, beta = wavenumber(w, np.inf, 9.81), np.radians([0.0, 90.0])
    x, y = 5.0, -8.0
    t11, t22 = table[0, 0, 1].real, table[1, 1, 2].real
    t12 = 0.5 * (table[0, 1, 1] + table[0, 1, 2])
    for t in (0.0, 11.0, 95.0):
        th = phi + k * (x * np.cos(beta) + y * np.sin(beta)) - w * t
        want = (a[0] ** 2 * t11 + a[1] ** 2 * t22
                + 2 * a[0] * a[1] * np.real(t12 * np.exp(1j * (th[0] - th[1]))))
        got = qtf_drift(t, x, y, 0.0, w, a, k, beta, phi, table, heading, False, 1.0)
        assert np.max(np.abs(got - want)) < 1e-9 * np.max(np.abs(want))


def test_drift_at_one_heading_serves_only_waves_from_it():
    # the IEA semi (first-order data at 37 headings) with a QTF at 0 deg only: waves from
    # 0 deg are served, waves from 30 deg refused (one-line CaseError naming the way out)
    semi = api.load("iea15-semi-decay").case
    a, w = np.array([0.8, 0.5]), np.array([0.6, 0.75])
    for deg in (0.0, 30.0):
        waves = WaveComponents(w, a, wavenumber(w, 200.0, 9.81), np.radians([deg, deg]),
                               np.zeros(2))
        if deg == 0.0:
            system = _with_qtf(semi, waves, _pair_table(), w)
            assert system.terms.find(WaveDrift).qtab.shape == (2, 2, 1, 6)
            continue
        with pytest.raises(CaseError, match="QTF are given at one heading .0 deg. only"):
            _with_qtf(semi, waves, _pair_table(), w)
