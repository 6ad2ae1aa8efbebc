"""Time simulation of any system with error control, events, checkpoints and a verdict.

Integration runs in chunks (the adaptive integrator of :mod:`moorsim.numerics.integrate`
within each), so that long runs report progress and can checkpoint: with
``checkpoint=path`` the accumulated output is saved after every chunk and a rerun with the
same case and settings resumes from it. The system supplies the events (slack hawser,
tension limit ...), the outputs along the run (tensions ...) and the state scales that
make the verdict nondimensional; a blow-up (a velocity beyond :data:`BLOWUP` scales)
stops the run.
"""

from __future__ import annotations

import hashlib
import json
import logging
import math
import os
from collections.abc import Callable
from pathlib import Path
from typing import NamedTuple

import numpy as np
import xarray as xr

from ..errors import CaseError, SimulationError
from ..model.case import InitialCondition, SimulationSettings
from ..numerics.integrate import FIXED, check_method, integrate
from ..numerics.memory import Memory
from ..results.provenance import provenance
from .stability import stability as stability_analysis
from .verdict import judge

LOG = logging.getLogger(__name__)
#: A velocity beyond this many of its scales (current speed, or Uc/L for a rate) is a
#: blow-up.
BLOWUP = 100.0
CHUNKS = 100  # progress and checkpoint intervals per run
VELOCITIES = ("u", "v", "w", "p", "q", "r", "r_T")


def _positions(system, init: InitialCondition, eq: xr.Dataset) -> np.ndarray:
    """Position states of the start: equilibrium ``from_equilibrium`` plus offsets, or
    absolute; a free turret's angle turns with the heading offset."""
    pos = system.positions()
    if init.from_equilibrium is not None:
        k = init.from_equilibrium
        if k > eq.sizes["equilibrium"]:
            raise CaseError(f"simulation.initial.from_equilibrium: value {k} is not allowed: "
                            f"the case has {eq.sizes['equilibrium']} equilibria")
        base = np.array([float(eq[s].sel(equilibrium=k)) for s in pos])
    else:
        if init.x_m is None or init.y_m is None:
            raise CaseError("simulation.initial: give x_m and y_m, or from_equilibrium")
        psi = float(init.psi_rad or 0.0)
        start = {"x": init.x_m, "y": init.y_m, "psi": psi, "theta": psi}
        base = np.array([start.get(s, 0.0) for s in pos], float)
    by_name = {"x": init.dx_m, "y": init.dy_m, "psi": init.dpsi_rad, "theta": init.dpsi_rad,
               "z": init.dz_m, "roll": init.droll_rad, "pitch": init.dpitch_rad}
    return base + np.array([by_name[s] for s in pos])


def initial_state(system, init: InitialCondition, eq: xr.Dataset) -> np.ndarray:
    """Initial state vector [SI] from an initial condition and the equilibria dataset:
    at rest over ground unless velocities are given."""
    y = system.rest_state(_positions(system, init, eq))
    at = {s: i for i, s in enumerate(system.state_names)}
    if init.u_mps is not None:
        y[at["u"]] = init.u_mps
    if init.v_mps is not None:
        y[at["v"]] = init.v_mps
    y[at["r"]] = init.r_radps
    return y


def _blowup(system):
    idx = np.array([i for i, s in enumerate(system.state_names) if s in VELOCITIES])
    scales = system.state_scales()[idx]

    def blowup(t, y):
        return BLOWUP - float(np.max(np.abs(y[idx]) / scales))

    def many(t, y):  # at many samples at once (n, states)
        return BLOWUP - np.max(np.abs(y[:, idx]) / scales, axis=1)

    blowup.terminal = True
    blowup.many = many
    return blowup


