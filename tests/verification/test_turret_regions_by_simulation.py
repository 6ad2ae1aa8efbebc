"""Each region of moorsim's FPSO chart confirmed by a simulation at a point inside it
(self-consistency of moorsim's classification with its own simulations; the measured
numbers in the comments are moorsim's, not the paper's)."""

from __future__ import annotations

import numpy as np
import pytest

from moorsim.analysis.verdict import _cycle_stats
from moorsim.errors import SimulationError
from moorsim.io.presets import classify_point, fpso_case
from moorsim.numerics.integrate import integrate
from moorsim.numerics.newton import newton
from moorsim.system.moored import MooredSystem

pytestmark = pytest.mark.slow


def _equilibrium(s: MooredSystem, q0, p=None) -> np.ndarray:
    """Equilibrium near the rest state at position q0 = (x, y, psi, theta)."""
    return newton(lambda z: s.residual(z, p), lambda z: s.jacobian(z, p),
                  s.rest_state(np.asarray(q0, float), p), **s.newton_options(p)).x


def simulate_turret(system: MooredSystem, y0, t_end: float, n_out: int = 4000,
                    rtol: float = 1e-7):
    """Times and states (n_out, 8) from ``y0`` to ``t_end`` [s] (LSODA)."""
    sol = integrate(system.rhs, (0.0, t_end), y0, "LSODA",
                    t_eval=np.linspace(0.0, t_end, n_out), rtol=rtol,
                    atol=1e-8 * system.state_scales())
    if sol.status != 0 or not sol.finite:
        raise SimulationError(f"turret simulation failed at t = {sol.t[-1]:.6g} s: "
                              f"{sol.message}")
    return sol.t, sol.y


def _start(system, offset_y=5.0, heading=0.02):
    a = _equilibrium(system, [0.0, 0.0, 0.0, 0.0])
    return a, a + np.array([0.0, offset_y, heading, 0.0, 0.0, 0.0, 0.0, 0.0])


def test_region_I_returns_to_A():
    assert classify_point(400.0, 1.0, 0.40)[0] == "I"
    system = MooredSystem(fpso_case(400.0, 1.0, 0.40))
    a, y0 = _start(system)
    _, y = simulate_turret(system, y0, 150_000.0)
    assert abs(y[-1, 1] - a[1]) < 0.05 * abs(y0[1] - a[1])
    assert abs(y[-1, 2] - a[2]) < 0.05 * abs(y0[2] - a[2])


def test_region_II_settles_at_B_or_its_mirror():
    label, heading_b = classify_point(600.0, 1.0, 0.33)
    assert label == "II"
    system = MooredSystem(fpso_case(600.0, 1.0, 0.33))
    _, y0 = _start(system, offset_y=0.5, heading=0.002)
    _, y = simulate_turret(system, y0, 200_000.0)
    assert abs(abs(y[-1, 2]) - abs(heading_b)) < 0.05 * abs(heading_b)
    assert np.max(np.abs(y[-400:, 6])) < 1e-7  # at rest: no yaw rate left


def test_region_III_grows_into_a_limit_cycle_about_A():
    assert classify_point(1000.0, 1.0, 0.40)[0] == "III"
    system = MooredSystem(fpso_case(1000.0, 1.0, 0.40))
    a, y0 = _start(system, offset_y=0.5, heading=0.001)
    t, y = simulate_turret(system, y0, 400_000.0, n_out=8000)
    tail = t > 250_000.0
    stats = _cycle_stats(t[tail], {"y": y[tail, 1]}, "y")
    assert stats is not None
    _, periods, amps = stats
    assert np.ptp(periods[-3:]) / periods[-3:].mean() < 0.02  # steady period
    assert abs(amps[-1] / amps[-3] - 1.0) < 0.02  # steady amplitude
    assert amps[-1] > 10 * abs(y0[1] - a[1])  # grew from the small start
    assert abs(np.mean(y[tail, 1]) - a[1]) < 0.2 * amps[-1]  # centred on A (y symmetric)


def _unstable_period(system, x):
    """Period [s] of the fastest-growing oscillatory mode of the equilibrium x."""
    lam = np.linalg.eigvals(system.jacobian(x))
    osc = lam[(lam.real > 0) & (np.abs(lam.imag) > 1e-9)]
    return 2 * np.pi / abs(osc[np.argmax(osc.real)].imag)


def _cycles(t, y, t0, t1, col=1):
    """Periods, amplitudes and the state averaged over whole cycles of y[:, col] in
    [t0, t1)."""
    sel = (t >= t0) & (t < t1)
    stats = _cycle_stats(t[sel], {"s": y[sel, col]}, "s")
    assert stats is not None
    cross, periods, amps = stats
    whole = (t >= cross[0]) & (t < cross[-1])
    return periods, amps, y[whole].mean(axis=0)


