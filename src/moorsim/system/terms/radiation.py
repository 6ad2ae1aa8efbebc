"""Radiation memory: the state-space fit (its states follow the velocities in the state
vector) and the direct convolution of K(t) with the velocity history.

Both radiate from the body's velocity over ground (the state's ``u, v`` plus the current
in body axes): a steady current moves the water, not the body, and radiates nothing.
The compiled state space runs each block in real modal form (O(order) per block); a
block whose eigenvectors are ill-conditioned keeps the fitted matrices (dense).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba
import numpy as np

from ...hydro.transfer import RadiationStateSpace
from ...numerics.memory import _history_sum
from .base import Term, f64, i64


def over_ground(y: np.ndarray, speed: float, direction: float) -> np.ndarray:
    """The six body velocities over ground (body axes) of state ``y`` [m/s, rad/s]."""
    rel = direction - y[5]
    out = np.array(y[6:12], float)
    out[0] += speed * np.cos(rel)
    out[1] += speed * np.sin(rel)
    return out


class StateSpaceData(NamedTuple):
    blocks: np.ndarray      # (nb, 4) int: influenced DOF, radiating DOF, start, order
    diag: np.ndarray        # (nr,) modal: Re of each state's eigenvalue
    off: np.ndarray         # (nr,) +-Im coupling to its partner (0: a real pole)
    partner: np.ndarray     # (nr,) int: the other state of its complex pair (or itself)
    b: np.ndarray           # (nr,) modal input from the block's radiating velocity
    c: np.ndarray           # (nr,) modal output into the block's influenced DOF
    t: np.ndarray           # (nr, m_max) modal -> fitted states, block-local columns
    tinv: np.ndarray        # (nr, m_max) fitted -> modal
    dense: bool             # no modal form: A, B, C below
    a_full: np.ndarray      # (nr, nr)
    b_full: np.ndarray      # (nr, 6)
    c_full: np.ndarray      # (6, nr)
    current_speed: float    # [m/s]
    current_direction: float  # [rad]


@numba.njit(cache=True, inline="always")
def state_space_kernel(t, y, dy, d, f) -> int:
    """``-C z`` added to ``f`` and the states' rates ``A z + B nu_ground`` into ``dy``."""
    if d.blocks.shape[0] == 0 and d.a_full.shape[0] == 0:
        return 1
    rel = d.current_direction - y[5]
    cu = d.current_speed * math.cos(rel)
    cv = d.current_speed * math.sin(rel)
    if d.dense:
        nr = d.a_full.shape[0]
        for r in range(nr):
            acc = 0.0
            for q in range(nr):
                acc += d.a_full[r, q] * y[12 + q]
            for j in range(6):
                vj = y[6 + j] + (cu if j == 0 else (cv if j == 1 else 0.0))
                acc += d.b_full[r, j] * vj
            dy[12 + r] = acc
        for a in range(6):
            acc = 0.0
            for q in range(nr):
                acc += d.c_full[a, q] * y[12 + q]
            f[a] -= acc
        return 1
    for k in range(d.blocks.shape[0]):
        i, j, s0, order = d.blocks[k, 0], d.blocks[k, 1], d.blocks[k, 2], d.blocks[k, 3]
        vj = y[6 + j] + (cu if j == 0 else (cv if j == 1 else 0.0))
        for r in range(s0, s0 + order):
            dy[12 + r] = (d.diag[r] * y[12 + r] + d.off[r] * y[12 + d.partner[r]]
                          + d.b[r] * vj)
            f[i] -= d.c[r] * y[12 + r]
    return 1