def _key(system, y0, t_end, rtol, dt, case_hash, method) -> str:
    text = json.dumps([system.name, case_hash, list(map(float, y0)), t_end, rtol, dt,
                       method, list(map(float, system.p0))])
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _load_checkpoint(path: Path | None, key: str, memory=None) -> dict | None:
    if path is None or not path.exists():
        return None
    with np.load(path, allow_pickle=False) as data:
        if str(data["key"]) != key:
            return None
        if memory is not None:  # the convolution's velocity history
            memory.buffer, memory.count = data["memory"].copy(), int(data["memory"].shape[0])
        return {"t": list(data["t"]), "y": list(data["y"]), "ev_t": list(data["ev_t"]),
                "ev_kind": [str(k) for k in data["ev_kind"]],
                "switches": json.loads(str(data["switches"]))}


def _save_checkpoint(path: Path | None, key, state: _Run) -> None:
    """The run so far: samples, events, switches (with their states, to rebuild the
    switched systems on resume) and the convolution's history."""
    if path is None:
        return
    path.parent.mkdir(parents=True, exist_ok=True)  # the default out/ may not exist yet
    tmp = path.with_name(path.name + ".tmp.npz")
    memory = state.memory
    history = memory.buffer[:memory.count] if memory is not None else np.zeros((0, 6))
    np.savez(tmp, key=key, t=np.asarray(state.ts), y=np.asarray(state.ys),
             ev_t=np.asarray(state.ev_t, float), ev_kind=np.asarray(state.ev_kind, dtype=str),
             switches=json.dumps(state.switches), memory=history)
    os.replace(tmp, path)


def _memory(system, method: str, dt: float, step: float | None, t_end: float):
    """The fixed step [s] and, for a system with a convolution kernel, its Memory."""
    if method not in FIXED:
        return None, None
    h = fixed_step(dt, step)
    limit = system.memory_step_limit()
    if limit is not None and h > limit[0] * (1 + 1e-9):
        raise CaseError(f"simulation.time_step_s: {h:g} s is too long for the "
                        f"convolution: {limit[1]}; allowed: at most {limit[0]:.4g} s"
                        f"{_step_note(dt, step)}")
    kernel_half = system.memory_kernel(0.5 * h)
    if kernel_half is None:
        return h, None
    if abs(t_end / dt - round(t_end / dt)) > 1e-9:
        raise CaseError(f"simulation: with the convolution the end time ({t_end:g} s) must "
                        f"be a multiple of the output step ({dt:g} s)")
    index = np.array([system.state_names.index(v) for v in ("u", "v", "w", "p", "q", "r")])
    return h, Memory(kernel_half, h, index, velocities=system.radiation_velocity)


def _grid(t_end: float, dt: float) -> tuple[np.ndarray, np.ndarray]:
    grid = np.arange(0.0, t_end + 0.5 * dt, dt)
    grid[-1] = min(grid[-1], t_end)
    bounds = np.unique(np.linspace(0, grid.size - 1, CHUNKS + 1).round().astype(int))
    return grid, bounds


class RunResult(NamedTuple):
    """What :func:`run` returns: output times [s], states (n, m), event times [s] and
    kinds, a divergence message ('' if none), the systems in force (``segments``: index of
    the first sample of each, and the system) and the switches that happened (one dict
    each: ``event``, ``time_s``, ``start``, the switch's own record such as
    ``component`` and ``reason``, and ``y``, the state at the switch)."""

    t: np.ndarray
    y: np.ndarray
    event_time: np.ndarray
    event_kind: list[str]
    diverged: str
    segments: list[tuple[int, object]]
    switches: list[dict]


