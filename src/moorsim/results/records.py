"""Plain records (for JSON and tables) from result datasets."""

from __future__ import annotations

import numpy as np
import xarray as xr


def _pairs(re: np.ndarray, im: np.ndarray) -> list[list[float]]:
    return [[float(a), float(b)] for a, b in zip(re, im, strict=True)]


def equilibrium_records(ds: xr.Dataset) -> list[dict]:
    """One dict per equilibrium: nondimensional and SI position, line, tension and, for a
    stability dataset, eigenvalues and classification."""
    out = []
    for k in ds.equilibrium.values:
        e = ds.sel(equilibrium=k)
        rec = {
            "index": int(k),
            "x_L": float(e.x_L), "y_L": float(e.y_L), "psi_rad": float(e.psi),
            "line_length_L": float(e.line_length_L), "tension_nd": float(e.tension_nd),
            "x_m": float(e.x), "y_m": float(e.y), "psi_deg": float(np.degrees(e.psi)),
            "line_length_m": float(e.line_length), "tension_N": float(e.tension),
            "line_angle_rad": float(e.line_angle), "u_mps": float(e.u), "v_mps": float(e.v),
        }
        if "eigenvalue_real" in ds:
            rec.update(
                eigenvalues_nd=_pairs(e.eigenvalue_nd_real.values, e.eigenvalue_nd_imag.values),
                eigenvalues_per_s=_pairs(e.eigenvalue_real.values, e.eigenvalue_imag.values),
                natural_periods_s=[float(p) if np.isfinite(p) else None
                                   for p in e.natural_period.values],
                damping_ratios=[float(z) for z in e.damping_ratio.values],
                mode_dofs=[str(d) for d in e.mode_dof.values],
                stable=bool(e.stable), type=str(e.type.values),
                unstable_count=int(e.unstable_count),
                unstable_behaviour=str(e.unstable_behaviour.values),
            )
        out.append(rec)
    return out
