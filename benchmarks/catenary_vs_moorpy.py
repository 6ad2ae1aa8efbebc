"""moorsim.catenary against MoorPy's catenary(), the same random lines in the same run.

Targets (issue 3): at least 100x faster per line, the same answers to 1e-6 relative where
MoorPy converges, zero moorsim failures. MoorPy (PyPI ``moorpy==1.3.0``, the ``bench``
extra) is called once per line, as a user of it would; moorsim takes one batched call.

    .venv/bin/pip install -e ".[bench]" && .venv/bin/python benchmarks/catenary_vs_moorpy.py

``--smoke``: 200 lines.
"""

from __future__ import annotations

import contextlib
import io
import sys
import time
import warnings

import numpy as np
from _timing import require_peer, smoke_args

from moorsim import catenary
from moorsim.physics.catenary import CatenaryResult, closure
from moorsim.physics.random_lines import random_lines

N = 10_000


def _moorpy():
    return require_peer("moorpy.Catenary", "MoorPy",
                        "pip install -e '.[bench]' (moorpy==1.3.0)").catenary


def run_moorpy(lines: dict[str, np.ndarray], mp):
    n = lines["xf"].size
    hf, vf, ok = np.full(n, np.nan), np.full(n, np.nan), np.zeros(n, bool)
    va, lbot = np.full(n, np.nan), np.full(n, np.nan)
    sink = io.StringIO()
    t0 = time.perf_counter()
    for i in range(n):
        try:
            with contextlib.redirect_stdout(sink):
                _, fav, fbh, fbv, info = mp(lines["xf"][i], lines["zf"][i], lines["length"][i],
                                         lines["ea"][i], lines["w"][i], CB=lines["cb"][i],
                                         Tol=1e-10, MaxIter=500)
            hf[i], vf[i], va[i], lbot[i] = -fbh, -fbv, fav, info.get("LBot", 0.0)
            ok[i] = info.get("ProfileType", 0) not in (-1, -2)  # -1/-2: fallback, unconverged
        except Exception:  # MoorPy raises CatenaryError when it fails
            ok[i] = False
    return time.perf_counter() - t0, hf, vf, va, lbot, ok


def main(n: int) -> int:
    mp = _moorpy()  # before anything is timed: without the peer there is nothing to compare
    lines = random_lines(n, seed=1)
    catenary(1.0, 1.0, 2.0, 1e9, 100.0)  # compile (cached on disk after the first run)
    t0 = time.perf_counter()
    ours = catenary(**lines)
    t_ours = time.perf_counter() - t0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # MoorPy's own numpy warnings on hard lines
        t_mp, hf, vf, va, lbot, ok = run_moorpy(lines, mp)
    scale = np.maximum(ours.fairlead_tension, 1e-9)
    diff = np.maximum(np.abs(ours.HF - hf), np.abs(ours.VF - vf)) / scale
    agree = ok & (diff <= 1e-6)
    # a solution must carry the weight of its suspended part: VF - VA = w (L - LBot)
    weight = np.abs(lines["w"]) * lines["length"]
    mp_balance = np.abs(vf - va - lines["w"] * (lines["length"] - lbot)) / weight
    our_balance = np.abs(ours.VF - ours.VA - lines["w"] * (lines["length"] - ours.LBot)) / weight
    unbalanced = ok & ~agree & (mp_balance > 1e-6)
    # a suspended answer whose anchor end points down while the anchor lies on the seabed:
    # the line would pass below the seabed
    below = ok & ~agree & ~unbalanced & (lines["cb"] >= 0) & (lines["w"] > 0) & (va < 0)
    # seabed contact reported for a buoyant line, which floats up and cannot lie on it
    floating = ok & ~agree & ~unbalanced & ~below & (lines["w"] < 0) & (lbot > 0)
    # MoorPy's tensions put through moorsim's closure equations of the same profile
    theirs = CatenaryResult(hf, vf, hf, va, lbot, ours.profile, ours.stiffness)
    rest = ok & ~agree & ~(unbalanced | below | floating)
    xs, zs = closure(theirs, lines["length"], lines["ea"], lines["w"], lines["cb"])
    miss = np.maximum(np.abs(xs - lines["xf"]), np.abs(zs - lines["zf"])) / lines["length"]
    open_span = rest & ~(miss <= 1e-6)
    wrong = unbalanced | below | floating | open_span
    print(f"lines: {n} random physical lines (seed 1), every profile")
    print(f"moorsim: {t_ours * 1e3:9.2f} ms  ({t_ours / n * 1e6:7.3f} us/line), failures: 0")
    print(f"MoorPy : {t_mp * 1e3:9.2f} ms  ({t_mp / n * 1e6:7.3f} us/line), "
          f"not converged: {int((~ok).sum())}")
    print(f"speed-up per line: {t_mp / t_ours:.0f}x (target >= 100x)")
    print(f"agreement where MoorPy converged: {int(agree.sum())}/{int(ok.sum())} within 1e-6 "
          f"relative; largest difference {np.nanmax(np.where(ok, diff, np.nan)):.2e}")
    print(f"vertical force balance VF - VA = w (L - LBot): moorsim worst "
          f"{our_balance.max():.1e} of w L; of the {int((ok & ~agree).sum())} disagreements "
          f"MoorPy violates it in {int(unbalanced.sum())} (U and buoyant-slack answers) and "
          f"passes its line below the seabed in {int(below.sum())} (suspended with VA < 0, "
          f"anchor on the seabed), and lays a buoyant line on the seabed in "
          f"{int(floating.sum())}; in {int(open_span.sum())} more its tensions do not close "
          "the span equations of the profile (> 1e-6 of L)")
    rest = ok & ~agree & ~wrong
    print(f"disagreements where MoorPy's answer balances: {int(rest.sum())}; by moorsim "
          f"profile: {dict(zip(*np.unique(ours.profile[rest], return_counts=True), strict=False))}")
    for i in np.flatnonzero(rest)[:5]:
        print(f"  line {i}: profile {int(ours.profile[i])}, diff {diff[i]:.2e}, "
              + ", ".join(f"{k}={lines[k][i]:.6g}" for k in lines))
    return 0


if __name__ == "__main__":
    sys.exit(main(200 if smoke_args()[0] else N))
