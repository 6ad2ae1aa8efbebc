"""Continuation of limit cycles from Hopf points: normal forms with closed-form branches and
bifurcations of cycles, and the SPM 6 limit cycle against the long simulation."""

from __future__ import annotations

import numpy as np
import pytest

from moorsim import api
from moorsim.analysis.branches import parameter_problem
from moorsim.analysis.continuation import continue_branch
from moorsim.analysis.cycles import continue_cycles, cycles_dataset, orbit_from_hopf
from moorsim.analysis.equilibria import find_equilibria
from moorsim.analysis.simulate import simulate


def _normal_form(sign: float):
    """x' = g x - y, y' = x + g y with g = mu - r^2 (sign -1, supercritical) or
    g = mu + r^2 - r^4 (sign +1, subcritical with quintic stabilisation)."""
    def g(r2, mu):
        return (mu - r2, -1.0) if sign < 0 else (mu + r2 - r2**2, 1.0 - 2.0 * r2)

    def rhs(t, x, mu):
        gv, _ = g(x[0] ** 2 + x[1] ** 2, mu)
        return np.array([gv * x[0] - x[1], x[0] + gv * x[1]])

    def jac(x, mu):
        gv, dg = g(x[0] ** 2 + x[1] ** 2, mu)  # dg = d g / d r^2
        gx, gy = 2 * x[0] * dg, 2 * x[1] * dg
        return np.array([[gv + x[0] * gx, -1 + x[0] * gy], [1 + x[1] * gx, gv + x[1] * gy]])

    return rhs, jac


def test_supercritical_hopf_branch_matches_the_closed_form():
    rhs, jac = _normal_form(-1.0)
    hopf = orbit_from_hopf(rhs, jac, [0.0, 0.0], 0.0)
    assert hopf.omega == pytest.approx(1.0, rel=1e-12)
    # tight tolerances: r = sqrt(mu) to 1e-6 at mu = 1e-4 needs mu to 2e-10
    br = continue_cycles(rhs, jac, hopf, (-0.1, 0.2), rtol=1e-11, tol=1e-10)
    assert br.stopped == "reached the end of the parameter range at mu = 0.2"
    assert br.orbits[-1].mu == pytest.approx(0.2, abs=1e-12)
    assert len(br.orbits) > 5 and not br.special
    for o in br.orbits:
        # radius sqrt(mu) (measured: 2e-8 rel; period 9e-11, multiplier 9e-11)
        assert o.amplitude[0] == pytest.approx(np.sqrt(o.mu), rel=1e-6)
        assert o.amplitude[1] == pytest.approx(np.sqrt(o.mu), rel=1e-6)
        assert o.period == pytest.approx(2 * np.pi, rel=1e-8)
        (m,) = o.multipliers
        assert m.real == pytest.approx(np.exp(-4 * np.pi * o.mu), rel=1e-6)
        assert o.stable and m.imag == 0.0
    ds = cycles_dataset(br, "mu", ["x", "y"], "hopf-normal-form")
    assert ds.sizes == {"orbit": len(br.orbits), "state": 2, "multiplier": 1, "special": 0}
    assert ds.attrs["analysis"] == "cycle-continuation" and ds.attrs["parameter"] == "mu"
    assert ds.attrs["stopped"] == br.stopped and ds.attrs["case"] == "hopf-normal-form"
    assert bool(ds.stable.all())
    np.testing.assert_allclose(ds.floquet_max_modulus, np.exp(-4 * np.pi * ds.mu), rtol=1e-6)


def test_subcritical_hopf_branch_turns_at_the_fold_of_cycles():
    # r' = r (mu + r^2 - r^4): cycles mu = r^4 - r^2, fold at r^2 = 1/2, mu = -1/4
    rhs, jac = _normal_form(1.0)
    br = continue_cycles(rhs, jac, orbit_from_hopf(rhs, jac, [0.0, 0.0], 0.0), (-0.5, 0.2))
    (fold,) = br.special
    assert fold.kind == "fold" and fold.located
    assert fold.mu == pytest.approx(-0.25, abs=1e-6)  # measured: 2.5e-12
    assert fold.amplitude[0] == pytest.approx(np.sqrt(0.5), rel=1e-6)
    assert abs(fold.multipliers[0] - 1.0) < 1e-6
    for o in br.orbits:
        r2 = o.amplitude[0] ** 2
        assert o.mu == pytest.approx(r2**2 - r2, abs=1e-8)
        assert o.stable == (r2 > 0.5)  # small cycles unstable, large ones stable
        assert o.period == pytest.approx(2 * np.pi, rel=1e-8)
    assert br.orbits[0].mu < 0 and br.orbits[-1].mu == pytest.approx(0.2, abs=1e-12)
    assert br.orbits[-1].amplitude[0] ** 2 == pytest.approx((1 + np.sqrt(1.8)) / 2, rel=1e-6)


