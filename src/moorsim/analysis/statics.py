"""Static equilibrium of a moored vessel as a labelled dataset: position, stiffness, and
every line's tensions, angle, touchdown length, utilisation and shape."""

from __future__ import annotations

import logging

import numpy as np
import xarray as xr

from ..lines.system import MooringSystem, StaticResult, solve_statics
from ..physics.catenary_shape import shape
from ..results.provenance import provenance

LOG = logging.getLogger(__name__)
DOFS = ("x", "y", "psi", "theta")
UNITS = {"x": "m", "y": "m", "psi": "rad", "theta": "rad"}


def _shapes(ms: MooringSystem, res: StaticResult, n: int = 60) -> np.ndarray:
    a = ms.arrays()
    cat = res.loads.catenary
    pts = np.zeros((len(ms.lines), n, 3))
    for i in range(len(ms.lines)):
        anchor, fair = a["anchor"][i], res.loads.fairleads[i]
        d = fair[:2] - anchor[:2]
        xf = float(np.hypot(*d))
        u = d / xf if xf > 0 else np.array([1.0, 0.0])
        if a["multi"][i]:
            s, z = _multisegment_shape(ms, ms.lines[i], xf, fair[2], n)
            pts[i, :, 0], pts[i, :, 1] = anchor[0] + s * u[0], anchor[1] + s * u[1]
            pts[i, :, 2] = z
            continue
        code = int(cat.profile[i])
        x, z = shape(code, cat.HF[i], cat.VF[i], cat.HA[i], cat.VA[i], cat.LBot[i],
                     a["L"][i], a["ea"][i], a["w"][i], a["cb"][i], xf, fair[2] - anchor[2], n)
        pts[i, :, 0] = anchor[0] + x * u[0]
        pts[i, :, 1] = anchor[1] + x * u[1]
        pts[i, :, 2] = anchor[2] + z
    return pts


