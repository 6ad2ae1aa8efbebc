"""Quasi-static drag of mooring lines moving through the water.

A documented engineering model after the "nonlinear drag" of Garza-Rios, Bernitsas &
Nishimoto (1997) for turret legs: when the fairlead moves relative to the water with
velocity ``V`` (vessel velocity at the fairlead minus the current), the suspended part of
the line is taken to move with it in proportion to the arc length from its lower end
(touchdown point, or anchor when fully suspended): ``v(s) = V (s - s0)/(L - s0)``; the part
on the seabed stays still. Each element of length ``ds`` feels the Morison drag

    f = -rho/2 d [Cd_n |v_n| v_n + pi Cd_t |v_t| v_t]        [N/m]

split into the components normal (``v_n``) and tangential (``v_t``) to the local line
direction, with ``d`` the drag (volume-equivalent) diameter. The resultant over the line is
carried to the fairlead, a conservative choice (a share factor < 1 can be given). The
model adds damping to slow motions; it is off unless a simulation asks for it.
"""

from __future__ import annotations

import numpy as np


def line_drag(points: np.ndarray, suspended_from: float, velocity, d: float, cd_n: float,
              cd_t: float = 0.0, rho: float = 1025.0, share: float = 1.0) -> np.ndarray:
    """Drag force [N] (x, y, z) on the fairlead of one line.

    ``points`` (n, 3): the line from anchor to fairlead [m]; ``suspended_from``: arc length
    [m] where the suspended part starts (0 if none lies on the seabed); ``velocity``: the
    fairlead's velocity relative to the water [m/s].
    """
    pts = np.asarray(points, float)
    seg = np.diff(pts, axis=0)
    ds = np.linalg.norm(seg, axis=1)
    s = np.concatenate([[0.0], np.cumsum(ds)])
    total = s[-1]
    mid = 0.5 * (s[:-1] + s[1:])
    span = max(total - suspended_from, 1e-12)
    weight = np.clip((mid - suspended_from) / span, 0.0, 1.0)
    t = seg / np.where(ds > 0, ds, 1.0)[:, None]
    v = weight[:, None] * np.asarray(velocity, float)[None, :]
    vt = np.sum(v * t, axis=1)[:, None] * t
    vn = v - vt
    f = -0.5 * rho * d * (cd_n * np.linalg.norm(vn, axis=1)[:, None] * vn
                          + np.pi * cd_t * np.linalg.norm(vt, axis=1)[:, None] * vt)
    return share * np.sum(f * ds[:, None], axis=0)


def system_drag(ms, loads, q, velocity, current=(0.0, 0.0), share: float = 1.0) -> np.ndarray:
    """Drag of every line on the vessel: horizontal force and yaw moment (Fx, Fy, Mz).

    ``loads`` from :func:`moorsim.lines.system.line_loads` at state ``q``; ``velocity``
    = (dx/dt, dy/dt, dpsi/dt) of the vessel [m/s, rad/s]; ``current`` earth (x, y) [m/s].
    Line shapes follow the solved catenaries (multi-segment lines as straight chords).
    """
    a = ms.arrays()
    cat = loads.catenary
    x, y = q[0], q[1]
    out = np.zeros(3)
    for i, line in enumerate(ms.lines):
        fair = loads.fairleads[i]
        arm = fair[:2] - np.array([x, y])
        v_fair = np.array([velocity[0] - velocity[2] * arm[1] - current[0],
                           velocity[1] + velocity[2] * arm[0] - current[1], 0.0])
        f = _drag_of_line(ms, a, i, fair, v_fair, cat if line.segments is None else None,
                          i, float(cat.LBot[i]), share)
        out[:2] += f[:2]
        out[2] += arm[0] * f[1] - arm[1] * f[0]
    return out


