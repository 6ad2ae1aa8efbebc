"""Dynamic mooring lines: a vessel's catenary and jetty lines in MoorDyn, coupled to
the moorsim vessel once per outer time step (``mooring.line_dynamics: moordyn``).

MoorDyn (its own Python package, ``moordyn``; imported here only) holds the lines'
state, so it cannot sit inside a right-hand side evaluated at RK4 stages. The coupling
is explicit and staggered, one MoorDyn advance per outer step ``h``:

1. the vessel (every load but the lines, fenders included) takes one RK4 step from
   ``(t_k, y_k)`` with the lines' load held constant over the step at
   ``F_k + (F_k - F_{k-1}) / 2`` (their load extrapolated linearly to the step's
   midpoint; ``F_0`` on the first step), ``F_k`` [N, N m, earth axes, about the
   reference point] the load MoorDyn gave at ``t_k``;
2. MoorDyn advances from ``t_k`` to ``t_k + h`` (its own sub-steps ``dtM``) with each
   coupled point (fairlead, chock) moving along the straight line from its position at
   ``y_k`` to its position at ``y_{k+1}`` (constant velocity, the secant), and returns
   the forces at ``t_{k+1}`` on those points, summed into ``F_{k+1}``.

The coupling is first order in ``h``: measured 1.06 on the IEA-15 semi's pitch decay
(steps 0.1, 0.05, 0.025 s, the largest surge and pitch differences over 30 s;
tests/verification/test_moordyn_agreement.py). The midpoint extrapolation is second
order for the elastic part of the force, but the fairlead moves at the secant velocity over a
step, so MoorDyn's velocity-dependent forces (internal damping, drag) lag by about half
a step; the extrapolation still cuts the error by about 20 % against the plain hold
``F_k``. The scheme is not iterated: its stability is that of the lag, fine while
``h`` is well below the periods of the line-vessel modes. The fairlead tension of each
line is the magnitude of MoorDyn's force on its coupled point at each step end; ``rhs``
and every analysis but a simulation (equilibria, stability, RAOs) keep the
quasi-static lines.
"""

from __future__ import annotations

import ctypes
import logging
import math
import os
import shutil
import tempfile
import weakref
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from ..errors import CaseError, SimulationError
from ..lines.moordyn_input import MoorDynInput
from ..physics.kinematics import rotation

LOG = logging.getLogger(__name__)
#: MoorDyn's start tensions this far (relative to the largest) from the quasi-static
#: ones are warned: measured 0.64 % on the IEA semi (pitched 5 deg), 0.09 % on the jetty
#: tanker
START_WARN = 0.05


def _moordyn():
    """The ``moordyn`` package, or a one-line CaseError naming how to install it."""
    try:
        import moordyn
    except ImportError as err:
        raise CaseError("mooring.line_dynamics: moordyn needs MoorDyn's Python package, "
                        "which is not installed; allowed: pip install 'moorsim[dynamic]' "
                        f"(moordyn==2.3.8), or line_dynamics: quasi-static ({err})") from None
    return moordyn


@contextmanager
def _quiet():
    """MoorDyn 2.3 prints its progress (``t = ...``) on the C stdout at every step,
    whatever its verbosity: the file descriptor is pointed at /dev/null meanwhile."""
    libc = ctypes.CDLL(None)
    saved, null = os.dup(1), os.open(os.devnull, os.O_WRONLY)
    libc.fflush(None)
    os.dup2(null, 1)
    try:
        yield
    finally:
        libc.fflush(None)
        os.dup2(saved, 1)
        os.close(saved)
        os.close(null)


