"""Plots of a hydrodynamic database: added mass, damping, excitation and retardation
functions of the six diagonal DOFs (one PNG each)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from .timeseries import _finish, _pyplot

UNITS = {"added_mass": ("kg", "kg m^2"), "radiation_damping": ("kg/s", "kg m^2/s"),
         "excitation_force": ("N/m", "N m/m"), "retardation": ("kg/s^2", "kg m^2/s^2")}
TITLES = {"added_mass": "added mass A(omega)", "radiation_damping": "damping B(omega)",
          "excitation_force": "|excitation| per unit wave amplitude",
          "retardation": "retardation function K(t)"}


def _diagonal(da: xr.DataArray, dof: str) -> xr.DataArray:
    return da.sel(influenced_dof=dof, radiating_dof=dof)


def _panel(ax, ds: xr.Dataset, name: str, dof: str, k: int) -> None:
    if name == "excitation_force":
        da = np.abs(ds[name].sel(influenced_dof=dof))
        for beta in ds.wave_direction.values[:: max(1, ds.sizes["wave_direction"] // 4)]:
            ax.plot(ds.omega.values, da.sel(wave_direction=beta).values,
                    label=f"{np.degrees(beta):.0f} deg")
        ax.legend(fontsize=6)
        x = "omega [rad/s]"
    elif name == "retardation":
        ax.plot(ds.time.values, _diagonal(ds[name], dof).values)
        x = "t [s]"
    else:
        fin = np.isfinite(ds.omega.values)
        ax.plot(ds.omega.values[fin], _diagonal(ds[name], dof).values[fin], ".-", ms=2)
        if name == "added_mass" and "added_mass_inf" in ds:
            ax.axhline(float(_diagonal(ds.added_mass_inf, dof)), color="0.5", ls="--",
                       lw=0.8, label="A_inf")
            ax.legend(fontsize=6)
        if name == "radiation_damping" and "far_field_damping" in ds:
            ax.plot(ds.omega.values[fin], ds.far_field_damping.sel(radiating_dof=dof).values[fin],
                    "--", color="0.4", lw=0.8, label="energy flux")
            ax.legend(fontsize=6)
        x = "omega [rad/s]"
    ax.set_title(f"{dof} [{UNITS[name][k >= 3]}]", fontsize=8)
    ax.set_xlabel(x, fontsize=7)
    ax.tick_params(labelsize=6)
    ax.grid(alpha=0.3)


def plot_hydro(ds: xr.Dataset, out: Path) -> list[Path]:
    """A, B, |F| and K of the diagonal DOFs, 2 x 3 panels per quantity."""
    plt = _pyplot()
    paths = []
    for name in ("added_mass", "radiation_damping", "excitation_force", "retardation"):
        if name not in ds or 0 in ds[name].shape:
            continue  # e.g. no excitation in a radiation-only database (no headings)
        fig, axes = plt.subplots(2, 3, figsize=(10, 5.5))
        for k, (ax, dof) in enumerate(zip(axes.ravel(), ds.influenced_dof.values,
                                          strict=True)):
            _panel(ax, ds, name, str(dof), k)
        fig.suptitle(f"{ds.attrs.get('case', ds.attrs.get('source', ''))}: {TITLES[name]}",
                     fontsize=9)
        paths.append(_finish(fig, Path(out), f"_{name}"))
    return paths
