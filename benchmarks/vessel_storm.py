"""A 3-hour storm of a 6-DOF vessel on 8 catenary legs: moorsim against its floor and a
hand-written numpy/scipy model of the same equations, in the same run (issue 11).

The vessel: the IEA-15 UMaine semi of ``iea15-semi-jonswap`` (WAMIT database, state-space
radiation of order 170), here on 8 catenary legs (the bundled leg, 850 m of 333 mm chain
in 200 m of water, repeated every 45 degrees), in a JONSWAP sea Hs 6 m, Tp 10 s from
ahead discretised into 200 components, all six DOFs free, RK4 at 0.25 s.

Printed, each measured in this run (moorsim, its integration and the floor: best of 3):
* ``moorsim simulate``: the whole analysis a user runs (stability, the 3-hour record at
  the output step, statistics and the frequency-domain check); target >= 5,000x real time;
* the integration alone (the compiled sweep);
* the floor: the direct convolution's memory cost alone, the radiation force of
  Cummins' equation from a 60 s kernel (36 DOF pairs, the history at the step), four
  evaluations per RK4 step, compiled, with no other load; target: the state-space run
  within 10x of it;
* the convolution variant (radiation by direct convolution, the reference Python
  path), measured over 600 s and quoted per simulated second;
* a plain numpy/scipy ``solve_ivp`` (RK45, rtol 1e-6) of the same equations, written
  as a user would (vectorised numpy loads, moorsim's compiled catenary), over 600 s;
  its standard deviations are compared with moorsim's over the same 600 s.
The 0.25 s step is justified in the same run: the standard deviations of surge, heave
and pitch over 1,200 s at 0.25 s and at 0.05 s are printed side by side.

    .venv/bin/python benchmarks/vessel_storm.py [--smoke]

``--smoke``: 20 components, 30 s instead of 3 hours, 10 s for the variants and 12 s for
the step check, each timed once, nothing warmed.
"""

from __future__ import annotations

import dataclasses
import math
import tempfile
import time
from pathlib import Path

import numba
import numpy as np
import yaml
from _timing import smoke_args
from scipy.integrate import solve_ivp

import moorsim.cases
from moorsim import api
from moorsim.analysis.simulate import simulate
from moorsim.hydro.transfer import heading_weights
from moorsim.io.casefile import read_raw
from moorsim.lines.loads6_kernel import loads6
from moorsim.numerics.memory import _history_sum
from moorsim.system.vessel import VesselSystem

SMOKE = smoke_args()[0]
STEP, T_END, SHORT = 0.25, 30.0 if SMOKE else 10800.0, 10.0 if SMOKE else 600.0
REPEAT = 1 if SMOKE else 3  # best of: moorsim, its integration and the floor
COMPONENTS = 20 if SMOKE else 200
SETTLE, CHECK = (2.0, 12.0) if SMOKE else (100.0, 1200.0)  # std after SETTLE; step check
DATA = Path(moorsim.cases.__file__).parent / "data" / "iea15-semi"


def storm_case(directory: Path) -> Path:
    """The 8-leg storm case file, written into ``directory``."""
    raw = read_raw("iea15-semi-jonswap")
    raw["name"] = "iea15-semi-8legs-storm"
    raw["hydro"]["wamit"] = str(DATA / "IEA-15-240-RWT-UMaineSemi")
    leg = raw["mooring"]["lines"][0]
    lines = []
    for k in range(8):
        a = math.radians(180.0 + 45.0 * k)
        lines.append({"name": f"L{k + 1}", "type": leg["type"], "length_m": 850.0,
                      "anchor_m": [837.6 * math.cos(a), 837.6 * math.sin(a), -200.0],
                      "fairlead_m": [58.0 * math.cos(a), 58.0 * math.sin(a), -14.0]})
    raw["mooring"]["lines"] = lines
    raw["waves"]["n_components"] = COMPONENTS
    raw["simulation"].update({"t_end_s": T_END, "output_step_s": 0.5,
                              "time_step_s": STEP})
    path = directory / "storm.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    return path