def run(system, y0: np.ndarray, t_end: float, dt: float, rtol: float, events,
        method: str = "DOP853", progress: Callable[[float], None] | None = None,
        checkpoint: Path | None = None, case_hash: str = "", step: float | None = None
        ) -> RunResult:
    """Integrate from ``y0`` to ``t_end`` [s] with output every ``dt`` [s] (a fixed-step
    method: steps of at most ``step`` [s], default ``dt``).

    ``events``: event functions, or ``events(system)`` -> them (asked again of each
    switched system). A terminal event with a ``switch`` (:mod:`moorsim.system.failure`)
    continues the run from the event state with the system it returns; one with ``at_s``
    is met exactly by splitting the integration there. Returns a :class:`RunResult`.
    Raises :class:`SimulationError` if the integrator fails or a state is not finite.
    """
    check = getattr(system, "check_run", None)  # a system may refuse the run
    if check is not None:
        check(method, checkpoint is not None)
    h, memory = _memory(system, method, dt, step, t_end)
    key = _key(system, y0, t_end, rtol, (dt, h), case_hash, method)
    saved = _load_checkpoint(checkpoint, key, memory)
    events_of = events if callable(events) else (lambda s, ev=tuple(events): list(ev))
    state = _Run(system, events_of, method, h, memory, rtol, dt, y0)
    if saved:
        state.restore(saved)
    grid, bounds = _grid(t_end, dt)
    diverged = ""
    for i0, i1 in zip(bounds[:-1], bounds[1:], strict=True):
        if grid[i1] <= state.ts[-1]:
            continue  # done before a restart
        diverged = state.advance(grid[i0 + 1:i1 + 1])
        if diverged:
            break
        _save_checkpoint(checkpoint, key, state)
        if progress is not None:
            progress(grid[i1] / t_end)
    return RunResult(np.asarray(state.ts), np.asarray(state.ys), np.asarray(state.ev_t),
                     state.ev_kind, diverged, state.segments, state.switches)


def _pieces(t0: float, times: np.ndarray) -> list[np.ndarray]:
    """The output times ``times`` after ``t0`` [s] in runs of equal intervals: a first or
    last interval unlike the others (after a switch, or up to a failure between samples)
    on its own, so that a fixed step stays equal within each."""
    gaps = np.diff(np.concatenate([[t0], times]))
    first = int(times.size > 1 and not math.isclose(gaps[0], gaps[1], rel_tol=1e-9))
    last = int(times.size - first > 1
               and not math.isclose(gaps[-1], gaps[-2], rel_tol=1e-9))
    cuts = [0, first, times.size - last, times.size]
    return [times[a:b] for a, b in zip(cuts[:-1], cuts[1:], strict=True) if b > a]


def _on_grid(t: np.ndarray, outs: np.ndarray, tol: float) -> np.ndarray:
    """Which of the times ``t`` [s] are output times ``outs`` (ascending), within
    ``tol`` plus the rounding of their size (a terminal event's step between samples is
    not one); O(n log n)."""
    if not outs.size or not t.size:
        return np.zeros(t.size, bool)
    near = tol + 1e-12 * float(np.abs(outs).max())
    k = np.clip(np.searchsorted(outs, t), 1, outs.size - 1) if outs.size > 1 else \
        np.zeros(t.size, int)
    gap = np.minimum(np.abs(t - outs[k]), np.abs(t - outs[np.maximum(k - 1, 0)]))
    return gap <= near


