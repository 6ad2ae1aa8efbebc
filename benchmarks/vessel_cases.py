"""Every bundled vessel case (and the IEA semi with ``--drag``) through ``moorsim
simulate``, in one run: the real-time factor of each and the ratio of the slowest to
``iea15-semi-jonswap`` (issue 22: target >= 1/3).

Each case is simulated twice from the command line, a short record and a 3-hour one
past its own end time (its own step, radiation, lines, waves ...), in fresh processes
with warm numba caches (one untimed run first); the real-time factor is the marginal
cost per simulated second, ``(T_long - T_short) / (t_long - t_short)``, so what every
run pays once (loading, the equilibrium and its stability, compiling nothing) is left
out, as in the issue's table. The wall time of the 3-hour run alone is printed beside it.

    .venv/bin/python benchmarks/vessel_cases.py [--smoke]

``--smoke``: the IEA case alone, 10 s and 40 s, unwarmed (not a measurement).
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _timing import smoke_args  # noqa: E402

CASES = ("iea15-semi-jonswap", "iea15-semi-jonswap --drag", "iea15-semi-decay",
         "garzarios1997-fpso-waves", "oes-sphere-decay", "vanoortmerssen-tanker-free",
         "vanoortmerssen-tanker-jetty", "wang2007-spm-waves")
LONG, SHORT = 10800.0, 600.0
MOORSIM = str(Path(sys.executable).with_name("moorsim"))


def run(case: str, t_end: float, out: Path) -> float:
    """Wall time [s] of ``moorsim simulate CASE --t-end t_end -o out``."""
    name, *flags = case.split()
    cmd = [MOORSIM, "simulate", name, "--t-end", f"{t_end:g}", "-o", str(out), *flags]
    t0 = time.perf_counter()
    done = subprocess.run(cmd, capture_output=True, text=True, env=os.environ.copy())
    wall = time.perf_counter() - t0
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed ({done.returncode}): "
                         f"{done.stderr.strip()[-500:]}")
    return wall


def main() -> None:
    smoke, _ = smoke_args()
    cases = CASES[:1] if smoke else CASES  # smoke: one case, nothing warmed
    long, short = (40.0, 10.0) if smoke else (LONG, SHORT)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for case in cases:
            out = Path(tmp) / "run.nc"
            if not smoke:  # warm: the kernels compiled or loaded, the hydro cached
                run(case, short, out)
            t_short = run(case, short, out)
            t_long = run(case, long, out)
            rate = (long - short) / max(t_long - t_short, 1e-9)
            rows.append((case, t_short, t_long, rate))
            print(f"{case:32s} {short:6.0f} s in {t_short:7.2f} s, {long:6.0f} s in "
                  f"{t_long:7.2f} s: {rate:9.0f}x real time", flush=True)
    base = next(r[3] for r in rows if r[0] == "iea15-semi-jonswap")
    slow = min(rows, key=lambda r: r[3])
    print(f"\n{'case':32s} {'x real time':>12s} {'vs IEA':>8s}")
    for case, _, _, rate in rows:
        print(f"{case:32s} {rate:12.0f} {rate / base:8.2f}")
    print(f"\nslowest: {slow[0]} at {slow[3]:.0f}x, ratio to iea15-semi-jonswap "
          f"{slow[3] / base:.2f} (target >= 0.33)")


if __name__ == "__main__":
    main()
