"""Hull forms from a table of offsets (a published lines plan), for the panel method.

A table gives half-breadths at stations 0 (FP) to ``n`` (AP) and waterlines in units of
the draft (0 the keel, 1 the design waterline), each as a fraction of ``B/2``; bundled:
``bsra-cb080``, the BSRA methodical series' C_B 0.80 parent (``hydro/data``, source in
the file). :func:`offsets_hull` scales it to a length, beam and draft and panels the
immersed part (port half interpolated by monotone cubics along the stations and the
waterlines, the flat of bottom closed to the centreline, an immersed transom closed by
a flat end face, mirrored to starboard), body axes as :mod:`moorsim.hydro.hulls`:
midships (station n/2) at x = 0, x forward, keel at z = -T.

The fullness can be changed by Lackenby's "1 - C_P" variation (Lackenby 1950, Trans.
INA 92, "On the systematic geometrical variation of ship forms"): each half-body's
stations move by ``dx = (1 - x) dC_P / (1 - C_P)`` (x the distance from midships as a
fraction of the half-length), which changes its prismatic coefficient by exactly
``dC_P`` and keeps the sections themselves (midship coefficient unchanged).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from importlib import resources
from pathlib import Path

import capytaine as cpt
import numpy as np
from scipy.interpolate import PchipInterpolator

from ..errors import CaseError
from .hulls import _grid_faces, _panel_edge, _segments

BUNDLED = {"bsra-cb080": "bsra-cb080.csv"}


@dataclass(frozen=True)
class OffsetTable:
    """``station`` (n,) from the FP; ``waterline`` (m,) [T]; ``half_breadth`` (n, m) [B/2];
    ``sar`` (n,) the table's own sectional area ratios (NaN if not given); ``name``."""

    station: np.ndarray
    waterline: np.ndarray
    half_breadth: np.ndarray
    sar: np.ndarray
    name: str

    def fraction(self) -> np.ndarray:
        """Station positions as a fraction of the length from the FP [-]."""
        return (self.station - self.station[0]) / (self.station[-1] - self.station[0])


def read_offsets(source: str) -> OffsetTable:
    """A bundled table (:data:`BUNDLED`) or a CSV file of the same layout: ``#`` comment
    lines, a header ``station, wl_1, ..., wl_m[, SAR]``, one row per station, and an
    optional last row ``MaxBm`` scaling each waterline's column."""
    if source in BUNDLED:
        text = resources.files("moorsim.hydro").joinpath("data", BUNDLED[source]).read_text()
    else:
        path = Path(source)
        if not path.is_file():
            raise CaseError(f"hull.offsets: {source!r} is neither a bundled table "
                            f"({', '.join(BUNDLED)}) nor a file")
        text = path.read_text(encoding="utf-8", errors="replace")
    return _parse(text, source)


def _parse(text: str, name: str) -> OffsetTable:
    rows = [r.strip().split(",") for r in text.splitlines()
            if r.strip() and not r.lstrip().startswith("#")]
    try:
        head = rows[0]
        has_sar = head[-1].strip().upper() == "SAR"
        wl = np.array([float(x) for x in head[1:len(head) - has_sar]])
        scale = np.ones(wl.size)
        if rows[-1][0].strip().lower() == "maxbm":
            scale = np.array([float(x) for x in rows[-1][1:1 + wl.size]])
            rows = rows[:-1]
        body = rows[1:]
        station = np.array([float(r[0]) for r in body])
        hb = np.array([[float(x) for x in r[1:1 + wl.size]] for r in body]) * scale
        sar = (np.array([float(r[-1]) for r in body]) if has_sar
               else np.full(station.size, np.nan))
    except (IndexError, ValueError) as err:
        raise CaseError(f"hull.offsets: {name!r} is not an offsets table ({err})") from None
    bad = (station.size < 3 or wl.size < 2 or np.any(np.diff(station) <= 0)
           or np.any(np.diff(wl) <= 0) or not np.all(np.isfinite(hb)) or np.any(hb < 0)
           or wl[0] != 0.0 or not np.any(np.isclose(wl, 1.0)))
    if bad:
        raise CaseError(f"hull.offsets: {name!r}: stations and waterlines must increase, "
                        "from the keel (0) through the design waterline (1), with finite "
                        "half-breadths >= 0")
    return OffsetTable(station, wl, hb, sar, name)


def section_areas(table: OffsetTable) -> np.ndarray:
    """Immersed area of each station's section by the trapezoidal rule, as a fraction of
    B T (so the midship value is the midship coefficient) [-]."""
    keep = table.waterline <= 1.0 + 1e-12
    return np.trapezoid(table.half_breadth[:, keep], table.waterline[keep], axis=1)


def coefficients(table: OffsetTable) -> dict[str, float]:
    """Block, midship and prismatic coefficients and the LCB (fraction of L forward of
    midships) of the immersed form (trapezoidal rule over the stations)."""
    area, x = section_areas(table), table.fraction()
    cb = float(np.trapezoid(area, x))
    cm = float(area.max())
    lcb = float(np.trapezoid(area * (0.5 - x), x) / cb)
    return {"block": cb, "midship": cm, "prismatic": cb / cm, "lcb": lcb}


