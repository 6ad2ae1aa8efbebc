"""Cost of the full stability analysis against one 75 L/Uc simulation, same case, same run.

Target (issue 2): the stability analysis of a case (every equilibrium, eigenvalues,
eigenvectors, classification, as a dataset) costs less than 1/100 of one simulation of
75 nondimensional time units (the span of the paper's figures) of the same case.

    .venv/bin/python benchmarks/spm_stability.py [case ...]

``--smoke``: the first case only (bernitsas1986-spm1 by default), a 10 L/Uc simulation,
each timed once.
"""

from __future__ import annotations

import sys

from _timing import median_time, smoke_args

from moorsim import api
from moorsim.analysis.simulate import simulate
from moorsim.analysis.stability import stability


def main(names: list[str], repeat: tuple[int, int] = (20, 3), span: float = 75.0) -> int:
    worst = 0.0
    print(f"{'case':22s} {'stability [ms]':>15s} {f'simulation {span:g} L/Uc [s]':>23s} "
          f"{'ratio':>8s}  verdict")
    for name in names:
        loaded = api.load(name)
        system = loaded.system
        stab = stability(system)  # warm caches (imports, compiled expansions)
        t75 = span * system.length_m / loaded.case.current.speed_mps
        t_stab = median_time(lambda s=system: stability(s), repeat[0])
        result = {}

        def run(s=system, st=stab, t=t75, out=result):
            out["ds"] = simulate(s, t_end_s=t, stab=st)

        t_sim = median_time(run, repeat[1])
        ratio = t_stab / t_sim
        worst = max(worst, ratio)
        print(f"{name:22s} {t_stab * 1e3:15.2f} {t_sim:23.3f} {ratio:8.4f}  "
              f"{result['ds'].attrs['verdict']}")
    print(f"worst ratio stability/simulation = {worst:.4f} (target < 0.01): "
          f"{'met' if worst < 0.01 else 'MISSED'}")
    return 0


if __name__ == "__main__":
    smoke, args = smoke_args()
    names = args or [f"bernitsas1986-spm{n}" for n in range(1, 7)]
    sys.exit(main(names[:1], (1, 1), 10.0) if smoke else main(names))
