"""Six-degree-of-freedom static equilibrium of a moored vessel with hydrostatic stiffness.

State ``q = (x, y, z, roll, pitch, yaw)`` of the vessel's reference point (earth, at the
still-water plane when free-floating) and its Euler angles (z-y-x: yaw, then pitch, then
roll). Fairleads move rigidly with the hull; every line gives its 3-D fairlead force
(horizontal and vertical catenary tensions). The hull adds the linear hydrostatic restoring
force ``-C (q - q_float)`` about the reference point, with ``C`` a 6x6 matrix [N/m, N m/rad]
(heave, roll, pitch terms; ``C33 = rho g A_wp``, ``C44 = rho g V GM_T``,
``C55 = rho g V GM_L``), so that the vessel floats at ``q_float`` with no moorings and no
load. Turrets are treated as locked in 6 DOF. Multi-segment lines (connectors: clumps,
buoys) are solved in the vertical plane through anchor and fairlead, as in 3 DOF.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import CaseError, ConvergenceError
from ..physics.catenary import catenary
from ..physics.kinematics import rotation as rotation  # the one rotation, kept importable
from .multiseg import solve_multisegment
from .system import MooringSystem


@dataclass(frozen=True)
class Statics6Result:
    """Equilibrium state (6,), mooring load (6,) at it, stiffness K = -dF/dq (6, 6)."""

    q: np.ndarray
    mooring_load: np.ndarray
    stiffness: np.ndarray
    iterations: int


def mooring_load6(ms: MooringSystem, q, warm: dict | None = None) -> np.ndarray:
    """Force [N] (3) and moment [N m] (3) of all lines on the vessel about its reference
    point, earth axes, at state ``q`` (m, rad). Compiled
    (:func:`moorsim.lines.loads6_kernel.load6` on :func:`moorsim.lines.lines6.lines6`);
    a line it cannot solve is handed to the reference :func:`_mooring_load6_reference`,
    which names it. ``warm`` (line index -> connector positions (m, 2)), kept by the
    caller along a run, starts each multi-segment solve from the last one (and is
    updated)."""
    from .lines6 import lines6
    from .loads6_kernel import MULTI, load6

    d = lines6(ms)
    q6 = np.ascontiguousarray(np.asarray(q, float).reshape(-1))
    if q6.size == 6:  # guess6(d) without the call's cost (typing d: some 15 us)
        guess = np.zeros((d.kind.size, max(8, 1 + 2 * int(np.diff(d.con0).max(initial=0)))))
        multi = np.flatnonzero(d.kind == MULTI)
        if warm:
            for i in multi:
                nodes = warm.get(int(i))
                size = 2 * int(d.con0[i + 1] - d.con0[i])
                if nodes is not None and np.size(nodes) == size:
                    guess[i, 0] = 1.0
                    guess[i, 1:1 + size] = np.ravel(nodes)
        out = np.empty(6)
        if load6(q6, d, out, guess) >= 0:
            if warm is not None:
                for i in multi:
                    size = 2 * int(d.con0[i + 1] - d.con0[i])
                    warm[int(i)] = guess[i, 1:1 + size].reshape(-1, 2).copy()
            return out
    return _mooring_load6_reference(ms, q, warm)


def _mooring_load6_reference(ms: MooringSystem, q, warm: dict | None = None) -> np.ndarray:
    """:func:`mooring_load6` in Python: single-segment lines by the vectorised
    :func:`catenary`, multi-segment lines by
    :func:`moorsim.lines.multiseg.solve_multisegment` (warm-started from ``warm``, which
    is updated); raises naming a line that cannot be solved."""
    a = ms.arrays()
    q = np.asarray(q, float)
    rot = rotation(*q[3:])
    local = a["fair"].copy()
    if ms.turret is not None:
        local[:, :2] += np.asarray(ms.turret.position)
    arm = local @ rot.T
    pos = q[:3] + arm
    d = pos[:, :2] - a["anchor"][:, :2]
    xf = np.hypot(d[:, 0], d[:, 1])
    u = d / np.maximum(xf, 1e-300)[:, None]
    hf, vf = _fairlead_forces(ms, xf, pos[:, 2], warm)
    f = np.column_stack([-hf * u[:, 0], -hf * u[:, 1], -vf])
    return np.concatenate([f.sum(axis=0), np.cross(arm, f).sum(axis=0)])


def fairlead_tensions6(ms: MooringSystem, q) -> np.ndarray:
    """Fairlead tension [N] (n_lines, n) of every line at the n states ``q`` (6, n)
    (m, rad; earth position and heading of the reference point): compiled and
    warm-started along the states (:func:`moorsim.lines.loads6_kernel.line_tensions6`,
    every kind of line), from the first state it cannot solve on by the vectorised
    reference :func:`_tensions_reference` (which names the line)."""
    from .lines6 import lines6
    from .loads6_kernel import line_tensions6

    q = np.ascontiguousarray(np.asarray(q, float).reshape(6, -1))
    d = lines6(ms)
    out = np.empty((d.kind.size, q.shape[1]))
    done = line_tensions6(q, d, out)
    if done < q.shape[1]:
        out[:, done:] = _tensions_reference(ms, q[:, done:])
    return out


def _tensions_reference(ms: MooringSystem, q: np.ndarray) -> np.ndarray:
    """:func:`fairlead_tensions6` by the vectorised catenary (names a failing line)."""
    a = ms.arrays()
    local = a["fair"].copy()
    if ms.turret is not None:
        local[:, :2] += np.asarray(ms.turret.position)
    rot = np.moveaxis(rotation(*q[3:]), -1, 0)  # (n, 3, 3)
    pos = q[:3].T[:, None, :] + np.einsum("nij,lj->nli", rot, local)  # (n, lines, 3)
    xf = np.hypot(pos[..., 0] - a["anchor"][:, 0], pos[..., 1] - a["anchor"][:, 1])
    n, lines = xf.shape
    hf, vf = np.empty((n, lines)), np.empty((n, lines))
    single = ~a["multi"]
    if single.any():
        lt = {k: np.tile(a[k][single], n) for k in ("L", "ea", "w", "cb", "names")}
        cat = catenary(xf[:, single].ravel(), (pos[..., 2] - a["anchor"][:, 2])[:, single]
                       .ravel(), lt["L"], lt["ea"], lt["w"], lt["cb"], names=lt["names"])
        hf[:, single] = cat.HF.reshape(n, -1)
        vf[:, single] = cat.VF.reshape(n, -1)
    warm: dict = {}  # along the record: each solve from the previous state's
    multi = np.flatnonzero(a["multi"])
    for k in range(n if multi.size else 0):
        h, v = _fairlead_forces(ms, xf[k], pos[k, :, 2], warm)
        hf[k, multi], vf[k, multi] = h[multi], v[multi]
    return np.hypot(hf, vf).T


def _fairlead_forces(ms: MooringSystem, xf: np.ndarray, z_fair: np.ndarray,
                     warm: dict | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Horizontal (along anchor -> fairlead) and vertical (up) fairlead tensions HF, VF [N]
    of every line, at horizontal anchor-fairlead distances ``xf`` [m] and fairlead heights
    ``z_fair`` [m] (earth). Single-segment lines: one vectorised :func:`catenary` call;
    multi-segment lines: :func:`solve_multisegment`, as in :mod:`moorsim.lines.system`,
    warm-started from ``warm`` (see :func:`mooring_load6`)."""
    a = ms.arrays()
    hf, vf = np.empty(xf.size), np.empty(xf.size)
    single = ~a["multi"]
    if single.any():
        cat = catenary(xf[single], z_fair[single] - a["anchor"][single, 2], a["L"][single],
                       a["ea"][single], a["w"][single], a["cb"][single],
                       names=a["names"][single])
        hf[single], vf[single] = cat.HF, cat.VF
    for i in np.flatnonzero(a["multi"]):
        line = ms.lines[i]
        sol = solve_multisegment(line.segments, line.connectors, float(xf[i]),
                                 line.anchor[2], float(z_fair[i]), ms.depth, line.friction,
                                 ms.rho, ms.g, name=line.name,
                                 guess=None if warm is None else warm.get(i))
        if warm is not None:
            warm[i] = sol.nodes
        hf[i], vf[i] = sol.HF, sol.VF
    return hf, vf


