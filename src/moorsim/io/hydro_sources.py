"""The sources a hydrodynamic database is read from: WAMIT output files (prefix or
``.1`` path) or a Capytaine NetCDF, both converted to the database schema of
:mod:`moorsim.hydro.database`."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from ..errors import CaseError
from ..results.provenance import provenance

WAMIT_SUFFIXES = (".1", ".3", ".3fk", ".3sc", ".hst")


def is_wamit(source: str) -> bool:
    """A WAMIT output: a ``.1`` or ``.3`` file, or a prefix with one of them beside it."""
    path = Path(source)
    if path.suffix.lower() in (".1", ".3") and path.is_file():
        return True
    return any(path.with_name(path.name + s).is_file() for s in (".1", ".3"))


def wamit_prefix(source: str) -> Path:
    """The run prefix of a WAMIT file or prefix (``dir/run.1`` -> ``dir/run``)."""
    path = Path(source)
    if path.suffix.lower() in WAMIT_SUFFIXES and path.is_file():
        return path.with_suffix("")
    return path


def from_source(source: str, **options) -> xr.Dataset:
    """A database read from WAMIT files (prefix or ``.1``/``.3`` path) or a Capytaine
    NetCDF. ``options`` (``rho`` [kg/m^3], ``g`` [m/s^2], ``ulen`` [m], ``water_depth``
    [m]; None: from the run's files) go to :func:`moorsim.io.wamit.read_wamit`; a NetCDF
    is dimensional already and takes none."""
    path = Path(source)
    given = {k: v for k, v in options.items() if v is not None}
    if is_wamit(source):
        from .wamit import read_wamit

        ds = read_wamit(wamit_prefix(source), **given)
    elif path.suffix == ".nc" and path.is_file():
        if given:
            raise CaseError(f"{', '.join('--' + k for k in given)} apply to WAMIT files "
                            f"only: {path.name} is a dimensional Capytaine NetCDF")
        ds = read_capytaine(path)
    elif path.suffix == ".nc":
        raise CaseError(f"hydro source {source!r}: no such file")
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