class _Run:
    """One run in progress: the system in force with its integration tools, the current
    time and state, the output samples, events and switches so far."""

    def __init__(self, system, events_of, method: str, h: float | None, memory,
                 rtol: float, dt: float, y0: np.ndarray) -> None:
        self.events_of, self.method, self.h, self.memory = events_of, method, h, memory
        self.rtol, self.dt = rtol, dt
        self.t, self.y = 0.0, np.asarray(y0, float)
        self.ts, self.ys = [0.0], [self.y]
        self.ev_t: list[float] = []
        self.ev_kind: list[str] = []
        self.switches: list[dict] = []
        self.segments: list[tuple[int, object]] = [(0, system)]
        self._use(system)

    def _use(self, system) -> None:
        """Make ``system`` the one in force: its right-hand side, compiled sweep, scales
        and events (those at a known time apart)."""
        self.system, memory = system, self.memory
        self.rhs = system.rhs if memory is None else (
            lambda t, y, mu: system.rhs(t, y, None, mu))
        self.stepper = system.stepper(self.method) if self.method in FIXED else None
        self.atol = self.rtol * system.state_scales()
        events = [*self.events_of(system), _blowup(system)]
        self.scheduled = sorted((e for e in events if getattr(e, "at_s", None) is not None),
                                key=lambda e: e.at_s)
        self.events = [e for e in events if getattr(e, "at_s", None) is None]
        self.names = [getattr(e, "__name__", f"event{i}") for i, e in enumerate(self.events)]
        for e in self.scheduled:
            self._check_at(e.at_s)

    def _check_at(self, at_s: float) -> None:
        if self.memory is not None and abs(at_s / self.h - round(at_s / self.h)) > 1e-9:
            raise CaseError(f"failures: at_s {at_s:g} s must be a multiple of the fixed "
                            f"step ({self.h:g} s) with the convolution")

    def restore(self, saved: dict) -> None:
        """Resume from a checkpoint: its samples and events, and its switches replayed
        on the system (each rebuilt by the switch event of that name)."""
        self.ts, self.ys = saved["t"], saved["y"]
        self.ev_t, self.ev_kind = saved["ev_t"], saved["ev_kind"]
        for rec in saved["switches"]:
            event = next(e for e in [*self.events, *self.scheduled]
                         if getattr(e, "__name__", "") == rec["event"])
            new, _ = event.switch(rec["switch_time_s"], np.asarray(rec["y"], float))
            self.switches.append(rec)
            self.segments.append((rec["start"], new))
            self._use(new)
        self.t, self.y = float(self.ts[-1]), np.asarray(self.ys[-1], float)

    def advance(self, outs: np.ndarray) -> str:
        """Integrate from the current state through the output times ``outs`` [s],
        switching systems at switch events. Returns a divergence message ('' if none)."""
        while True:
            outs = outs[outs > self.t + 1e-9 * self.dt]
            if not outs.size:
                return ""
            due = next((e for e in self.scheduled if e.at_s <= outs[-1]), None)
            if due is not None and due.at_s <= self.t + 1e-9 * self.dt:
                self._switch(due, self.t, self.y)
                continue
            over = next((e for e in self.events if hasattr(e, "switch")
                         and e(self.t, self.y) < 0.0), None)
            if over is not None:  # already beyond its limit: no sign change to find
                self._switch(over, self.t, self.y)
                continue
            stop = self._integrate(outs if due is None else self._up_to(outs, due.at_s),
                                   outs)
            if due is not None and stop is None:  # reached the time of the failure
                self._switch(due, self.t, self.y)
            elif stop is not None:
                index, t, y = stop
                event = self.events[index]
                if not hasattr(event, "switch"):
                    return (f"velocities exceeded {BLOWUP:g} times their scales at "
                            f"t = {self.ev_t[-1]:.6g} s") if index == len(self.events) - 1 \
                        else f"stopped by the terminal event {self.names[index]}"
                self.t, self.y = t, y
                self._switch(event, t, y, record=False)

    def _up_to(self, outs: np.ndarray, at_s: float) -> np.ndarray:
        """The output times before ``at_s`` [s], then ``at_s`` (the output time itself
        where it is one)."""
        near = np.abs(outs - at_s) <= 1e-9 * self.dt
        return np.append(outs[outs < at_s - 1e-9 * self.dt], outs[near][:1] if near.any()
                         else at_s)

    def _integrate(self, times: np.ndarray, outs: np.ndarray
                   ) -> tuple[int, float, np.ndarray] | None:
        """Integrate through ``times`` [s] (in pieces of equal intervals, see
        :func:`_pieces`); the samples at the output times ``outs`` appended, events
        recorded. Returns where a terminal event stopped it (index, time, state)."""
        for piece in _pieces(self.t, times):
            count = max(self.memory.count, 1) if self.memory is not None else 0
            sol = integrate(self.rhs, (self.t, piece[-1]), self.y, self.method, piece,
                            self.rtol, self.atol, self.events, step=self.h,
                            memory=self.memory, stepper=self.stepper)
            if sol.status == -1 or not sol.finite:
                raise SimulationError(f"integration failed between t = {self.t:.6g} s and "
                                      f"{piece[-1]:.6g} s: {sol.message}; try a smaller rtol "
                                      "or check the case")
            for i, hit in enumerate(sol.t_events):
                self.ev_t += list(hit)
                self.ev_kind += [self.names[i]] * len(hit)
            on_grid = _on_grid(sol.t, outs, 1e-9 * self.dt)
            self.ts += list(sol.t[on_grid])
            self.ys += list(sol.y[on_grid])
            if sol.stop is not None:
                self._rewind_memory(count, sol.stop[1], piece)
                return sol.stop
            self.t, self.y = float(piece[-1]), sol.y[-1]
        return None

    def _rewind_memory(self, count: int, t_stop: float, piece: np.ndarray) -> None:
        """The convolution's history back to the step of a terminal event (the fixed-step
        sweep ran on to the end of the piece)."""
        if self.memory is None:
            return
        gap = piece[0] - self.t
        h = gap / max(1, math.ceil(gap / self.h - 1e-9))
        self.memory.count = count + round((t_stop - self.t) / h)

    def _switch(self, event, t: float, y: np.ndarray, record: bool = True) -> None:
        """Apply a switch event at ``(t, y)``: the new system in force from here, the
        event recorded (``record``: its time too; a located event's is already)."""
        new, info = event.switch(t, y)
        name = event.__name__
        if record:
            self.ev_t.append(float(t))
            self.ev_kind.append(name)
        when = float(event.at_s) if getattr(event, "at_s", None) is not None \
            else float(self.ev_t[len(self.ev_kind) - 1 - self.ev_kind[::-1].index(name)])
        self.switches.append({"event": name, "time_s": when, "switch_time_s": float(t),
                              "start": len(self.ts), **info,
                              "y": [float(v) for v in y]})
        self.segments.append((len(self.ts), new))
        self._use(new)