def _multisegment_shape(ms, line, xf, z_fair, n):
    """Points along a multi-segment line: each segment's catenary between its ends."""
    from ..lines.multiseg import solve_multisegment

    sol = solve_multisegment(line.segments, line.connectors, xf, line.anchor[2], z_fair,
                             ms.depth, line.friction, ms.rho, ms.g, name=line.name)
    ends = [(0.0, line.anchor[2]), *map(tuple, sol.nodes), (xf, z_fair)]
    per = max(n // len(line.segments), 2)
    s_all, z_all = [], []
    for k, (seg, cat) in enumerate(zip(line.segments, sol.segments, strict=True)):
        (sa, za), (sb, zb) = ends[k], ends[k + 1]
        lt = seg.line_type
        h = za + ms.depth
        cb = line.friction if h <= 1e-9 else -h
        x, z = shape(int(cat.profile), float(cat.HF), float(cat.VF), float(cat.HA),
                     float(cat.VA), float(cat.LBot), seg.length, lt.ea,
                     lt.weight_in_water(ms.rho, ms.g), cb, abs(sb - sa), zb - za, per)
        s_all.append(sa + np.sign(sb - sa or 1.0) * x)
        z_all.append(za + z)
    s_cat, z_cat = np.concatenate(s_all), np.concatenate(z_all)
    idx = np.linspace(0, s_cat.size - 1, n).round().astype(int)
    return s_cat[idx], z_cat[idx]


def statics(ms: MooringSystem, load=(0.0, 0.0, 0.0), name: str = "", case_hash: str = "",
            q0=None) -> xr.Dataset:
    """Solve the equilibrium under ``load`` (Fx, Fy [N], Mz [N m], earth) and describe it."""
    res = solve_statics(ms, load, q0)
    a = ms.arrays()
    cat = res.loads.catenary
    dofs = list(DOFS[:ms.n_dof])
    fair_t = np.hypot(cat.HF, cat.VF)
    util = fair_t / a["mbl"]
    for nm, t, mbl in zip(a["names"], fair_t, a["mbl"], strict=True):
        if t > mbl:
            LOG.warning("line %s: fairlead tension %.4g N exceeds its breaking load %.4g N "
                        "(utilisation %.2f): the line would break", nm, t, mbl, t / mbl)
    pts = _shapes(ms, res)
    line = ("line",)
    ds = xr.Dataset(
        {
            "position": (("dof",), res.q, {"long_name": "equilibrium state",
                                          "units": ", ".join(UNITS[d] for d in dofs)}),
            "stiffness": (("dof", "dof_j"), res.stiffness,
                          {"long_name": "K = -d load/d state at equilibrium",
                           "units": "N/m, N, N m per m or rad"}),
            "fairlead_tension": (line, fair_t, {"units": "N"}),
            "anchor_tension": (line, np.hypot(cat.HA, cat.VA), {"units": "N"}),
            "horizontal_tension": (line, cat.HF, {"units": "N"}),
            "vertical_tension": (line, cat.VF, {"units": "N"}),
            "fairlead_angle": (line, np.degrees(np.arctan2(cat.VF, cat.HF)),
                               {"units": "deg", "long_name": "line angle below horizontal"}),
            "touchdown_length": (line, cat.LBot, {"units": "m",
                                                  "long_name": "length on the seabed"}),
            "mbl": (line, a["mbl"], {"units": "N", "long_name": "minimum breaking load"}),
            "utilisation": (line, util, {"units": "1", "long_name": "fairlead tension / MBL"}),
            "fairlead": (("line", "xyz"), res.loads.fairleads, {"units": "m"}),
            "anchor": (("line", "xyz"), a["anchor"], {"units": "m"}),
            "shape": (("line", "point", "xyz"), pts, {"units": "m",
                                                      "long_name": "points along each line"}),
        },
        coords={"dof": dofs, "dof_j": dofs, "line": list(a["names"]), "xyz": ["x", "y", "z"],
                "point": np.arange(pts.shape[1])},
    )
    ds.attrs.update(provenance("statics", name, case_hash, iterations=res.iterations))
    ds.attrs.update(depth_m=ms.depth, load_N=list(map(float, load)))
    return ds


def static_equilibrium(system, case_hash: str = "", dof: int = 3,
                       stiffness: bool = False) -> xr.Dataset | None:
    """The static equilibrium of any System as a dataset (``position`` and ``stiffness``
    over ``dof``, ``dof_j`` where it has them):

    * a System with a hull-less statics of its catenary lines (``line_statics``: the
      mooring and turret kinds): the lines' equilibrium under the steady load,
      :func:`statics` (3 DOF, analysis ``statics``), or with ``dof=6`` the 6-DOF one
      with the case's hydrostatics (:func:`statics6`, analysis ``statics6``);
    * any other System: its equilibria (:func:`moorsim.analysis.equilibria.equilibria`,
      every load of its residual); with ``stiffness`` also the first one's position and
      the restoring stiffness ``K = -dF/dq`` of its loads there (a System with a
      frequency domain, :func:`moorsim.analysis.frequency.linearised`), and None for a
      System without one (an SPM: no static stiffness to give).
    """
    lines = system.line_statics()
    if lines is not None:
        if dof == 6:
            return _statics6_dataset(system, case_hash)
        return statics(*lines, system.name, case_hash)
    if stiffness and not system.has_frequency_domain():
        return None
    from .equilibria import equilibria

    ds = equilibria(system, case_hash=case_hash)
    return _with_stiffness(system, ds) if stiffness else ds


def _with_stiffness(system, ds: xr.Dataset) -> xr.Dataset:
    """An equilibria dataset with the first equilibrium's 6-DOF position and the
    linearised restoring stiffness of the System's loads there."""
    from ..conventions import POSITIONS6
    from .frequency import linearised

    first = ds.isel(equilibrium=0)
    x_eq = np.array([float(first[n]) for n in system.state_names])
    names = list(POSITIONS6)
    return ds.assign(
        position=(("dof",), [float(first[n]) for n in names],
                  {"long_name": "first equilibrium's position", "units": "m, m, m, rad, "
                                                                        "rad, rad"}),
        stiffness=(("dof", "dof_j"), linearised(system, x_eq)[0],
                   {"long_name": "K = -dF/dq of the lines, springs and hydrostatics",
                    "units": "N/m, N, N m per m or rad"})).assign_coords(dof=names,
                                                                         dof_j=names)


def _statics6_dataset(system, case_hash: str) -> xr.Dataset:
    """:func:`statics6` of the system's case as a dataset."""
    res = statics6(system.case)
    names = ["x", "y", "z", "roll", "pitch", "yaw"]
    ds = xr.Dataset(
        {"position": (("dof",), res.q, {"long_name": "equilibrium state",
                                        "units": "m, m, m, rad, rad, rad"}),
         "mooring_load": (("dof",), res.mooring_load,
                          {"long_name": "load of the lines at equilibrium, earth",
                           "units": "N, N, N, N m, N m, N m"}),
         "stiffness": (("dof", "dof_j"), res.stiffness,
                       {"long_name": "K = -dF/dq of the lines and hydrostatics",
                        "units": "N/m, N, N m per m or rad"})},
        coords={"dof": names, "dof_j": names})
    ds.attrs.update(provenance("statics6", system.name, case_hash,
                               iterations=res.iterations))
    ds.attrs["iterations"] = res.iterations
    return ds


def statics6(case):
    """Six-DOF equilibrium of a moored case under its steady load, with its hydrostatics
    (:class:`moorsim.lines.statics6.Statics6Result`)."""
    from ..errors import CaseError
    from ..lines.statics6 import solve_statics6

    if getattr(case, "hydrostatics", None) is None:
        raise CaseError(f"case {case.name!r}: 6-DOF statics needs a 'hydrostatics' block "
                        "(c33_Npm, c44_Nmprad, c55_Nmprad)")
    fx, fy, mz = case.steady_load
    return solve_statics6(case.mooring, case.hydrostatics, np.array([fx, fy, 0.0, 0.0, 0.0, mz]))
