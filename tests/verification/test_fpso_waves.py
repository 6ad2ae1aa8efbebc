"""The Garza-Rios & Bernitsas (1997) FPSO on its turret in waves (seed 002): the 6-DOF
Cummins time domain (bundled case ``garzarios1997-fpso-waves``: the tanker's panel
database, the turret case's hull, current model and legs, JONSWAP Hs 2 m, Tp 10 s, head
seas with the 2 kn current) against the slow-motion (3-DOF) analysis of the turret case
``garzarios1997-fpso`` with the same sea's mean drift among its loads.

What the runs show (measured here, all from a 5 deg yaw offset at the equilibrium):

* P_H 5 % ABS (Table 1's 5 % row): region I by the slow-motion model (yaw pair
  -1.3e-4 +- 5.5e-3i 1/s, surge pair -1.2e-4 +- 4.7e-3i); the 6-DOF run settles into
  wave-driven motion about its equilibrium (yaw 5 deg to 0.29 deg in 6000 s).
* P_H 1 % (the bundled case, the paper's Fig. 6 region III): Hopf by the slow-motion
  model (3.9e-4 +- 3.37e-3i 1/s, 1864 s with Clarke's added masses; 4.5e-4 +- 3.28e-3i,
  1918 s, with the database's infinite-frequency added masses); the 6-DOF run fishtails
  into a limit cycle in yaw and sway.
* Its period: with the radiation memory left out (``radiation: none``: the added mass
  A_inf on the velocity relative to the water, as the slow-motion model has its added
  mass) the first cycle lasts 1572 s (the Hopf period 1918 s; the cycle shortens as it
  grows) and the limit cycle 1169 s, +-64 deg; the slow-motion model's own limit cycle
  with the same added masses (moorsim simulate, 24000 s): 1211 s, +-66.9 deg, 3.5 % and
  2.6 deg apart. With the radiation memory (``convolution``, the bundled case) the cycle is
  2484 s and +-54 deg: the memory is driven by the velocity over ground (a steady
  current radiates nothing, docs/wave-time-domain.md), so A(omega) - A_inf acts on the
  motion over ground while the slow-motion model's whole added mass acts on the motion
  through the water; for a hull yawing +-54 deg in a 1 m/s current the two differ by
  (A - A_inf) times the turning current, and the slow period doubles. Which is right
  for the slow yaw is not settled here; the numbers below are moorsim's own answers
  (REGRESSION SNAPSHOTS of the 6-DOF periods and amplitudes), with the slow-motion
  model's beside them.
"""

from __future__ import annotations

import numpy as np
import pytest

from moorsim import api
from moorsim.analysis.equilibria import find_equilibria
from moorsim.analysis.simulate import simulate
from moorsim.analysis.stability import stability
from moorsim.io.turret_vessel import leg_overrides, leg_points
from moorsim.system.terms.moorings import CatenaryLines, LinearSpring, SteadyLoad

WAVES = "garzarios1997-fpso-waves"
TURRET = "garzarios1997-fpso"
SEA = ["waves.hs_m=2.0"]  # the vessel case's sea, in the turret case
A_INF = ["hull.added_mass_surge_kg=3.394e6", "hull.added_mass_sway_kg=4.870e7",
         "hull.added_inertia_yaw_kgm2=2.320e11"]  # the database's omega = inf row


def _turret(pretension: float, extra=()):
    return api.load(TURRET, [f"legs.pretension.percent_mbl={pretension!r}", *SEA, *extra])


def _run(pretension: float, t_end: float, dpsi_deg: float, extra=()):
    """The 6-DOF run of the vessel case on the turret case's legs at ``pretension``."""
    legs = leg_overrides(_turret(pretension).case)
    system = api.load(WAVES, [*legs, f"simulation.t_end_s={t_end!r}",
                              f"simulation.initial.dpsi_deg={dpsi_deg!r}", *extra]).system
    return system, simulate(system)


def _cycles(t, psi):
    """Times of the zero up-crossings of the yaw about its late mean [s]."""
    p = psi - psi[t > t[-1] / 2].mean()
    up = np.flatnonzero((p[:-1] < 0) & (p[1:] >= 0))
    return t[up] - p[up] * (t[up + 1] - t[up]) / (p[up + 1] - p[up])


def _slow_pair(system):
    """The least stable complex eigenvalue of the slow-motion equilibrium A [1/s]."""
    st = stability(system)
    lam = st.eigenvalue_real.values[0] + 1j * st.eigenvalue_imag.values[0]
    lam = lam[lam.imag > 0]
    return st.attrs["region"], lam[np.argmax(lam.real)]


def test_the_vessel_case_lines_are_the_turret_cases_legs():
    anchor, fair = leg_points(api.load(TURRET).case)
    lines = api.load(WAVES).system.case.mooring.arrays()
    assert np.allclose(lines["anchor"], anchor, rtol=0, atol=1e-6)
    assert np.allclose(lines["fair"], fair, rtol=0, atol=1e-6)
    legs = api.load(TURRET).case.mooring.arrays()
    for key in ("L", "w", "ea", "mbl"):
        assert np.array_equal(lines[key], legs[key]), key


