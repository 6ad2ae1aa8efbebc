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

    blowup.terminal = True
    return blowup


def _key(system, y0, t_end, rtol, dt, case_hash, method) -> str:
    text = json.dumps([system.name, case_hash, list(map(float, y0)), t_end, rtol, dt,
                       method, list(map(float, system.p0))])
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _load_checkpoint(path: Path | None, key: str, memory=None):
    if path is None or not path.exists():
        return None
    with np.load(path, allow_pickle=False) as data:
        if str(data["key"]) != key:
            return None
        if memory is not None:  # the convolution's velocity history
            memory.buffer, memory.count = data["memory"].copy(), int(data["memory"].shape[0])
        return (list(data["t"]), list(data["y"]), list(data["ev_t"]), list(data["ev_kind"]))


def _save_checkpoint(path: Path | None, key, ts, ys, ev_t, ev_kind, memory=None) -> None:
    if path is None:
        return
    tmp = path.with_name(path.name + ".tmp.npz")
    history = memory.buffer[:memory.count] if memory is not None else np.zeros((0, 6))
    np.savez(tmp, key=key, t=np.asarray(ts), y=np.asarray(ys), ev_t=np.asarray(ev_t, float),
             ev_kind=np.asarray(ev_kind, dtype="U16"), memory=history)
    os.replace(tmp, path)


def _memory(system, method: str, dt: float, step: float | None, t_end: float):
    """The fixed step [s] and, for a system with a convolution kernel, its Memory."""
    if method not in FIXED:
        return None, None
    h = fixed_step(dt, step)
    limit = getattr(system, "memory_step_limit", lambda: None)()
    if limit is not None and h > limit[0] * (1 + 1e-9):
        raise CaseError(f"simulation.time_step_s: {h:g} s is too long for the "
                        f"convolution: {limit[1]}; allowed: at most {limit[0]:.4g} s"
                        f"{_step_note(dt, step)}")
    kernel_half = (system.memory_kernel(0.5 * h) if hasattr(system, "memory_kernel")
                   else None)
    if kernel_half is None:
        return h, None
    if abs(t_end / dt - round(t_end / dt)) > 1e-9:
        raise CaseError(f"simulation: with the convolution the end time ({t_end:g} s) must "
                        f"be a multiple of the output step ({dt:g} s)")
    index = np.array([system.state_names.index(v) for v in ("u", "v", "w", "p", "q", "r")])
    return h, Memory(kernel_half, h, index)


def _grid(t_end: float, dt: float) -> tuple[np.ndarray, np.ndarray]:
    grid = np.arange(0.0, t_end + 0.5 * dt, dt)
    grid[-1] = min(grid[-1], t_end)
    bounds = np.unique(np.linspace(0, grid.size - 1, CHUNKS + 1).round().astype(int))
    return grid, bounds


def run(system, y0: np.ndarray, t_end: float, dt: float, rtol: float, events: list,
        method: str = "DOP853", progress: Callable[[float], None] | None = None,
        checkpoint: Path | None = None, case_hash: str = "", step: float | None = None):
    """Integrate from ``y0`` to ``t_end`` [s] with output every ``dt`` [s] (a fixed-step
    method: steps of at most ``step`` [s], default ``dt``).

    Returns times, states (n, m), event times, event kinds and a divergence message.
    Raises :class:`SimulationError` if the integrator fails or a state is not finite.
    """
    h, memory = _memory(system, method, dt, step, t_end)
    key = _key(system, y0, t_end, rtol, (dt, h), case_hash, method)
    saved = _load_checkpoint(checkpoint, key, memory)
    rhs = system.rhs if memory is None else (lambda t, y, mu: system.rhs(t, y, None, mu))
    stepper = system.stepper(method) if memory is None and method in FIXED else None
    ts, ys, ev_t, ev_kind = saved or ([0.0], [np.asarray(y0, float)], [], [])
    atol = rtol * system.state_scales()
    events = [*events, _blowup(system)]
    names = [getattr(e, "__name__", f"event{i}") for i, e in enumerate(events)]
    grid, bounds = _grid(t_end, dt)
    diverged = ""
    for i0, i1 in zip(bounds[:-1], bounds[1:], strict=True):
        if grid[i1] <= ts[-1]:
            continue  # done before a restart
        sol = integrate(rhs, (grid[i0], grid[i1]), ys[-1], method, grid[i0 + 1:i1 + 1],
                        rtol, atol, events, step=h, memory=memory, stepper=stepper)
        if sol.status == -1 or not sol.finite:
            raise SimulationError(f"integration failed between t = {grid[i0]:.6g} s and "
                                  f"{grid[i1]:.6g} s: {sol.message}; try a smaller rtol or "
                                  "check the case")
        for i, times in enumerate(sol.t_events):
            ev_t += list(times)
            ev_kind += [names[i]] * len(times)
        ts += list(sol.t)
        ys += list(sol.y)
        if sol.status == 1 and sol.t_events[-1].size:
            diverged = (f"velocities exceeded {BLOWUP:g} times their scales at "
                        f"t = {sol.t_events[-1][0]:.6g} s")
            break
        _save_checkpoint(checkpoint, key, ts, ys, ev_t, ev_kind, memory)
        if progress is not None:
            progress(grid[i1] / t_end)
    return np.asarray(ts), np.asarray(ys), np.asarray(ev_t), ev_kind, diverged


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
    events = system.events(tension_limit_N=tension_limit_N)
    t, y, ev_t, ev_kind, diverged = run(system, y0, t_end, dt, rtol, events, method,
                                        progress, checkpoint, case_hash or "",
                                        settings.time_step_s)
    ds = _dataset(system, t, y, ev_t, ev_kind, tscale, stab)
    ds.attrs.update(provenance("simulate", system.name, case_hash, method=method,
                               rtol=rtol, output_step_s=dt, t_end_s=t_end,
                               time_step_s=settings.time_step_s,
                               initial=[float(a) for a in y0]))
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
        elif name == "fairlead_tension":
            for k, line in enumerate(ds[var.dims[0]].values):
                channels[f"tension_{line}"] = var.values[k]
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


def _dataset(system, t, y, ev_t, ev_kind, tscale, stab) -> xr.Dataset:
    """States and outputs against time, events, and the equilibria for reference."""
    units = system.state_units()
    data = {name: ("time", y[:, i], {"units": units[name][0], "long_name": units[name][1]})
            for i, name in enumerate(system.state_names)}
    for name, out in {**system.outputs(y.T), **system.time_outputs(t, y)}.items():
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
