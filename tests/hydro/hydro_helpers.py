"""Shared test helpers: the IEA 15 MW UMaine semi WAMIT data as plain arrays."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from moorsim.io.wamit import read_wamit

# real WAMIT output of the IEA 15 MW UMaine semi (Apache-2.0, see tests/data/iea15_wamit)
IEA = Path(__file__).resolve().parents[1] / "data" / "iea15_wamit"


def read_wamit1(path: Path):
    """omega [rad/s] (0 and inf rows), A [kg..], B [kg/s..] as (omega, force DOF, motion
    DOF) arrays, read with moorsim's WAMIT reader."""
    ds = read_wamit(path)
    order = ("omega", "influenced_dof", "radiating_dof")
    return (ds.omega.values, ds.added_mass.transpose(*order).values,
            np.nan_to_num(ds.radiation_damping.transpose(*order).values))
