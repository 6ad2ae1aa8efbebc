"""Assembly of a single point mooring case into a dynamical system.

State ``y = (x, y, psi, u, v, r)``: CG position in earth axes [m], heading [rad],
velocities relative to the water in body axes [m/s] and yaw rate [rad/s]. For a uniform
steady current the rigid-body equations hold unchanged in relative velocities, because
the current's body-axis components rotate exactly as the rigid-body Coriolis terms need:

    (m - X_udot) du/dt                 = X + m v r + F_x
    (m - Y_vdot) dv/dt - Y_rdot dr/dt  = Y - m u r + F_y
    -N_vdot dv/dt + (Izz - N_rdot) dr/dt = N + M_z
    dx/dt = u cos psi - v sin psi + Uc cos beta
    dy/dt = u sin psi + v cos psi + Uc sin beta
    dpsi/dt = r

with ``F``, ``M`` from the hawser, wind and drift. Every function broadcasts over trailing
axes of ``y`` and accepts complex input (complex-step Jacobians, vectorised scans).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ..conventions import SPM_STATES
from ..errors import CaseError
from ..model.case import SPMCase
from ..physics import hawser as hawser_law
from ..physics.loads import drift_load, wind_load
from ..physics.manoeuvring import hydrodynamic_forces, mass_matrix
from .jacobian import complex_step_jacobian, finite_difference_jacobian


@dataclass(frozen=True)
class LineState:
    """Hawser geometry and load at a state: stretched length [m], tension [N], the line
    angle ``gamma`` from earth x to the line (fairlead towards terminal) [rad] and the same
    angle in body axes ``omega`` [rad]."""

    length_m: np.ndarray
    tension_N: np.ndarray
    gamma_rad: np.ndarray
    omega_rad: np.ndarray


class SPMSystem:
    """A vessel on one elastic hawser to a fixed terminal: ``rhs``, ``residual``,
    ``jacobian`` with labelled states and named parameters."""

    state_names: tuple[str, ...] = SPM_STATES

    def __init__(self, case: SPMCase) -> None:
        self.case = case
        vessel = case.vessel
        self.length_m = vessel.length_m
        self._model = vessel.manoeuvring
        self._minv = np.linalg.inv(mass_matrix(self._model))
        self._rf = np.array([vessel.fairlead_x_m, vessel.fairlead_y_m])
        self._terminal = np.array([case.terminal.x_m, case.terminal.y_m])
        self.param_names, self.p0 = self._parameters()

    # -- parameters -------------------------------------------------------------------
    def _parameters(self) -> tuple[tuple[str, ...], np.ndarray]:
        c = self.case
        names = ["current_speed", "current_direction", "working_length", "rudder",
                 "propeller_scale"]
        values = [c.current.speed_mps, c.current.direction_rad, c.hawser.working_length_m,
                  c.vessel.rudder_rad, 1.0]
        if c.wind is not None:
            names += ["wind_speed", "wind_direction"]
            values += [c.wind.speed_mps, c.wind.direction_rad]
        if c.drift is not None:
            names += ["drift_force", "drift_direction"]
            values += [c.drift.force_N, c.drift.direction_rad]
        return tuple(names), np.array(values, dtype=float)

    def params(self, p=None) -> dict[str, float]:
        """Parameter values by name: defaults from the case, updated by ``p`` (a mapping of
        names to values, or an array in the order of ``param_names``)."""
        values = dict(zip(self.param_names, self.p0, strict=True))
        if p is None:
            return values
        if isinstance(p, dict):
            unknown = set(p) - set(values)
            if unknown:
                raise CaseError(f"unknown system parameter(s) {sorted(unknown)}; "
                                f"allowed: {', '.join(self.param_names)}")
            values.update(p)
            return values
        return dict(zip(self.param_names, np.asarray(p), strict=True))

    # -- kinematics and loads ---------------------------------------------------------
    def current_body(self, psi, pv: dict[str, float]):
        """Current velocity components in body axes [m/s]."""
        rel = pv["current_direction"] - psi
        return pv["current_speed"] * np.cos(rel), pv["current_speed"] * np.sin(rel)

    def rest_velocities(self, psi, p=None):
        """Relative velocities (u, v) [m/s] of a vessel at rest over ground at heading psi."""
        cu, cv = self.current_body(psi, self.params(p))
        return -cu, -cv

    def fairlead_position(self, y):
        """Earth position of the fairlead [m] at state ``y``."""
        c, s = np.cos(y[2]), np.sin(y[2])
        xf, yf = self._rf
        return y[0] + c * xf - s * yf, y[1] + s * xf + c * yf

    def line(self, y, p=None) -> LineState:
        """Hawser length, tension and angles at state ``y``."""
        pv = self.params(p)
        fx, fy = self.fairlead_position(y)
        dx, dy = self._terminal[0] - fx, self._terminal[1] - fy
        length = np.sqrt(dx * dx + dy * dy)
        ten = hawser_law.tension(self.case.hawser, length, pv["working_length"])
        gamma = np.arctan2(np.real(dy), np.real(dx))
        return LineState(length, ten, gamma, np.angle(np.exp(1j * (gamma - np.real(y[2])))))

    def _hawser_body(self, y, pv):
        fx, fy = self.fairlead_position(y)
        dx, dy = self._terminal[0] - fx, self._terminal[1] - fy
        length = np.sqrt(dx * dx + dy * dy)
        ten = hawser_law.tension(self.case.hawser, length, pv["working_length"])
        ex, ey = ten * dx / length, ten * dy / length
        c, s = np.cos(y[2]), np.sin(y[2])
        bx, by = c * ex + s * ey, -s * ex + c * ey
        return bx, by, self._rf[0] * by - self._rf[1] * bx

    def external_loads(self, psi, u, v, r, pv, ground_u=0.0, ground_v=0.0):
        """Hydrodynamic (with propeller), wind and drift loads in body axes [N, N, N m]."""
        fx, fy, mz = hydrodynamic_forces(self._model, u, v, r, pv["rudder"], propeller=False)
        if pv["propeller_scale"] != 0.0:
            px, py, pz = hydrodynamic_forces(_propeller_only(self._model), u, v, r,
                                             pv["rudder"], propeller=True)
            k = pv["propeller_scale"]
            fx, fy, mz = fx + k * px, fy + k * py, mz + k * pz
        if self.case.wind is not None:
            wind = dataclasses.replace(self.case.wind, speed_mps=pv["wind_speed"],
                                       direction_rad=pv["wind_direction"])
            wx, wy, wz = wind_load(wind, self.length_m, psi, ground_u, ground_v)
            fx, fy, mz = fx + wx, fy + wy, mz + wz
        if self.case.drift is not None:
            drift = dataclasses.replace(self.case.drift, force_N=pv["drift_force"],
                                        direction_rad=pv["drift_direction"])
            dx, dy, dz = drift_load(drift, psi)
            fx, fy, mz = fx + dx, fy + dy, mz + dz
        return fx, fy, mz

    # -- the one signature ------------------------------------------------------------
    def rhs(self, t, y, p=None):
        """Time derivative of the state (shape of ``y``); ``t`` [s] is unused (autonomous)."""
        pv = self.params(p)
        y = np.asarray(y)
        _, _, psi, u, v, r = y
        cu, cv = self.current_body(psi, pv)
        fx, fy, mz = self.external_loads(psi, u, v, r, pv, u + cu, v + cv)
        hx, hy, hz = self._hawser_body(y, pv)
        m = self._model.mass_kg
        force = np.stack([fx + hx + m * v * r, fy + hy - m * u * r, mz + hz])
        acc = np.tensordot(self._minv, force, axes=1)
        c, s = np.cos(psi), np.sin(psi)
        beta = pv["current_direction"]
        xdot = c * u - s * v + pv["current_speed"] * np.cos(beta)
        ydot = s * u + c * v + pv["current_speed"] * np.sin(beta)
        return np.stack([xdot, ydot, r + 0.0 * xdot, acc[0], acc[1], acc[2]])

    def residual(self, x, p=None):
        """Equilibrium residual: the state derivative, zero at an equilibrium."""
        return self.rhs(0.0, x, p)

    def jacobian(self, x, p=None, method: str = "complex-step") -> np.ndarray:
        """6x6 Jacobian d rhs / d y at ``x`` [1/s and mixed units].

        ``method``: ``complex-step`` (exact to rounding) or ``central`` differences.
        """
        def f(z):
            return self.rhs(0.0, z, p)

        if method == "complex-step":
            return complex_step_jacobian(f, np.asarray(x, dtype=float))
        if method == "central":
            return finite_difference_jacobian(f, np.asarray(x, dtype=float), self.state_scales())
        raise CaseError(f"jacobian method {method!r} unknown; allowed: complex-step, central")

    def state_scales(self) -> np.ndarray:
        """Characteristic magnitude of each state (L, L, 1, Uc, Uc, Uc/L)."""
        big_l = self.length_m
        uc = max(float(self.p0[0]), 1e-3)
        return np.array([big_l, big_l, 1.0, uc, uc, uc / big_l])

    # -- equilibria by heading --------------------------------------------------------
    def heading_loads(self, psi, p=None):
        """Loads on a vessel at rest over ground at heading ``psi`` (array): X, Y, N."""
        pv = self.params(p)
        u, v = self.rest_velocities(psi, p)
        return self.external_loads(psi, u, v, 0.0 * psi, pv)

    def heading_residual(self, psi, p=None):
        """Moment balance about the fairlead of a vessel at rest, ``N - x_f Y + y_f X``
        [N m]: zero exactly at the headings of the equilibria (generalises eq. 39)."""
        fx, fy, mz = self.heading_loads(psi, p)
        return mz - self._rf[0] * fy + self._rf[1] * fx

    def state_at_heading(self, psi: float, p=None) -> tuple[np.ndarray, bool]:
        """The equilibrium state whose heading is ``psi``, and whether the hawser leads
        away from the hull there (``False``: it would pass through the vessel)."""
        pv = self.params(p)
        fx, fy, _ = (float(np.real(a)) for a in self.heading_loads(np.array(psi), p))
        ten = float(np.hypot(fx, fy))
        dbx, dby = -fx / ten, -fy / ten
        outward = bool(dbx * self._rf[0] + dby * self._rf[1] >= 0.0)
        eps = float(hawser_law.strain_at_tension(self.case.hawser, ten))
        length = pv["working_length"] * (1.0 + eps)
        c, s = np.cos(psi), np.sin(psi)
        dex, dey = c * dbx - s * dby, s * dbx + c * dby
        fair = self._terminal - length * np.array([dex, dey])
        cg = fair - np.array([c * self._rf[0] - s * self._rf[1], s * self._rf[0] + c * self._rf[1]])
        u, v = self.rest_velocities(psi, p)
        return np.array([cg[0], cg[1], psi, float(u), float(v), 0.0]), outward


@lru_cache(maxsize=32)
def _propeller_only(model):
    """The manoeuvring model with its hull terms removed (propeller terms kept)."""
    empty = type(model.X)()
    return dataclasses.replace(model, X=empty, Y=empty, N=empty)


def assemble(case: SPMCase) -> SPMSystem:
    """Assemble a frozen case into its dynamical system."""
    return SPMSystem(case)
