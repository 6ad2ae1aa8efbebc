"""Plain records (for JSON and tables) from equilibrium and stability datasets."""

from __future__ import annotations

import numpy as np
import xarray as xr


def _pairs(re: np.ndarray, im: np.ndarray) -> list[list[float]]:
    return [[float(a), float(b)] for a, b in zip(re, im, strict=True)]


SUFFIX = {"m": "_m", "rad": "_rad", "N": "_N", "m/s": "_mps", "rad/s": "_radps", "1": "",
          "": "", "N m": "_Nm", "s": "_s"}


def _key(name: str, units: str) -> str:
    """Record key of a variable: its name with the unit suffix of the case files."""
    return name + SUFFIX.get(units, "_" + units.replace("/", "p").replace(" ", ""))


def _scalars(e: xr.Dataset) -> dict:
    """Every per-equilibrium number of the dataset (states and outputs), keyed by name
    and unit (``x_m``, ``psi_rad``, ``tension_N``; nondimensional ones by name)."""
    return {_key(name, e[name].attrs.get("units", "")): float(e[name])
            for name in e.data_vars
            if e[name].ndim == 0 and np.issubdtype(e[name].dtype, np.number)
            and not name.startswith(("stable", "unstable_count"))}


def equilibrium_records(ds: xr.Dataset) -> list[dict]:
    """One dict per equilibrium: its index and label, every state and output (SI, keys
    with unit suffixes, plus ``psi_deg``) and, for a stability dataset, eigenvalues,
    periods and classification."""
    out = []
    for k in ds.equilibrium.values:
        e = ds.sel(equilibrium=k)
        rec = {"index": int(k), "label": str(e.label.values) if "label" in ds else str(k),
               **_scalars(e), "psi_deg": float(np.degrees(e.psi))}
        for name in ds.data_vars:  # per-line outputs as lists
            if e[name].ndim == 1 and "mode" not in e[name].dims and "state" not in e[name].dims:
                rec[_key(name, e[name].attrs.get("units", ""))] = [float(v) for v in
                                                                   e[name].values]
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