def point_kinematics(y: np.ndarray, points: np.ndarray, current: tuple[float, float]
                     ) -> tuple[np.ndarray, np.ndarray]:
    """Earth positions and velocities (nc, 3) [m, m/s] of the body points ``points``
    (nc, 3, body axes) at state ``y``; ``current`` (speed [m/s], direction [rad]) turns
    the water-relative ``u, v`` into the motion over ground."""
    rot = rotation(float(y[3]), float(y[4]), float(y[5]))
    arm = points @ rot.T
    psi = y[5]
    c, s = np.cos(psi), np.sin(psi)
    ug = y[6] + current[0] * np.cos(current[1] - psi)
    vg = y[7] + current[0] * np.sin(current[1] - psi)
    v_ref = np.array([c * ug - s * vg, s * ug + c * vg, y[8]])
    omega = np.array([c * y[9] - s * y[10], s * y[9] + c * y[10], y[11]])
    return y[:3] + arm, v_ref + np.cross(omega, arm)


class MoorDynLines:
    """One MoorDyn model of a vessel's lines along one run: started at the run's first
    state, then advanced step by step; records the line tensions at each step end."""

    def __init__(self, spec: MoorDynInput, current: tuple[float, float],
                 reference=None) -> None:
        self.spec, self.current, self.reference = spec, current, reference
        self.start_difference = math.nan  # MoorDyn's start against the quasi-static
        self.md = None
        self.t: float | None = None
        self.y: np.ndarray | None = None
        self.times: list[float] = []
        self.tensions: list[np.ndarray] = []
        self.loads = [np.zeros(6), np.zeros(6)]  # F_{k-1}, F_k
        self._dir = tempfile.mkdtemp(prefix="moorsim-moordyn-")  # input and MoorDyn's .out
        weakref.finalize(self, shutil.rmtree, self._dir, True)

    def start(self, t0: float, y0: np.ndarray) -> None:
        """Write the input, create MoorDyn and find its initial condition (MoorDyn's
        dynamic relaxation) with the coupled points at state ``y0``."""
        moordyn = _moordyn()
        path = Path(self._dir) / "lines.txt"
        path.write_text(self.spec.text)
        x, v = point_kinematics(y0, self.spec.points, self.current)
        with _quiet():
            self.md = moordyn.Create(str(path))
            moordyn.SetVerbosity(self.md, moordyn.LEVEL_ERR)
            code = moordyn.Init(self.md, x.ravel().tolist(), (0.0 * v).ravel().tolist())
        if code != 0:
            raise SimulationError(f"MoorDyn could not find the lines' initial condition "
                                  f"(error {code})")
        f = np.array(moordyn.Step(self.md, x.ravel().tolist(), [0.0] * x.size, t0, 0.0))
        self._take(t0, y0, f)
        self.loads[0] = self.loads[1].copy()
        self._check_start(y0)

    def _check_start(self, y0: np.ndarray) -> None:
        """MoorDyn's tensions after its initial-condition relaxation against the
        quasi-static ones (``reference(y)``, per coupled point) at the start: the
        largest difference over the largest tension; warned above :data:`START_WARN`."""
        if self.reference is None:
            return
        qs = np.asarray(self.reference(y0), float)
        self.start_difference = float(np.max(np.abs(self.tensions[-1] - qs))
                                      / max(float(np.max(qs)), 1e-300))
        if self.start_difference > START_WARN:
            LOG.warning("MoorDyn's lines start %.2g %% off the quasi-static tensions: its "
                        "initial condition did not settle (lengthen mooring.moordyn."
                        "ic_time_s, or change the segments)", 100 * self.start_difference)

    def held(self) -> np.ndarray:
        """The lines' load (6,) held over the next step: linearly extrapolated to its
        midpoint, ``F_k + (F_k - F_{k-1}) / 2`` (earth axes, about the reference
        point)."""
        return 1.5 * self.loads[1] - 0.5 * self.loads[0]

    def advance(self, h: float, y1: np.ndarray) -> None:
        """MoorDyn from ``t`` to ``t + h`` [s], the coupled points moving at constant
        velocity from their positions at the last state to those at ``y1``."""
        moordyn = _moordyn()
        x0, _ = point_kinematics(self.y, self.spec.points, self.current)
        x1, _ = point_kinematics(y1, self.spec.points, self.current)
        vel = (x1 - x0) / h
        try:
            f = np.array(moordyn.Step(self.md, x0.ravel().tolist(), vel.ravel().tolist(),
                                      self.t, h))
        except RuntimeError as err:
            f = np.full(x0.size, np.nan)
            LOG.error("MoorDyn at t = %.6g s: %s", self.t, err)
        if not np.all(np.isfinite(f)):
            raise SimulationError(f"MoorDyn's line forces are not finite at t = "
                                  f"{self.t + h:.6g} s: shorten mooring.moordyn."
                                  "time_step_s (MoorDyn's explicit step) or change "
                                  "the segments")
        self.loads[0] = self.loads[1]
        self._take(self.t + h, y1, f)

    def _take(self, t: float, y: np.ndarray, f: np.ndarray) -> None:
        """Record the forces ``f`` (3 nc,) of MoorDyn's coupled points at ``(t, y)``:
        the load about the reference point and each point's tension."""
        f = f.reshape(-1, 3)
        pos, _ = point_kinematics(y, self.spec.points, self.current)
        arm = pos - y[:3]
        load = np.concatenate([f.sum(axis=0), np.cross(arm, f).sum(axis=0)])
        self.t, self.y = float(t), np.array(y, float)
        self.loads[1] = load
        self.times.append(self.t)
        self.tensions.append(np.linalg.norm(f, axis=1))

    def tensions_at(self, t: np.ndarray) -> np.ndarray:
        """Tension of every coupled point (nc, n) [N] at the recorded times ``t`` [s]
        (NaN where none was recorded)."""
        times = np.asarray(self.times)
        ten = np.asarray(self.tensions).reshape(len(self.times), -1)
        k = np.clip(np.searchsorted(times, t - 1e-9), 0, max(times.size - 1, 0))
        ok = np.abs(times[k] - t) <= 1e-6 if times.size else np.zeros(t.size, bool)
        out = np.full((ten.shape[1], t.size), np.nan)
        out[:, ok] = ten[k[ok]].T
        return out

    def close(self) -> None:
        """Free MoorDyn's model."""
        if self.md is not None:
            _moordyn().Close(self.md)
            self.md = None


