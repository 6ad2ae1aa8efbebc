"""Harmonic balance (analysis/harmonic_balance.py) against closed forms, the classical
perturbation result, direct time integration and the shooting monodromy; and the
sub-harmonic sway of a tanker on lines and fenders (van Oortmerssen 1976, App. II; 1977)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

from moorsim.analysis import harmonic_balance as hb
from moorsim.analysis.periodic import flow_with_monodromy
from moorsim.numerics.integrate import integrate
from moorsim.physics.sway_restoring import line_fender_sway, rest_position


def ode(osc: hb.Oscillator, omega: float):
    """rhs and state Jacobian of m x'' + c x' + f(x) = F cos(omega t)."""
    def rhs(t, y):
        f = osc.restoring(np.array([y[0]]))[0][0]
        return np.array([y[1], (osc.force * np.cos(omega * t) - osc.damping * y[1] - f)
                         / osc.mass])

    def jac(y):
        k = osc.restoring(np.array([y[0]]))[1][0]
        return np.array([[0.0, 1.0], [-k / osc.mass, -osc.damping / osc.mass]])
    return rhs, jac


def start_state(ds) -> np.ndarray:
    """(x, x') at t = 0 of a balanced solution."""
    x, v = hb.orbit(hb.vector(ds), ds.attrs["omega_rad_s"], ds.attrs["order"], np.zeros(1))
    return np.array([x[0], v[0]])


def last_period(osc, omega, order, y0, periods, harmonics, samples=256, rtol=1e-12):
    """Coefficients of x over the last of ``periods`` periods (order 2 pi / omega)
    integrated from ``y0``."""
    rhs, _ = ode(osc, omega)
    period = order * 2.0 * np.pi / omega
    t_out = (periods - 1) * period + period * np.arange(samples) / samples
    sol = integrate(rhs, (0.0, periods * period), y0, "DOP853", t_out, rtol, 1e-14)
    assert sol.status == 0
    return hb.coefficients(sol.y[:, 0], harmonics)


def deviation(osc, ds, periods: int, kick=(0.0, 0.0), rtol: float = 1e-12) -> np.ndarray:
    """|x(t) - x_HB(t)| [m] at 64 samples per period over ``periods`` periods of the
    orbit, integrated from its own initial state moved by ``kick`` (x [m], x' [m/s])."""
    omega, order = ds.attrs["omega_rad_s"], ds.attrs["order"]
    period = order * 2.0 * np.pi / omega
    t = np.linspace(0.0, periods * period, 64 * periods + 1)
    rhs, _ = ode(osc, omega)
    sol = integrate(rhs, (0.0, t[-1]), start_state(ds) + np.asarray(kick), "DOP853", t, rtol,
                    1e-13)
    x_hb, _ = hb.orbit(hb.vector(ds), omega, order, t)
    return np.abs(sol.y[:, 0] - x_hb)


def solved(osc, omega, order, harmonics, z0=None, samples=None):
    """harmonic_balance, converged to a residual far below the force amplitude."""
    ds = hb.harmonic_balance(osc, omega, order, harmonics, z0, samples)
    assert ds.attrs["residual_N"] < 1e-9 * abs(osc.force)
    return ds


# (a) linear oscillator ------------------------------------------------------------------

@pytest.mark.parametrize("omega", [0.4, 1.3, 4.0])
def test_linear_oscillator_matches_the_closed_form(omega):
    m, c, k, force = 2.0, 0.3, 5.0, 1.5
    osc = hb.Oscillator(m, c, hb.polynomial(k), force)
    ds = solved(osc, omega, 1, 6)
    h = force / (k - m * omega**2 + 1j * c * omega)  # x = Re(h e^{i omega t})
    assert float(ds["cos"][1]) == pytest.approx(h.real, abs=1e-10)
    assert float(ds["sin"][1]) == pytest.approx(-h.imag, abs=1e-10)
    others = np.delete(ds["amplitude"].values, 1)
    assert np.all(others < 1e-10)
    # Liouville: |mu|^2 = det M = exp(-c T / m) for the complex pair
    assert np.prod(ds["multiplier_abs"].values) == pytest.approx(
        np.exp(-c * 2 * np.pi / omega / m), rel=1e-8)
    assert bool(ds["stable"])