def test_region_V_leaves_A_for_a_limit_cycle_about_B_or_its_mirror():
    # Well inside V: at 1600 m V spans D_cc/L ~0.305-0.333 (II aft, IV forward of it).
    label, heading_b = classify_point(1600.0, 1.0, 0.32)
    assert label == "V"
    system = MooredSystem(fpso_case(1600.0, 1.0, 0.32))
    a, y0 = _start(system, offset_y=0.5, heading=0.001)
    b = _equilibrium(system, [a[0], a[1], 0.3, 0.0])
    period_b = _unstable_period(system, b)  # 2127 s
    t, y = simulate_turret(system, y0, 700_000.0, n_out=14_000)
    # A statically unstable: the hull swings off to B' (measured: mean heading and sway
    # within 0.04 % of B's mirror) and oscillates about it, growing (B dynamically
    # unstable; measured amplitude 1.5 -> 2.8 m over 19 cycles, period 2127.3 s).
    periods, amps, mean = _cycles(t, y, 100_000.0, 200_000.0)
    side = np.sign(mean[2])
    assert abs(mean[2] - side * abs(heading_b)) < 0.02 * abs(heading_b)
    assert abs(mean[1] - a[1] - side * abs(b[1] - a[1])) < 0.02 * abs(b[1] - a[1])
    assert abs(periods.mean() / period_b - 1.0) < 0.01
    assert amps[-1] > 1.5 * amps[0]
    # Steady limit cycle (measured: period 2142.05 s, sway amplitude 81.0 m, yaw 14.1 deg)
    # about B', not A: its mean heading keeps the side (measured 0.82 psi_B, sway 0.71 y_B).
    periods, amps, mean = _cycles(t, y, 500_000.0, 700_000.0)
    assert np.ptp(periods[-3:]) / periods[-3:].mean() < 0.02  # steady period
    assert abs(amps[-1] / amps[-3] - 1.0) < 0.02  # steady amplitude
    assert amps[-1] > 20 * abs(y0[1] - a[1])  # grew from the small start
    assert 0.5 < side * mean[2] / abs(heading_b) < 1.0  # off-axis heading, B's side
    assert 0.4 < side * (mean[1] - a[1]) / abs(b[1] - a[1]) < 1.0


def test_region_IV_leaves_A_both_ways_into_large_motion_unlike_the_paper():
    # moorsim's region IV, and where it DIFFERS from the paper: Garza-Rios & Bernitsas
    # (1997) describe IV as trajectories leaving A for a stable limit cycle about B or B'
    # (Fig. 7; its turret position reads 0.55 L in the OCR, outside their own Fig. 3
    # range, and at 2000 m moorsim gives region III at 0.35-0.55 L). Here the motion grows
    # into a large irregular one instead (asserted below, measured); not investigated
    # further: the paper's hull model (Tanaka's fifth-order derivatives) is not public.
    # Well inside IV: at 2000 m IV spans D_cc/L ~0.329-0.344 (V aft, III forward of it).
    assert classify_point(2000.0, 1.0, 0.335)[0] == "IV"
    system = MooredSystem(fpso_case(2000.0, 1.0, 0.335))
    a, y0 = _start(system, offset_y=0.5, heading=0.001)
    b = _equilibrium(system, [a[0], a[1], 0.3, 0.0])
    period_a = _unstable_period(system, a)  # 2210 s
    t, y = simulate_turret(system, y0, 220_000.0, n_out=4400)
    # Statically unstable: drifts off-axis towards B or B' (measured mean 0.90 y_B and
    # 0.90 psi_B over 50-100 ks) ...
    _, _, mean = _cycles(t, y, 50_000.0, 100_000.0)
    side = np.sign(mean[1] - a[1])
    assert 0.5 < side * (mean[1] - a[1]) / abs(b[1] - a[1]) < 1.2
    assert 0.5 < side * mean[2] / abs(b[2]) < 1.2
    # ... and dynamically unstable: the slow oscillation grows at A's Hopf period
    # (measured: mean period 2212 s / 2203 s against 2210 s, mean sway amplitude 7.2 m
    # over 60-100 ks, 46 m over 125-150 ks).
    p1, a1, _ = _cycles(t, y, 60_000.0, 100_000.0)
    p2, a2, _ = _cycles(t, y, 125_000.0, 150_000.0)
    assert abs(np.concatenate([p1, p2]).mean() / period_a - 1.0) < 0.03
    assert a2.mean() > 3 * a1.mean()
    # No limit cycle about B or B' (the paper's IV) in moorsim: the motion grows into a
    # large irregular one, the hull turning right round (measured: sway 701 m = 78 y_B,
    # heading beyond 180 deg at 201 ks and 453 deg by 220 ks, the same with rtol 1e-8;
    # still turning at the end). Run on to 1e6 s (about 220 s of CPU, too long here) it
    # settles after ~480 ks, six net turns later, on a large off-axis cycle: period 1911
    # s, sway amplitude 392 m about a mean of -233 m, heading +-90 deg about -7.8 deg.
    late = t > 150_000.0
    assert np.max(np.abs(y[late, 1] - a[1])) > 30 * abs(b[1] - a[1])
    assert np.max(np.abs(y[late, 2])) > np.pi
    assert np.max(np.abs(y[-400:, 6])) > 1e-4  # not at rest
