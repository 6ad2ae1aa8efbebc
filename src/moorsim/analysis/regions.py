"""Qualitative regions of a turret mooring (Garza-Rios & Bernitsas 1997, Fig. 3) by a
brute-force grid classification: at every grid point the aligned equilibrium A and, where
A is statically unstable, the off-axis equilibrium B (B' is its mirror) are found and their
eigenvalues classified.

* I   A stable;
* II  A statically unstable (pitchfork), B/B' stable;
* III A dynamically unstable (Hopf: an unstable complex pair only), limit cycle about A;
* IV  A unstable both ways (II and III merged), limit cycle about B or B';
* V   A statically unstable, B/B' dynamically unstable, limit cycle about B or B'.

(Region IV is told from V here by A's complex pair: unstable in IV, stable in V.)
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..errors import ConvergenceError
from ..results.provenance import provenance
from ..system.garzarios1997 import L, fpso_case
from ..system.turret import TurretSystem

REGIONS = ("I", "II", "III", "IV", "V")


def _counts(system: TurretSystem, x) -> tuple[int, int]:
    lam = np.linalg.eigvals(system.jacobian(x))
    tol = 1e-12 * np.abs(lam).max()
    unstable = lam[lam.real > tol]
    real = int(np.sum(np.abs(unstable.imag) <= tol))
    return real, int(unstable.size - real)


def classify_point(depth: float, pretension: float, turret_x_L: float) -> tuple[str, float]:
    """Region label and the off-axis heading of B [rad] (0 when A is statically stable)."""
    system = TurretSystem(fpso_case(depth, pretension, turret_x_L))
    a = system.equilibrium([0.0, 0.0, 0.0, 0.0])
    real_a, osc_a = _counts(system, a)
    if real_a == 0:
        return ("I" if osc_a == 0 else "III"), 0.0
    try:  # B: start with the hull turned; the turret stays with the legs
        b = system.equilibrium([a[0], a[1], 0.3, 0.0])
    except ConvergenceError:
        return "II?", 0.0
    if abs(b[2]) < 1e-6:  # fell back onto A
        return "II?", 0.0
    real_b, osc_b = _counts(system, b)
    if real_b + osc_b == 0:
        return ("II" if osc_a == 0 else "IV"), float(b[2])
    return ("V" if osc_a == 0 else "IV"), float(b[2])


def region_grid(pretension: float, turret_x_L, depths) -> xr.Dataset:
    """Region of every (turret position, depth) grid point for one pretension [% ABS]."""
    xs, hs = np.asarray(turret_x_L, float), np.asarray(depths, float)
    labels = np.empty((xs.size, hs.size), dtype=object)
    heading = np.zeros((xs.size, hs.size))
    for i, x in enumerate(xs):
        for j, h in enumerate(hs):
            labels[i, j], heading[i, j] = classify_point(h, pretension, x)
    ds = xr.Dataset({"region": (("turret_x_L", "depth"), labels),
                     "heading_B": (("turret_x_L", "depth"), heading, {"units": "rad"})},
                    coords={"turret_x_L": xs, "depth": ("depth", hs, {"units": "m"})})
    ds.attrs.update(provenance("regions", f"garzarios1997-fpso PH={pretension:g}%",
                               pretension_pct_abs=pretension))
    ds.attrs.update(pretension_pct_abs=pretension, length_m=L)
    return ds
