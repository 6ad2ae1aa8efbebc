"""Static equilibrium of moored vessels: moorsim against MoorPy's solveEquilibrium.

Target (issue 3): at least 20x faster and the same position to 1e-6 m, for a 3-line
spread-moored vessel and a 4-line turret vessel (turret locked, as MoorPy has no turret
bearing), in the same run, the same lines (moorsim's line type pushed into MoorPy), the
same steady load, from the same start. MoorPy's line and solver tolerances are tightened
(1e-10 m) so that both codes solve to the same accuracy.

    .venv/bin/pip install -e ".[bench]" && .venv/bin/python benchmarks/statics_vs_moorpy.py

``--smoke``: each code timed over a few solves.
"""

from __future__ import annotations

import contextlib
import io
import sys

import numpy as np
from _timing import median_time, require_peer, smoke_args

from moorsim.lines.linetypes import line_type
from moorsim.lines.system import solve_statics
from moorsim.model.lines import MooringLine, MooringSystem, Turret

DEPTH, LOAD = 200.0, (2.0e5, 3.0e4, 1.0e6)
INSTALL = "pip install -e '.[bench]' (moorpy==1.3.0)"


def spread() -> MooringSystem:
    chain = line_type("chain", 0.12)
    lines = []
    for i, deg in enumerate((0.0, 120.0, 240.0)):
        a = np.radians(deg)
        lines.append(MooringLine(f"S{i + 1}", chain, 850.0, (800 * np.cos(a), 800 * np.sin(a),
                                 -DEPTH), (40 * np.cos(a), 15 * np.sin(a), -10.0)))
    return MooringSystem(DEPTH, tuple(lines))


def turret() -> MooringSystem:
    chain = line_type("chain", 0.12)
    lines = []
    for i, deg in enumerate((45.0, 135.0, 225.0, 315.0)):
        a = np.radians(deg)
        lines.append(MooringLine(f"T{i + 1}", chain, 850.0, (100 + 800 * np.cos(a),
                                 800 * np.sin(a), -DEPTH), (7 * np.cos(a), 7 * np.sin(a), -10.0)))
    return MooringSystem(DEPTH, tuple(lines), Turret((100.0, 0.0), locked=True))


def moorpy_system(ms: MooringSystem):
    """The same vessel in MoorPy: a body free in surge, sway and yaw."""
    moorpy = require_peer("moorpy", "MoorPy", INSTALL)
    require_peer("moorpy.line", "MoorPy", INSTALL)
    moorpy.line.Line.staticSolve.__defaults__ = (False, 1e-10, 0)  # tight catenary closure
    mp = moorpy.System(depth=ms.depth, rho=ms.rho, g=ms.g)
    body = mp.addBody(0, np.zeros(6), DOFs=[0, 1, 5], f6Ext=np.array([*LOAD[:2], 0, 0, 0,
                                                                      LOAD[2]]))
    lt = ms.lines[0].line_type
    mp.setLineType(dnommm=lt.d_nom * 1000, material="chain", name="chain")
    mp.lineTypes["chain"].update(m=lt.mass_per_m, EA=lt.ea, d_vol=lt.d_vol,
                                 w=lt.weight_in_water(ms.rho, ms.g), MBL=lt.mbl)
    offset = np.zeros(2) if ms.turret is None else np.asarray(ms.turret.position)
    for ln in ms.lines:
        anchor = mp.addPoint(1, np.array(ln.anchor))
        rel = np.array([ln.fairlead[0] + offset[0], ln.fairlead[1] + offset[1], ln.fairlead[2]])
        fair = mp.addPoint(1, rel)
        body.attachPoint(fair.number, rel)
        mp.addLine(ln.length, "chain", pointA=anchor.number, pointB=fair.number)
    mp.initialize()
    return mp, body


def compare(name: str, ms: MooringSystem, repeat: tuple[int, int]) -> tuple[float, float]:
    q0 = np.zeros(3)  # the same start for both codes: at the origin, heading 0
    solve_statics(ms, LOAD, q0)  # warm the compiled kernels
    ours = solve_statics(ms, LOAD, q0)
    t_ours = median_time(lambda: solve_statics(ms, LOAD, q0), repeat[0])
    mp, body = moorpy_system(ms)

    def run_moorpy():
        body.setPosition(np.array([q0[0], q0[1], 0, 0, 0, q0[2]]))
        with contextlib.redirect_stdout(io.StringIO()):  # MoorPy prints its iterations
            mp.solveEquilibrium(tol=1e-10, maxIter=500)

    t_mp = median_time(run_moorpy, repeat[1])
    theirs = body.r6[[0, 1, 5]]
    dpos = np.abs(ours.q[:2] - theirs[:2]).max()
    print(f"{name:8s} moorsim {t_ours * 1e3:8.3f} ms ({ours.iterations} Newton steps)   "
          f"MoorPy {t_mp * 1e3:8.2f} ms   speed-up {t_mp / t_ours:6.1f}x (target >= 20x)")
    print(f"{'':8s} position moorsim ({ours.q[0]:.9f}, {ours.q[1]:.9f}) m, heading "
          f"{ours.q[2]:.12f} rad; MoorPy ({theirs[0]:.9f}, {theirs[1]:.9f}) m, "
          f"{theirs[2]:.12f} rad; |dx| max {dpos:.2e} m (target 1e-6 m)")
    return t_mp / t_ours, dpos


def main(smoke: bool) -> int:
    require_peer("moorpy", "MoorPy", INSTALL)  # before anything is timed
    repeat = (5, 1) if smoke else (200, 5)
    results = [compare("spread", spread(), repeat), compare("turret", turret(), repeat)]
    ok = all(r >= 20 and d <= 1e-6 for r, d in results)
    print("targets met" if ok else "targets MISSED")
    return 0


if __name__ == "__main__":
    sys.exit(main(smoke_args()[0]))