def coupled_stepper(bare, lines: MoorDynLines):
    """The stepper ``step(t0, y0, h, n) -> states (n, m)`` of a vessel coupled to
    MoorDyn ``lines``: ``bare`` is the vessel without the lines MoorDyn carries (its
    compiled sweep: :meth:`moorsim.system.vessel.VesselSystem.stepper`), the lines' load
    held over each step (module docstring) through the vessel's public
    :meth:`~moorsim.system.vessel.VesselSystem.hold`. A call must go on from where the
    last one ended: MoorDyn's lines cannot go back in time."""
    sweep = bare.stepper("RK4")

    def step(t0: float, y0: np.ndarray, h: float, n: int) -> np.ndarray:
        y = np.asarray(y0, float)
        if lines.t is None:
            with _quiet():
                lines.start(t0, y)
        elif abs(t0 - lines.t) > 1e-9 * max(1.0, abs(t0)) or not np.array_equal(y, lines.y):
            raise SimulationError(f"the MoorDyn lines are at t = {lines.t:.6g} s and the "
                                  f"integration asks for t = {t0:.6g} s from another "
                                  "state: MoorDyn's line state cannot go back in time")
        out = np.empty((n, y.size))
        with _quiet():
            for k in range(n):
                bare.hold(lines.held())
                y = sweep(t0 + k * h, y, h, 1)[0]
                lines.advance(h, y)
                out[k] = y
        return out

    return step