def turret_drag(ms, loads, q, velocity, turret_x: float) -> tuple[float, float, float, float]:
    """Drag of the lines of a free turret: hull force (body axes) and moment [N, N m]
    passed through the bearing, and the moment about the turret axis [N m].

    ``q`` = (x, y, psi, theta); ``velocity`` = (u, v, r, r_T), the hull's velocity through
    the water in body axes and the two yaw rates; the turret centre sits ``turret_x``
    [m] ahead of the CG.
    """
    x, y, psi, _ = q
    u, v, r, rt = velocity
    a, cat = ms.arrays(), loads.catenary
    c, s = np.cos(psi), np.sin(psi)
    centre = np.array([x + c * turret_x, y + s * turret_x])
    # turret centre through the water: the CG's (earth axes) plus r x arm
    v_centre = np.array([c * u - s * v, s * u + c * v]) + r * turret_x * np.array([-s, c])
    force, moment = np.zeros(2), 0.0
    for i in range(len(ms.lines)):
        fair = loads.fairleads[i]
        arm = fair[:2] - centre
        vel_f = np.array([v_centre[0] - rt * arm[1], v_centre[1] + rt * arm[0], 0.0])
        f = _drag_of_line(ms, a, i, fair, vel_f, cat, i, float(cat.LBot[i]))
        force += f[:2]
        moment += arm[0] * f[1] - arm[1] * f[0]
    bx, by = c * force[0] + s * force[1], -s * force[0] + c * force[1]
    return bx, by, turret_x * by, moment


def line_drag6(ms, q, nu, share: float = 1.0) -> np.ndarray:
    """Drag of every line on a vessel in 6 DOF: earth force [N] (3) and moment [N m] (3)
    about the reference point, with each line's fairlead moving at its own velocity.

    ``q`` (6): earth position and attitude of the reference point [m, rad]; ``nu`` (6):
    body-axis velocities relative to the water (u, v, w [m/s], p, q, r [rad/s]; the
    small-angle kinematics of :class:`moorsim.system.vessel.VesselSystem`, turned to
    earth by the heading). Line shapes follow the solved catenaries (multi-segment lines
    as straight chords, as :func:`system_drag`). Compiled:
    :func:`moorsim.lines.drag_kernel.drag6`.
    """
    from ..physics.catenary import catenary
    from ..physics.kinematics import rotation

    a = ms.arrays()
    q, nu = np.asarray(q, float), np.asarray(nu, float)
    arm = a["fair"] @ rotation(*q[3:]).T
    pos = q[:3] + arm
    rz = rotation(0.0, 0.0, q[5])  # the heading's turn
    vel = rz @ nu[:3] + np.cross(rz @ nu[3:], arm)  # (lines, 3) through the water
    xf = np.hypot(*(pos[:, :2] - a["anchor"][:, :2]).T)
    zf = pos[:, 2] - a["anchor"][:, 2]
    one = np.flatnonzero(~a["multi"])
    cat = catenary(xf[one], zf[one], a["L"][one], a["ea"][one], a["w"][one], a["cb"][one],
                   names=a["names"][one])
    out = np.zeros(6)
    for i, line in enumerate(ms.lines):
        j = int(np.searchsorted(one, i))
        single = line.segments is None
        f = _drag_of_line(ms, a, i, pos[i], vel[i], cat if single else None, j,
                          float(cat.LBot[j]) if single else 0.0, share)
        out[:3] += f
        out[3:] += np.cross(arm[i], f)
    return out


def _drag_of_line(ms, a: dict, i: int, fair: np.ndarray, velocity: np.ndarray, cat,
                  j: int, bottom: float, share: float = 1.0) -> np.ndarray:
    """:func:`line_drag` [N] (x, y, z) of line ``i`` (``a`` = ``ms.arrays()``) with its
    fairlead at ``fair`` (earth [m]) moving at ``velocity`` through the water [m/s]: its
    shape the catenary of row ``j`` of ``cat`` (None: the straight chord, as for a
    multi-segment line), ``bottom`` its length on the seabed [m]."""
    from ..physics.catenary_shape import shape

    anchor = a["anchor"][i]
    d = fair[:2] - anchor[:2]
    xf, zf = float(np.hypot(*d)), float(fair[2] - anchor[2])
    e = d / xf if xf > 0 else np.array([1.0, 0.0])
    if cat is None:
        sh, zh = np.linspace(0.0, xf, 30), np.linspace(0.0, zf, 30)
    else:
        sh, zh = shape(int(cat.profile[j]), cat.HF[j], cat.VF[j], cat.HA[j], cat.VA[j],
                       cat.LBot[j], a["L"][i], a["ea"][i], a["w"][i], a["cb"][i], xf, zf)
    pts = np.column_stack([anchor[0] + sh * e[0], anchor[1] + sh * e[1], anchor[2] + zh])
    lt = ms.lines[i].line_type
    return line_drag(pts, bottom, velocity, lt.d_vol, lt.cd_normal, lt.cd_axial, ms.rho,
                     share)
