"""From a frequency-domain database to the time-domain products (the file formats a
database is read from live in :mod:`moorsim.io.hydro_sources`).

:func:`derive` adds the retardation functions K(t), the infinite-frequency added mass
(direct solve where present, else Ogilvie), the consistency of the database (A and B
rebuilt from (A_inf, K) against the given ones, per DOF pair) and the state-space
radiation models.
"""

from __future__ import annotations

import logging

import numpy as np
import xarray as xr

from ..errors import CaseError
from .retardation import add_retardation, consistency
from .statespace import fit_database

MAT = ("influenced_dof", "radiating_dof")
LOG = logging.getLogger(__name__)


def derive(ds: xr.Dataset, t_max: float = 60.0, dt: float = 0.2, ss_error: float = 0.05,
           ss_max_order: int = 20) -> xr.Dataset:
    """The database with ``retardation``, ``added_mass_inf``, ``consistency_*`` and the
    ``ss_*`` state-space variables added (those of an earlier derivation, e.g. a
    ``moorsim hydro`` output given as a database, replaced)."""
    ds = _underived(ds)
    finite = np.isfinite(ds.omega.values) & (ds.omega.values > 0)
    if finite.sum() < 3:
        raise CaseError(f"the database has {int(finite.sum())} finite frequencies; "
                        "retardation functions need at least 3 (better dozens)")
    t = np.arange(0.0, t_max + 0.5 * dt, dt)
    used = _trusted(ds)
    out = add_retardation(used, t)
    dims = ("omega", *MAT)
    c = consistency(used.omega.values, used.added_mass.transpose(*dims).values,
                    np.nan_to_num(used.radiation_damping.transpose(*dims).values), t,
                    out.retardation.transpose("time", *MAT).values,
                    a_inf=out.added_mass_inf.transpose(*MAT).values)
    out["consistency_added_mass"] = (MAT, c.added_mass_error, {
        "long_name": "max |A rebuilt from (A_inf, K) - A| / max |A|"})
    out["consistency_damping"] = (MAT, c.damping_error, {
        "long_name": "max |B rebuilt from K - B| / max |B|"})
    fit = fit_database(out, tol=ss_error, max_order=ss_max_order)
    new = [v for v in out.data_vars if v not in ds.data_vars and "omega" not in out[v].dims]
    result = ds.assign_coords(time=out.time).assign(
        {v: (out[v].dims, out[v].values, out[v].attrs) for v in new})
    result.attrs["retardation_frequencies_dropped"] = int(ds.sizes["omega"]
                                                         - used.sizes["omega"])
    return result.merge(fit, compat="no_conflicts")


DERIVED = ("retardation", "added_mass_inf_ogilvie", "added_mass_inf", "added_mass_inf_check",
           "consistency_added_mass", "consistency_damping")


def _underived(ds: xr.Dataset) -> xr.Dataset:
    """The database without the products of an earlier :func:`derive`."""
    drop = [v for v in ds.data_vars if v in DERIVED or str(v).startswith("ss_")]
    out = ds.drop_vars(drop)
    unused = [c for c in ("time", "ss_state", "ss_state_from") if c in out.coords
              and not any(c in out[v].dims for v in out.data_vars)]
    return out.drop_vars(unused)


def _trusted(ds: xr.Dataset) -> xr.Dataset:
    """The frequencies the time-domain products use: rows that failed the energy check
    (``damping_check`` False: negative diagonal damping, see :mod:`moorsim.hydro.quay`)
    are left out, so B is interpolated linearly across them in K(t)."""
    if "damping_check" not in ds:
        return ds
    keep = ds.damping_check.values.astype(bool)
    if keep.all():
        return ds
    LOG.warning(
        "retardation functions leave out %d frequencies that failed the energy check: %s "
        "rad/s", int((~keep).sum()), np.round(ds.omega.values[~keep], 4).tolist())
    return ds.isel(omega=np.flatnonzero(keep))
