"""The compiled right-hand side and RK4 sweep of the vessel in waves (state-space
radiation): the same equation as :meth:`moorsim.system.vessel.VesselSystem.rhs`, which
stays the reference, in one numba loop so that a long record costs microseconds per
step rather than the Python call overhead of every load.

Covered: rigid-body and A_inf inertia with held DOFs, hydrostatics, linear and quadratic
viscous damping, the horizontal rigid-body terms, the block-diagonal radiation state
space, first-order wave excitation, wave drift (mean, Newman, full QTF) and wave drift
damping at the instantaneous heading and position (:mod:`moorsim.physics.wave_loads`),
the ramp, single-segment catenary lines (:func:`moorsim.lines.loads6_kernel.loads6`),
the linear mooring spring, the steady load, jetty lines and fenders
(:mod:`moorsim.physics.shore`), and the current's kinematics. Not covered
(the reference path runs): large-drift current loads, wind and gusts, multi-segment or
turret moorings, the convolution. A step whose line cannot be solved by the compiled
catenary is handed back to the reference (which names the line).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba
import numpy as np

from ..lines.loads6_kernel import loads6_warm
from ..numerics.trig import LIMIT
from ..physics.shore import shore_loads
from ..physics.wave_loads import (
    drift,
    drift_damping,
    drift_long_crested,
    excitation,
    excitation_long_crested,
    phases_into,
    qtf_drift,
)

DRIFT_MODES = {"none": 0, "mean": 1, "newman": 2, "qtf": 3}


class Model(NamedTuple):
    """Everything the compiled right-hand side reads (SI units as in VesselSystem)."""

    minv: np.ndarray         # (nf, nf) inverse of (M + A_inf) on the free DOFs
    free: np.ndarray         # (nf,) int indices of the free DOFs
    hydrostatics: np.ndarray  # (6, 6)
    damp_lin: np.ndarray     # (6, 6)
    damp_quad: np.ndarray    # (6,)
    mass: float              # [kg] for the m v r, -m u r terms
    k_moor: np.ndarray       # (6, 6) linear spring, earth
    steady: np.ndarray       # (6,) steady load + trim, earth axes
    fair: np.ndarray         # (nl, 3) fairleads, body axes
    anchor: np.ndarray       # (nl, 3) anchors, earth
    length: np.ndarray       # (nl,) unstretched lengths [m]
    ea: np.ndarray           # (nl,) [N]
    weight: np.ndarray       # (nl,) wet weight [N/m]
    cb: np.ndarray           # (nl,) seabed friction
    guess: np.ndarray        # (nl, 8) each line's last solution: the warm start
    sh_chock: np.ndarray     # (nj, 3) jetty line chocks, body axes [m]
    sh_bollard: np.ndarray   # (nj, 3) their bollards, earth [m]
    sh_length: np.ndarray    # (nj,) unstretched branch length [m]
    sh_n_par: np.ndarray     # (nj,) parallel branches
    sh_wire: np.ndarray      # (nj,) int: the wire's curve in the bank
    sh_tail: np.ndarray      # (nj,) int: the tail's (-1: none)
    sh_contact: np.ndarray   # (nf, 3) fender contact points, body axes [m]
    sh_panel: np.ndarray     # (nf, 3) a point of each panel, earth [m]
    sh_normal: np.ndarray    # (nf, 3) its outward unit normal
    sh_fcurve: np.ndarray    # (nf,) int: the fender's curve
    sh_mu: np.ndarray        # (nf,) friction coefficient
    sh_veps: np.ndarray      # (nf,) friction regularisation velocity [m/s]
    sh_ckind: np.ndarray     # (nc,) int: 0 polynomial, 1 table
    sh_cx: np.ndarray        # (nc, P) table elongation [m]
    sh_ct: np.ndarray        # (nc, P) table tension [N]
    sh_cn: np.ndarray        # (nc,) int: table points
    sh_cc: np.ndarray        # (nc, D) polynomial coefficients [N/m^k]
    blocks: np.ndarray       # (nb, 4) int: influenced DOF, radiating DOF, start, order
    ss_diag: np.ndarray      # (nr,) modal form: Re of each state's eigenvalue
    ss_off: np.ndarray       # (nr,) +-Im coupling to its partner (0: a real pole)
    ss_partner: np.ndarray   # (nr,) int: the other state of its complex pair (or itself)
    ss_b: np.ndarray         # (nr,) modal input from the block's radiating velocity
    ss_c: np.ndarray         # (nr,) modal output into the block's influenced DOF
    ss_t: np.ndarray         # (nr, m_max) modal -> fitted states, block-local columns
    ss_tinv: np.ndarray      # (nr, m_max) fitted -> modal states
    omega: np.ndarray        # (n,) wave components [rad/s]
    amp: np.ndarray          # (n,) [m]
    wavenumber: np.ndarray   # (n,) [1/m]
    direction: np.ndarray    # (n,) [rad]
    phase: np.ndarray        # (n,) [rad]
    xtab: np.ndarray         # (n, nh, 6) complex excitation per component
    heading: np.ndarray      # (nh,)
    dtab: np.ndarray         # (n, nhd, 6) mean drift per component
    dheading: np.ndarray     # (nhd,)
    qtab: np.ndarray         # (n, n, nhd, 6) complex QTF at the component pairs (qtf)
    wdd: bool                # wave drift damping (Aranha) from dtab and the two below
    dtab_w: np.ndarray       # (n, nhd, 6) d(mean drift)/d(omega) per component
    dtab_b: np.ndarray       # (n, nhd, 6) d(mean drift)/d(heading)
    wdd_b: np.ndarray        # (6, 2) scratch: the damping
    g: float                 # [m/s^2]
    axisymmetric: bool
    drift_mode: int          # 0 none, 1 mean, 2 newman, 3 full QTF
    ramp_s: float
    wave_scale: float
    omega_max: float         # [rad/s] the fastest component
    long_crested: bool       # every component at one direction: the sums below
    xre: np.ndarray          # (nh, 6, n) Re of amplitude x excitation (long-crested)
    xim: np.ndarray          # (nh, 6, n) Im
    dmean: np.ndarray        # (nhd, 6) sum_j a_j^2 T_j at each drift heading
    dtab_t: np.ndarray       # (nhd, 6, n) T_j (Newman, long-crested)
    ph: np.ndarray           # (n,) scratch: phases
    cw: np.ndarray           # (n,) scratch: their cosines
    sw: np.ndarray           # (n,) scratch: their sines
    current_speed: float     # [m/s]
    current_direction: float  # [rad]
    scratch: np.ndarray      # (6, 6) scratch loads of one evaluation (no allocation)
    sh_scratch: np.ndarray   # (3, max(nj, nf, 1)) scratch tensions, forces, powers


@numba.njit(cache=True)
def _ramp(t: float, ramp_s: float) -> float:
    """Half-cosine ramp (1 after ``ramp_s``), as :meth:`WaveComponents.ramp`."""
    if ramp_s <= 0.0 or t >= ramp_s:
        return 1.0
    return 0.5 * (1.0 - math.cos(math.pi * max(t, 0.0) / ramp_s))


@numba.njit(cache=True, inline="always")
def _earth_loads(m: Model, pos: np.ndarray, f: np.ndarray, lines: np.ndarray) -> int:
    """Spring, steady load and lines (earth axes) turned into body axes, added to ``f``;
    returns the line solver's code (< 0: use the reference)."""
    e = m.scratch[3]
    for a in range(6):
        acc = m.steady[a]
        for b in range(6):
            acc -= m.k_moor[a, b] * pos[b]
        e[a] = acc
    code = 1
    if m.length.size:
        code = loads6_warm(pos, m.fair, m.anchor, m.length, m.ea, m.weight, m.cb, lines,
                           m.guess)
        for a in range(6):
            e[a] += lines[a]
    _add_turned(f, e, pos[5])
    return code


