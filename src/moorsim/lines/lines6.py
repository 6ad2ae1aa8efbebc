"""The compiled kernels' view of a mooring system: :func:`lines6` packs every line
(single- and multi-segment) into one :class:`moorsim.lines.loads6_kernel.Lines6`."""

from __future__ import annotations

import math

import numpy as np

from .loads6_kernel import INVALID, MULTI, SINGLE, Lines6
from .system import MooringSystem


def _finite_positive(*values) -> bool:
    return all(math.isfinite(v) and v > 0 for v in values)


def _build(ms: MooringSystem) -> Lines6:
    a = ms.arrays()
    n = len(ms.lines)
    kind = np.full(n, SINGLE, np.int64)
    seg0, con0 = np.zeros(n + 1, np.int64), np.zeros(n + 1, np.int64)
    seg_L, seg_ea, seg_w, con_w = [], [], [], []
    friction, scale = np.zeros(n), np.zeros(n)
    for i, line in enumerate(ms.lines):
        friction[i] = line.friction
        if line.segments is None:
            if not (_finite_positive(a["L"][i], a["ea"][i])
                    and math.isfinite(a["w"][i]) and math.isfinite(a["cb"][i])):
                kind[i] = INVALID
        else:
            segs, conns = line.segments, line.connectors
            lengths = [float(sg.length) for sg in segs]
            eas = [float(sg.line_type.ea) for sg in segs]
            ws = [float(sg.line_type.weight_in_water(ms.rho, ms.g)) for sg in segs]
            weights = [float(c.net_weight(ms.rho, ms.g)) for c in conns]
            if (len(conns) != len(segs) - 1 or not conns
                    or not all(_finite_positive(x, y) for x, y in zip(lengths, eas, strict=True))
                    or not all(map(math.isfinite, ws + weights + [line.friction]))):
                kind[i] = INVALID  # the reference refuses (or fails on) it, naming it
            else:
                kind[i] = MULTI
                seg_L += lengths
                seg_ea += eas
                seg_w += ws
                con_w += weights
                # as moorsim.lines.multiseg._Problem
                scale[i] = max(float(np.sum(np.abs(np.array(ws)) * np.array(lengths))), 1.0)
        seg0[i + 1], con0[i + 1] = len(seg_L), len(con_w)
    lt = [line.line_type for line in ms.lines]
    offset = np.zeros(3)
    if ms.turret is not None:
        offset[:2] = ms.turret.position

    def f64(x, shape=None):
        out = np.array(x, dtype=np.float64, order="C")
        return out.reshape(shape) if shape is not None else out.reshape(-1)

    return Lines6(
        kind=kind, fair=f64(a["fair"], (n, 3)), anchor=f64(a["anchor"], (n, 3)),
        L=f64(a["L"]), ea=f64(a["ea"]), w=f64(a["w"]), cb=f64(a["cb"]),
        friction=friction, scale=scale,
        d_vol=f64([t.d_vol for t in lt]), cd_normal=f64([t.cd_normal for t in lt]),
        cd_axial=f64([t.cd_axial for t in lt]),
        seg0=seg0, seg_L=f64(seg_L), seg_ea=f64(seg_ea), seg_w=f64(seg_w),
        con0=con0, con_w=f64(con_w), offset=offset, depth=f64([ms.depth]),
        rho=f64([ms.rho]))


def lines6(ms: MooringSystem) -> Lines6:
    """Every line of ``ms`` for :func:`moorsim.lines.loads6_kernel.load6` and
    :func:`moorsim.lines.drag_kernel.drag6`, built once and kept with the system's
    arrays (treat it as read-only)."""
    a = ms.arrays()
    held = a.get("lines6")
    if held is None or held[0] is not a["fair"]:  # built from these arrays
        held = (a["fair"], _build(ms))
        a["lines6"] = held
    return held[1]
