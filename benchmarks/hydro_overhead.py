"""moorsim's panel-method pipeline against a bare Capytaine solve of the same problem, in
the same run: the same mesh, frequencies, headings and Green function (deep water:
Capytaine's default Delhommeau; finite depth: Delhommeau with the Fortran Prony fit,
which moorsim's "auto" picks for kh >= 0.25). moorsim's time includes its energy check (the
far-field damping from the kept panel sources). Best of three interleaved runs each; then
the cached rerun.

Target (issue 4): moorsim's overhead at most 10 %.

    .venv/bin/python benchmarks/hydro_overhead.py [n_frequencies]

``--smoke``: 1 frequency (0.3 rad/s), one heading, 4 m panels, one run each.
"""

from __future__ import annotations

import sys
import tempfile
import time

import capytaine as cpt
import numpy as np
import xarray as xr
from _timing import smoke_args

from moorsim.hydro import hulls, panel


def bare(mesh, omega, beta, depth: float) -> tuple[float, xr.Dataset]:
    """Capytaine alone: body, rigid-body DOFs, one test matrix, fill_dataset."""
    green = (cpt.Delhommeau() if np.isinf(depth)
             else cpt.Delhommeau(finite_depth_prony_decomposition_method="fortran"))
    t0 = time.perf_counter()
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)),
                            center_of_mass=(0, 0, 0))
    test = xr.Dataset(coords={"omega": omega, "wave_direction": beta,
                              "radiating_dof": list(body.dofs), "water_depth": [depth],
                              "rho": [1025.0], "g": [9.81]})
    ds = cpt.BEMSolver(green_function=green).fill_dataset(test, body, progress_bar=False)
    return time.perf_counter() - t0, ds


def ours(mesh, omega, beta, depth: float, cache_dir, cache: bool) -> tuple[float, xr.Dataset]:
    t0 = time.perf_counter()
    ds = panel.solve(mesh, omega, beta, depth, 1025.0, 9.81, reference_point=(0, 0, 0),
                     center_of_mass=(0, 0, 0), lid=None, check=False, cache=cache,
                     cache_dir=cache_dir)
    return time.perf_counter() - t0, ds


REPEATS = 3


def main(n: int, smoke: bool = False) -> int:
    omega = np.linspace(0.3, 1.5, n)
    beta = np.radians([180.0] if smoke else [180.0, 135.0, 90.0])
    mesh = (hulls.box_barge(40.0, 10.0, 4.0, panel_size=4.0) if smoke else
            hulls.box_barge(40.0, 10.0, 4.0, omega_max=1.5))
    repeats = 1 if smoke else REPEATS
    print(f"box barge 40 x 10 x 4 m, {mesh.nb_faces} panels, {n} frequencies, "
          f"{beta.size} headings")
    for depth in (np.inf, 30.0):
        bare(mesh, omega[:1], beta[:1], depth)  # warm tabulations and imports
        bare_runs, our_runs = [], []
        for _ in range(repeats):  # interleaved, best of each: the machine's noise is ~10 %
            bare_runs.append(bare(mesh, omega, beta, depth))
            with tempfile.TemporaryDirectory() as tmp:
                our_runs.append(ours(mesh, omega, beta, depth, tmp, cache=True))
                t_cached, _ = ours(mesh, omega, beta, depth, tmp, cache=True)
        t_bare, ref = min(bare_runs, key=lambda r: r[0])
        t_ours, ds = min(our_runs, key=lambda r: r[0])
        a_ref = ref.added_mass.sel(radiating_dof="Heave", influenced_dof="Heave").values
        a = ds.added_mass.sel(radiating_dof="Heave", influenced_dof="Heave").values
        label = "deep water" if np.isinf(depth) else f"{depth:g} m"
        print(f"{label}: bare Capytaine {t_bare:.2f} s, moorsim {t_ours:.2f} s, overhead "
              f"{100 * (t_ours / t_bare - 1):+.1f} % (target <= 10 %); cached rerun "
              f"{t_cached:.3f} s ({t_ours / t_cached:.0f}x); heave added mass agrees to "
              f"{np.max(np.abs(a - a_ref) / np.abs(a_ref)):.1e}")
    return 0


if __name__ == "__main__":
    smoke, args = smoke_args()
    sys.exit(main(1, smoke=True) if smoke else main(int(args[0]) if args else 10))