def solve_statics6(ms: MooringSystem, hydrostatic: np.ndarray, external=None,
                   q_float=None, q0=None, tol: float = 1e-9,
                   max_iter: int = 60) -> Statics6Result:
    """Equilibrium: mooring load + external load - C (q - q_float) = 0, by Newton with a
    central-difference Jacobian (steps 1e-6 m and 1e-8 rad)."""
    c = np.asarray(hydrostatic, float)
    if c.shape != (6, 6):
        raise CaseError(f"hydrostatic stiffness must be 6x6, got shape {c.shape}")
    if c[2, 2] <= 0 or c[3, 3] <= 0 or c[4, 4] <= 0:
        raise CaseError("hydrostatic stiffness: C33, C44 and C55 must be > 0 (a vessel "
                        "without heave, roll or pitch restoring has no 6-DOF equilibrium)")
    ext = np.zeros(6) if external is None else np.asarray(external, float)
    q_float = np.zeros(6) if q_float is None else np.asarray(q_float, float)
    q = np.array(q_float if q0 is None else q0, float)
    steps = np.array([1e-6, 1e-6, 1e-6, 1e-8, 1e-8, 1e-8])

    def total(x):
        return mooring_load6(ms, x) + ext - c @ (x - q_float)

    size = max(np.abs(ms.arrays()["anchor"][:, :2]).max(), 1.0)
    weights = np.array([1.0, 1.0, 1.0, size, size, size])
    for it in range(1, max_iter + 1):
        r = total(q)
        jac = np.empty((6, 6))
        for k in range(6):
            h = np.zeros(6)
            h[k] = steps[k]
            jac[:, k] = (total(q + h) - total(q - h)) / (2 * steps[k])
        step = np.linalg.solve(jac, -r)
        scale = max(np.abs(mooring_load6(ms, q)).max(), np.abs(ext).max(), 1.0)
        if np.all(np.abs(r) <= tol * scale * weights) and np.max(np.abs(step[:3])) < 1e-9:
            return Statics6Result(q, mooring_load6(ms, q), -jac, it)
        lam = 1.0
        while lam > 1e-4:
            trial = q + lam * step
            if np.linalg.norm(total(trial) / weights) < np.linalg.norm(r / weights):
                break
            lam *= 0.5
        q = q + lam * step
    raise ConvergenceError(f"6-DOF static equilibrium not found in {max_iter} Newton steps "
                           f"(residual {total(q)})")
