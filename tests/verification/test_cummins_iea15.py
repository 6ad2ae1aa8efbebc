"""Free decay of the IEA 15 MW VolturnUS-S semi on its three catenaries (bundled case
``iea15-semi-decay``: the platform's WAMIT files, the public MoorDyn mooring) in heave and
pitch together, against the frequency-domain solution of the same database, lines and
hydrostatics (:func:`moorsim.analysis.frequency.decay`). PREDICTED: nothing tuned.

Linear damping is added in heave (6e5 N s/m) and pitch (2e8 N m s/rad), about 2-4 % of
critical, because the semi's radiation damping at its 20 s heave period is 1.5e-4 of
critical: the inverse transform would need a frequency step below 1e-5 rad/s to resolve
that resonance (with 1e-4 rad/s it is 7 % off while both time-domain methods agree to
2e-4), which is a limit of the oracle, not of the time domain.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from moorsim import api
from moorsim.analysis.frequency import decay
from moorsim.analysis.simulate import simulate
from moorsim.model.case import InitialCondition
from moorsim.system.vessel import VesselSystem

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def semi():
    return api.load("iea15-semi-decay")


@pytest.mark.parametrize("radiation", ["state-space", "convolution"])
@pytest.mark.parametrize("dt", [0.1, 0.05])
def test_heave_and_pitch_decay_match_the_frequency_domain(semi, radiation, dt):
    # Issue 11: within 1 % of the initial amplitude over 60 s. Measured: heave 0.42 %
    # (state space) and 0.44/0.43 % (convolution, 0.1/0.05 s); pitch 0.19 % for all.
    body = dataclasses.replace(semi.case.body, fixed=(True, True, False, True, False, True),
                               linear_damping=np.diag([0, 0, 6e5, 0, 2e8, 0]))
    settings = dataclasses.replace(semi.case.simulation, time_step_s=dt)
    system = VesselSystem(dataclasses.replace(semi.case, body=body, radiation=radiation,
                                              simulation=settings))
    x0 = [0.0, 0.0, 1.0, 0.0, np.radians(5.0), 0.0]
    ds = simulate(system, t_end_s=60.0, output_step_s=0.1,
                  initial=InitialCondition(from_equilibrium=1, dz_m=1.0,
                                           dpitch_rad=np.radians(5.0)))
    oracle = decay(system, x0, ds.time.values, omega_max=5.0, n_omega=50001)
    assert np.max(np.abs(ds.z.values - oracle[:, 2])) < 0.01 * 1.0
    assert np.max(np.abs(ds.pitch.values - oracle[:, 4])) < 0.01 * np.radians(5.0)


def test_the_lines_hold_the_semi_where_it_floats(semi):
    # the ballast trim balances the lines' vertical pull at rest (the case's default), so
    # calm water leaves the semi at rest at the origin; without the trim it sinks by the
    # lines' vertical load over the heave stiffness (measured 0.9-1.4 m for 3 x ~2 MN).
    eq = api.load("iea15-semi-decay").system
    from moorsim.analysis.equilibria import find_equilibria

    # (the MoorDyn file's anchor coordinates are rounded to 1 mm: the pattern's surge
    # balance leaves 0.3 mm of offset)
    assert np.allclose(find_equilibria(eq)[0][0][:6], 0.0, atol=1e-3)
    untrimmed = VesselSystem(dataclasses.replace(semi.case, trim=False))
    z = find_equilibria(untrimmed)[0][0][2]
    assert -3.0 < z < -0.3


@pytest.mark.parametrize("heading_deg", [15.0, -165.0])
def test_regular_waves_between_tabulated_headings_match_the_rao(semi, heading_deg):
    # The excitation of the compiled time-domain kernel and of the frequency domain, at a
    # relative heading between the database's 10-degree headings (15 deg; and -165, on
    # the other side of +-180), with the lines' linearised stiffness: heave, roll and
    # pitch free (surge, sway, yaw held: their mooring periods are ~100 s and undamped),
    # linear damping about 10 % of critical so the start-up transient of the 20-30 s
    # heave, roll and pitch modes dies out in the 600 s run; the last 5 periods of the
    # 10 s wave are fitted. Tolerance 1 % and 2 deg as in issue 11. Measured at both
    # headings: amplitudes within 0.016 %, phases within 0.051 deg (heave, roll, pitch).
    from moorsim.analysis.frequency import rao
    from moorsim.physics.waves import regular

    body = dataclasses.replace(semi.case.body, fixed=(True, True, False, False, False, True),
                               linear_damping=np.diag([0, 0, 2e6, 2e9, 2e9, 0]))
    beta = np.radians(heading_deg)
    waves = regular(2.0, 10.0, beta, 0.0, 200.0, 9.80665, ramp_s=20.0)
    system = VesselSystem(dataclasses.replace(semi.case, body=body, waves=waves))
    ds = simulate(system, t_end_s=600.0, output_step_s=0.1)
    omega = 2 * np.pi / 10.0
    expected = rao(system, omega, beta)[0]
    t = ds.time.values
    last = t >= t[-1] - 50.0
    basis = np.column_stack([np.cos(omega * t[last]), np.sin(omega * t[last]),
                             np.ones(last.sum())])
    for name, k in (("z", 2), ("roll", 3), ("pitch", 4)):
        c = np.linalg.lstsq(basis, ds[name].values[last], rcond=None)[0]
        got = (c[0] + 1j * c[1]) / 1.0
        if abs(expected[k]) < 1e-4 * np.max(np.abs(expected[2:5])):
            continue  # a DOF the wave does not excite at this heading
        assert abs(got) == pytest.approx(abs(expected[k]), rel=0.01), name
        assert abs(np.degrees(np.angle(got / expected[k]))) < 2.0, name