class StateSpaceRadiation(Term):
    """The radiation memory force ``mu = C z``, ``z' = A z + B nu_ground`` of a
    block-diagonal state-space fit (:class:`moorsim.hydro.transfer.RadiationStateSpace`;
    its states are the state vector's ``rad1 ...``)."""

    name = "radiation (state space)"
    kernel = state_space_kernel

    def __init__(self, ss: RadiationStateSpace) -> None:
        from .modal import modal_radiation

        self.ss = ss
        self._modal = modal_radiation(ss)

    @property
    def order(self) -> int:
        """The number of radiation states."""
        return self.ss.order

    def force(self, t, y, pv, mu):
        return -(self.ss.C @ y[12:])

    def rates(self, t, y, pv, dy) -> None:
        nu = over_ground(y, pv["current_speed"], pv["current_direction"])
        dy[12:] = self.ss.A @ y[12:] + self.ss.B @ nu

    def data(self, pv) -> StateSpaceData:
        cur = (float(pv["current_speed"]), float(pv["current_direction"]))
        m = self._modal
        if m is None:
            e = self.empty()
            return e._replace(dense=True, a_full=f64(self.ss.A, 2),
                              b_full=f64(self.ss.B, 2), c_full=f64(self.ss.C, 2),
                              current_speed=cur[0], current_direction=cur[1])
        return StateSpaceData(i64(m["blocks"], 2), f64(m["ss_diag"]), f64(m["ss_off"]),
                              i64(m["ss_partner"]), f64(m["ss_b"]), f64(m["ss_c"]),
                              f64(m["ss_t"], 2), f64(m["ss_tinv"], 2), False,
                              np.zeros((0, 0)), np.zeros((0, 6)), np.zeros((6, 0)), *cur)

    @classmethod
    def empty(cls) -> StateSpaceData:
        return StateSpaceData(np.zeros((0, 4), np.int64), np.zeros(0), np.zeros(0),
                              np.zeros(0, np.int64), np.zeros(0), np.zeros(0),
                              np.zeros((0, 0)), np.zeros((0, 0)), False, np.zeros((0, 0)),
                              np.zeros((0, 6)), np.zeros((6, 0)), 0.0, 0.0)

    def to_kernel(self, y, d) -> None:
        _map_blocks(y[None, :], d, d.tinv)

    def from_kernel(self, states, d) -> None:
        _map_blocks(states, d, d.t)


def _map_blocks(states: np.ndarray, d: StateSpaceData, t: np.ndarray) -> None:
    """Each block's radiation states of the rows of ``states`` mapped by ``t``
    (block-local columns), in place."""
    if not d.dense and d.blocks.shape[0]:
        _map_rows(states, d.blocks, t)


@numba.njit(cache=True)
def _map_rows(states, blocks, t) -> None:
    """Plain loops, not BLAS: the same bits whatever BLAS's thread count (a record is
    then the same in a Dask worker, which runs BLAS on one thread)."""
    row = np.empty(t.shape[1])
    for n in range(states.shape[0]):
        for k in range(blocks.shape[0]):
            s0, m = blocks[k, 2], blocks[k, 3]
            for q in range(m):
                row[q] = states[n, 12 + s0 + q]
            for r in range(m):
                acc = 0.0
                for q in range(m):
                    acc += t[s0 + r, q] * row[q]
                states[n, 12 + s0 + r] = acc


class ConvolutionData(NamedTuple):
    kernel_half: np.ndarray  # (nk, 6, 6) K every half step [N s/m ... per s]
    h: float                 # [s] the fixed step
    buffer: np.ndarray       # (capacity, 6) the velocity history at the step points
    count: np.ndarray        # (1,) int: rows used
    t_last: np.ndarray       # (1,) [s] time of the last row
    v: np.ndarray            # (6,) scratch: the stage's velocity over ground
    current_speed: float
    current_direction: float


@numba.njit(cache=True, inline="always")
def _ground(y, d, v) -> None:
    rel = d.current_direction - y[5]
    for a in range(6):
        v[a] = y[6 + a]
    v[0] += d.current_speed * math.cos(rel)
    v[1] += d.current_speed * math.sin(rel)