def with_prismatic(table: OffsetTable, prismatic: float) -> OffsetTable:
    """The form with prismatic coefficient ``prismatic`` by Lackenby's 1 - C_P variation
    of each half-body (its sections moved, not changed; see the module docstring)."""
    c = coefficients(table)
    cp = c["prismatic"]
    if not 0.5 <= prismatic < 1.0 or abs(prismatic - cp) > 0.15:
        raise CaseError(f"hull.prismatic_coefficient: {prismatic!r} is not allowed; "
                        f"allowed: within 0.15 of the table's {cp:.4f}, below 1")
    x = table.fraction()
    mid = 0.5
    d = np.abs(x - mid) / mid  # from midships, fraction of the half-length
    shift = (1.0 - d) * (prismatic - cp) / (1.0 - cp)
    moved = x + np.sign(x - mid) * shift * mid
    station = table.station[0] + moved * (table.station[-1] - table.station[0])
    keep = np.concatenate([[True], np.diff(station) > 1e-9])  # a parallel midbody merges
    return replace(table, station=station[keep], half_breadth=table.half_breadth[keep],
                   sar=table.sar[keep], name=f"{table.name} (C_P {prismatic:g})")


def offsets_hull(table: OffsetTable, length: float, beam: float, draft: float, *,
                 panel_size: float | None = None, omega_max: float | None = None,
                 water_depth: float = np.inf, g: float = 9.81,
                 panels_per_wavelength: float = 8.0, name: str = "offsets") -> cpt.Mesh:
    """Immersed hull [m] of ``table`` scaled to ``length`` (FP to AP), ``beam`` and
    ``draft``, panels of about the :func:`moorsim.hydro.hulls._panel_edge` size."""
    edge = _panel_edge((length, beam, draft), panel_size, omega_max, water_depth, g,
                       panels_per_wavelength)
    keep = table.waterline <= 1.0 + 1e-12
    wl, hb = table.waterline[keep], table.half_breadth[:, keep]
    along = PchipInterpolator(table.fraction(), hb, axis=0)
    frac = _stations(along, length, beam, edge)
    x = (0.5 - frac) * length  # FP forward at +L/2
    n_side = _segments(draft, edge, 8)
    z = np.linspace(1.0, 0.0, n_side + 1)  # waterline down to the keel [T]
    y_side = np.clip(PchipInterpolator(wl, along(frac), axis=1)(z), 0.0, None)
    n_bottom = _segments(0.5 * beam, edge, 4)
    t = np.linspace(1.0, 0.0, n_bottom + 1)[1:]  # keel edge in to the centreline
    y = np.concatenate([y_side, y_side[:, -1:] * t[None, :]], axis=1) * 0.5 * beam
    zz = np.concatenate([(z - 1.0) * draft, np.full(n_bottom, -draft)])
    verts = np.stack([np.broadcast_to(x[:, None], y.shape), y,
                      np.broadcast_to(zz[None, :], y.shape)], axis=-1)
    faces = _grid_faces(x.size - 1, zz.size - 1)
    # (x decreasing, s increasing down the section: turn the quads so normals point out)
    port = cpt.Mesh(verts.reshape(-1, 3), faces[:, ::-1], name=f"port_of_{name}",
                    auto_check=False)
    for end in (0, x.size - 1):
        if np.max(y[end]) > 1e-9 * beam:  # an immersed transom or flat stem: close it
            port = port.join_meshes(_end_face(verts[end], forward=end == 0, edge=edge))
    return port.join_meshes(port.mirrored("xOz"), name=name)


def _stations(along, length: float, beam: float, edge: float) -> np.ndarray:
    """Station positions (fraction of L from the FP) at equal arc length of the steepest
    waterline, so that no panel edge along the hull is much longer than ``edge`` where
    the waterlines curve in at the ends."""
    fine = np.linspace(0.0, 1.0, 4001)
    y = along(fine) * 0.5 * beam  # (4001, waterlines)
    step = np.hypot(np.diff(fine) * length, np.max(np.abs(np.diff(y, axis=0)), axis=1))
    arc = np.concatenate([[0.0], np.cumsum(step)])
    n = _segments(float(arc[-1]), edge, 40)
    return np.interp(np.linspace(0.0, arc[-1], n + 1), arc, fine)


def _end_face(section: np.ndarray, forward: bool, edge: float) -> cpt.Mesh:
    """A flat end face from a section's port half (k, 3) to the centreline."""
    n = _segments(float(section[:, 1].max()), edge, 2)
    s = np.linspace(1.0, 0.0, n + 1)
    verts = np.repeat(section[:, None, :], n + 1, axis=1)
    verts[..., 1] *= s[None, :]
    faces = _grid_faces(section.shape[0] - 1, n)
    return cpt.Mesh(verts.reshape(-1, 3), faces[:, ::-1] if forward else faces,
                    auto_check=False)