@numba.njit(cache=True, inline="always")
def _add_turned(f: np.ndarray, e: np.ndarray, psi: float) -> None:
    """The earth-axes load ``e`` (6,) turned into body axes by the heading ``psi``
    [rad], added to ``f``."""
    c, s = math.cos(psi), math.sin(psi)
    f[0] += c * e[0] + s * e[1]
    f[1] += -s * e[0] + c * e[1]
    f[2] += e[2]
    f[3] += c * e[3] + s * e[4]
    f[4] += -s * e[3] + c * e[4]
    f[5] += e[5]


@numba.njit(cache=True, inline="always")
def _shore(m: Model, y: np.ndarray, f: np.ndarray) -> None:
    """Jetty lines and fenders (:func:`moorsim.physics.shore.shore_loads`, earth axes)
    turned into body axes, added to ``f``."""
    e = m.scratch[4]
    nj, nf = m.sh_length.size, m.sh_fcurve.size
    ten, fn, pw = m.sh_scratch[0, :nj], m.sh_scratch[1, :nf], m.sh_scratch[2, :nf]
    shore_loads(y, m.current_speed, m.current_direction, m.sh_chock, m.sh_bollard,
                m.sh_length, m.sh_n_par, m.sh_wire, m.sh_tail, m.sh_contact, m.sh_panel,
                m.sh_normal, m.sh_fcurve, m.sh_mu, m.sh_veps, m.sh_ckind, m.sh_cx,
                m.sh_ct, m.sh_cn, m.sh_cc, e, ten, fn, pw)
    _add_turned(f, e, y[5])


