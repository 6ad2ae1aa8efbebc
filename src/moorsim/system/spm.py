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

from ..conventions import SPM_STATES, wrap_angle
from ..model.case import SPMCase
from ..physics import hawser as hawser_law
from ..physics.loads import drift_load, wind_load
from ..physics.manoeuvring import hydrodynamic_forces, mass_matrix
from ..results.names import VARIABLES
from .base import BaseSystem, Guess, Output
from .failure import broken_copy, failure_events


@dataclass(frozen=True)
class LineState:
    """Hawser geometry and load at a state: stretched length [m], tension [N], the line
    angle ``gamma`` from earth x to the line (fairlead towards terminal) [rad] and the same
    angle in body axes ``omega`` [rad]."""

    length_m: np.ndarray
    tension_N: np.ndarray
    gamma_rad: np.ndarray
    omega_rad: np.ndarray


class SPMSystem(BaseSystem):
    """A vessel on one elastic hawser to a fixed terminal: ``rhs``, ``residual``,
    ``jacobian`` with labelled states and named parameters."""

    state_names: tuple[str, ...] = SPM_STATES

    def __init__(self, case: SPMCase) -> None:
        self.case = case
        self.name = case.name
        self._fast = {}
        vessel = case.vessel
        self.length_m = vessel.length_m
        self._model = vessel.manoeuvring
        self._minv = np.linalg.inv(mass_matrix(self._model))
        self._rf = np.array([vessel.fairlead_x_m, vessel.fairlead_y_m])
        self._terminal = np.array([case.terminal.x_m, case.terminal.y_m])
        self.param_names, self.p0 = self._parameters()
        self._broken: tuple[str, ...] = ()  # ("hawser",) once it broke in a simulation
        self._hawser_on = 1.0  # 0 after the hawser broke: it carries no load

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
        ten = self._hawser_on * hawser_law.tension(self.case.hawser, length,
                                                   pv["working_length"])
        gamma = np.arctan2(np.real(dy), np.real(dx))
        return LineState(length, ten, gamma, np.angle(np.exp(1j * (gamma - np.real(y[2])))))

    def _hawser_body(self, y, pv):
        fx, fy = self.fairlead_position(y)
        dx, dy = self._terminal[0] - fx, self._terminal[1] - fy
        length = np.sqrt(dx * dx + dy * dy)
        ten = self._hawser_on * hawser_law.tension(self.case.hawser, length,
                                                   pv["working_length"])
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

    def state_scales(self, p=None) -> np.ndarray:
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


    # -- hooks of the System interface ------------------------------------------------
    def time_scale(self, p=None) -> float:
        """L / Uc [s], the time scale of the seed paper's nondimensional results."""
        return self.length_m / self.params(p)["current_speed"]

    def rest_state(self, position, p=None) -> np.ndarray:
        """State at rest over ground at ``position`` = (x, y, psi)."""
        u, v = (float(a) for a in self.rest_velocities(position[2], p))
        return np.array([position[0], position[1], position[2], u, v, 0.0])

    def equilibrium_guesses(self, p=None) -> list[Guess]:
        """The exact equilibria of the heading scan (:mod:`moorsim.system.spm_scan`),
        flagged ``rejected`` where the hawser would lead through the hull."""
        from .spm_scan import heading_roots

        out = []
        for psi in heading_roots(self, p):
            x, outward = self.state_at_heading(psi, p)
            out.append(Guess(x, rejected="" if outward else "hawser through the hull"))
        return out

    def newton_options(self, p=None) -> dict:
        """Newton polish of the scan's roots: 20 steps at most, converged at a residual
        1e-12 of its scale or steps at rounding, accepted up to 1e-6."""
        scales = self.state_scales(p)
        return {"scales": scales, "tol": 1e-13, "max_iter": 20,
                "weights": scales / self.length_m, "res_tol": 1e-12 * scales.max(),
                "accept_tol": 1e-6}

    def order_equilibria(self, states, p=None):
        """As the paper: by distance of the heading from head-to-current, + before -."""
        align = self.params(p)["current_direction"] + np.pi

        def key(x: np.ndarray) -> tuple[float, float]:
            d = float(wrap_angle(x[2] - align))
            return (round(abs(d), 9), -d)
        return sorted(states, key=key)

    def outputs(self, y, p=None) -> dict[str, Output]:
        """Hawser length, tension, angles and strain, and the seed paper's
        nondimensional values (lengths / L, tension / (rho/2 L^2 Uc^2))."""
        pv = self.params(p)
        y = np.real(np.asarray(y, float))
        line = self.line(y, p)
        big_l = self.length_m
        tscale = 0.5 * self.case.water_density_kgpm3 * big_l**2 * pv["current_speed"] ** 2
        sb = hawser_law.breaking_strength(self.case.hawser)
        util = () if sb is None else (("utilisation", line.tension_N / sb),)
        return {name: Output(values, *VARIABLES[name]) for name, values in (*util,
            ("line_length", line.length_m), ("tension", line.tension_N),
            ("line_angle", line.gamma_rad), ("line_angle_body", line.omega_rad),
            ("strain", line.length_m / pv["working_length"] - 1.0),
            ("x_L", y[0] / big_l), ("y_L", y[1] / big_l),
            ("line_length_L", line.length_m / big_l), ("tension_nd", line.tension_N / tscale))}

    def events(self, p=None, tension_limit_N: float | None = None, **options) -> list:
        """Slack hawser and (given here, in the case, or as the hawser's breaking
        strength) the tension limit [N]; the case's hawser failure still to come (a
        switch event ``break_hawser`` of :mod:`moorsim.system.failure`). None of them
        after the hawser broke."""
        if self._broken:
            return []
        fail = failure_events(self.case.failures, self._broken, self.hawser_tension,
                              self.hawser_mbl, self.without_line)
        lw = self.params(p)["working_length"]
        sim = self.case.simulation
        limit = (tension_limit_N or sim.tension_limit_N
                 or hawser_law.breaking_strength(self.case.hawser))

        def slack(t, y):
            return float(np.real(self.line(y, p).length_m)) - lw

        def tension_limit(t, y):
            return float(np.real(self.line(y, p).tension_N)) - limit

        return [slack] + ([tension_limit] if limit is not None else []) + fail

    def hawser_tension(self, name: str, y: np.ndarray) -> float:
        """Hawser tension [N] at state ``y`` (``name``: "hawser", its component name)."""
        return float(np.real(self.line(np.asarray(y, float)).tension_N))

    def hawser_mbl(self, name: str) -> float:
        """The hawser's breaking strength [N] (validated as given where a failure at
        the MBL asks for it)."""
        return float(hawser_law.breaking_strength(self.case.hawser))

    def without_line(self, name: str) -> SPMSystem:
        """This system after the hawser broke: no hawser load (its tension 0 in the
        outputs); the vessel drifts off in the current, wind and drift."""
        new = broken_copy(self, name)
        new._hawser_on = 0.0
        return new

    def utilisation_warnings(self, states, p=None) -> list[str]:
        """A warning for each equilibrium whose tension exceeds the breaking strength."""
        sb = hawser_law.breaking_strength(self.case.hawser)
        out = []
        for k, x in enumerate(states, start=1):
            ten = float(np.real(self.line(x, p).tension_N))
            if sb is not None and ten > sb:
                out.append(f"equilibrium {k}: hawser tension {ten:.4g} N exceeds the breaking "
                           f"strength {sb:.4g} N (utilisation {ten / sb:.2f})")
        return out

    def result_attrs(self, p=None) -> dict:
        """Scales of the nondimensional results."""
        pv = self.params(p)
        return {"length_m": self.length_m, "current_speed_mps": pv["current_speed"],
                "time_scale_s": self.time_scale(p)}



@lru_cache(maxsize=32)
def _propeller_only(model):
    """The manoeuvring model with its hull terms removed (propeller terms kept)."""
    empty = type(model.X)()
    return dataclasses.replace(model, X=empty, Y=empty, N=empty)


def assemble(case: SPMCase) -> SPMSystem:
    """Assemble a frozen case into its dynamical system."""
    return SPMSystem(case)