def _hopf_with_transverse(block):
    """The supercritical normal form in (x, y) times a transverse linear block in (u, v)
    that leaves the cycle u = v = 0 invariant: ``block(x, y, mu)`` gives its 2x2 matrix
    and its derivatives by x and y."""
    def rhs(t, s, mu):
        x, y, u, v = s
        r2 = x * x + y * y
        a = block(x, y, mu)[0]
        return np.r_[mu * x - y - x * r2, x + mu * y - y * r2, a @ np.array([u, v])]

    def jac(s, mu):
        x, y, u, v = s
        r2 = x * x + y * y
        a, ax, ay = block(x, y, mu)
        j = np.zeros((4, 4))
        j[:2, :2] = [[mu - r2 - 2 * x * x, -1 - 2 * x * y], [1 - 2 * x * y, mu - r2 - 2 * y * y]]
        j[2:, 0], j[2:, 1], j[2:, 2:] = ax @ [u, v], ay @ [u, v], a
        return j

    return rhs, jac


def test_period_doubling_of_cycles_located():
    # (u, v) turns half a revolution per cycle (a Moebius band): u' = J/2 u + D(theta) u with
    # D = c I + [[x, y], [y, -x]] has multipliers -exp(2 pi (c +- r)), r = sqrt(mu): with
    # c = -1/2 one passes -1 at mu = 1/4
    def block(x, y, mu):
        return (np.array([[-0.5 + x, -0.5 + y], [0.5 + y, -0.5 - x]]),
                np.array([[1.0, 0.0], [0.0, -1.0]]), np.array([[0.0, 1.0], [1.0, 0.0]]))

    rhs, jac = _hopf_with_transverse(block)
    br = continue_cycles(rhs, jac, orbit_from_hopf(rhs, jac, np.zeros(4), 0.0), (-0.1, 0.4))
    (pd,) = br.special
    assert pd.kind == "period doubling" and pd.mu == pytest.approx(0.25, abs=1e-6)
    assert np.min(np.abs(pd.multipliers + 1.0)) < 1e-6
    for o in br.orbits:
        expected = [np.exp(-4 * np.pi * o.mu), -np.exp(2 * np.pi * (np.sqrt(o.mu) - 0.5)),
                    -np.exp(2 * np.pi * (-np.sqrt(o.mu) - 0.5))]
        np.testing.assert_allclose(np.sort(o.multipliers.real), np.sort(expected), atol=1e-6)
        assert o.stable == (o.mu < 0.25)


def test_neimark_sacker_of_cycles_located():
    # (u, v) rotating at 0.3 rad/s and growing at mu - 0.1: pair exp(2 pi (mu - 0.1 +- 0.3i))
    def block(x, y, mu):
        return np.array([[mu - 0.1, -0.3], [0.3, mu - 0.1]]), np.zeros((2, 2)), np.zeros((2, 2))

    rhs, jac = _hopf_with_transverse(block)
    br = continue_cycles(rhs, jac, orbit_from_hopf(rhs, jac, np.zeros(4), 0.0), (-0.1, 0.2))
    (ns,) = br.special
    assert ns.kind == "neimark-sacker" and ns.mu == pytest.approx(0.1, abs=1e-6)
    pair = ns.multipliers[np.abs(ns.multipliers.imag) > 0]
    np.testing.assert_allclose(np.abs(pair), 1.0, atol=1e-6)
    np.testing.assert_allclose(np.sort(np.angle(pair)), [-0.6 * np.pi, 0.6 * np.pi], atol=1e-6)
    assert [o.stable for o in br.orbits] == [o.mu < 0.1 for o in br.orbits]