def coupled_stepper_of(system, method: str):
    """The RK4 stepper of ``system`` (a vessel) coupled to MoorDyn's lines, a fresh
    MoorDyn model for each run (:func:`coupled_stepper`); the lines are kept on the
    system (``system._dynamic``) for its outputs after the run."""
    from ..lines.moordyn_input import moordyn_input

    system.check_run(method, False)
    case, pv = system.case, system.params()
    db = case.body.database
    spec = moordyn_input(case.mooring, case.shore, case.line_dynamics,
                         water_depth(case), float(db.attrs.get("rho", 1025.0)),
                         float(db.attrs.get("g", 9.80665)))
    system._dynamic = MoorDynLines(spec, (float(pv["current_speed"]),
                                          float(pv["current_direction"])),
                                   lambda y: _static_tensions(system, spec, y))
    return coupled_stepper(system.without_lines(), system._dynamic)


def water_depth(case) -> float:
    """The lines' water depth [m] of a vessel case (the database's where there are no
    catenaries; 1000 m for deep water)."""
    if case.mooring is not None:
        return float(case.mooring.depth)
    db = case.body.database
    depth = float(db.coords["water_depth"]) if "water_depth" in db.coords else \
        float(db.attrs.get("water_depth", np.inf))
    return depth if np.isfinite(depth) else 1000.0


def _static_tensions(system, spec, y: np.ndarray) -> np.ndarray:
    """The quasi-static tension [N] of each of MoorDyn's coupled points at state ``y``
    (its catenary's fairlead tension or its jetty line's tension)."""
    out = system.outputs(np.asarray(y, float)[:, None])
    ten = np.zeros(len(spec.points))
    if spec.catenary_point:
        ten[list(spec.catenary_point)] = out["fairlead_tension"].values[:, 0]
    if spec.jetty_point:
        ten[list(spec.jetty_point)] = out["jetty_tension"].values[:, 0]
    return ten


def coupling_attrs(md: MoorDynLines) -> dict:
    """The result attributes of a run with MoorDyn's lines: the coupling, how far
    MoorDyn's start was from the quasi-static lines (largest tension difference over the
    largest tension) and what was linearised."""
    return dict(line_dynamics="moordyn", moordyn_coupling="explicit, staggered, once "
                "per RK4 step (first order; moorsim.system.moordyn_lines)",
                moordyn_start_difference=md.start_difference,
                moordyn_notes="; ".join(md.spec.notes))


def dynamic_outputs(system, t: np.ndarray, y: np.ndarray) -> dict:
    """With MoorDyn's lines, after a run: the dynamic tensions at the times ``t`` [s]
    (``fairlead_tension``, ``jetty_tension`` and their utilisations, replacing the
    quasi-static ones) and the quasi-static ones at the same states beside them
    (``fairlead_tension_quasi_static``, ``jetty_tension_quasi_static``)."""
    md = system._dynamic
    if md is None or not md.times or system.case.line_dynamics is None:
        return {}
    ten = md.tensions_at(t)
    static = system.outputs(y.T)
    out = {}
    for name, idx, util in (("fairlead_tension", md.spec.catenary_point,
                             "line_utilisation"),
                            ("jetty_tension", md.spec.jetty_point, "jetty_utilisation")):
        if not idx:
            continue
        qs = static[name]
        dyn = ten[list(idx)]
        out[name] = qs._replace(values=dyn, long_name=qs.long_name + " (MoorDyn)")
        out[f"{name}_quasi_static"] = qs._replace(
            long_name=qs.long_name + " (quasi-static, at the same states)")
        mbl = (system.case.mooring.arrays()["mbl"] if name == "fairlead_tension"
               else system.case.shore.arrays()["mbl"])
        out[util] = static[util]._replace(values=dyn / mbl[:, None])
    if "fairlead_tension" in out:
        dyn = out["fairlead_tension"].values
        out["tension"] = static["tension"]._replace(values=dyn.max(axis=0))
        out["utilisation"] = static["utilisation"]._replace(
            values=out["line_utilisation"].values.max(axis=0))
    return out
