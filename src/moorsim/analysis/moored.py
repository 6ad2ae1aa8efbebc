"""Time simulation of a moored vessel case as a labelled dataset."""

from __future__ import annotations

import math

import numpy as np
import xarray as xr

from ..errors import CaseError
from ..lines.dynamics import HullInertia, simulate_moored
from ..lines.system import line_loads, solve_statics
from ..results.provenance import provenance


def simulate_mooring(mooring, t_end: float, offsets: dict[str, float], drag: bool,
                     case_hash: str = "", dt: float = 1.0) -> xr.Dataset:
    """Free motions from the static equilibrium displaced by ``offsets`` (dx_m, dy_m,
    dpsi_deg), at rest; fairlead tension of every line along the way."""
    spec = mooring.spec
    if spec is None or spec.hull is None:
        raise CaseError(f"case {mooring.name!r}: simulation needs a 'hull' block (mass_kg, "
                        "yaw_inertia_kgm2, added masses, damping)")
    hull = HullInertia(**spec.hull.model_dump())
    eq = solve_statics(mooring.system, mooring.load)
    q0 = eq.q[:3] + np.array([offsets.get("dx_m", 0.0), offsets.get("dy_m", 0.0),
                              math.radians(offsets.get("dpsi_deg", 0.0))])
    t, y = simulate_moored(mooring.system, hull, mooring.load, np.r_[q0, np.zeros(3)],
                           t_end, dt, drag)
    tension = np.array([line_loads(mooring.system, s[:3]).catenary.fairlead_tension
                        for s in y])
    names = [ln.name for ln in mooring.system.lines]
    ds = xr.Dataset(
        {"x": ("time", y[:, 0], {"units": "m"}), "y": ("time", y[:, 1], {"units": "m"}),
         "psi": ("time", y[:, 2], {"units": "rad"}),
         "fairlead_tension": (("time", "line"), tension, {"units": "N"})},
        coords={"time": ("time", t, {"units": "s"}), "line": names})
    ds.attrs.update(provenance("simulate-mooring", mooring.name, case_hash, drag=drag,
                               method="DOP853", offsets=offsets))
    return ds