def _settings(system) -> SimulationSettings:
    case = getattr(system, "case", None)
    return getattr(case, "simulation", None) or SimulationSettings()


def simulate(system, t_end_s: float | None = None, initial: InitialCondition | None = None,
             rtol: float | None = None, output_step_s: float | None = None,
             tension_limit_N: float | None = None,
             progress: Callable[[float], None] | None = None, checkpoint: Path | None = None,
             case_hash: str | None = None, stab: xr.Dataset | None = None,
             method: str | None = None) -> xr.Dataset:
    """Simulate the case from its (or the given) initial condition; returns the time series
    of states and outputs with events, and a verdict on the long-run behaviour in the
    attributes. ``method``: a name of :data:`moorsim.numerics.integrate.METHODS`
    (default: the system's choice)."""
    settings = _settings(system)
    t_end = float(t_end_s or settings.t_end_s)
    rtol = float(rtol or settings.rtol)
    tscale = system.time_scale()
    dt = float(output_step_s or settings.output_step_s or system.output_step())
    method = check_method(method or system.integrator())
    if t_end <= 0 or dt <= 0:
        raise CaseError(f"simulation: t_end {t_end} s and output step {dt} s must be > 0")
    stab = stability_analysis(system, case_hash=case_hash) if stab is None else stab
    _warn_output_step(stab, dt)
    if method in FIXED:
        _check_fixed_step(system, stab, fixed_step(dt, settings.time_step_s), method,
                          _step_note(dt, settings.time_step_s))
    y0 = initial_state(system, initial or settings.initial, stab)
    res = run(system, y0, t_end, dt, rtol,
              lambda s: s.events(tension_limit_N=tension_limit_N), method, progress,
              checkpoint, case_hash or "", settings.time_step_s)
    t, y, diverged = res.t, res.y, res.diverged
    ds = _dataset(res.segments, t, y, res.event_time, res.event_kind, tscale, stab)
    ds.attrs.update(provenance("simulate", system.name, case_hash, method=method,
                               rtol=rtol, output_step_s=dt, t_end_s=t_end,
                               time_step_s=settings.time_step_s,
                               initial=[float(a) for a in y0]))
    ds.attrs["failures"] = json.dumps([{k: v for k, v in rec.items() if k != "y"}
                                       for rec in res.switches])
    if system.forced():
        stats = _statistics(system, ds, stab, settings.statistics_skip_s, diverged)
        ds = ds.merge(stats)
        ds.attrs.update(stats.attrs)
    else:
        ds.attrs.update(_verdict(system, t, y, ds, stab, diverged, tscale))
    ds.attrs.update(system.result_attrs())
    if checkpoint is not None and checkpoint.exists():
        checkpoint.unlink()
    return ds