def test_locking_the_turret_adds_little_yaw_stiffness():
    # the lines' yaw moment about the CG per rad of heading at the calm equilibrium:
    # locked (fairleads on the hull, the vessel case) against free (the turret case,
    # whose bearing carries no static moment); measured -1.75e7 free, -1.99e7 locked
    # N m/rad: 2.3e6 more, against the current's 7.47e7 N m/rad (3.1 %)
    turret = api.load(TURRET).system
    vessel = api.load(WAVES, ["waves.hs_m=1e-9"]).system
    x3 = find_equilibria(turret)[0][0]
    x6 = find_equilibria(vessel)[0][0]
    pv6 = {**vessel.params(), "wave_scale": 0.0}
    e = 1e-3

    def free(d):
        y = x3.copy()
        y[2] += d
        return turret._totals(y, turret.params())[0][2]

    def locked(d):
        pos = x6[:6].copy()
        pos[5] += d
        y = np.zeros(len(vessel.state_names))
        y[:6] = pos
        return sum(term.force(0.0, y, pv6, None)[5] for term in vessel.terms
                   if isinstance(term, (CatenaryLines, LinearSpring, SteadyLoad)))

    k_free, k_locked = (free(e) - free(-e)) / (2 * e), (locked(e) - locked(-e)) / (2 * e)
    y = turret.rest_state(x3[:4])
    current = (turret.case.hull_loads.loads(-y[4], -y[5], 0.0)[2]
               - turret.case.hull_loads.loads(*_turned(y, e), 0.0)[2]) / e
    assert k_locked < k_free < 0.0  # both restore; the locked turret a little more
    assert abs(k_locked - k_free) < 0.05 * abs(current)


def _turned(y, e):
    """The water's velocity (wx, wy) relative to the hull turned by ``e`` [rad] (body)."""
    c, s = np.cos(e), np.sin(e)
    return -(c * y[4] + s * y[5]), -(-s * y[4] + c * y[5])


@pytest.mark.slow
def test_a_stable_case_settles_into_wave_motion_about_its_equilibrium():
    region, lam = _slow_pair(_turret(5.0).system)
    # the least stable pair measured -1.16e-4 + 4.70e-3i 1/s (surge; yaw -1.32e-4 +
    # 5.51e-3i)
    assert region == "I" and lam.real < 0
    system, ds = _run(5.0, 6000.0, 5.0)
    t, psi = ds.time.values, np.degrees(ds.psi.values)
    late = t > 4500.0
    # the 5 deg offset dies out (measured 0.29 deg in the last 1500 s, the first-order
    # head-sea yaw is nil); the hull surges about its static offset (6-DOF statics
    # x -15.07 m; the last 1500 s: mean -15.36 m, standard deviation 0.54 m)
    assert np.abs(psi[late]).max() < 1.0
    x_eq = find_equilibria(system)[0][0][0]
    assert abs(ds.x.values[late].mean() - x_eq) < 1.5
    assert np.std(ds.x.values[late]) > 0.05  # wave-driven motion, not rest


@pytest.mark.slow
def test_the_hopf_case_fishtails_with_the_slow_motion_period():
    region, lam = _slow_pair(_turret(1.0, A_INF).system)
    assert region == "III"
    hopf_period = 2 * np.pi / lam.imag  # measured 1918 s, growth 4.5e-4 1/s
    assert lam.real > 0 and 1800.0 < hopf_period < 2000.0
    # the memory left out: the slow-motion model's kinematics of the added mass (heave
    # and pitch then have no radiation damping: 5e7 N s/m and 5e11 N m s/rad ASSUMED)
    _, ds = _run(1.0, 14000.0, 5.0, ["radiation=none", "body.linear_damping.heave=5e7",
                                     "body.linear_damping.pitch=5e11"])
    t, psi = ds.time.values, np.degrees(ds.psi.values)
    ups = _cycles(t, psi)
    first, late = ups[1] - ups[0], np.diff(ups[-4:]).mean()
    # predicted (no fit): the first cycle near the Hopf period (measured 1572 s, 0.82 of
    # it), the limit cycle the slow-motion model's own (1211 s, +-66.9 deg from moorsim
    # simulate of the turret case with these added masses; measured 1169 s, +-64.3 deg)
    assert 0.7 * hopf_period < first < 1.1 * hopf_period
    assert late == pytest.approx(1211.0, rel=0.08)
    amp = np.abs(psi[t > t[-1] - 2 * late]).max()
    assert amp == pytest.approx(66.9, abs=6.0)
    # grown from 5 deg and saturated: the last two cycles' amplitudes agree
    a1 = np.abs(psi[(t > t[-1] - 2 * late) & (t <= t[-1] - late)]).max()
    a2 = np.abs(psi[t > t[-1] - late]).max()
    assert abs(a1 - a2) < 0.1 * a2
    assert np.abs(ds.y.values[t > t[-1] - 2 * late]).max() > 150.0  # sway with it


@pytest.mark.slow
def test_regression_snapshot_the_fishtailing_with_the_radiation_memory():
    # REGRESSION SNAPSHOT (moorsim's own answer, the bundled case's convolution): the
    # limit cycle is slower than the slow-motion model's (see the module docstring);
    # measured 2484 s, +-54.4 deg, sway +-205 m
    _, ds = _run(1.0, 16000.0, 5.0)
    t, psi = ds.time.values, np.degrees(ds.psi.values)
    ups = _cycles(t, psi)
    late = np.diff(ups[-3:]).mean()
    assert late == pytest.approx(2484.0, rel=0.05)
    assert np.abs(psi[t > t[-1] - late]).max() == pytest.approx(54.0, abs=4.0)