def test_linear_oscillator_has_no_sub_harmonic():
    osc = hb.Oscillator(1.0, 0.05, hb.polynomial(1.0), 1.0)
    z0 = hb.guess(8, 0.0, {1: 0.5, 2: -0.3})  # a large omega/2 start
    ds = solved(osc, 2.0, 2, 8, z0)
    assert float(ds["sub_amplitude"]) < 1e-10
    h = 1.0 / (1.0 - 4.0 + 0.1j)
    assert float(ds["forced_amplitude"]) == pytest.approx(abs(h), rel=1e-10)


def test_tabulated_restoring_reproduces_the_piecewise_one():
    k_f, k_l, t0 = 3.0e7, 1.4e5, 2.0e5
    xs = np.array([-1.0, 0.0, 2.0])
    table = hb.tabulated(xs, line_fender_sway(xs, k_f, k_l, t0)[0])
    x = np.linspace(-0.9, 1.9, 41)
    f, df = line_fender_sway(x, k_f, k_l, t0)
    ft, dft = table(x)
    np.testing.assert_allclose(ft, f, rtol=1e-12, atol=1e-6)
    np.testing.assert_allclose(dft, df, rtol=1e-12)


# (b) symmetric Duffing, primary resonance -------------------------------------------------

def one_term_amplitude(omega, zeta, eps, force, branch="upper"):
    """First-order HB / averaging: [(w^2 - 1 - 3/4 eps a^2)^2 + (2 zeta w)^2] a^2 = F^2
    (Nayfeh & Mook 1979, sec. 4.1); the largest or smallest positive root."""
    def g(a):
        return ((omega**2 - 1 - 0.75 * eps * a**2)**2 + (2 * zeta * omega)**2) * a**2 - force**2
    a = np.linspace(1e-6, 10.0, 200001)
    roots = np.flatnonzero(np.sign(g(a[1:])) != np.sign(g(a[:-1])))
    i = roots[-1] if branch == "upper" else roots[0]
    return brentq(g, a[i], a[i + 1], xtol=1e-15)


@pytest.mark.parametrize(("omega", "force"), [(1.1, 0.1), (1.25, 0.1)])
def test_duffing_primary_resonance_against_the_perturbation_result(omega, force):
    # x'' + 2 zeta x' + x + eps x^3 = F cos(omega t). The one-term relation drops the
    # third harmonic (a_3 ~ eps a^3 / 32) and its feedback on the first, so it is exact
    # to O(eps): relative error O((eps a^2)^2). Measured: 3.3e-5 at eps a^2 = 0.02
    # (omega 1.1, eps 0.1); the tolerance (eps a^2)^2 has a margin of ~10, and halving
    # eps must cut the error by ~4 (order 2 in eps at the amplitude of the branch).
    zeta = 0.02
    errors = []
    for eps in (0.1, 0.05):
        a1 = one_term_amplitude(omega, zeta, eps, force)
        osc = hb.Oscillator(1.0, 2 * zeta, hb.polynomial(1.0, 0.0, eps), force)
        z0 = hb.guess(15, 0.0, {1: -1j * a1})  # at resonance the response lags by 90 deg
        ds = solved(osc, omega, 1, 15, z0)
        a = float(ds["forced_amplitude"])
        err = abs(a - a1) / a
        assert err < (eps * a**2) ** 2
        errors.append((err, eps * a**2))
    order = np.log(errors[0][0] / errors[1][0]) / np.log(errors[0][1] / errors[1][1])
    assert 1.6 < order < 2.4


def test_duffing_primary_resonance_against_time_integration():
    # single attractor at omega 1.1 (below the hysteresis band): integrate from rest to
    # steady state (80 periods, transient e^{-zeta t} ~ e^{-23}) and compare harmonics
    zeta, eps, force, omega = 0.05, 0.1, 0.1, 1.1
    osc = hb.Oscillator(1.0, 2 * zeta, hb.polynomial(1.0, 0.0, eps), force)
    z_hb = hb.vector(solved(osc, omega, 1, 15))
    z_ti = last_period(osc, omega, 1, [0.0, 0.0], 80, 15)
    assert np.max(np.abs(z_ti - z_hb)) < 1e-6  # measured 5e-11
    assert abs(z_hb[5:7]).max() > 1e-4  # the third harmonic is resolved, not zero


