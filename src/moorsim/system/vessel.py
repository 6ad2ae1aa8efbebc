"""A vessel in waves: the 6-DOF Cummins equation on the one System interface.

State: ``x, y, z, roll, pitch, psi`` (earth position of the reference point, heave up
from rest, small roll and pitch, heading: any angle) and body-axis velocities
``u, v, w, p, q, r`` (``u, v`` relative to the water, as in every moorsim system), then
the radiation states of the state-space fit. The equation, in body axes,

    (M + A_inf) nu' = sum of the load terms

over one list of terms (:mod:`moorsim.system.terms`): radiation (``mu = C_r z_r``,
``z_r' = A_r z_r + B_r nu`` by state space, or the direct convolution of K(t) with the
velocity history), hydrostatics ``-C eta`` with ``eta = (0, 0, z, roll, pitch, 0)`` (the
horizontal motions have no hydrostatic restoring and may be large), viscous damping, the
horizontal rigid-body terms ``m v r`` and ``-m u r``, the current and wind models, the
moorings, the steady load, the first-order wave excitation and the drift at the
instantaneous heading and position (a vessel that turns or drifts meets the waves as they
are where it is). The Python path (:meth:`VesselSystem.rhs`) and the compiled RK4 sweep
(:meth:`VesselSystem.stepper`) sum the same list. Details: docs/wave-time-domain.md.
"""

from __future__ import annotations

import copy
import dataclasses
import logging

import numpy as np

from ..conventions import POSITIONS6, VELOCITIES6
from ..errors import CaseError
from ..model.floating import VesselCase
from ..numerics.jacobian import central_jacobian
from .base import BaseSystem, Guess, Output
from .failure import broken_copy, failure_events
from .terms.assembly import Terms
from .terms.build import vessel_terms
from .terms.moorings import CatenaryLines, LineDrag, ShoreLines, SteadyLoad
from .terms.radiation import ConvolutionRadiation, StateSpaceRadiation, over_ground
from .terms.waves import DriftDamping, WaveDrift, WaveExcitation

LOG = logging.getLogger(__name__)


