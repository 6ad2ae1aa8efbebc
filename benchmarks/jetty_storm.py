"""The jetty tanker in a 3-hour irregular sea: moorsim with quasi-static lines against
the same case with its jetty lines in MoorDyn, in the same run (issue 12).

The case: ``vanoortmerssen-tanker-jetty`` as bundled (van Oortmerssen's 200 000 dwt
tanker at an open jetty on four lines, each two wires with nylon tails, and two stiff
fenders with friction; the thesis's Pierson-Moskowitz beam sea Hs 2.6 m, T1 8.9 s, with
slowly varying drift, but in 100 equal-energy components over 0.3-1.2 rad/s rather than
the thesis's 15-band comb, which repeats every 251 s; state-space radiation; RK4 at the
case's 0.2 s), run for 3 hours.

Printed, each measured in this run:
* ``moorsim simulate`` with quasi-static lines through :mod:`moorsim.analysis.simulate`
  (stability, the 3-hour record, outputs, statistics and the frequency-domain check),
  best of 3, and its real-time factor against the target of 5,000x;
* the integration alone (the compiled sweep), best of 3;
* the same case with ``mooring.line_dynamics: moordyn`` (the jetty lines in MoorDyn,
  fenders in moorsim, MoorDyn's step 2e-4 s: at 1e-3 s the stiff wire-and-tail lines
  blow up within two minutes), timed over a shorter stretch (``SHORT``) and scaled to
  3 hours per simulated second (the MoorDyn cost is uniform in time), once;
* the ratio of the two, and the two runs' sway and roll standard deviations and
  largest jetty tension over the same stretch (the same case, not a different one).
The machine may be shared: the load average is printed beside the numbers, and the
real-time factors by this process's CPU time (which leaves out the waiting for a core)
beside the wall-clock ones.

    .venv/bin/python benchmarks/jetty_storm.py [--smoke]

``--smoke``: 30 s instead of 3 hours, 2 s of MoorDyn, each timed once, nothing warmed.
"""

from __future__ import annotations

import math
import os
import time

import numpy as np
from _timing import require_peer, smoke_args

from moorsim import api
from moorsim.analysis.simulate import simulate

CASE, T_END, SHORT = "vanoortmerssen-tanker-jetty", 10800.0, 300.0
REPEAT = 3
SEA = ["waves.n_components=100", "waves.discretisation=equal-area",
       "waves.omega_range_radps=[0.3,1.2]"]
MOORDYN = [*SEA, "mooring.line_dynamics=moordyn", "mooring.moordyn.time_step_s=2e-4"]


CPU = {}  # label -> best process CPU time [s] of the timed job


def timed(job, repeat: int = 1, label: str = ""):
    """(result, best wall time [s] of ``repeat`` calls); the best CPU time of this
    process in ``CPU[label]`` (on a shared machine the wall time includes waiting for a
    core, the CPU time does not)."""
    best, cpu, out = math.inf, math.inf, None
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        out = job()
        best = min(best, time.perf_counter() - t0)
        cpu = min(cpu, time.process_time() - c0)
    CPU[label] = cpu
    return out, best


def compare(quasi, dynamic, short: float = SHORT) -> None:
    """Sway, roll and the largest jetty tension of both runs over the first ``SHORT``."""
    keep = quasi.time.values <= short
    for name in ("y", "roll"):
        a, b = quasi[name].values[keep].std(), dynamic[name].values.std()
        print(f"std {name:4s} 0-{short:.0f} s: quasi-static {a:.5g}, MoorDyn {b:.5g}")
    a = quasi.jetty_tension.values[:, keep].max()
    b = dynamic.jetty_tension.values.max()
    print(f"largest jetty tension 0-{short:.0f} s: quasi-static {a:.4g} N, MoorDyn {b:.4g} N")


def main(smoke: bool = False) -> None:
    require_peer("moordyn", "MoorDyn", "pip install -e '.[dynamic]' (moordyn==2.3.8)")
    t_end, short, repeat = (30.0, 2.0, 1) if smoke else (T_END, SHORT, REPEAT)
    system = api.load(CASE, overrides=SEA).system
    y0 = np.zeros(len(system.state_names))
    print(f"case {CASE}: {system.case.waves.omega.size} components, "
          f"{len(system.state_names)} states, RK4 at {system.case.simulation.output_step_s} s;"
          f" load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    if not smoke:
        simulate(system, t_end_s=20.0)  # compiles or loads the cached kernels
    quasi, t_sim = timed(lambda: simulate(system, t_end_s=t_end), repeat, "quasi")
    step = system.stepper("RK4")
    h = system.case.simulation.output_step_s
    _, t_int = timed(lambda: step(0.0, y0, h, int(round(t_end / h))), repeat, "sweep")
    dyn_system = api.load(CASE, overrides=MOORDYN).system
    dynamic, t_md = timed(lambda: simulate(dyn_system, t_end_s=short), 1, "moordyn")
    t_md_end = t_md * t_end / short
    rows = [("moorsim simulate, quasi-static lines", t_sim, t_end),
            ("  integration alone (compiled sweep)", t_int, t_end),
            (f"MoorDyn-coupled simulate ({short:.0f} s, scaled)", t_md_end, t_end)]
    print(f"\n{'variant':46s} {'wall [s]':>9s} {'record [s]':>10s} {'x real time':>12s}")
    for name, wall, rec in rows:
        print(f"{name:46s} {wall:9.3f} {rec:10.0f} {rec / wall:12.0f}")
    print(f"\nquasi-static: {t_end / t_sim:.0f}x real time (target >= 5000x); "
          f"MoorDyn-coupled: {t_end / t_md_end:.1f}x real time (measured over {short:.0f} s "
          f"and scaled to {t_end:.0f} s); quasi-static / MoorDyn cost ratio "
          f"{t_md_end / t_sim:.0f}x; load average now {os.getloadavg()[0]:.1f}")
    print(f"by this process's CPU time (no waiting for a core): quasi-static "
          f"{t_end / CPU['quasi']:.0f}x, its sweep {t_end / CPU['sweep']:.0f}x, MoorDyn-"
          f"coupled {short / CPU['moordyn']:.1f}x real time")
    compare(quasi, dynamic, short)


if __name__ == "__main__":
    main(smoke_args()[0])