def _verdict(system, t, y, ds, stab, diverged, tscale) -> dict:
    """Verdict attributes, refined by shooting when the run ends on a limit cycle."""
    scales = system.state_scales()
    eq = np.stack([stab[s].values for s in system.state_names], axis=-1).reshape(
        -1, len(system.state_names))
    signals = {s: y[:, i] for i, s in enumerate(system.positions())}
    if "tension" in ds:
        signals["tension"] = ds.tension.values
    verdict = judge(t, y / scales, eq / scales, stab.stable.values, signals, diverged)
    attrs = verdict.attrs(tscale)
    if verdict.kind == "limit cycle":
        refined = _refine_cycle(system, y[-1], verdict.period_s)
        attrs.update(refined)
        if refined["limit_cycle_shooting"] == "converged":
            moduli = sorted(refined["limit_cycle_floquet_moduli"], key=lambda m: abs(m - 1))
            attrs["verdict_message"] += (
                f"; by shooting {refined['limit_cycle_period_shooting_s']:.6g} s, "
                f"{'stable' if refined['limit_cycle_stable'] else 'unstable'} "
                f"(largest other Floquet modulus {max(moduli[1:]):.3g})")
    return attrs


def _statistics(system, ds: xr.Dataset, stab: xr.Dataset, skip_s: float,
                diverged: str) -> xr.Dataset:
    """A forced run's verdict: the statistics and spectra of its motions, wave
    elevations and line tensions (:mod:`moorsim.analysis.statistics`)."""
    from .statistics import dataset as stats_dataset

    t = ds.time.values
    channels = {s: ds[s].values for s in system.positions() if np.ptp(ds[s].values) > 0}
    for name, var in ds.data_vars.items():
        if var.dims == ("time",) and name.startswith(("wave_elevation", "tension")):
            channels[name] = var.values
        elif name in ("fairlead_tension", "line_utilisation"):
            prefix = "tension" if name == "fairlead_tension" else "utilisation"
            for k, line in enumerate(ds[var.dims[0]].values):
                channels[f"{prefix}_{line}"] = var.values[k]
        elif name in ("jetty_tension", "fender_force"):  # jetty_tension_<line>, ...
            for k, item in enumerate(ds[var.dims[0]].values):
                channels[f"{name}_{item}"] = var.values[k]
    if t[-1] - t[0] <= skip_s or t.size < 32:
        return xr.Dataset(attrs={"verdict": "too short for statistics",
                                 "verdict_message": diverged or "run too short"})
    out = stats_dataset(t, channels, skip_s)
    if system.has_frequency_domain() and getattr(system.case, "waves", None) is not None:
        first = np.array([float(stab[n].isel(equilibrium=0)) for n in system.state_names])
        out = _with_linear(system, out, first)
    out.attrs.update(verdict="diverged" if diverged else "forced response",
                     verdict_message=diverged or "statistics of the forced response")
    return out