class VesselSystem(BaseSystem):
    """The Cummins equation of a :class:`~moorsim.model.floating.VesselCase`."""

    def __init__(self, case: VesselCase) -> None:
        self.case = case
        self.name = case.name
        built = vessel_terms(case)
        body = case.body
        self.terms = Terms(built.terms, body.rigid_mass() + body.added_mass_inf(),
                           body.free)
        self._table = built.table
        ss = self.terms.find(StateSpaceRadiation)
        nr = 0 if ss is None else ss.order
        self.state_names = (*POSITIONS6, *VELOCITIES6, *(f"rad{k + 1}" for k in range(nr)))
        self.param_names = ("current_speed", "current_direction", "wind_speed",
                            "wind_direction", "steady_fx", "steady_fy", "steady_mz",
                            "wave_scale")
        self.p0 = np.array([case.current_speed_mps, case.current_direction_rad,
                            case.wind_speed_mps, case.wind_direction_rad, *case.steady_load,
                            1.0], float)
        self.length_m = case.length_m
        self._fast = {}
        self._broken: tuple[str, ...] = ()  # lines broken in a simulation (failures)
        self._dynamic = None  # the MoorDyn lines of the last run (line_dynamics)

    # -- the terms ----------------------------------------------------------------------
    @property
    def trim(self) -> np.ndarray:
        """The ballast (6,) earth [N, N m] that balances the lines at rest."""
        return self.terms.find(SteadyLoad).trim

    def _lines(self) -> CatenaryLines | None:
        return self.terms.find(CatenaryLines)

    def _shore(self) -> ShoreLines | None:
        return self.terms.find(ShoreLines)

    def _with_terms(self, terms: Terms) -> VesselSystem:
        new = copy.copy(self)
        new.__dict__.pop("_jacobians", None)
        new.terms = terms
        return new

    def hold(self, load: np.ndarray) -> None:
        """Hold an earth load (6,) [N, N m] on the body beside the trim, in place: the
        coupling to MoorDyn's lines sets their load here before every step."""
        self.terms.find(SteadyLoad).hold(load)

    def check_equilibrium(self, x: np.ndarray, p=None) -> None:
        """The sea's relative headings at the equilibrium's yaw ``x[5]`` [rad] lie within
        the database's headings (its excitation and drift are not extrapolated): else one
        :class:`CaseError` naming the yaw and the headings covered."""
        if self._table is None:
            return
        psi = float(np.real(x[5]))
        self._table.check(self.case.waves.direction - psi,
                          f"case {self.case.name!r}: the equilibrium's heading psi = "
                          f"{np.degrees(psi):.4g} deg (waves.direction_deg)")

    # -- loads --------------------------------------------------------------------------
    def wave_force(self, t: float, x: float, y: float, psi: float) -> np.ndarray:
        """First-order wave excitation (6,) [N, N m] in body axes at time ``t`` [s] on
        the body at earth (x, y) with heading ``psi``."""
        term = self.terms.find(WaveExcitation)
        if term is None:
            return np.zeros(6)
        state = np.zeros(12)
        state[[0, 1, 5]] = x, y, psi
        return term.force(t, state, {"wave_scale": 1.0}, None)

    def drift_force(self, t: float, x: float, y: float, psi: float) -> np.ndarray:
        """Wave drift (6,) [N, N m] in body axes: the mean drift of every component,
        Newman's slowly varying drift or the full difference-frequency QTF sum
        (``case.drift``); zero without a drift table."""
        term = self.terms.find(WaveDrift)
        return np.zeros(6) if term is None else term.at(t, x, y, psi)

    def mean_drift(self, pos: np.ndarray) -> np.ndarray:
        """The mean drift (6,) at the heading of ``pos`` (the equilibrium's steady
        load); zero without a drift table."""
        term = self.terms.find(WaveDrift)
        return np.zeros(6) if term is None else term.mean(pos)

    def drift_damping(self, psi: float) -> np.ndarray:
        """The wave drift damping (6, 2) [N s/m, N m s/m] at heading ``psi`` [rad]: load
        ``-B @ (u, v)``."""
        term = self.terms.find(DriftDamping)
        return np.zeros((6, 2)) if term is None else term.matrix(psi)

    def forces(self, t: float, y: np.ndarray, pv, mu: np.ndarray | None = None
               ) -> np.ndarray:
        """Every load but inertia (6,) [N, N m], body axes, with a convolution's
        radiation force ``mu``: the sum of the terms."""
        return self.terms.force(t, np.asarray(y, float), pv, mu)

    # -- the one signature --------------------------------------------------------------
    def rhs(self, t, y, p=None, mu=None):
        """Time derivative of the state; ``mu`` (6,): the radiation memory force from a
        convolution (else the state-space states give it; zero without either)."""
        return self.terms.rhs(t, np.asarray(y, float), self.params(p), mu)

    def radiation_velocity(self, y, p=None) -> np.ndarray:
        """The six body velocities over ground (body axes) of state ``y``: what radiates
        waves. The state's ``u, v`` are relative to the water; a steady current moves
        the water, not the body, and radiates nothing."""
        pv = self.params(p)
        return over_ground(np.asarray(y, float), pv["current_speed"],
                           pv["current_direction"])

    def rest_state(self, position, p=None) -> np.ndarray:
        """At rest over ground at ``position`` (6,): ``u, v`` minus the current in body
        axes, the radiation memory empty."""
        y = np.zeros(len(self.state_names))
        y[:6] = np.asarray(position, float)[:6]
        y[6:12] = -self.radiation_velocity(y, p) + y[6:12]
        return y

    def residual(self, x, p=None):
        """The state derivative in calm water (waves off, mean loads on)."""
        return self.rhs(0.0, x, {**self.params(p), "wave_scale": 0.0})

    def jacobian(self, x, p=None, method: str = "central") -> np.ndarray:
        """d rhs / d y in calm water by central differences (state-scaled steps)."""
        return central_jacobian(lambda z: self.residual(z, p), x, 1e-6 * self.state_scales(p))

    def state_scales(self, p=None) -> np.ndarray:
        """L for horizontal positions, 1 m / 0.1 rad for heave / roll and pitch, velocities
        over 10 s, radiation states 1."""
        big_l = self.length_m
        pos = np.array([big_l, big_l, 1.0, 0.1, 0.1, 1.0])
        return np.concatenate([pos, pos / 10.0, np.ones(len(self.state_names) - 12)])

    # -- memory (convolution) -----------------------------------------------------------
    def memory_kernel(self, dt: float) -> np.ndarray | None:
        """K(t) (n, 6, 6) sampled every ``dt`` [s] for the convolution integrator, or
        None with the state-space radiation (the radiation term's)."""
        term = self.terms.find(ConvolutionRadiation)
        return None if term is None else term.memory_kernel(dt)

    def memory_step_limit(self) -> tuple[float, str] | None:
        """The longest fixed step [s] of the convolution and why (None without it)."""
        term = self.terms.find(ConvolutionRadiation)
        return None if term is None else term.step_limit()

    # -- hooks --------------------------------------------------------------------------
    def time_scale(self, p=None) -> float:
        """1 s: wave-frequency results are given in seconds."""
        return 1.0

    def output_step(self, p=None) -> float:
        """0.1 s."""
        return 0.1

    def stepper(self, method: str):
        """The compiled fixed-step sweep ``step(t0, y0, h, n, memory=None) -> states
        (n, m)`` of this system's terms for ``method`` (RK4; None for another method:
        the Python scheme then steps :meth:`rhs`); with MoorDyn's lines, the coupled
        stepper. Raises :class:`CaseError` naming a term that has no kernel."""
        if self.case.line_dynamics is not None:
            from .moordyn_lines import coupled_stepper_of

            return coupled_stepper_of(self, method)
        if method != "RK4":
            return None

        def reference(t, y, mu=None):
            return self.rhs(t, y, None, mu)

        return self.terms.stepper(self.params(), reference)

    def resumable(self) -> bool:
        """False with MoorDyn's lines (their state is not saved in a checkpoint)."""
        return self.case.line_dynamics is None

    def check_run(self, method: str, checkpoint: bool) -> None:
        """Refuse what a run with MoorDyn's lines cannot do (:mod:`moorsim.system.
        moordyn_lines`): another integrator than RK4, the convolution, a checkpoint."""
        if self.case.line_dynamics is None:
            return
        if method != "RK4" or self.case.radiation == "convolution":
            raise CaseError(f"simulation.method: {method!r} with radiation "
                            f"{self.case.radiation!r} is not allowed with "
                            "mooring.line_dynamics: moordyn (MoorDyn is advanced once a "
                            "step); allowed: RK4 with radiation state-space or none")
        if checkpoint:
            raise CaseError("checkpoint: a run with mooring.line_dynamics: moordyn cannot "
                            "be checkpointed or resumed (MoorDyn's line state is not "
                            "saved); allowed: run it without a checkpoint")

    def result_attrs(self, p=None) -> dict:
        """The base attributes and, with MoorDyn's lines after a run, the coupling
        (:func:`moorsim.system.moordyn_lines.coupling_attrs`)."""
        from .moordyn_lines import coupling_attrs

        out = super().result_attrs(p)
        if self.case.line_dynamics is not None and self._dynamic is not None:
            out.update(coupling_attrs(self._dynamic))
        return out

    def integrator(self) -> str:
        """The case's integrator (fixed-step RK4 by default; the convolution needs it)."""
        return self.case.method

    def has_frequency_domain(self) -> bool:
        """True: the frequency-domain response of :mod:`moorsim.analysis.frequency`."""
        return True

    def forced(self) -> bool:
        """True in waves or gusts: a simulation's verdict is then its statistics."""
        return self._table is not None or self.case.gusts is not None

    def equilibrium_guesses(self, p=None) -> list[Guess]:
        """The rest position at the origin."""
        return [Guess(np.zeros(len(self.state_names)))]

    def outputs(self, y, p=None) -> dict[str, Output]:
        """The horizontal positions over the length scale and every term's outputs: on
        lines the fairlead tension of each line [N] (dim ``line``; 0 for a broken line),
        its utilisation, the largest tension and utilisation; the jetty lines' and
        fenders' (the wave elevation, which depends on time, is in
        :meth:`time_outputs`)."""
        y = np.real(np.asarray(y, float))
        out = {"x_L": Output(y[0] / self.length_m, "1", "x over the length scale"),
               "y_L": Output(y[1] / self.length_m, "1", "y over the length scale")}
        out.update(self.terms.outputs(y, self.params(p)))
        return out

    def output_coords(self) -> dict[str, list[str]]:
        """The lines' names (the ``line`` dimension of the tensions; broken ones too),
        the jetty lines' (``jetty_line``, with their OCIMF ``jetty_line_role``) and the
        fenders'."""
        lines, shore = self._lines(), self._shore()
        out = {"line": list(lines.names_all)} if lines is not None else {}
        if shore is not None and shore.names_all:
            out["jetty_line"] = list(shore.names_all)
            out["jetty_line_role"] = ("jetty_line", list(shore.roles_all))
        if shore is not None and shore.shore.fenders:
            out["fender"] = [f.name for f in shore.shore.fenders]
        return out

    # -- line failures ------------------------------------------------------------------
    def events(self, p=None, **options) -> list:
        """The case's line failures still to come (switch events of
        :mod:`moorsim.system.failure`: ``break_<line>``, catenary or jetty lines)."""
        return failure_events(self.case.failures, self._broken, self.line_tension,
                              self.line_mbl, self.without_line)

    def line_tension(self, name: str, y: np.ndarray) -> float:
        """Tension [N] of the intact line ``name`` at state ``y``: a catenary's at its
        fairlead, a jetty line's (n branches) at its chock."""
        y = np.asarray(y, float)
        shore = self._shore()
        if shore is not None and name in shore.names_all:
            k = [ln.name for ln in shore.shore.lines].index(name)
            pv = self.params()
            return float(shore.earth(y, pv["current_speed"], pv["current_direction"])[1][k])
        lines = self._lines()
        k = [str(n) for n in lines.mooring.arrays()["names"]].index(name)
        return float(lines.tensions(y[:6].reshape(6, 1))[k, 0])

    def line_mbl(self, name: str) -> float:
        """Minimum breaking load [N] of line ``name`` (a jetty line's: n x a branch's)."""
        shore = self._shore()
        if shore is not None and name in shore.names_all:
            return float(shore.mbl_all[shore.names_all.index(name)])
        lines = self._lines()
        return float(lines.mbl_all[lines.names_all.index(name)])

    def with_line_drag(self) -> VesselSystem:
        """The same system with quasi-static drag of its catenary lines
        (:func:`moorsim.lines.drag.line_drag6`, each fairlead at its own velocity through
        the water), in both paths."""
        if self.case.mooring is None or not self.case.mooring.lines:
            raise CaseError("--drag: the case has no catenary lines (mooring.lines)")
        return self._with_terms(self.terms.replaced(LineDrag, LineDrag(self.case.mooring)))

    def without_line(self, name: str) -> VesselSystem:
        """This system after line ``name`` broke: its mooring (catenaries, or jetty lines
        and fenders) without the line, the ballast trim of the intact mooring kept,
        outputs still over every line (the broken one's tension 0)."""
        new = broken_copy(self, name)
        shore = self._shore()
        if shore is not None and name in shore.names_all:
            term = shore.without(name)
            new.case = dataclasses.replace(self.case, shore=term.shore)
            new.terms = self.terms.replaced(ShoreLines, term)
            return new
        lines = self._lines()
        mooring = self.case.mooring.without([name])
        new.case = dataclasses.replace(self.case, mooring=mooring)
        terms = self.terms.replaced(CatenaryLines, CatenaryLines(
            mooring, lines.names_all, lines.mbl_all))
        if terms.find(LineDrag) is not None:
            terms = terms.replaced(LineDrag, LineDrag(mooring))
        new.terms = terms
        return new

    def without_lines(self) -> VesselSystem:
        """This system without the lines MoorDyn carries (catenaries and jetty lines;
        fenders stay, and the ballast trim of the moored case), for the coupling."""
        from ..model.shore import ShoreMooring

        sh = self.case.shore
        fenders = ShoreMooring((), sh.fenders) if sh is not None and sh.fenders else None
        case = dataclasses.replace(self.case, mooring=None, shore=fenders,
                                   line_dynamics=None)
        terms = self.terms
        for kind in (CatenaryLines, LineDrag):  # MoorDyn's lines drag too
            terms = terms.replaced(kind, None)
        terms = terms.replaced(ShoreLines, None if fenders is None else ShoreLines(fenders))
        terms = terms.replaced(SteadyLoad, SteadyLoad(self.trim))  # its own held load
        new = self._with_terms(terms)
        new.case = case
        return new

    def time_outputs(self, t: np.ndarray, y: np.ndarray) -> dict[str, Output]:
        """The fenders' friction energy, MoorDyn's tensions after a run with its lines,
        and the wave elevation along a run: at the body (its earth position) and at the
        case's fixed point (if given) [m]."""
        from .moordyn_lines import dynamic_outputs

        shore = self._shore()
        out = shore.friction_energy(t, y, self.params()) if shore is not None else {}
        out.update(dynamic_outputs(self, np.asarray(t, float), np.asarray(y, float)))
        w = self.case.waves
        if w is None:
            return out
        at_body = w.elevation_along(t, y[:, 0], y[:, 1])
        out["wave_elevation"] = Output(at_body, "m", "wave elevation at the body")
        if self.case.wave_point_m is not None:
            out["wave_elevation_point"] = Output(w.elevation(t, *self.case.wave_point_m), "m",
                                                 "wave elevation at the case's wave point")
        return out
