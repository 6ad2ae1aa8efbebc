"""A vessel moored by catenary lines: spread mooring or turret, horizontal loads and
their analytic stiffness, and the static equilibrium under steady loads.

Frames as everywhere in moorsim: earth x, y horizontal, z up (still water level z = 0),
heading psi counter-clockwise. A spread line's fairlead is fixed on the hull (body axes);
a turret sits at ``turret.position`` on the hull and carries its lines' fairleads in its
own frame, rotated by the turret angle ``theta`` (earth), free to turn on a frictionless
bearing unless ``turret.locked``: then the turret turns with the hull. Anchors are earth
points; an anchor at the seabed (``z <= -depth``) takes the seabed friction coefficient.

The state is ``q = (x, y, psi)`` plus ``theta`` with a free turret.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ConvergenceError
from ..model.lines import MooringLine, MooringSystem
from ..physics.catenary import CatenaryResult, catenary
from . import loads_kernel
from .multiseg import multisegment_stiffness, solve_multisegment


@dataclass(frozen=True)
class LineLoads:
    """Loads of every line at a vessel state: fairlead earth positions (n, 3), solved
    catenaries, fairlead forces on the vessel (n, 3) [N], total horizontal load
    ``(Fx, Fy, Mz[, Mt])`` and its Jacobian ``d load/d q``."""

    fairleads: np.ndarray
    catenary: object
    forces: np.ndarray
    total: np.ndarray
    jacobian: np.ndarray


def _layout(ms: MooringSystem, q, turret_position):
    """The state as floats, DOF and line counts, the kernel's mode (0 spread, 1 locked
    turret, 2 free turret) and the turret position [m]."""
    mode = 0 if ms.turret is None else (1 if ms.turret.locked else 2)
    tpos = (np.zeros(2) if ms.turret is None else np.asarray(
        ms.turret.position if turret_position is None else turret_position, float))
    return np.asarray(q, float), ms.n_dof, ms.arrays()["L"].size, mode, tpos


def line_totals(ms: MooringSystem, q, turret_position=None) -> tuple[np.ndarray, np.ndarray]:
    """The total horizontal load ``(Fx, Fy, Mz[, Mt])`` of :func:`line_loads` and its
    Jacobian ``d load/d q``, without the per-line results (the right-hand side's path)."""
    a = ms.arrays()
    if a["multi"].any():
        loads = line_loads(ms, q, turret_position)
        return loads.total, loads.jacobian
    q, n, m, mode, tpos = _layout(ms, q, turret_position)
    total, jac = np.empty(n), np.empty((n, n))
    ps, rs, ks = np.empty((m, 3)), np.empty((m, 5)), np.empty((m, 2, 2))
    cs = np.empty(m, dtype=np.int64)
    sub = a["single"]
    worst = loads_kernel.loads(q, mode, tpos, sub["anchor"], sub["fair"], sub["L"], sub["ea"],
                               sub["w"], sub["cb"], total, jac, ps, rs, ks, cs)
    if worst < 0 or not np.all(np.isfinite(rs)):
        loads = line_loads(ms, q, turret_position)  # raises, naming the line
        return loads.total, loads.jacobian
    return total, jac


def line_loads(ms: MooringSystem, q, turret_position=None) -> LineLoads:
    """Horizontal loads of the mooring on the vessel at state ``q`` and their Jacobian.

    ``total[2]`` is the yaw moment on the hull about the CG [N m]; with a free turret
    ``total[3]`` is the yaw moment of the lines about the turret axis, zero at equilibrium.
    Compiled (:mod:`moorsim.lines.loads_kernel`); raises like :func:`moorsim.catenary`.
    """
    a = ms.arrays()
    q, n, m, mode, tpos = _layout(ms, q, turret_position)
    total, jac = np.empty(n), np.empty((n, n))
    pos, res, k = np.empty((m, 3)), np.empty((m, 5)), np.empty((m, 2, 2))
    single = ~a["multi"]
    sub = a["single"]
    ms_ = int(single.sum())
    ps, rs, ks = np.empty((ms_, 3)), np.empty((ms_, 5)), np.empty((ms_, 2, 2))
    cs = np.empty(ms_, dtype=np.int64)
    worst = loads_kernel.loads(q, mode, tpos, sub["anchor"], sub["fair"], sub["L"], sub["ea"],
                               sub["w"], sub["cb"], total, jac, ps, rs, ks, cs)
    if worst < 0 or not np.all(np.isfinite(rs)):
        d = ps[:, :2] - sub["anchor"][:, :2]
        catenary(np.hypot(d[:, 0], d[:, 1]), ps[:, 2] - sub["anchor"][:, 2], sub["L"],
                 sub["ea"], sub["w"], sub["cb"], names=a["names"][single])  # names the line
    code = np.zeros(m, dtype=np.int64)  # 0: a multi-segment line (several profiles)
    pos[single], res[single], k[single], code[single] = ps, rs, ks, cs
    for i in np.flatnonzero(a["multi"]):
        pos[i], res[i], k[i] = _add_multisegment(ms, ms.lines[i], q, mode, tpos, total, jac)
    cat = CatenaryResult(res[:, 0], res[:, 1], res[:, 2], res[:, 3], res[:, 4], code, k)
    d = pos[:, :2] - a["anchor"][:, :2]
    u = d / np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-300)[:, None]
    forces = np.column_stack([-cat.HF * u[:, 0], -cat.HF * u[:, 1], -cat.VF])
    return LineLoads(pos, cat, forces, total, jac)