@numba.njit(cache=True, inline="always")
def _radiation(m: Model, y: np.ndarray, dy: np.ndarray, mu: np.ndarray) -> None:
    """The state-space memory force ``mu`` and the (modal) radiation states'
    derivatives: each block in real modal form, so O(order) per block. The input is the
    body's velocity over ground (the state's u, v plus the current in body axes)."""
    rel = m.current_direction - y[5]
    cu, cv = m.current_speed * math.cos(rel), m.current_speed * math.sin(rel)
    for a in range(6):
        mu[a] = 0.0
    for b in range(m.blocks.shape[0]):
        i, j, s0, order = m.blocks[b, 0], m.blocks[b, 1], m.blocks[b, 2], m.blocks[b, 3]
        vj = y[6 + j] + (cu if j == 0 else (cv if j == 1 else 0.0))
        for r in range(s0, s0 + order):
            dy[12 + r] = (m.ss_diag[r] * y[12 + r] + m.ss_off[r] * y[12 + m.ss_partner[r]]
                          + m.ss_b[r] * vj)
            mu[i] += m.ss_c[r] * y[12 + r]


@numba.njit(cache=True)
def _to_basis(m: Model, src: np.ndarray, dst: np.ndarray, t: np.ndarray) -> None:
    """``dst = src`` with each block's radiation states mapped by ``t`` (block-local)."""
    for i in range(12):
        dst[i] = src[i]
    for b in range(m.blocks.shape[0]):
        s0, order = m.blocks[b, 2], m.blocks[b, 3]
        for r in range(s0, s0 + order):
            acc = 0.0
            for q in range(order):
                acc += t[r, q] * src[12 + s0 + q]
            dst[12 + r] = acc


@numba.njit(cache=True, inline="always")
def rhs(t: float, y: np.ndarray, dy: np.ndarray, m: Model) -> int:
    """The state derivative into ``dy``; returns the line code (< 0: not solved)."""
    f, mu, lines = m.scratch[0], m.scratch[1], m.scratch[2]
    for a in range(6):
        f[a] = 0.0
    _radiation(m, y, dy, mu)
    for a in range(6):
        acc = -mu[a] - m.damp_quad[a] * abs(y[6 + a]) * y[6 + a]
        for b in range(6):
            acc -= m.damp_lin[a, b] * y[6 + b]
        for b in range(2, 5):
            acc -= m.hydrostatics[a, b] * y[b]
        f[a] = acc
    f[0] += m.mass * y[7] * y[11]
    f[1] -= m.mass * y[6] * y[11]
    code = _earth_loads(m, y[:6], f, lines)
    if m.sh_length.size or m.sh_fcurve.size:
        _shore(m, y, f)
    if m.omega.size and m.wave_scale != 0.0:
        _waves(m, t, y, f)
    if m.wdd:
        drift_damping(y[5], m.omega, m.amp, m.direction, m.dtab, m.dtab_w, m.dtab_b,
                      m.dheading, m.axisymmetric, m.g, m.wdd_b)
        for a in range(6):
            f[a] -= m.wdd_b[a, 0] * y[6] + m.wdd_b[a, 1] * y[7]
    _kinematics(m, y, dy)
    for a in range(6):
        dy[6 + a] = 0.0
    for ii in range(m.free.size):
        acc = 0.0
        for jj in range(m.free.size):
            acc += m.minv[ii, jj] * f[m.free[jj]]
        dy[6 + m.free[ii]] = acc
    return code