def test_floquet_multipliers_match_the_shooting_monodromy():
    zeta, eps, force, omega = 0.02, 0.1, 0.1, 1.25
    osc = hb.Oscillator(1.0, 2 * zeta, hb.polynomial(1.0, 0.0, eps), force)
    a1 = one_term_amplitude(omega, zeta, eps, force)
    for z0 in (hb.guess(15, 0.0, {1: -1j * a1}), None):  # upper branch, lower branch
        ds = solved(osc, omega, 1, 15, z0)
        rhs, jac = ode(osc, omega)
        _, mono, _, _ = flow_with_monodromy(rhs, jac, start_state(ds), 2 * np.pi / omega)
        shoot = np.sort_complex(np.linalg.eigvals(mono))
        mine = np.sort_complex(ds["multiplier_real"].values + 1j * ds["multiplier_imag"].values)
        np.testing.assert_allclose(mine, shoot, atol=1e-7)


# (c) sub-harmonics -----------------------------------------------------------------------

def sub_starts(base, order: int, harmonics: int, amplitudes, phases=8):
    """Starts: the harmonic solution ``base`` re-expressed in harmonics of omega/order,
    plus an omega/order component of each amplitude [m] and of ``phases`` phases."""
    zb = hb.vector(base)
    starts = []
    for amp in amplitudes:
        for ph in np.linspace(0.0, 2 * np.pi, phases, endpoint=False):
            z = np.zeros(2 * harmonics + 1)
            z[0] = zb[0]
            n = min(harmonics // order, (zb.size - 1) // 2)
            z[2 * order - 1::2 * order][:n] = zb[1::2][:n]
            z[2 * order::2 * order][:n] = zb[2::2][:n]
            z[1:3] = amp * np.cos(ph), -amp * np.sin(ph)
            starts.append(z)
    return starts


def test_half_sub_harmonic_of_the_asymmetric_quadratic_oscillator():
    # x'' + 0.02 x' + x + 0.5 x^2 = 0.5 cos(2 t): the harmonic solution has lost stability
    # by period doubling (a multiplier below -1); the 1/2 sub-harmonic born there is
    # stable, the orbit started on it stays on it, and it is the steady state from rest
    osc = hb.Oscillator(1.0, 0.02, hb.polynomial(1.0, 0.5), 0.5)
    omega, harmonics = 2.0, 24
    base = solved(osc, omega, 1, 12)
    assert not bool(base["stable"])
    assert float(base["multiplier_real"].min()) < -1.0
    assert np.all(np.abs(base["multiplier_imag"]) < 1e-12)
    found = hb.search(osc, omega, 2, harmonics, sub_starts(base, 2, harmonics, [0.2, 0.5, 1.0]),
                      min_sub=1e-3)
    stable = [ds for ds in found if bool(ds["stable"])]
    assert len(stable) == 1
    sub = stable[0]
    # measured: omega/2 amplitude 0.5638, mean -0.0925 (the quadratic term's offset)
    assert float(sub["sub_amplitude"]) == pytest.approx(0.5638, abs=1e-3)
    assert float(sub["mean"]) < -0.05
    assert deviation(osc, sub, 30).max() < 1e-7
    z_ti = last_period(osc, omega, 2, [0.01, 0.0], 400, harmonics)
    amp_ti = np.hypot(z_ti[1::2], z_ti[2::2])  # time shifts change phases, not amplitudes
    np.testing.assert_allclose(amp_ti, sub["amplitude"].values[1:], atol=1e-6)
    assert abs(z_ti[0] - float(sub["mean"])) < 1e-6


def test_third_sub_harmonic_of_the_duffing_oscillator():
    # x'' + 0.02 x' + x + 0.5 x^3 = 4 cos(3.4 t): the harmonic solution is stable and
    # two 1/3 sub-harmonics coexist with it, a stable one (the resonant branch) and an
    # unstable one (the saddle between them). Started on the stable one the orbit stays;
    # on the unstable one it leaves, as its multiplier > 1 says.
    osc = hb.Oscillator(1.0, 0.02, hb.polynomial(1.0, 0.0, 0.5), 4.0)
    omega, harmonics = 3.4, 24
    base = solved(osc, omega, 1, 12)
    assert bool(base["stable"])
    found = hb.search(osc, omega, 3, harmonics,
                      sub_starts(base, 3, harmonics, [0.3, 1.0, 2.0]), min_sub=1e-3)
    assert sorted(bool(ds["stable"]) for ds in found) == [False, True]
    stable = next(ds for ds in found if bool(ds["stable"]))
    saddle = next(ds for ds in found if not bool(ds["stable"]))
    # measured: omega/3 amplitudes 0.8895 (stable) and 0.5119 (unstable), mean 0
    assert float(stable["sub_amplitude"]) == pytest.approx(0.8895, abs=1e-3)
    assert float(saddle["sub_amplitude"]) == pytest.approx(0.5119, abs=1e-3)
    assert abs(float(stable["mean"])) < 1e-10  # symmetric restoring: no offset
    assert deviation(osc, stable, 30).max() < 1e-7
    kick = np.array([1e-4, 0.0])
    assert deviation(osc, stable, 150, kick)[-64:].max() < 1e-6  # |mu| 0.53: decays
    assert deviation(osc, saddle, 150, kick)[-64:].max() > 1e-2  # mu 1.05: leaves
    z_ti = last_period(osc, omega, 3, start_state(stable), 60, harmonics)
    np.testing.assert_allclose(z_ti, hb.vector(stable), atol=1e-8)


# (d) a 200,000 dwt tanker on lines and fenders in long beam waves ------------------------
# Numbers (van Oortmerssen 1977, OTC 2882; thesis 1976): Vol = 235,000 m^3, sway added
# mass m22 = 0.5 rho Vol (thesis Table 4.2: 0.505), so M = 1.5 rho Vol = 3.61e8 kg; two
# fenders of 1575 tf/m each (3150 tf/m in pure sway; Table 5.2: fender 1 at 1530 tf when
# the sway peaks at 0.99 m); four lines of 20 tf pretension. The line load-elongation
# curves (Fig. 7) are not in the seeds: the line stiffness is set so that the free
# line-fender oscillation (half a cycle on the lines, half on the fenders) has the
# 'natural' sway frequency 0.07 rad/s the paper names, giving 14.5 tf/m per line
# (1.4 m of stretch at the pretension). Linear damping 5 % of critical at 0.07 rad/s
# (assumed). Wave force: the long-wave (Taylor) sway force M du/dt of beam waves in water
# 1.2 drafts deep (h = 22.7 m, the draft 18.9 m being a placeholder), u = zeta_a sqrt(g/h),
# for waves 0.3 m high.
TF = 1000.0 * 9.80665  # N per tonne-force
MASS = 1.5 * 1025.0 * 235000.0
K_FENDER, PRETENSION, OMEGA_N = 2 * 1575 * TF, 20 * TF, 0.07


def line_stiffness() -> float:
    """Per-line sway stiffness [N/m] giving a line-fender cycle of 2 pi / 0.07 s."""
    def gap(k):
        return (np.pi / np.sqrt(4 * k / MASS) + np.pi / np.sqrt((K_FENDER + 4 * k) / MASS)
                - 2 * np.pi / OMEGA_N)
    return brentq(gap, 1e3, 1e7)


def tanker(omega: float, wave_height: float = 0.3, zeta: float = 0.05) -> hb.Oscillator:
    """The sway oscillator of the tanker in beam waves of frequency omega [rad/s]."""
    k_line = line_stiffness()
    depth = 1.2 * 18.9
    force = MASS * omega * 0.5 * wave_height * np.sqrt(9.80665 / depth)
    return hb.Oscillator(MASS, 2 * zeta * MASS * OMEGA_N,
                         lambda x: line_fender_sway(x, K_FENDER, k_line, PRETENSION), force)


def steady_state(osc, omega, t_end=6000.0, samples=128, keep=12):
    """x over the last ``keep`` forcing periods of a run from rest, (keep, samples)."""
    rhs, _ = ode(osc, omega)
    period = 2 * np.pi / omega
    n = int(t_end / period) + keep
    x0 = rest_position(K_FENDER, line_stiffness(), PRETENSION)
    t_out = (n - keep) * period + period * np.arange(keep * samples) / samples
    sol = integrate(rhs, (0.0, n * period), [x0, 0.0], "DOP853", t_out, 1e-10, 1e-12)
    return sol.y[:, 0].reshape(keep, samples)


def response_period(xs) -> int | None:
    """Smallest p (forcing periods) with x(t + p T) = x(t) to 1e-5 of the range."""
    keep = xs.shape[0]
    return next((p for p in range(1, keep // 2 + 1)
                 if np.abs(xs[p:] - xs[:keep - p]).max() < 1e-5 * np.ptp(xs)), None)


def test_tanker_parameters():
    k_line = line_stiffness()
    assert k_line / TF == pytest.approx(14.52, abs=0.01)  # tf/m per line
    assert np.sqrt(4 * k_line / MASS) == pytest.approx(0.0397, abs=1e-4)  # on the lines
    assert np.sqrt((K_FENDER + 4 * k_line) / MASS) == pytest.approx(0.295, abs=1e-3)
    assert rest_position(K_FENDER, k_line, PRETENSION) == pytest.approx(-0.0249, abs=1e-4)


@pytest.mark.parametrize(("omega", "order", "sub", "mean"),
                         [(0.18, 2, 1.6116, 2.0298), (0.25, 3, 2.2537, 2.5376)])
def test_tanker_sub_harmonic_sway_is_the_steady_state(omega, order, sub, mean):
    # from rest the sway settles on a period-order response (the 1/2 below 0.20 rad/s,
    # the 1/3 from 0.22 to 0.28 rad/s in the scan); HB started from the run's last cycle
    # converges to it, calls it stable, and the harmonic (period-1) solution unstable by
    # period doubling. The restoring has kinks (fender contact): the Fourier series
    # converges like k^-4, and the run and HB agree to 1e-3 m (measured 3e-4, 1e-4).
    osc = tanker(omega)
    xs = steady_state(osc, omega)
    assert response_period(xs) == order
    harmonics = 24 * order
    z_run = hb.coefficients(xs[-order:].ravel(), harmonics)
    ds = solved(osc, omega, order, harmonics, z_run)
    assert bool(ds["stable"])
    assert np.max(np.abs(hb.vector(ds) - z_run)) < 1e-3
    assert float(ds["sub_amplitude"]) == pytest.approx(sub, abs=2e-3)  # [m]
    assert float(ds["mean"]) == pytest.approx(mean, abs=2e-3)  # off the fenders [m]
    assert float(ds["x_min"]) < 0.0  # it hits the fenders once per sub-harmonic cycle
    base = solved(osc, omega, 1, 48, hb.guess(48, 0.3, {1: -osc.force / (MASS * omega**2)}))
    assert float(base["multiplier_real"].min()) < -1.0


def test_tanker_above_021_rad_s_the_harmonic_sway_is_still_unstable():
    # The paper: no sub-harmonics above ~0.21 rad/s. This model does not reproduce that
    # threshold: the harmonic solution stays unstable by period doubling up to ~0.45
    # rad/s for 0.3 m waves, stable 1/3 sub-harmonics exist up to 0.28 rad/s, and at
    # 0.30 rad/s the run from rest is not periodic within 6 forcing periods.
    omega = 0.30
    osc = tanker(omega)
    base = solved(osc, omega, 1, 48, hb.guess(48, 0.3, {1: -osc.force / (MASS * omega**2)}))
    assert float(base["multiplier_real"].min()) < -1.0


def test_tanker_in_small_waves():
    # the paper: 'when the amplitude of motion was decreased, the sub-harmonic motion
    # disappeared'. In 2 cm waves a bouncing harmonic sway (amplitude 0.172 m, mean
    # 0.072 m) is stable; but from rest the ship settles on a small response that barely
    # lifts off the fenders (x in [-0.071, 0.017] m), itself of period 2 with an omega/2
    # component of only 2.7 mm against 27 mm at omega: measured, not the paper's claim.
    omega = 0.18
    osc = tanker(omega, wave_height=0.02)
    base = solved(osc, omega, 1, 48, hb.guess(48, 0.0, {1: -osc.force / (MASS * omega**2)}))
    assert bool(base["stable"])
    assert float(base["forced_amplitude"]) == pytest.approx(0.172, abs=1e-3)
    xs = steady_state(osc, omega)
    assert response_period(xs) == 2
    ds = solved(osc, omega, 2, 96, hb.coefficients(xs[-2:].ravel(), 96))
    assert bool(ds["stable"])
    assert float(ds["sub_amplitude"]) == pytest.approx(0.0027, abs=2e-4)
    assert float(ds["forced_amplitude"]) == pytest.approx(0.0269, abs=2e-4)