def test_branch_stops_cleanly_when_the_corrector_fails():
    # the vector field is undefined beyond r = 0.3: the orbits up to there are kept
    rhs0, jac = _normal_form(-1.0)

    def rhs(t, x, mu):
        return rhs0(t, x, mu) + 0.0 * np.sqrt(0.09 - x[0] ** 2 - x[1] ** 2)

    br = continue_cycles(rhs, jac, orbit_from_hopf(rhs, jac, [0.0, 0.0], 0.0), (-0.1, 0.2))
    assert br.stopped.startswith("corrector failed")
    assert 0.25 < br.orbits[-1].amplitude[0] < 0.3
    ds = cycles_dataset(br, "mu", ["x", "y"])
    assert ds.sizes["orbit"] == len(br.orbits) and ds.attrs["stopped"] == br.stopped


@pytest.mark.slow
def test_spm6_cycle_branch_from_the_hopf_point_matches_the_long_simulation():
    loaded = api.load("bernitsas1986-spm6")
    system, par = loaded.system, "current_speed"
    mu0 = system.params()[par]
    (x0,), _ = find_equilibria(system)
    eq = continue_branch(parameter_problem(system, par)[0], x0, mu0, (0.8 * mu0, mu0), direction=-1)
    (hp,) = [s for s in eq.special if s.kind == "hopf"]
    # measured: the equilibrium loses stability at Uc = 1.139624 m/s (2.215 kn)
    assert hp.mu == pytest.approx(1.139624, abs=1e-6)

    def rhs(t, y, mu):
        return system.rhs(t, y, {par: mu})

    def jac(y, mu):
        return system.jacobian(y, {par: mu})

    hopf = orbit_from_hopf(rhs, jac, hp.x, hp.mu, system.state_scales())
    assert hopf.period == pytest.approx(3768.43, abs=0.01)
    br = continue_cycles(rhs, jac, hopf, (hp.mu - 0.05, mu0), rtol=1e-9)
    assert br.stopped.startswith("reached the end of the parameter range")
    assert not br.special and all(o.stable for o in br.orbits)
    last = br.orbits[-1]
    assert last.mu == pytest.approx(mu0, abs=1e-12)

    sim = simulate(system)  # the case's own long run and its shooting refinement
    assert sim.attrs["verdict"] == "limit cycle"
    # measured: 3958.8331 s on the branch, 3958.8330 s by shooting from the simulation's end
    # (9e-9 rel), 3958.8310 s from its last cycles (5e-7); amplitude of y 54.014 m (2.4e-5)
    assert last.period == pytest.approx(sim.attrs["limit_cycle_period_shooting_s"], rel=1e-7)
    assert last.period == pytest.approx(sim.attrs["limit_cycle_period_s"], rel=1e-4)
    assert last.amplitude[1] == pytest.approx(sim.attrs["limit_cycle_amplitude_y"], rel=1e-3)
    settled = sim.time.values > sim.time.values[-1] - 2 * last.period
    seen = [0.5 * np.ptp(sim[k].values[settled]) for k in system.state_names]
    # measured: within 2.4e-5 (x, y, psi) to 6e-4 (r, sampled every 12.6 s) of the simulation
    np.testing.assert_allclose(last.amplitude, seen, rtol=2e-3)
    moduli = sorted(sim.attrs["limit_cycle_floquet_moduli"], key=lambda m: abs(m - 1))[1:]
    assert last.floquet_max_modulus == pytest.approx(max(moduli), rel=1e-4)

    # near the Hopf point: amplitude^2 linear in mu - mu_H (square-root law), period 2 pi/omega
    near = [o for o in br.orbits if o.mu - hp.mu < 0.01]
    dmu = np.array([o.mu - hp.mu for o in near])
    amp2 = np.array([o.amplitude[1] ** 2 for o in near])
    assert len(near) >= 3 and np.all(dmu > 0)  # supercritical
    slope = amp2 / dmu
    assert np.ptp(slope) < 0.02 * slope.mean()  # measured: 0.5 %
    c0 = np.polyfit(dmu, amp2, 2)[-1]
    assert abs(c0) < 1e-3 * amp2.max()  # measured: 1.4e-5
    t0 = np.polyfit(dmu, [o.period for o in near], 2)[-1]
    assert t0 == pytest.approx(hopf.period, rel=1e-6)  # measured: 4.5e-8

    ds = cycles_dataset(br, par, system.state_names, system.case.name, loaded.case_hash)
    assert ds.attrs["case"] == "bernitsas1986-spm6" and ds.attrs["case_hash"]
    assert list(ds.state.values) == list(system.state_names)
    assert float(ds.period_s[-1]) == last.period
