"""Frequency-domain screening of one vessel: sea states per second (issue 11 target:
at least 1,000), against calling the one-sea-state ``response`` in a loop, the way a
user would screen without it, in the same run.

The vessel: ``iea15-semi-jonswap`` (IEA-15 semi on its three catenaries, WAMIT
database). Sea states: long-crested JONSWAP (DNV gamma), Hs 1-12 m, Tp 4-20 s, four
headings, 400 frequencies. Also printed: the same with a quadratic heave damping, where
each sea state needs its own stochastic linearisation.

    .venv/bin/python benchmarks/vessel_screening.py [--smoke]

``--smoke``: 50 frequencies, 100 sea states (20 with the quadratic damping), a loop of 1,
not warmed.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np
from _timing import smoke_args

from moorsim import api
from moorsim.analysis.frequency import response
from moorsim.analysis.screening import screen
from moorsim.physics.waves import jonswap
from moorsim.system.vessel import VesselSystem


def sea_states(n: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    return (rng.uniform(1.0, 12.0, n), rng.uniform(4.0, 20.0, n),
            rng.choice(np.radians([0.0, 30.0, 60.0, 90.0]), n))


def rate(job, n: int) -> float:
    t0 = time.perf_counter()
    job()
    return n / (time.perf_counter() - t0)


def main(smoke: bool = False) -> None:
    n_w, n_fast, n_loop, n_quad = (50, 100, 1, 20) if smoke else (400, 10_000, 50, 2000)
    system = api.load("iea15-semi-jonswap").system
    w = np.linspace(0.05, 3.5, n_w)
    if not smoke:
        screen(system, 6.0, 10.0, omega=w)  # warm: numba caches, database
    hs, tp, hd = sea_states(n_fast)
    fast = rate(lambda: screen(system, hs, tp, hd, omega=w), hs.size)
    loop = rate(lambda: [response(system, w, jonswap(w, h, t), b) for h, t, b in
                         zip(hs[:n_loop], tp[:n_loop], hd[:n_loop], strict=True)], n_loop)
    body = dataclasses.replace(system.case.body,
                               quadratic_damping=np.array([0, 0, 4e6, 0, 0, 0.0]))
    damped = VesselSystem(dataclasses.replace(system.case, body=body))
    quad = rate(lambda: screen(damped, hs[:n_quad], tp[:n_quad], hd[:n_quad], omega=w),
                n_quad)
    print(f"{'variant':52s} {'sea states/s':>12s}")
    print(f"{f'moorsim screen, {n_fast:,} sea states':52s} {fast:12.0f}")
    print(f"{f'response() per sea state in a loop ({n_loop})':52s} {loop:12.0f}")
    print(f"{f'moorsim screen with quadratic heave damping ({n_quad:,})':52s} {quad:12.0f}")
    print(f"\nscreen: {fast:.0f} sea states/s (target >= 1000), {fast / loop:.0f}x the loop; "
          f"with quadratic damping {quad:.0f}/s ({'meets' if quad >= 1000 else 'misses'} "
          "the target)")


if __name__ == "__main__":
    main(smoke_args()[0])
