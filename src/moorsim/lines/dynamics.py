"""Slow horizontal motions of a moored vessel (surge, sway, yaw) in the time domain.

    M_e(psi) qdd = F_lines(q) + F_drag(q, qd) [optional] - R B R^T qd + F_steady

with the rigid-body plus added mass ``diag(m + a11, m + a22, Izz + a66)`` and the linear
hull damping ``diag(b11, b22, b66)`` given in body axes and rotated to earth axes, the
line loads of :func:`moorsim.lines.system.line_loads` and, when switched on, the line drag
of :func:`moorsim.lines.drag.system_drag` (current taken as still water). Spread moorings
and locked turrets; a free turret's own dynamics are not modelled here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from ..errors import SimulationError, Unsupported
from .drag import system_drag
from .system import MooringSystem, line_loads


@dataclass(frozen=True)
class HullInertia:
    """Mass [kg], yaw inertia [kg m^2], added masses and linear damping in body axes."""

    mass_kg: float
    yaw_inertia_kgm2: float
    added_mass_surge_kg: float = 0.0
    added_mass_sway_kg: float = 0.0
    added_inertia_yaw_kgm2: float = 0.0
    damping_surge_Nspm: float = 0.0
    damping_sway_Nspm: float = 0.0
    damping_yaw_Nmsprad: float = 0.0

    def mass(self) -> np.ndarray:
        return np.diag([self.mass_kg + self.added_mass_surge_kg,
                        self.mass_kg + self.added_mass_sway_kg,
                        self.yaw_inertia_kgm2 + self.added_inertia_yaw_kgm2])

    def damping(self) -> np.ndarray:
        return np.diag([self.damping_surge_Nspm, self.damping_sway_Nspm,
                        self.damping_yaw_Nmsprad])


def _rot3(psi: float) -> np.ndarray:
    c, s = np.cos(psi), np.sin(psi)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def moored_rhs(ms: MooringSystem, hull: HullInertia, load, drag: bool):
    """Right-hand side f(t, y) with y = (x, y, psi, dx/dt, dy/dt, dpsi/dt), earth axes."""
    if ms.turret is not None and not ms.turret.locked:
        raise Unsupported("time simulation of a free turret needs the turret's own dynamics "
                          "(inertia, bearing friction); lock the turret for now")
    m_b, b_b = hull.mass(), hull.damping()
    steady = np.asarray(load, float)

    def rhs(t, y):
        q, qd = y[:3], y[3:]
        rot = _rot3(q[2])
        loads = line_loads(ms, q)
        force = loads.total + steady - rot @ b_b @ rot.T @ qd
        if drag:
            force = force + system_drag(ms, loads, q, qd)
        acc = np.linalg.solve(rot @ m_b @ rot.T, force)
        return np.concatenate([qd, acc])

    return rhs


def simulate_moored(ms: MooringSystem, hull: HullInertia, load, y0, t_end: float,
                    dt: float, drag: bool = False, rtol: float = 1e-8):
    """Integrate from ``y0`` to ``t_end`` [s]; returns (times, states (n, 6))."""
    grid = np.arange(0.0, t_end + 0.5 * dt, dt)
    grid = grid[grid <= t_end]
    scale = np.array([1.0, 1.0, 0.01, 0.1, 0.1, 0.001])
    sol = solve_ivp(moored_rhs(ms, hull, load, drag), (0.0, grid[-1]), np.asarray(y0, float),
                    method="DOP853", t_eval=grid, rtol=rtol, atol=rtol * scale)
    if sol.status != 0 or not np.all(np.isfinite(sol.y)):
        raise SimulationError(f"moored-vessel integration failed at t = {sol.t[-1]:.6g} s: "
                              f"{sol.message}")
    return sol.t, sol.y.T