def _with_linear(system, out: xr.Dataset, x_eq: np.ndarray) -> xr.Dataset:
    """The frequency-domain response of the same components about the equilibrium
    ``x_eq`` beside the measured one: ``std_linear`` per motion channel and
    ``spectrum_linear`` on the Welch grid."""
    from .frequency import linear_spectra

    std, dens = linear_spectra(system, out.omega_welch.values, x_eq)
    names = list(out.channel.values)
    positions = list(system.positions())
    rows = [positions.index(c) if c in positions else -1 for c in names]
    waves = system.case.waves
    own = {"wave_elevation": float(np.sqrt(0.5 * np.sum(waves.amplitude**2)))}
    out["std_linear"] = ("channel", np.array([std[r] if r >= 0 else own.get(c, np.nan)
                                              for r, c in zip(rows, names, strict=True)]),
                         {"long_name": "standard deviation of the linear frequency-domain "
                                       "response to the same components"})
    out["spectrum_linear"] = (("channel", "omega_welch"), np.array(
        [dens[r] if r >= 0 else np.full(dens.shape[1], np.nan) for r in rows]),
        {"long_name": "linear response spectrum of the same components"})
    return out


def _refine_cycle(system, start: np.ndarray, period: float) -> dict:
    """Shooting from the simulation's end: the exact period and the Floquet multipliers."""
    from ..errors import ConvergenceError
    from .periodic import shoot

    try:
        orbit = shoot(system.rhs, system.jacobian, start, period, section=1,
                      scales=system.state_scales())
    except ConvergenceError as err:
        return {"limit_cycle_shooting": f"not converged: {err}"}
    return {"limit_cycle_shooting": "converged",
            "limit_cycle_period_shooting_s": orbit.period,
            "limit_cycle_floquet_moduli": [float(m) for m in np.abs(orbit.multipliers)],
            "limit_cycle_stable": int(orbit.stable)}


#: |lambda| h refused above, per fixed-step method: RK4's stability limit is 2.785 on the
#: negative real axis and 2.828 on the imaginary one; ABM4 (PECE) is stable to about 1.3
#: on the real axis and 1.0 near the imaginary one. Warned below 20 steps a period.
STEP_LIMIT = {"RK4": 2.5, "ABM4": 0.9}


def fixed_step(dt: float, step: float | None) -> float:
    """The fixed step [s] of a run with output step ``dt`` and at most ``step``: equal
    steps that land on every output time."""
    return dt / math.ceil(dt / step - 1e-9) if step else dt


def _step_note(dt: float, step: float | None) -> str:
    """Where the fixed step came from, when not from ``simulation.time_step_s``."""
    return "" if step and step <= dt else (" (simulation.time_step_s not given or longer: "
                                           "the step is the output step)")


def _motion_share(system, stab: xr.Dataset) -> np.ndarray:
    """(equilibrium, mode): the share of each mode in the motion states (positions and
    velocities over their scales) against internal ones (radiation memory)."""
    motion = np.array([n in system.positions() or n in VELOCITIES
                       for n in system.state_names])
    vec = np.abs(stab.eigenvector_real.values + 1j * stab.eigenvector_imag.values)
    vec = vec / system.state_scales()[None, :, None]
    return (np.linalg.norm(vec[:, motion], axis=1)
            / np.maximum(np.linalg.norm(vec, axis=1), 1e-300))


def _fastest(stab: xr.Dataset, share: np.ndarray) -> tuple[float, str]:
    """|lambda| [1/s] of the fastest mode and what it is (a motion mode by its DOF and
    natural period, or a pole of the radiation state-space fit)."""
    lam = np.abs(stab.eigenvalue_real.values + 1j * stab.eigenvalue_imag.values)
    lam = np.where(np.isfinite(lam), lam, 0.0)
    k = np.unravel_index(int(np.argmax(lam)), lam.shape)
    period = float(stab.natural_period.values[k])
    when = f"natural period {period:.4g} s" if np.isfinite(period) else "not oscillating"
    if share[k] >= 0.5:
        what = f"the {stab.mode_dof.values[k]} mode ({when})"
    else:
        what = f"an internal mode (a pole of the radiation state-space fit, {when})"
    return float(lam[k]), what


