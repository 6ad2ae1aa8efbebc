"""The vessel time domain's integrators: an undamped body conserves its energy, and RK4
and ABM4 converge at their orders on a decay (the radiation state space: 4; the direct
convolution: 2, set by the trapezoids of its velocity history, whatever the scheme).

Energy (IEA-15 semi, all six DOFs free, ``radiation: none``: A_inf only, no radiation
damping, no viscous damping, no waves, hydrostatics and linear springs in surge, sway
and yaw): the loads are conservative (the springs act on the earth position and are
turned into body axes with the heading; the rigid-body terms ``m v r``, ``-m u r`` do no
work), so ``E = 1/2 nu^T (M + A_inf) nu + 1/2 eta^T C eta + 1/2 q^T K q`` is constant.
RK4's energy error on an oscillator is ``1 - |R(i omega h)|^2 ~ (omega h)^6 / 72`` per
step, so the drift over a fixed time falls as h^5. The database's A_inf is symmetrised
first: its antisymmetric part (3.3e-6 of its largest entry in the WAMIT file) is not a
conservative inertia and leaves a drift of 4e-5 of E over the run whatever the step
(measured).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from moorsim import api
from moorsim.analysis.simulate import simulate
from moorsim.model.case import InitialCondition
from moorsim.numerics.integrate import integrate
from moorsim.numerics.memory import Memory
from moorsim.system.vessel import VesselSystem

pytestmark = pytest.mark.slow
SPRINGS = np.diag([1e6, 1e6, 0.0, 0.0, 0.0, 1e9])  # N/m, N m/rad: periods 34-40 s


@pytest.fixture(scope="module")
def undamped() -> VesselSystem:
    semi = api.load("iea15-semi-decay").case
    db = semi.body.database
    a = db.added_mass_inf
    body = dataclasses.replace(semi.body, database=db.assign(
        added_mass_inf=0.5 * (a + a.transpose().values)))
    return VesselSystem(dataclasses.replace(semi, body=body, radiation="none", mooring=None,
                                            mooring_stiffness=SPRINGS))


def _energy(system: VesselSystem, ds) -> np.ndarray:
    """E(t) [J]: kinetic (M + A_inf), hydrostatic and spring energy."""
    y = np.stack([ds[n].values for n in system.state_names[:12]], axis=1)
    pos, nu = y[:, :6], y[:, 6:]
    eta = pos * np.array([0, 0, 1, 1, 1, 0])
    m = system.case.body.rigid_mass() + system.case.body.added_mass_inf()
    c = system.case.body.hydrostatics
    return 0.5 * (np.einsum("ti,ij,tj->t", nu, m, nu) + np.einsum("ti,ij,tj->t", eta, c, eta)
                  + np.einsum("ti,ij,tj->t", pos, SPRINGS, pos))


def test_an_undamped_body_conserves_its_energy(undamped):
    # 1200 s (30 surge/yaw periods, 60 heave periods) from 5 m, -3 m, 1 m, 2, 3 and
    # 20 deg. Measured drift of E: 9.0e-4 (h = 1 s), 2.84e-5 (0.5 s), 8.9e-7 (0.25 s),
    # orders 4.98 and 5.00 (RK4's h^5 on an oscillator). Bounds: 6e-5 at 0.5 s, 2e-6 at
    # 0.25 s, order 4.5 to 5.5.
    init = InitialCondition(from_equilibrium=1, dx_m=5.0, dy_m=-3.0, dz_m=1.0,
                            droll_rad=np.radians(2.0), dpitch_rad=np.radians(3.0),
                            dpsi_rad=np.radians(20.0))
    drift = []
    for h in (0.5, 0.25):
        settings = dataclasses.replace(undamped.case.simulation, time_step_s=h)
        system = VesselSystem(dataclasses.replace(undamped.case, simulation=settings))
        ds = simulate(system, t_end_s=1200.0, output_step_s=1.0, initial=init)
        e = _energy(system, ds)
        assert np.ptp(ds.psi.values) > np.radians(30.0)  # the heading really turns
        drift.append(np.max(np.abs(e - e[0])) / e[0])
    assert drift[0] < 6e-5 and drift[1] < 2e-6, drift
    assert 4.5 < np.log2(drift[0] / drift[1]) < 5.5, drift


@pytest.fixture(scope="module")
def sphere():
    return api.load("oes-sphere-decay").case


def _z_at(case, radiation: str, method: str, h: float, t_end: float = 10.0) -> float:
    """Heave [m] at ``t_end`` of the decay from 1 m, one sweep of equal steps ``h``."""
    system = VesselSystem(dataclasses.replace(case, radiation=radiation))
    y0 = np.zeros(len(system.state_names))
    y0[2] = 1.0
    k = system.memory_kernel(0.5 * h)
    memory = None if k is None else Memory(k, h, np.arange(6, 12))
    rhs = system.rhs if memory is None else (lambda t, y, mu: system.rhs(t, y, None, mu))
    return float(integrate(rhs, (0.0, t_end), y0, method, t_eval=[t_end], step=h,
                           memory=memory).y[-1, 2])


@pytest.mark.parametrize("method", ["RK4", "ABM4"])
@pytest.mark.parametrize(("radiation", "low", "high"), [("state-space", 3.5, 4.5),
                                                        ("convolution", 1.7, 2.3)])
def test_the_integrators_converge_at_their_order(sphere, radiation, method, low, high):
    # The sphere's heave decay at t = 10 s, steps 0.05, 0.025, 0.0125 s against 1/640 s.
    # Measured orders: state space RK4 4.03, 4.02; ABM4 4.14, 4.09 (errors 3.3e-6 to
    # 1.1e-8 m); convolution RK4 2.02, 2.02; ABM4 1.97, 2.01 (errors 1.1e-4 to 6.7e-6 m):
    # the trapezoids of the velocity history are second order, and they set the order of
    # either scheme.
    ref = _z_at(sphere, radiation, method, 0.2 / 128)
    err = np.array([abs(_z_at(sphere, radiation, method, h) - ref)
                    for h in (0.05, 0.025, 0.0125)])
    orders = np.log2(err[:-1] / err[1:])
    assert np.all((orders > low) & (orders < high)), (err, orders)