def _add_multisegment(ms: MooringSystem, line: MooringLine, q, mode, tpos, total, jac):
    """Add one multi-segment line's loads and Jacobian (same algebra as the kernel)."""
    x, y, psi = q[0], q[1], q[2]
    c, s = np.cos(psi), np.sin(psi)
    fx, fy, fz = line.fairlead
    if mode == 0:
        lever = np.array([c * fx - s * fy, s * fx + c * fy])
        arm, local = lever, np.zeros(2)
    else:
        theta = q[3] if mode == 2 else psi
        ct, st = np.cos(theta), np.sin(theta)
        centre = np.array([c * tpos[0] - s * tpos[1], s * tpos[0] + c * tpos[1]])
        local = np.array([ct * fx - st * fy, st * fx + ct * fy])
        lever = centre + local
        arm = centre if mode == 2 else lever
    pos = np.array([x + lever[0], y + lever[1], fz])
    d = pos[:2] - np.asarray(line.anchor[:2])
    xf = float(np.hypot(*d))
    u = d / xf if xf > 0 else np.array([1.0, 0.0])
    args = (line.segments, line.connectors, xf, line.anchor[2], fz, ms.depth, line.friction,
            ms.rho, ms.g)
    sol = solve_multisegment(*args, name=line.name)
    kk = multisegment_stiffness(*args, base=sol)
    hf = sol.HF
    fh = -hf * u
    lat = hf / xf if xf > 0 else 0.0
    kh = kk[0, 0] * np.outer(u, u) + lat * (np.eye(2) - np.outer(u, u))
    n = total.size
    dp = np.zeros((2, n))
    dp[:, 0], dp[:, 1] = (1.0, 0.0), (0.0, 1.0)
    dp[:, 2] = (-arm[1], arm[0]) if mode == 2 else (-lever[1], lever[0])
    if mode == 2:
        dp[:, 3] = (-local[1], local[0])
    dforce = -kh @ dp
    total[:2] += fh
    total[2] += arm[0] * fh[1] - arm[1] * fh[0]
    jac[:2] += dforce
    darm = np.zeros((2, n))
    darm[:, 2] = (-arm[1], arm[0])
    jac[2] += darm[0] * fh[1] - darm[1] * fh[0] + arm[0] * dforce[1] - arm[1] * dforce[0]
    if mode == 2:
        total[3] += local[0] * fh[1] - local[1] * fh[0]
        dloc = np.zeros((2, n))
        dloc[:, 3] = (-local[1], local[0])
        jac[3] += dloc[0] * fh[1] - dloc[1] * fh[0] + local[0] * dforce[1] - local[1] * dforce[0]
    return pos, np.array([sol.HF, sol.VF, sol.HA, sol.VA, sol.LBot]), kk


@dataclass(frozen=True)
class StaticResult:
    """Static equilibrium: state q, loads there, stiffness K = -d load/d q, iterations."""

    q: np.ndarray
    loads: LineLoads
    stiffness: np.ndarray
    iterations: int


def _newton_step(jac: np.ndarray, rhs: np.ndarray, bound: float) -> np.ndarray:
    """Solve J dq = rhs; least squares where J is (nearly) singular, which shows as a step
    beyond ``bound`` (a slack or unloaded mooring)."""
    try:
        step = np.linalg.solve(jac, rhs)
        if np.all(np.isfinite(step)) and np.abs(step).max() <= bound:
            return step
    except np.linalg.LinAlgError:
        pass
    return np.linalg.lstsq(jac, rhs, rcond=1e-12)[0]


def _initial_state(ms: MooringSystem, ext: np.ndarray) -> np.ndarray:
    """Start at the origin; a turret vessel starts weathervaned: turret into the load."""
    q = np.zeros(ms.n_dof)
    if ms.turret is not None and np.hypot(ext[0], ext[1]) > 0:
        tx, ty = ms.turret.position
        q[2] = np.arctan2(-ext[1], -ext[0]) - np.arctan2(ty, tx)  # the turret stays put
    return q


def solve_statics(ms: MooringSystem, external=(0.0, 0.0, 0.0), q0=None, tol: float = 1e-9,
                  max_iter: int = 100) -> StaticResult:
    """Equilibrium of the vessel under steady external loads ``(Fx, Fy, Mz)`` (earth
    force [N] and yaw moment [N m] about the CG): damped Newton on the analytic Jacobian.

    Converged when every force residual is below ``tol`` times the largest line tension
    (moments over that tension times the system size) and the step is below 1e-10 m.
    """
    n = ms.n_dof
    ext = np.zeros(n)
    ext[:3] = external
    q = _initial_state(ms, ext) if q0 is None else np.array(q0, float)
    size = max(np.abs(ms.arrays()["anchor"][:, :2]).max(), 1.0)
    weights = np.r_[1.0, 1.0, size, size][:n]  # moments are compared over the system size
    loads = line_loads(ms, q)
    for it in range(1, max_iter + 1):
        res = loads.total + ext
        scale = max(float(loads.catenary.fairlead_tension.max()), np.abs(ext).max(), 1.0)
        step = _newton_step(loads.jacobian / weights[:, None], -res / weights, 10.0 * size)
        small = np.abs(res) <= tol * scale * weights
        # converged: the residual is small and the step too, or the residual is at
        # rounding level (a slack line leaves the position undetermined: singular K)
        if np.all(small) and (np.max(np.abs(step[:2])) < 1e-10 or np.all(
                np.abs(res) <= 1e-12 * scale * weights)):
            return StaticResult(q, loads, -loads.jacobian, it)
        norm = np.linalg.norm(res / weights)
        lam = 1.0
        while True:
            trial = q + lam * step
            tl = line_loads(ms, trial)
            if np.linalg.norm((tl.total + ext) / weights) < norm or lam < 1e-3:
                q, loads = trial, tl
                break
            lam *= 0.5
    raise ConvergenceError(f"static equilibrium not found in {max_iter} Newton steps "
                           f"(residual {res}); try another initial position q0")