@numba.njit(cache=True, inline="always")
def _waves(m: Model, t: float, y: np.ndarray, f: np.ndarray) -> None:
    """Wave excitation and drift added to ``f``: the long-crested sums (one set of
    phases for both) while the phases stay in the exact range of the vector sine, else
    the component-by-component reference kernels."""
    ramp = _ramp(t, m.ramp_s)
    if m.drift_mode == 3:
        df = qtf_drift(t, y[0], y[1], y[5], m.omega, m.amp, m.wavenumber, m.direction,
                       m.phase, m.qtab, m.dheading, m.axisymmetric, ramp)
        wf = excitation(t, y[0], y[1], y[5], m.omega, m.amp, m.wavenumber, m.direction,
                        m.phase, m.xtab, m.heading, m.axisymmetric, ramp)
    elif m.long_crested and m.omega_max * abs(t) < 0.5 * LIMIT:
        phases_into(t, y[0], y[1], m.direction[0], m.omega, m.wavenumber, m.phase, m.ph,
                    m.cw, m.sw)
        rel = m.direction[0] - y[5]
        wf = excitation_long_crested(rel, m.xre, m.xim, m.heading, m.axisymmetric, m.cw,
                                     m.sw, ramp)
        df = (drift_long_crested(rel, m.dmean, m.dtab_t, m.dheading, m.axisymmetric,
                                 m.amp, m.cw, m.sw, ramp, m.drift_mode == 2)
              if m.drift_mode > 0 else np.zeros(6))
    else:
        wf = excitation(t, y[0], y[1], y[5], m.omega, m.amp, m.wavenumber, m.direction,
                        m.phase, m.xtab, m.heading, m.axisymmetric, ramp)
        df = (drift(t, y[0], y[1], y[5], m.omega, m.amp, m.wavenumber, m.direction,
                    m.phase, m.dtab, m.dheading, m.axisymmetric, ramp, m.drift_mode == 2)
              if m.drift_mode > 0 else np.zeros(6))
    for a in range(6):
        f[a] += m.wave_scale * wf[a] + df[a]


@numba.njit(cache=True, inline="always")
def _kinematics(m: Model, y: np.ndarray, dy: np.ndarray) -> None:
    """Earth-frame position rates of the body velocities plus the current; held DOFs
    stay put."""
    psi = y[5]
    c, s = math.cos(psi), math.sin(psi)
    rel = m.current_direction - psi
    u = y[6] + m.current_speed * math.cos(rel)
    v = y[7] + m.current_speed * math.sin(rel)
    dy[0], dy[1] = c * u - s * v, s * u + c * v
    for a in range(2, 6):
        dy[a] = y[6 + a]
    for a in range(6):
        held = True
        for ii in range(m.free.size):
            if m.free[ii] == a:
                held = False
        if held:
            dy[a] = 0.0


@numba.njit(cache=True)
def rk4_sweep(t0: float, y0: np.ndarray, h: float, n_steps: int, m: Model,
              out: np.ndarray) -> int:
    """``n_steps`` classical RK4 steps of ``h`` [s] from ``(t0, y0)``, the state after
    each into ``out`` (n_steps, n); returns the number of steps taken (fewer: a line
    could not be solved in the next one, or a state is not finite)."""
    n = y0.size
    y = np.empty(n)
    _to_basis(m, y0, y, m.ss_tinv)  # the radiation states in modal form
    m.guess[:] = 0.0  # cold at the start of every sweep: a resumed run repeats itself
    k1, k2, k3, k4 = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    z = np.empty(n)
    for k in range(n_steps):
        t = t0 + k * h
        ok = rhs(t, y, k1, m) >= 0
        for i in range(n):
            z[i] = y[i] + 0.5 * h * k1[i]
        ok = ok and rhs(t + 0.5 * h, z, k2, m) >= 0
        for i in range(n):
            z[i] = y[i] + 0.5 * h * k2[i]
        ok = ok and rhs(t + 0.5 * h, z, k3, m) >= 0
        for i in range(n):
            z[i] = y[i] + h * k3[i]
        ok = ok and rhs(t + h, z, k4, m) >= 0
        if not ok:
            return k
        finite = True
        for i in range(n):
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            finite = finite and math.isfinite(y[i])
        for i in range(n):  # radiation states modal: restored after the sweep
            out[k, i] = y[i]
        if not finite:
            return k + 1
    return n_steps


def compiled_rk4(model: Model, reference, t0: float, y0: np.ndarray, h: float,
                 n_steps: int) -> np.ndarray:
    """RK4 states (n_steps, n) by :func:`rk4_sweep`; the steps after one the compiled
    lines cannot take are taken by the reference right-hand side ``reference(t, y)``
    (which solves or names the line), a non-finite state ends the sweep (NaN after)."""
    from ..numerics.memory import rk4

    y0 = np.ascontiguousarray(y0, float)
    out = np.empty((n_steps, y0.size))
    done = rk4_sweep(float(t0), y0, float(h), int(n_steps), model, out)
    _from_modal(model, out[:done])
    if done == n_steps:
        return out
    start = out[done - 1] if done else y0
    if not np.all(np.isfinite(start)):
        out[done:] = np.nan
        return out
    out[done:] = rk4(reference, t0 + done * h, start, h, n_steps - done)
    return out


