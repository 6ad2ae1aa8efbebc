"""A vessel on catenary lines (spread mooring, locked or free turret) as a System.

State ``(x, y, psi[, theta], u, v, r[, r_T])``: CG position [m] and heading [rad] in earth
axes, with a free turret its angle theta [rad] (earth); velocities relative to the water
in body axes [m/s], yaw rate [rad/s], with a free turret its yaw rate r_T [rad/s]. For a
uniform steady current the rigid-body equations hold in relative velocities (see
:mod:`moorsim.system.spm`):

    M [du, dv, dr] = [X + m v r, Y - m u r, N + tau (r_T - r)] + lines + steady + wind
    I_T dr_T = M_lines about the turret axis - tau (r_T - r)           (free turret)

``M`` is the hull's rigid-body plus added mass (:class:`moorsim.model.hull.HullInertia`),
(X, Y, N) the hull load model on the relative velocity (a large-drift current model, or
linear damping), ``tau`` the bearing damping (Garza-Rios & Bernitsas 1997, eq. 11). The
line loads and their analytic Jacobian come from the compiled line engine
(:func:`moorsim.lines.system.line_loads`); quasi-static line drag (optional) from
:mod:`moorsim.lines.drag`. Only the rigid-body Coriolis terms are added here; added-mass
Coriolis (Munk) terms belong to the hull load model.

Parameters: current_speed [m/s], current_direction [rad, towards], turret_x [m ahead of
the CG] (turret moorings), wind_speed [m/s], wind_direction [rad, towards], steady_fx,
steady_fy [N, earth] and steady_mz [N m] (the case's summed steady load); with a sea
state (``case.wave_drift``) wave_hs [m] and wave_direction [rad, towards]: its mean wave
drift ``Hs^2 F(beta - psi)`` and wave drift damping ``-Hs^2 B(beta - psi) (u, v)``
(:mod:`moorsim.physics.slow_drift`) join the hull loads (Hs 0: none, the calm-water
system exactly).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..errors import CaseError
from ..lines.system import line_loads, line_totals
from ..model.moored import MooredCase
from ..numerics.jacobian import central_jacobian
from ..physics.slow_drift import fourier_eval
from .base import BaseSystem, Guess, Output
from .failure import broken_copy, failure_events, over_all


class MooredSystem(BaseSystem):
    """``rhs``/``residual``/``jacobian`` of a vessel on catenary lines."""

    def __init__(self, case: MooredCase) -> None:
        self.case = case
        self.name = case.name
        ms = case.mooring
        self._free = ms.turret is not None and not ms.turret.locked
        self._npos = 4 if self._free else 3
        self.state_names = (("x", "y", "psi", "theta", "u", "v", "r", "r_T") if self._free
                            else ("x", "y", "psi", "u", "v", "r"))
        names = ["current_speed", "current_direction"]
        values = [case.current_speed_mps, case.current_direction_rad]
        if ms.turret is not None:
            names.append("turret_x")
            values.append(ms.turret.position[0])
        names += ["wind_speed", "wind_direction", "steady_fx", "steady_fy", "steady_mz"]
        values += [case.wind_speed_mps, case.wind_direction_rad, *case.steady_load]
        if case.wave_drift is not None:
            names += ["wave_hs", "wave_direction"]
            values += [case.wave_drift.hs_m, case.wave_drift.direction_rad]
        self.param_names, self.p0 = tuple(names), np.array(values, float)
        self.length_m = case.length_m
        self._fast = {}
        self._lines_all = tuple(str(n) for n in ms.arrays()["names"])
        self._mbl_all = ms.arrays()["mbl"].copy()  # [N], in _lines_all order
        self._broken: tuple[str, ...] = ()  # lines broken in a simulation (failures)
        if case.hull is not None:
            self._m = case.hull.mass_kg
            self._minv = np.linalg.inv(case.hull.mass())
        if self._free and ms.turret.inertia_kgm2 is None and case.hull is not None:
            raise CaseError(f"case {case.name!r}: a free turret needs turret.inertia_kgm2 "
                            "(and damping_Nmsprad) for dynamics")

    # -- loads --------------------------------------------------------------------------
    def _lines(self, y, pv):
        ms = self.case.mooring
        tpos = None if ms.turret is None else (pv["turret_x"], ms.turret.position[1])
        return line_loads(ms, np.real(y[:self._npos]), turret_position=tpos)

    def _totals(self, y, pv) -> tuple[np.ndarray, np.ndarray]:
        ms = self.case.mooring
        tpos = None if ms.turret is None else (pv["turret_x"], ms.turret.position[1])
        return line_totals(ms, np.real(y[:self._npos]), turret_position=tpos)

    def mooring_loads(self, y, p=None):
        """The lines' loads (:class:`moorsim.lines.system.LineLoads`) at state ``y``."""
        return self._lines(np.asarray(y, float), self.params(p))

    def line_statics(self, p=None):
        """The lines' own statics, without the hull: ``(mooring, steady load (Fx, Fy [N],
        Mz [N m], earth))`` (:func:`moorsim.analysis.statics.static_equilibrium`; a case
        without a hull block has these statics and no dynamics)."""
        pv = self.params(p)
        return self.case.mooring, (pv["steady_fx"], pv["steady_fy"], pv["steady_mz"])

    def _require_hull(self) -> None:
        if self.case.hull is None:
            raise CaseError(f"case {self.case.name!r}: dynamics (stability, simulate, "
                            "continue) need a 'hull' block (mass_kg, yaw_inertia_kgm2, "
                            "added masses, damping)")

    # -- the one signature --------------------------------------------------------------
    def rhs(self, t, y, p=None):
        """Time derivative of the state (the shape of ``y``); autonomous."""
        self._require_hull()
        pv = self.params(p)
        y = np.asarray(y)
        if self.case.line_drag:
            loads = self._lines(y, pv)
            return self._core(y, pv, loads.total, self._drag(loads, np.real(y), pv))
        return self._core(y, pv, self._totals(y, pv)[0], np.zeros(4))

    def _core(self, y, pv, lines, extra):
        """Right-hand side from line loads ``lines`` = (Fx, Fy earth, Mz about the CG[, M
        about the turret axis]) and ``extra`` (body X, Y, N and turret moment of line
        drag); complex-step safe in ``y`` and ``lines``."""
        n = self._npos
        psi = y[2]
        u, v, r = y[n], y[n + 1], y[n + 2]
        c, s = np.cos(psi), np.sin(psi)
        rel = pv["current_direction"] - psi
        cu, cv = pv["current_speed"] * np.cos(rel), pv["current_speed"] * np.sin(rel)
        model = self.case.hull_loads
        fx, fy, mz = model.loads(-u, -v, r) if model is not None else (0.0, 0.0, 0.0)
        ex, ey = lines[0] + pv["steady_fx"], lines[1] + pv["steady_fy"]
        bx, by = c * ex + s * ey + extra[0], -s * ex + c * ey + extra[1]
        if self.case.wind_model is not None and pv["wind_speed"] != 0.0:
            wx, wy, wn = self.case.wind_model.loads(pv["wind_speed"], pv["wind_direction"],
                                                    psi)
            fx, fy, mz = fx + wx, fy + wy, mz + wn
        if self.case.wave_drift is not None and pv["wave_hs"] != 0.0:
            dx, dy, dn = self._wave_drift(psi, u, v, pv)
            fx, fy, mz = fx + dx, fy + dy, mz + dn
        moment = mz + lines[2] + extra[2] + pv["steady_mz"]
        rates = [r]
        if self._free:
            turret = self.case.mooring.turret
            tau = turret.damping_Nmsprad * (y[7] - r)
            moment = moment + tau
            rates = [r, y[7]]
        force = np.stack(np.broadcast_arrays(fx + bx + self._m * v * r,
                                             fy + by - self._m * u * r, moment))
        acc = self._minv @ force
        out = [c * (u + cu) - s * (v + cv), s * (u + cu) + c * (v + cv), *rates,
               acc[0], acc[1], acc[2]]
        if self._free:
            out.append((lines[3] + extra[3] - tau) / turret.inertia_kgm2)
        return np.stack(np.broadcast_arrays(*out))

    def _wave_drift(self, psi, u, v, pv):
        """Mean wave drift (body X, Y [N], N [N m]) at heading ``psi`` and the wave drift
        damping on the velocities ``u, v`` relative to the water [m/s]; complex-step safe."""
        wd = self.case.wave_drift
        rel = pv["wave_direction"] - psi
        hs2 = pv["wave_hs"] ** 2
        f = hs2 * fourier_eval(wd.force, rel)
        if wd.damping is not None:
            b = hs2 * fourier_eval(wd.damping, rel)
            f = f - b[:, 0] * u - b[:, 1] * v
        return f[0], f[1], f[2]

    def _drag(self, loads, y, pv) -> np.ndarray:
        """Line drag: body force and moment on the hull [N, N m] and (free turret) the
        moment about the turret axis [N m]."""
        from ..lines.drag import system_drag, turret_drag

        n = self._npos
        psi = y[2]
        c, s = np.cos(psi), np.sin(psi)
        u, v, r = y[n], y[n + 1], y[n + 2]
        if self._free:
            return np.asarray(turret_drag(self.case.mooring, loads, y[:4], (u, v, r, y[7]),
                                          pv["turret_x"]))
        ground = (c * u - s * v, s * u + c * v, r)  # through the water, earth axes
        f = system_drag(self.case.mooring, loads, y[:3], ground)
        return np.array([c * f[0] + s * f[1], -s * f[0] + c * f[1], f[2], 0.0])

    def state_scales(self, p=None) -> np.ndarray:
        """(L, L, 1[, 1], U, U, U/L[, U/L]) with U the current speed (at least 0.1 m/s)."""
        big_l = self.length_m
        uc = max(float(self.params(p)["current_speed"]), 0.1 if self._uncurrented() else 1e-3)
        pos = [big_l, big_l, 1.0] + ([1.0] if self._free else [])
        vel = [uc, uc, uc / big_l] + ([uc / big_l] if self._free else [])
        return np.array(pos + vel)

    def _uncurrented(self) -> bool:
        return self.case.current_speed_mps == 0.0

    def jacobian(self, x, p=None, method: str = "exact") -> np.ndarray:
        """Exact to rounding: complex step through the hull, current and wind terms and
        the line engine's analytic Jacobian (chain rule); central differences with line
        drag on, or when asked (``method='central'``)."""
        x = np.asarray(x, float)
        if self.case.line_drag or method == "central":
            return self._central(x, p)
        self._require_hull()
        pv = self.params(p)
        key = (x.tobytes(), tuple(pv.values()))
        memo = self.__dict__.setdefault("_jacobians", {})
        if key not in memo:  # equilibria, their stability and region ask at one x
            if len(memo) >= 8:
                memo.pop(next(iter(memo)))
            memo[key] = self._exact_jacobian(x, pv)
        return memo[key].copy()

    def _exact_jacobian(self, x: np.ndarray, pv: dict[str, float]) -> np.ndarray:
        """The exact Jacobian at ``x`` with parameter values ``pv``."""
        p = np.array(list(pv.values()))
        total, dtotal = self._totals(x, pv)
        n, k = x.size, self._npos
        h = 1e-30  # one batched complex-step call: n state columns, then k line loads
        steps = np.concatenate([h * self.state_scales(p), np.full(k, h)])
        ys = np.repeat(x[:, None], n + k, axis=1).astype(complex)
        ls = np.repeat(np.asarray(total, float)[:, None], n + k, axis=1).astype(complex)
        ys[np.arange(n), np.arange(n)] += 1j * steps[:n]
        ls[np.arange(k), n + np.arange(k)] += 1j * h
        cols = np.imag(self._core(ys, pv, ls, np.zeros((4, 1)))) / steps[None, :]
        jac = cols[:, :n]
        jac[:, :k] += cols[:, n:] @ dtotal
        return jac

    def _central(self, x: np.ndarray, p=None) -> np.ndarray:
        """Central differences of the right-hand side, one state at a time (the line
        engine takes one state per call)."""
        return central_jacobian(lambda z: self.rhs(0, z, p), x, 1e-7 * self.state_scales(p))

    # -- hooks --------------------------------------------------------------------------
    def time_scale(self, p=None) -> float:
        """L / Uc with a current, else 1 s."""
        uc = float(self.params(p)["current_speed"])
        return self.length_m / uc if uc > 0 else 1.0

    def output_step(self, p=None) -> float:
        """1/20 of L/Uc in current, else 1 s."""
        return self.time_scale(p) / 20.0 if not self._uncurrented() else 1.0

    def integrator(self) -> str:
        """LSODA with a free turret (its bearing mode is fast and damped), else DOP853."""
        return "LSODA" if self._free else "DOP853"

    def rest_state(self, position, p=None) -> np.ndarray:
        """State at rest over ground at ``position`` = (x, y, psi[, theta])."""
        pv = self.params(p)
        y = np.zeros(len(self.state_names))
        y[:len(position)] = position
        rel = pv["current_direction"] - y[2]
        k = self._npos
        y[k], y[k + 1] = -pv["current_speed"] * np.cos(rel), -pv["current_speed"] * np.sin(rel)
        return y

    def newton_options(self, p=None) -> dict:
        """Minimum-norm Newton steps (a symmetric branch stays symmetric), scaled step
        below 1e-10; with no current a line search (a slack line makes J singular)."""
        opts = {"scales": self.state_scales(p), "tol": 1e-10, "max_iter": 60,
                "minimum_norm": True}
        if self._uncurrented():
            opts.update(line_search=True, minimum_norm=False, max_iter=100)
        return opts

    def equilibrium_guesses(self, p=None) -> list[Guess]:
        """With a current and a free turret: A, heading into the current, then, where A
        is statically unstable (an unstable real eigenvalue: the pitchfork), starts for
        B and B' from A turned by +-0.3 rad (optional). A pair beside a statically stable
        A (a subcritical pitchfork) is not searched, as in Garza-Rios & Bernitsas (1997).
        Otherwise the statics start: the origin, the hull of a turret vessel turned
        into the steady load (the free turret itself as laid out, theta = 0)."""
        from ..numerics.newton import newton
        from .regions import unstable_counts

        pv = self.params(p)
        heading = pv["current_direction"] - np.pi
        if not self._free or self._uncurrented():
            return [Guess(self.rest_state(self._statics_start(pv), p))]
        a = newton(lambda z: self.residual(z, p), lambda z: self.jacobian(z, p),
                   self.rest_state([0.0, 0.0, heading, 0.0], p),
                   what="turret equilibrium A", **self.newton_options(p)).x
        guesses = [Guess(a, label="A", converged=True)]
        if unstable_counts(self, a, p)[0]:
            guesses += [Guess(self.rest_state([a[0], a[1], a[2] + d, a[3]], p),
                              required=False, label=f"A turned by {d:+g} rad")
                        for d in (0.3, -0.3)]
        return guesses

    def _statics_start(self, pv) -> np.ndarray:
        q = np.zeros(self._npos)
        ext = np.array([pv["steady_fx"], pv["steady_fy"]])
        turret = self.case.mooring.turret
        if turret is not None and np.hypot(*ext) > 0:
            q[2] = np.arctan2(-ext[1], -ext[0]) - np.arctan2(turret.position[1],
                                                            turret.position[0])
        return q  # a free turret starts as laid out (theta = 0): its lines' neutral angle

    def equilibrium_labels(self, states, p=None) -> list[str]:
        """A, B, B' for a turret in current (the aligned one first), else numbers."""
        if self._free and not self._uncurrented():
            return ["A", "B", "B'"][:len(states)]
        return super().equilibrium_labels(states, p)

    def region(self, states, p=None) -> str:
        """Region I-V of Garza-Rios & Bernitsas (1997) for a turret in current."""
        if not (self._free and not self._uncurrented()) or not states:
            return ""
        from .regions import classify_equilibria

        return classify_equilibria(self, states, p)[0]

    def outputs(self, y, p=None) -> dict[str, Output]:
        """Fairlead tension of every line [N] (dim ``line``; 0 for a broken line), its
        utilisation (tension / MBL), the largest of each, and the positions over the
        hull length."""
        y = np.real(np.asarray(y, float))
        flat = y.reshape(y.shape[0], -1)
        pv = self.params(p)
        ten = np.array([self._lines(flat[:, k], pv).catenary.fairlead_tension
                        for k in range(flat.shape[1])]).T
        ten = over_all(self._lines_all, self.case.mooring.arrays()["names"],
                       ten.reshape((ten.shape[0],) + y.shape[1:]))
        util = ten / self._mbl_all.reshape((-1,) + (1,) * (ten.ndim - 1))
        return {"fairlead_tension": Output(ten, "N", "fairlead tension of each line", "line"),
                "line_utilisation": Output(util, "1", "fairlead tension / MBL of each "
                                                      "line", "line"),
                "tension": Output(ten.max(axis=0), "N", "largest fairlead tension"),
                "utilisation": Output(util.max(axis=0), "1",
                                      "largest fairlead tension / MBL"),
                "x_L": Output(y[0] / self.length_m, "1", "x over the length scale"),
                "y_L": Output(y[1] / self.length_m, "1", "y over the length scale")}

    def output_coords(self) -> dict[str, list[str]]:
        """The lines' names (the ``line`` dimension of the tensions; broken ones too)."""
        return {"line": list(self._lines_all)}

    # -- line failures ------------------------------------------------------------------
    def events(self, p=None, **options) -> list:
        """The case's line failures still to come (switch events of
        :mod:`moorsim.system.failure`: ``break_<line>``)."""
        return failure_events(self.case.failures, self._broken, self.line_tension,
                              self.line_mbl, self.without_line)

    def line_tension(self, name: str, y: np.ndarray) -> float:
        """Fairlead tension [N] of the intact line ``name`` at state ``y``."""
        k = [str(n) for n in self.case.mooring.arrays()["names"]].index(name)
        loads = self._lines(np.asarray(y, float), self.params())
        return float(loads.catenary.fairlead_tension[k])

    def line_mbl(self, name: str) -> float:
        """Minimum breaking load [N] of line ``name``."""
        return float(self._mbl_all[self._lines_all.index(name)])

    def without_line(self, name: str) -> MooredSystem:
        """This system after line ``name`` broke: its mooring without the line, outputs
        still over every line (the broken one's tension 0)."""
        new = broken_copy(self, name)
        new.case = dataclasses.replace(self.case, mooring=self.case.mooring.without([name]))
        return new

    def result_attrs(self, p=None) -> dict:
        """Scales of the nondimensional results."""
        pv = self.params(p)
        return {"length_m": self.length_m, "current_speed_mps": pv["current_speed"],
                "time_scale_s": self.time_scale(p)}

    def with_line_drag(self) -> MooredSystem:
        """The same system with quasi-static line drag on."""
        new = MooredSystem(dataclasses.replace(self.case, line_drag=True))
        new.rebuilder, new._fast = self.rebuilder, dict(self._fast)
        return new._set_fast(self._fast) if self._fast else new