@numba.njit(cache=True, inline="always")
def convolution_kernel(t, y, dy, d, f) -> int:
    """``-mu``: the trapezoid convolution of the history and the part of the step the
    stage covers (:class:`moorsim.numerics.memory.Memory.force`), added to ``f``."""
    nk = d.kernel_half.shape[0]
    if nk == 0 or d.count[0] == 0:
        return 1
    c2 = int(round((t - d.t_last[0]) / (0.5 * d.h)))
    c2 = min(max(c2, 0), 2)
    n = d.count[0] - 1
    keep = min(n + 1, (nk + 1) // 2 + 2)
    hist = d.buffer[n + 1 - keep:n + 1]
    mu = _history_sum(d.kernel_half, hist, keep - 1, c2, d.h)
    if c2 > 0:
        _ground(y, d, d.v)
        ch = 0.5 * c2 * d.h
        for a in range(6):
            acc = 0.0
            for b in range(6):
                acc += (d.kernel_half[c2, a, b] * hist[keep - 1, b]
                        + d.kernel_half[0, a, b] * d.v[b])
            mu[a] += 0.5 * ch * acc
    for a in range(6):
        f[a] -= mu[a]
    return 1


@numba.njit(cache=True, inline="always")
def convolution_commit(t, y, d) -> None:
    """The velocity over ground at a step point appended to the history (the first
    point of an empty history too; a sweep's start repeats none)."""
    if d.kernel_half.shape[0] == 0:
        return
    if d.count[0] == 0 or t > d.t_last[0] + 0.25 * d.h:
        _ground(y, d, d.v)
        k = d.count[0]
        for a in range(6):
            d.buffer[k, a] = d.v[a]
        d.count[0] = k + 1
    d.t_last[0] = t


class ConvolutionRadiation(Term):
    """The radiation memory force ``mu`` by direct convolution of the retardation
    function with the velocity history over ground (held by
    :class:`moorsim.numerics.memory.Memory`; the Python path receives ``mu`` from it)."""

    name = "radiation (convolution)"
    kernel = convolution_kernel
    commit = convolution_commit

    def __init__(self, database, t_max_s: float | None, fixed) -> None:
        self.database, self.t_max_s = database, t_max_s
        self.fixed = np.asarray(fixed, bool)

    def memory_kernel(self, dt: float) -> np.ndarray:
        """K(t) (n, 6, 6) sampled every ``dt`` [s] to the truncation time, the held
        DOFs' columns zero."""
        from ...hydro.transfer import kernel

        k = kernel(self.database, dt, self.t_max_s)
        k[:, :, self.fixed] = 0.0
        return k

    def step_limit(self) -> tuple[float, str]:
        """The longest fixed step [s] and why: the history holds the velocities once a
        step, so K(t) is sampled every step and resolves frequencies up to pi/h only;
        h <= pi / omega_max of the database."""
        w = self.database.omega.values.astype(float)
        w_max = float(np.max(w[np.isfinite(w)]))
        return np.pi / w_max, (f"the history samples K(t) once a step, which resolves "
                               f"frequencies up to pi/h, below the database's highest "
                               f"frequency omega_max = {w_max:.4g} rad/s")

    def force(self, t, y, pv, mu):
        return np.zeros(6) if mu is None else -np.asarray(mu, float)

    def data(self, pv) -> ConvolutionData:
        return self.empty()._replace(current_speed=float(pv["current_speed"]),
                                     current_direction=float(pv["current_direction"]))

    @classmethod
    def empty(cls) -> ConvolutionData:
        return ConvolutionData(np.zeros((0, 6, 6)), 1.0, np.zeros((0, 6)),
                               np.zeros(1, np.int64), np.zeros(1), np.zeros(6), 0.0, 0.0)

    def before_sweep(self, d, memory, n_steps):
        if memory is None:
            from ...errors import CaseError

            raise CaseError("radiation: convolution needs the velocity history: the "
                            "compiled sweep was called without it")
        need = memory.count + n_steps + 2
        if memory.buffer.shape[0] < need:
            grown = np.zeros((max(1024, 2 * need), 6))
            grown[:memory.count] = memory.buffer[:memory.count]
            memory.buffer = grown
        memory.buffer = np.ascontiguousarray(memory.buffer, float)
        return d._replace(kernel_half=f64(memory.kernel_half, 3), h=float(memory.h),
                          buffer=memory.buffer, count=np.array([memory.count], np.int64),
                          t_last=np.full(1, np.inf))  # the sweep's start: no repeat

    def after_sweep(self, d, memory) -> None:
        memory.count = int(d.count[0])
