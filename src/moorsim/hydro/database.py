"""The hydrodynamic database: one ``xarray.Dataset`` in Capytaine's conventions, the
interface between panel solvers, file importers and the time-domain tools.

Conventions (SI, body axes x forward, y to port, z up, origin at the reference point
given in ``attrs["reference_point"]``):

* ``omega`` [rad/s] (coordinate; may include 0 and ``inf`` rows), ``wave_direction``
  [rad] (direction the waves travel towards, 0 = towards +x, Capytaine's beta),
  ``radiating_dof`` and ``influenced_dof`` (names in :data:`DOFS`);
* ``added_mass`` and ``radiation_damping`` (omega, radiating_dof, influenced_dof): force
  on ``influenced_dof`` per unit acceleration / velocity of ``radiating_dof``, [kg, kg m,
  kg m^2] and [kg/s, kg m/s, kg m^2/s];
* ``excitation_force`` (omega, wave_direction, influenced_dof), complex, per unit wave
  amplitude [N/m, N m/m], with Capytaine's time dependence ``Re(F exp(-i omega t))``
  (WAMIT uses ``exp(+i omega t)``: its complex amplitudes are the conjugates); split
  into ``Froude_Krylov_force`` and ``diffraction_force`` where the source gives them;
* ``hydrostatic_stiffness`` (influenced_dof, radiating_dof) [N/m, N, N m/rad];
* panel-method databases add the energy check (:mod:`moorsim.hydro.energy`):
  ``far_field_damping`` (omega, radiating_dof), the diagonal damping from the radiated
  energy flux, and ``damping_check`` (omega), False where the damping fails it;
* later stages add ``retardation`` (time, influenced_dof, radiating_dof) [N/m, N/rad,
  N m/m, N m/rad per second], ``added_mass_inf``, the far-field ``drift_force``
  (omega, wave_direction, influenced_dof) [N/m^2, N m/m^2] and the state-space
  matrices;
* attrs: ``rho`` [kg/m^3], ``g`` [m/s^2], ``water_depth`` [m] (``inf`` for deep water),
  ``source`` (what produced it), ``reference_point`` [m] and moorsim provenance.

NetCDF cannot hold complex numbers: :func:`write_database` stores each complex variable
as ``<name>__re`` and ``<name>__im`` and :func:`read_database` joins them again.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import xarray as xr

from ..errors import ResultFileError

DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")
RADIATION = ("added_mass", "radiation_damping")
COMPLEX_SUFFIX = ("__re", "__im")


def empty_database(omega, wave_direction, rho: float = 1025.0, g: float = 9.81,
                   water_depth: float = np.inf, source: str = "",
                   reference_point=(0.0, 0.0, 0.0)) -> xr.Dataset:
    """A database with NaN-filled radiation and excitation arrays on the given grids."""
    omega = np.asarray(omega, float)
    beta = np.asarray(wave_direction, float)
    n, m, k = omega.size, beta.size, len(DOFS)
    coords = {"omega": omega, "wave_direction": beta, "radiating_dof": list(DOFS),
              "influenced_dof": list(DOFS)}
    rad_dims = ("omega", "radiating_dof", "influenced_dof")
    ds = xr.Dataset(
        {"added_mass": (rad_dims, np.full((n, k, k), np.nan)),
         "radiation_damping": (rad_dims, np.full((n, k, k), np.nan)),
         "excitation_force": (("omega", "wave_direction", "influenced_dof"),
                              np.full((n, m, k), np.nan + 0j)),
         "hydrostatic_stiffness": (("influenced_dof", "radiating_dof"), np.zeros((k, k)))},
        coords=coords)
    ds.attrs.update(rho=float(rho), g=float(g), water_depth=float(water_depth),
                    source=source, reference_point=list(map(float, reference_point)))
    return ds


def write_database(ds: xr.Dataset, path: str | Path) -> Path:
    """Write a database to NetCDF, complex variables split into real and imaginary parts."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    out = ds.copy()
    for name in list(out.data_vars):
        if np.iscomplexobj(out[name].values):
            da = out[name]
            out[name + COMPLEX_SUFFIX[0]] = da.real.assign_attrs(da.attrs)
            out[name + COMPLEX_SUFFIX[1]] = da.imag.assign_attrs(da.attrs)
            out = out.drop_vars(name)
    attrs = {k: (v if not isinstance(v, bool) else int(v)) for k, v in out.attrs.items()}
    out.attrs = attrs
    # the temporary name is per process: two processes filling the same panel-method
    # cache entry (moorsim.hydro.panel.cached) each write their own, and the last rename wins
    tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
    out.to_netcdf(tmp)
    tmp.replace(path)
    return path


def read_database(path: str | Path) -> xr.Dataset:
    """Read a database written by :func:`write_database` (complex variables joined)."""
    path = Path(path)
    if not path.is_file():
        raise ResultFileError(f"hydrodynamic database {str(path)!r} not found")
    with xr.open_dataset(path) as raw:
        ds = raw.load()
    for name in list(ds.data_vars):
        if name.endswith(COMPLEX_SUFFIX[0]):
            base = name[: -len(COMPLEX_SUFFIX[0])]
            im = base + COMPLEX_SUFFIX[1]
            if im not in ds:
                raise ResultFileError(f"{path}: {name} has no matching {im}")
            ds[base] = (ds[name] + 1j * ds[im]).assign_attrs(ds[name].attrs)
            ds = ds.drop_vars([name, im])
    return ds
