"""Variable names, units and long names shared by result datasets."""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..conventions import SPM_STATE_LONG_NAMES, SPM_STATE_UNITS

VARIABLES: dict[str, tuple[str, str]] = {
    **{k: (SPM_STATE_UNITS[k], SPM_STATE_LONG_NAMES[k]) for k in SPM_STATE_UNITS},
    "line_length": ("m", "stretched hawser length"),
    "tension": ("N", "hawser tension"),
    "line_angle": ("rad", "line direction fairlead to terminal, from earth x (gamma)"),
    "line_angle_body": ("rad", "line direction in body axes (omega)"),
    "x_L": ("1", "x over vessel length"),
    "y_L": ("1", "y over vessel length"),
    "line_length_L": ("1", "hawser length over vessel length"),
    "tension_nd": ("1", "tension over rho/2 L^2 Uc^2"),
    "strain": ("1", "hawser strain of the working length"),
    "utilisation": ("1", "hawser tension / breaking strength"),
}


def data_array(name: str, dims, values, **extra) -> xr.DataArray:
    """A DataArray with the registered units and long name of ``name``."""
    units, long_name = VARIABLES[name]
    return xr.DataArray(np.asarray(values), dims=dims, name=name,
                        attrs={"units": units, "long_name": long_name, **extra})


def variable(name: str, dims, values, **extra) -> tuple:
    """``(dims, values, attrs)`` of a registered variable, for one-shot Dataset building."""
    units, long_name = VARIABLES[name]
    return (dims, np.asarray(values), {"units": units, "long_name": long_name, **extra})