def timed(job, repeat: int = 1):
    """(result, best wall time [s] of ``repeat`` calls)."""
    best = math.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = job()
        best = min(best, time.perf_counter() - t0)
    return out, best


@numba.njit(cache=True)
def _convolution_only(kh: np.ndarray, v: np.ndarray, h: float) -> float:
    """The memory force four times per step over the record ``v`` (n, 6), nothing else."""
    keep = (kh.shape[0] + 1) // 2 + 2
    acc = 0.0
    for n in range(v.shape[0]):
        lo = max(0, n + 1 - keep)
        hist = v[lo:n + 1]
        for c2 in (0, 1, 1, 2):
            acc += _history_sum(kh, hist, hist.shape[0] - 1, c2, h)[0]
    return acc


def floor(system: VesselSystem, velocities: np.ndarray) -> float:
    """Wall time [s] of the convolution memory alone over the record."""
    conv = VesselSystem(dataclasses.replace(system.case, radiation="convolution"))
    kh = conv.memory_kernel(0.5 * STEP)
    _convolution_only(kh, velocities[:50], STEP)
    return timed(lambda: _convolution_only(kh, velocities, STEP), REPEAT)[1]


def _parts(system: VesselSystem):
    """(radiation state space, excitation table (n, n_heading, 6) at the components'
    frequencies, its headings [rad], trim (6,)) of the system's frozen data."""
    terms = getattr(system, "terms", None)
    if terms is None:  # a System before the load terms
        return system._ss, system._xc, system._table.heading, system._trim
    from moorsim.system.terms.radiation import StateSpaceRadiation
    from moorsim.system.terms.waves import WaveExcitation

    excitation = terms.find(WaveExcitation)
    return (terms.find(StateSpaceRadiation).ss, excitation.xc, excitation.table.heading,
            system.trim)


