"""A two-parameter chart by brute force: at every grid point of two parameters or case
fields, all equilibria, how many are stable, and the system's region label (the turret's
regions I-V of Garza-Rios & Bernitsas 1997; none for other kinds). The exact boundaries
come from :mod:`moorsim.analysis.bifurcation_loci`."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import xarray as xr

from ..errors import MoorsimError
from ..results.provenance import provenance
from .equilibria import find_equilibria
from .stability import classify


def classify_point(system, p=None) -> dict:
    """Equilibria count, stable count, region label and the heading of equilibrium 2
    relative to 1 [rad] (0 with one equilibrium) of one system."""
    states, _ = find_equilibria(system, p)
    stable = [classify(np.linalg.eigvals(system.jacobian(x, p)))[1] == 0 for x in states]
    offset = float(states[1][2] - states[0][2]) if len(states) > 1 else 0.0
    return {"n_equilibria": len(states), "n_stable": int(sum(stable)),
            "region": system.region(states, p), "heading_offset": offset}


def _check_ranges(system, keys: tuple[str, str], values) -> None:
    """CaseError (naming the field) unless the case is valid at each axis's ends: case
    fields set as system parameters (e.g. ``waves.hs_m``) are not validated per point."""
    rebuilder = getattr(system, "rebuilder", None)
    if rebuilder is None:
        return
    for key, v in zip(keys, values, strict=True):
        if key not in system.param_names and v.size:
            for end in (float(v.min()), float(v.max())):
                rebuilder.validate({key: end})


def chart_grid(system, keys: tuple[str, str], values_a, values_b, case_hash: str = "",
               progress: Callable[[int, int], None] | None = None) -> xr.Dataset:
    """The classification of every point of the grid ``values_a`` x ``values_b`` of the
    two parameters or case fields ``keys``; a point whose equilibria cannot be found is
    labelled '?' (counts NaN)."""
    va, vb = np.asarray(values_a, float), np.asarray(values_b, float)
    _check_ranges(system, keys, (va, vb))
    shape = (va.size, vb.size)
    counts = {k: np.full(shape, np.nan) for k in ("n_equilibria", "n_stable", "heading_offset")}
    labels = np.full(shape, "", dtype=object)
    for i, a in enumerate(va):
        for j, b in enumerate(vb):
            try:
                rec = classify_point(system.with_params({keys[0]: a, keys[1]: b}))
                labels[i, j] = rec.pop("region")
                for k, v in rec.items():
                    counts[k][i, j] = v
            except MoorsimError:
                labels[i, j] = "?"
            if progress:
                progress(i * vb.size + j + 1, va.size * vb.size)
    ds = xr.Dataset(
        {"n_equilibria": (keys, counts["n_equilibria"], {"long_name": "equilibria"}),
         "n_stable": (keys, counts["n_stable"], {"long_name": "stable equilibria"}),
         "region": (keys, labels, {"long_name": "region of the parameter space"}),
         "heading_offset": (keys, counts["heading_offset"], {
             "units": "rad", "long_name": "heading of equilibrium 2 relative to 1"})},
        coords={keys[0]: va, keys[1]: vb})
    ds.attrs.update(provenance("chart", system.name, case_hash, keys=list(keys)))
    ds.attrs.update(system.result_attrs(), keys=list(keys))
    return ds
