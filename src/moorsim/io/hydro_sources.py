"""The sources a hydrodynamic database is read from: WAMIT output files (prefix or
``.1`` path) or a Capytaine NetCDF, both converted to the database schema of
:mod:`moorsim.hydro.database`."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from ..errors import CaseError
from ..results.provenance import provenance


def is_wamit(source: str) -> bool:
    """A WAMIT output: a ``.1`` file, or a prefix with a ``.1`` file next to it."""
    path = Path(source)
    return path.suffix == ".1" and path.is_file() or path.with_name(path.name + ".1").is_file()


def from_source(source: str, **options) -> xr.Dataset:
    """A database read from WAMIT files (prefix or ``.1`` path) or a Capytaine NetCDF."""
    path = Path(source)
    if is_wamit(source):
        from .wamit import read_wamit

        ds = read_wamit(path.with_suffix("") if path.suffix == ".1" else path, **options)
    elif path.suffix == ".nc" and path.is_file():
        ds = read_capytaine(path)
    else:
        raise CaseError(f"hydro source {source!r}: expected a hydro case, a WAMIT prefix or "
                        ".1 file, or a Capytaine NetCDF (.nc)")
    ds.attrs.update(provenance("hydro", path.name, ""))
    return ds


def read_capytaine(path: str | Path) -> xr.Dataset:
    """A Capytaine dataset saved to NetCDF (complex values separated, as Capytaine's
    ``separate_complex_values`` writes them) in the database schema."""
    with xr.open_dataset(path) as raw:
        ds = raw.load()
    if "complex" in ds.dims:
        from capytaine.io.xarray import merge_complex_values

        ds = merge_complex_values(ds)
    needed = {"added_mass", "radiation_damping"}
    if not needed <= set(ds.data_vars):
        raise CaseError(f"{path}: not a Capytaine dataset (needs {', '.join(sorted(needed))})")
    keep = [v for v in ("added_mass", "radiation_damping", "excitation_force",
                        "Froude_Krylov_force", "diffraction_force", "hydrostatic_stiffness")
            if v in ds]
    out = ds[keep]
    for name in ("rho", "g", "water_depth"):
        if name in ds.coords or name in ds:
            out.attrs[name] = float(np.asarray(ds[name]).ravel()[0])
    out.attrs.setdefault("water_depth", np.inf)
    out.attrs["source"] = f"Capytaine NetCDF {Path(path).name}"
    return out
