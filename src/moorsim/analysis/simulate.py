"""Time integration of a moored vessel with error control, events and a verdict.

Integration runs in chunks (adaptive DOP853 within each), so that long runs report
progress and can checkpoint: with ``checkpoint=path`` the accumulated output is saved
after every chunk and a rerun with the same case and settings resumes from it.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
from collections.abc import Callable
from pathlib import Path

import numpy as np
import xarray as xr
from scipy.integrate import solve_ivp

from ..errors import CaseError, SimulationError
from ..model.case import InitialCondition
from ..results.names import data_array
from ..results.provenance import provenance
from ..system.spm import SPMSystem
from .stability import stability as stability_analysis
from .verdict import judge

LOG = logging.getLogger(__name__)
#: A velocity beyond this many current speeds (or r beyond it in Uc/L) means blow-up.
BLOWUP = 100.0
CHUNKS = 100  # progress and checkpoint intervals per run


def initial_state(system: SPMSystem, init: InitialCondition, eq: xr.Dataset) -> np.ndarray:
    """Initial state vector [SI] from an initial condition and the equilibria dataset."""
    if init.from_equilibrium is not None:
        k = init.from_equilibrium
        if k > eq.sizes["equilibrium"]:
            raise CaseError(f"simulation.initial.from_equilibrium: value {k} is not allowed: "
                            f"the case has {eq.sizes['equilibrium']} equilibria")
        base = eq.sel(equilibrium=k)
        x = float(base.x) + init.dx_m
        y = float(base.y) + init.dy_m
        psi = float(base.psi) + init.dpsi_rad
    else:
        x, y = float(init.x_m), float(init.y_m)
        psi = float(init.psi_rad or 0.0) + init.dpsi_rad
    u0, v0 = (float(a) for a in system.rest_velocities(psi))
    u = u0 if init.u_mps is None else init.u_mps
    v = v0 if init.v_mps is None else init.v_mps
    return np.array([x, y, psi, u, v, init.r_radps])


def _events(system: SPMSystem, tension_limit: float | None):
    lw = system.params()["working_length"]
    uc = system.params()["current_speed"]
    big_l = system.length_m

    def slack(t, y):
        return float(np.real(system.line(y).length_m)) - lw

    def limit(t, y):
        return float(np.real(system.line(y).tension_N)) - tension_limit

    def blowup(t, y):
        return BLOWUP - max(abs(y[3]) / uc, abs(y[4]) / uc, abs(y[5]) * big_l / uc)

    blowup.terminal = True
    events = [slack, blowup]
    if tension_limit is not None:
        events.append(limit)
    return events


def _key(system: SPMSystem, y0, t_end, rtol, dt, case_hash) -> str:
    text = json.dumps([system.case.name, case_hash, list(map(float, y0)), t_end, rtol, dt])
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _load_checkpoint(path: Path | None, key: str):
    if path is None or not path.exists():
        return None
    with np.load(path, allow_pickle=False) as data:
        if str(data["key"]) != key:
            return None
        return (list(data["t"]), list(data["y"]), list(data["ev_t"]), list(data["ev_kind"]))


def _save_checkpoint(path: Path | None, key, ts, ys, ev_t, ev_kind) -> None:
    if path is None:
        return
    tmp = path.with_name(path.name + ".tmp.npz")
    np.savez(tmp, key=key, t=np.asarray(ts), y=np.asarray(ys), ev_t=np.asarray(ev_t, float),
             ev_kind=np.asarray(ev_kind, dtype="U16"))
    os.replace(tmp, path)


def integrate(system: SPMSystem, y0: np.ndarray, t_end: float, dt: float, rtol: float,
              tension_limit: float | None = None,
              progress: Callable[[float], None] | None = None,
              checkpoint: Path | None = None, case_hash: str = ""):
    """Integrate from ``y0`` to ``t_end`` [s] with output every ``dt`` [s].

    Returns times, states (n, 6), event times, event kinds and a divergence message.
    Raises :class:`SimulationError` if the integrator fails or a state is not finite.
    """
    key = _key(system, y0, t_end, rtol, dt, case_hash)
    saved = _load_checkpoint(checkpoint, key)
    ts, ys, ev_t, ev_kind = saved or ([0.0], [np.asarray(y0, float)], [], [])
    atol = rtol * system.state_scales()
    events = _events(system, tension_limit)
    names = ["slack", "blowup", "tension_limit"]
    grid = np.arange(0.0, t_end + 0.5 * dt, dt)
    grid[-1] = min(grid[-1], t_end)
    bounds = np.unique(np.linspace(0, grid.size - 1, CHUNKS + 1).round().astype(int))
    diverged = ""
    for i0, i1 in zip(bounds[:-1], bounds[1:], strict=True):
        if grid[i1] <= ts[-1]:
            continue  # done before a restart
        with np.errstate(over="ignore", invalid="ignore"):  # rejected trial steps
            sol = solve_ivp(system.rhs, (grid[i0], grid[i1]), ys[-1], method="DOP853",
                            t_eval=grid[i0 + 1:i1 + 1], rtol=rtol, atol=atol, events=events)
        if sol.status == -1 or not np.all(np.isfinite(sol.y)):
            raise SimulationError(f"integration failed between t = {grid[i0]:.6g} s and "
                                  f"{grid[i1]:.6g} s: {sol.message}; try a smaller rtol or "
                                  "check the case")
        for i, times in enumerate(sol.t_events):
            ev_t += list(times)
            ev_kind += [names[i]] * len(times)
        ts += list(sol.t)
        ys += list(sol.y.T)
        if sol.status == 1 and sol.t_events[1].size:
            diverged = (f"velocities exceeded {BLOWUP:g} current speeds at "
                        f"t = {sol.t_events[1][0]:.6g} s")
            break
        _save_checkpoint(checkpoint, key, ts, ys, ev_t, ev_kind)
        if progress is not None:
            progress(grid[i1] / t_end)
    return np.asarray(ts), np.asarray(ys), np.asarray(ev_t), ev_kind, diverged


def simulate(system: SPMSystem, t_end_s: float | None = None,
             initial: InitialCondition | None = None, rtol: float | None = None,
             output_step_s: float | None = None, tension_limit_N: float | None = None,
             progress: Callable[[float], None] | None = None, checkpoint: Path | None = None,
             case_hash: str | None = None, stab: xr.Dataset | None = None) -> xr.Dataset:
    """Simulate the case from its (or the given) initial condition; returns the time series
    with events and a verdict on the long-run behaviour in the attributes."""
    settings = system.case.simulation
    t_end = float(t_end_s or settings.t_end_s)
    rtol = float(rtol or settings.rtol)
    pv = system.params()
    tscale = system.length_m / pv["current_speed"]
    dt = float(output_step_s or settings.output_step_s or tscale / 20.0)
    limit = tension_limit_N or settings.tension_limit_N or system.case.hawser.breaking_strength_N
    if t_end <= 0 or dt <= 0:
        raise CaseError(f"simulation: t_end {t_end} s and output step {dt} s must be > 0")
    stab = stability_analysis(system, case_hash=case_hash) if stab is None else stab
    _warn_output_step(stab, dt)
    y0 = initial_state(system, initial or settings.initial, stab)
    t, y, ev_t, ev_kind, diverged = integrate(system, y0, t_end, dt, rtol, limit, progress,
                                              checkpoint, case_hash or "")
    ds = _dataset(system, t, y, ev_t, ev_kind, tscale)
    ds = ds.assign(equilibrium_x_L=stab.x_L, equilibrium_y_L=stab.y_L,
                   equilibrium_stable=stab.stable)
    eq_nd = _nondim(system, np.stack([stab[s].values for s in system.state_names], axis=-1))
    signals = {"x": y[:, 0], "y": y[:, 1], "psi": y[:, 2], "tension": ds.tension.values}
    verdict = judge(t, _nondim(system, y), eq_nd, stab.stable.values, signals, diverged)
    ds.attrs.update(provenance("simulate", system.case.name, case_hash, method="DOP853",
                               rtol=rtol, output_step_s=dt, t_end_s=t_end,
                               initial=[float(a) for a in y0]))
    ds.attrs.update(verdict.attrs(tscale))
    if verdict.kind == "limit cycle":
        refined = _refine_cycle(system, y[-1], verdict.period_s)
        ds.attrs.update(refined)
        if refined["limit_cycle_shooting"] == "converged":
            moduli = sorted(refined["limit_cycle_floquet_moduli"], key=lambda m: abs(m - 1))
            ds.attrs["verdict_message"] += (
                f"; by shooting {refined['limit_cycle_period_shooting_s']:.6g} s, "
                f"{'stable' if refined['limit_cycle_stable'] else 'unstable'} "
                f"(largest other Floquet modulus {max(moduli[1:]):.3g})")
    ds.attrs.update(length_m=system.length_m, current_speed_mps=pv["current_speed"],
                    time_scale_s=tscale)
    if checkpoint is not None and checkpoint.exists():
        checkpoint.unlink()
    return ds


def _refine_cycle(system: SPMSystem, start: np.ndarray, period: float) -> dict:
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


def _warn_output_step(stab: xr.Dataset, dt: float) -> None:
    """Warn when the output step cannot resolve the shortest natural period."""
    periods = stab.natural_period.values
    finite = periods[np.isfinite(periods)]
    if finite.size and dt > finite.min() / 4.0:
        LOG.warning("output step %.4g s is more than a quarter of the shortest natural "
                    "period %.4g s: the output aliases the fastest mode (the integration "
                    "itself is error-controlled)", dt, finite.min())


def _nondim(system: SPMSystem, y: np.ndarray) -> np.ndarray:
    big_l, uc = system.length_m, system.params()["current_speed"]
    return y / np.array([big_l, big_l, 1.0, uc, uc, uc / big_l])


def _dataset(system: SPMSystem, t, y, ev_t, ev_kind, tscale) -> xr.Dataset:
    line = system.line(y.T)
    big_l = system.length_m
    pv = system.params()
    qscale = 0.5 * system.case.water_density_kgpm3 * big_l**2 * pv["current_speed"] ** 2
    ds = xr.Dataset(coords={"time": ("time", t, {"units": "s", "long_name": "time"})})
    ds = ds.assign_coords(time_nd=("time", t / tscale, {"units": "1",
                                                        "long_name": "time over L/Uc"}))
    for i, name in enumerate(system.state_names):
        ds[name] = data_array(name, ("time",), y[:, i])
    ds["line_length"] = data_array("line_length", ("time",), line.length_m)
    ds["tension"] = data_array("tension", ("time",), line.tension_N)
    ds["line_angle"] = data_array("line_angle", ("time",), line.gamma_rad)
    ds["x_L"] = data_array("x_L", ("time",), y[:, 0] / big_l)
    ds["y_L"] = data_array("y_L", ("time",), y[:, 1] / big_l)
    ds["tension_nd"] = data_array("tension_nd", ("time",), line.tension_N / qscale)
    ds["event_time"] = xr.DataArray(np.asarray(ev_t, float), dims="event",
                                    attrs={"units": "s", "long_name": "event time"})
    ds["event_kind"] = xr.DataArray(np.asarray(ev_kind, dtype=object), dims="event",
                                    attrs={"long_name": "slack, tension_limit or blowup"})
    return ds