def _check_fixed_step(system, stab: xr.Dataset, step: float, method: str,
                      note: str = "") -> None:
    """A fixed step against the fastest eigenvalue (refused where RK4 would be unstable)
    and the shortest natural period of a motion mode (warned below 20 steps per period;
    modes living mostly in internal states, e.g. the radiation memory, are not motions)."""
    share = _motion_share(system, stab)
    lam, what = _fastest(stab, share) if share.size else (0.0, "")
    limit = STEP_LIMIT[method]
    if lam * step > limit:
        raise CaseError(f"simulation.time_step_s: {step:g} s is too long for {method}: the "
                        f"fastest mode, {what}, has |lambda| = {lam:.4g} 1/s and {method} "
                        f"is stable to |lambda| h = {limit:g}; allowed: at most "
                        f"{limit / lam:.3g} s{note}")
    periods = np.where(share >= 0.5, stab.natural_period.values, np.inf)
    finite = periods[np.isfinite(periods)]
    if finite.size and step > finite.min() / 20.0:
        LOG.warning("fixed step %.4g s gives fewer than 20 steps in the shortest natural "
                    "period %.4g s: expect a period and damping error", step, finite.min())


def _warn_output_step(stab: xr.Dataset, dt: float) -> None:
    """Warn when the output step cannot resolve the shortest natural period."""
    periods = stab.natural_period.values
    finite = periods[np.isfinite(periods)]
    if finite.size and dt > finite.min() / 4.0:
        LOG.warning("output step %.4g s is more than a quarter of the shortest natural "
                    "period %.4g s: the output aliases the fastest mode (the integration "
                    "itself is error-controlled)", dt, finite.min())


def _outputs(segments: list[tuple[int, object]], t: np.ndarray, y: np.ndarray) -> dict:
    """The outputs along the run, each stretch of samples by the system in force there
    (a switched system, e.g. after a line broke, gives its own: a broken line's tension
    is 0), joined along time."""
    ends = [start for start, _ in segments[1:]] + [t.size]
    parts = [{**system.outputs(y[a:b].T), **system.time_outputs(t[a:b], y[a:b])}
             for (a, system), b in zip(segments, ends, strict=True) if b > a]
    return {name: out._replace(values=np.concatenate(
        [np.asarray(p[name].values) for p in parts], axis=-1)) for name, out in parts[0].items()}


def _dataset(segments, t, y, ev_t, ev_kind, tscale, stab) -> xr.Dataset:
    """States and outputs against time, events, and the equilibria for reference."""
    system = segments[0][1]
    units = system.state_units()
    data = {name: ("time", y[:, i], {"units": units[name][0], "long_name": units[name][1]})
            for i, name in enumerate(system.state_names)}
    for name, out in _outputs(segments, t, y).items():
        dims = ("time",) if out.dim is None else (out.dim, "time")
        data[name] = (dims, np.asarray(out.values), {"units": out.units,
                                                     "long_name": out.long_name})
    ds = xr.Dataset(data, coords={"time": ("time", t, {"units": "s", "long_name": "time"}),
                                  **system.output_coords()})  # one build: O(n) not O(n^2)
    ds = ds.assign_coords(time_nd=("time", t / tscale, {
        "units": "1", "long_name": "time over the time scale"}))
    ds["event_time"] = xr.DataArray(np.asarray(ev_t, float), dims="event",
                                    attrs={"units": "s", "long_name": "event time"})
    ds["event_kind"] = xr.DataArray(np.asarray(ev_kind, dtype=object), dims="event",
                                    attrs={"long_name": "event function that fired"})
    big_l = system.length_m
    return ds.assign(equilibrium_x_L=("equilibrium", stab.x.values / big_l),
                     equilibrium_y_L=("equilibrium", stab.y.values / big_l),
                     equilibrium_stable=stab.stable)