def _from_modal(model: Model, states: np.ndarray) -> None:
    """The sweep's modal radiation states (rows of ``states``) back to the fitted ones,
    block by block, in place."""
    for _, _, s0, m in model.blocks:
        cols = slice(12 + s0, 12 + s0 + m)
        states[:, cols] = states[:, cols] @ model.ss_t[s0:s0 + m, :m].T


def long_crested_tables(omega, amp, direction, xtab, dtab) -> dict:
    """The :class:`Model` fields of the long-crested sums (empty where the components
    do not all travel one way): ``xtab`` (n, nh, 6) excitation and ``dtab`` (n, nhd, 6)
    mean drift per component."""
    n = omega.size
    lc = bool(n) and bool(np.all(direction == direction[0]))
    x = np.transpose(xtab * amp[:, None, None], (1, 2, 0)) if lc else np.zeros((1, 6, 0))
    d = np.transpose(dtab, (1, 2, 0)) if lc else np.zeros((1, 6, 0))
    return {"omega_max": float(np.max(omega)) if n else 0.0, "long_crested": lc,
            "xre": np.ascontiguousarray(x.real), "xim": np.ascontiguousarray(x.imag),
            "dmean": np.ascontiguousarray(d @ amp**2) if lc else np.zeros((1, 6)),
            "dtab_t": np.ascontiguousarray(d), "ph": np.zeros(n), "cw": np.zeros(n),
            "sw": np.zeros(n)}


def modal_radiation(ss) -> dict[str, np.ndarray] | None:
    """The radiation state space ``ss`` (a :class:`RadiationStateSpace`) block by block
    in real modal form ``z = T zh``: a real pole's state alone, a complex pair
    ``a +- i b`` as ``[[a, b], [-b, a]]``; the arrays of :class:`Model` (``ss_*``,
    ``blocks``), or None when a block's eigenvectors are too ill-conditioned (> 1e8)
    for the transform to be exact to rounding."""
    blocks = np.array(ss.blocks, np.int64).reshape(-1, 4)
    nr = ss.order
    mmax = int(blocks[:, 3].max()) if blocks.size else 0
    out = {"blocks": blocks, "ss_diag": np.zeros(nr), "ss_off": np.zeros(nr),
           "ss_partner": np.arange(nr, dtype=np.int64), "ss_b": np.zeros(nr),
           "ss_c": np.zeros(nr), "ss_t": np.zeros((nr, mmax)),
           "ss_tinv": np.zeros((nr, mmax))}
    for i, j, s0, m in blocks:
        sl = slice(s0, s0 + m)
        t, lam = _real_modal_basis(ss.A[sl, sl])
        if t is None:
            return None
        tinv = np.linalg.inv(t)
        _modal_rows(out, s0, lam)
        out["ss_b"][sl] = tinv @ ss.B[sl, j]
        out["ss_c"][sl] = ss.C[i, sl] @ t
        out["ss_t"][sl, :m] = t
        out["ss_tinv"][sl, :m] = tinv
    return out


def _real_modal_basis(a: np.ndarray):
    """(T, eigenvalues in T's order) with ``T^-1 a T`` in real modal form, or
    (None, None) when the eigenvector matrix is ill-conditioned."""
    lam, vec = np.linalg.eig(a)
    if np.linalg.cond(vec) > 1e8:
        return None, None
    cols, vals = [], []
    used = np.zeros(lam.size, bool)
    for k in range(lam.size):
        if used[k]:
            continue
        used[k] = True
        if abs(lam[k].imag) <= 1e-12 * max(abs(lam[k]), 1.0):
            cols.append(vec[:, k].real)
            vals.append(lam[k].real + 0j)
            continue
        mate = int(np.argmin(np.where(used, np.inf, np.abs(lam - lam[k].conjugate()))))
        used[mate] = True
        top = k if lam[k].imag > 0 else mate
        cols += [vec[:, top].real, vec[:, top].imag]
        vals += [lam[top], lam[top].conjugate()]
    t = np.array(cols).T
    return (t, np.array(vals)) if np.linalg.cond(t) <= 1e8 else (None, None)


def _modal_rows(out: dict, s0: int, lam: np.ndarray) -> None:
    """Fill the diagonal, coupling and partner of one block's modal states."""
    k = 0
    while k < lam.size:
        r = s0 + k
        out["ss_diag"][r] = lam[k].real
        if lam[k].imag == 0.0:
            k += 1
            continue
        b = lam[k].imag
        out["ss_diag"][r + 1] = lam[k].real
        out["ss_off"][r], out["ss_off"][r + 1] = b, -b
        out["ss_partner"][r], out["ss_partner"][r + 1] = r + 1, r
        k += 2