def by_hand(system: VesselSystem):
    """The same equations as a user would write them for ``solve_ivp``."""
    ss, table, heading, trim = _parts(system)
    case, body, w = system.case, system.case.body, system.case.waves
    a = case.mooring.arrays()
    minv = np.linalg.inv(body.rigid_mass() + body.added_mass_inf())
    c_hyd, m = np.asarray(body.hydrostatics, float), body.mass_kg
    cb, sb = np.cos(w.direction), np.sin(w.direction)
    rows, lines = np.arange(w.omega.size), np.empty(6)

    def rhs(t, y):
        pos, nu, z = y[:6], y[6:12], y[12:]
        psi = pos[5]
        ramp = 1.0 if t >= w.ramp_s else 0.5 * (1 - np.cos(np.pi * t / w.ramp_s))
        i0, i1, wt = heading_weights(heading, w.direction - psi)
        x = (1 - wt)[:, None] * table[rows, i0] + wt[:, None] * table[rows, i1]
        ph = w.phase + w.wavenumber * (pos[0] * cb + pos[1] * sb) - w.omega * t
        f = ramp * np.real(np.sum(x * (w.amplitude * np.exp(1j * ph))[:, None], axis=0))
        loads6(pos, a["fair"], a["anchor"], a["L"], a["ea"], a["w"], a["cb"], lines)
        e = lines + trim
        c, s = np.cos(psi), np.sin(psi)
        f += np.array([c * e[0] + s * e[1], -s * e[0] + c * e[1], e[2],
                       c * e[3] + s * e[4], -s * e[3] + c * e[4], e[5]])
        eta = np.array([0.0, 0.0, pos[2], pos[3], pos[4], 0.0])
        f += -c_hyd @ eta - ss.C @ z + np.array([m * nu[1] * nu[5], -m * nu[0] * nu[5],
                                                   0, 0, 0, 0])
        dpos = np.concatenate([[c * nu[0] - s * nu[1], s * nu[0] + c * nu[1]], nu[2:]])
        return np.concatenate([dpos, minv @ f, ss.A @ z + ss.B @ nu])

    return rhs


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        loaded, t_load = timed(lambda: api.load(str(storm_case(Path(tmp)))))
    system = loaded.system
    print(f"case: 8 legs, {system.case.waves.omega.size} components, "
          f"{len(system.state_names)} states; load (database cached) {t_load:.2f} s")
    if not SMOKE:
        simulate(system, t_end_s=20.0)  # compiles or loads the cached kernels
    ds, t_sim = timed(lambda: simulate(system), REPEAT)
    y0 = np.zeros(len(system.state_names))
    step = system.stepper("RK4")
    states, t_int = timed(lambda: step(0.0, y0, STEP, int(T_END / STEP)), REPEAT)
    t_floor = floor(system, np.ascontiguousarray(states[:, 6:12]))
    conv = VesselSystem(dataclasses.replace(system.case, radiation="convolution"))
    _, t_conv = timed(lambda: simulate(conv, t_end_s=SHORT))
    rhs = by_hand(system)
    hand, t_hand = timed(lambda: solve_ivp(rhs, (0.0, SHORT), y0, rtol=1e-6,
                                           atol=1e-6, t_eval=np.arange(0.0, SHORT, 0.5)))
    rows = [("moorsim simulate (state space, compiled)", t_sim, T_END),
            ("  integration alone", t_int, T_END),
            ("floor: convolution memory alone", t_floor, T_END),
            ("convolution variant (reference path)", t_conv, SHORT),
            ("numpy/scipy solve_ivp by hand (RK45)", t_hand, SHORT)]
    print(f"\n{'variant':44s} {'wall [s]':>9s} {'record [s]':>10s} {'x real time':>12s}")
    for name, wall, rec in rows:
        print(f"{name:44s} {wall:9.3f} {rec:10.0f} {rec / wall:12.0f}")
    print(f"\nsimulate: {T_END / t_sim:.0f}x real time (target >= 5000x); "
          f"{t_sim / t_floor:.1f}x the floor (target <= 10x); "
          f"integration alone {t_int / t_floor:.1f}x the floor")
    print(f"per simulated second: convolution variant {t_conv / SHORT * T_END / t_sim:.0f}x "
          f"and solve_ivp by hand {t_hand / SHORT * T_END / t_sim:.0f}x moorsim's cost")
    check_hand(system, hand)
    check_step(system)


def check_hand(system: VesselSystem, hand) -> None:
    """The hand-written model's standard deviations against moorsim's over ``SHORT`` (600 s)."""
    ours = simulate(system, t_end_s=SHORT, output_step_s=0.5)
    keep = hand.t >= SETTLE
    for name, k in (("surge", 0), ("heave", 2), ("pitch", 4)):
        a = hand.y[k][keep].std()
        b = ours[system.state_names[k]].values[ours.time.values >= SETTLE].std()
        print(f"std {name:5s} {SETTLE:.0f}-{SHORT:.0f} s: solve_ivp {a:.5g}, moorsim {b:.5g} "
              f"({abs(a - b) / b:.1e} relative)")


def check_step(system: VesselSystem) -> None:
    """Standard deviations over ``CHECK`` (1,200 s) at the benchmark step and at 0.05 s,
    after the first sixth."""
    step = system.stepper("RK4")
    y0 = np.zeros(len(system.state_names))
    out = {}
    for h in (STEP, 0.05):
        s = step(0.0, y0, h, int(CHECK / h))[int(CHECK / 6 / h):]
        out[h] = s[:, [0, 2, 4]].std(axis=0)
    rel = np.abs(out[STEP] - out[0.05]) / out[0.05]
    print(f"std surge/heave/pitch {CHECK / 6:.0f}-{CHECK:.0f} s at {STEP} s vs 0.05 s: relative "
          f"differences {rel[0]:.1e} {rel[1]:.1e} {rel[2]:.1e}")


if __name__ == "__main__":
    main()
