"""Fixed-step integration: classical RK4 and the fourth-order Adams-Bashforth-Moulton
predictor-corrector (van Oortmerssen's seed time domain is a predictor-corrector too:
velocities extrapolated, Simpson's rule, corrected; ABM4 is the standard fourth-order
member of that family, not his exact scheme), each
optionally with a convolution memory term (the radiation force of Cummins' equation
computed directly from the velocity history).

The memory force at time ``t`` is ``mu(t) = int_0^t K(t - s) v(s) ds`` with ``K``
(n, 6, 6) sampled every half step ``h / 2`` and ``v`` the six body velocities. The
history is held at the step points ``t_j = j h``; at an RK4 stage time ``t_n + c h``
(``c`` = 0, 1/2, 1) with stage velocity ``v_s``:

    mu = sum_{j < n} h/2 [K(t_s - t_j) v_j + K(t_s - t_{j+1}) v_{j+1}]
         + c h / 2 [K(c h) v_n + K(0) v_s]

(trapezoids over the history and over the part of the step the stage covers). ``K`` is
zero after its last sample (the truncation time, which the caller states); the history
is cut there, so the cost per stage is ``O(T_K / h)``. The sum is compiled with numba.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numba
import numpy as np


@numba.njit(cache=True)
def _history_sum(kh: np.ndarray, hist: np.ndarray, n: int, c2: int, h: float) -> np.ndarray:
    """Trapezoid sum over the history ``hist[0..n]`` of ``K(t_n + c2 h/2 - t_j) v_j``
    (``kh``: K every half step)."""
    out = np.zeros(6)
    nk = kh.shape[0]
    j0 = max(0, n - (nk - 1 - c2) // 2)
    for j in range(j0, n + 1):
        idx = 2 * (n - j) + c2
        if idx >= nk:
            continue
        w = 0.5 * h if (j == j0 or j == n) else h
        if j == n and n == 0:
            w = 0.0
        for a in range(6):
            acc = 0.0
            for b in range(6):
                acc += kh[idx, a, b] * hist[j, b]
            out[a] += w * acc
    return out


@dataclass
class Memory:
    """The convolution's state: the kernel every half step ``kernel_half`` (m, 6, 6),
    the step ``h`` [s], the indices of the six velocities in the state vector and the
    velocity history at the step points (``count`` rows of ``buffer`` used)."""

    kernel_half: np.ndarray
    h: float
    velocity_index: np.ndarray
    buffer: np.ndarray = field(default_factory=lambda: np.zeros((0, 6)))
    count: int = 0
    velocities: Callable[[np.ndarray], np.ndarray] | None = None

    def velocity(self, y: np.ndarray) -> np.ndarray:
        """The six velocities the memory integrates, of state ``y``: ``velocities(y)``
        where given (e.g. over ground while the state holds them relative to the water),
        else the states at ``velocity_index``."""
        return y[self.velocity_index] if self.velocities is None else self.velocities(y)

    def append(self, v: np.ndarray) -> None:
        """Add the velocities of the next step point."""
        if self.count == self.buffer.shape[0]:
            grown = np.zeros((max(1024, 2 * self.buffer.shape[0]), 6))
            grown[:self.count] = self.buffer[:self.count]
            self.buffer = grown
        self.buffer[self.count] = v
        self.count += 1

    def force(self, c2: int, v_stage: np.ndarray) -> np.ndarray:
        """``mu`` at the stage ``t_n + c2 h / 2`` with stage velocity ``v_stage``."""
        n = self.count - 1
        keep = min(n + 1, (self.kernel_half.shape[0] + 1) // 2 + 2)
        hist = self.buffer[n + 1 - keep:n + 1]
        base = _history_sum(self.kernel_half, hist, keep - 1, c2, self.h)
        if c2 == 0:
            return base
        ch = 0.5 * c2 * self.h
        return base + 0.5 * ch * (self.kernel_half[c2] @ hist[-1]
                                  + self.kernel_half[0] @ v_stage)


def rk4(f: Callable, t0: float, y0: np.ndarray, h: float, n_steps: int,
        memory: Memory | None = None) -> np.ndarray:
    """``n_steps`` RK4 steps of ``h`` [s] from ``(t0, y0)``: the states (n_steps, n)
    after each step. ``f(t, y)``, or with ``memory`` ``f(t, y, mu)``."""
    y = np.asarray(y0, float).copy()
    out = np.empty((n_steps, y.size))
    if memory is not None and memory.count == 0:
        memory.append(memory.velocity(y))

    def call(t, z, c2):
        if memory is None:
            return f(t, z)
        return f(t, z, memory.force(c2, memory.velocity(z)))

    t = t0
    for k in range(n_steps):
        k1 = call(t, y, 0)
        k2 = call(t + 0.5 * h, y + 0.5 * h * k1, 1)
        k3 = call(t + 0.5 * h, y + 0.5 * h * k2, 1)
        k4 = call(t + h, y + h * k3, 2)
        y = y + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        t = t0 + (k + 1) * h
        if memory is not None:
            memory.append(memory.velocity(y))
        out[k] = y
    return out


#: Adams-Bashforth (predictor) and Adams-Moulton (corrector) weights of order 4
AB4 = np.array([55.0, -59.0, 37.0, -9.0]) / 24.0
AM4 = np.array([9.0, 19.0, -5.0, 1.0]) / 24.0


def abm4(f: Callable, t0: float, y0: np.ndarray, h: float, n_steps: int,
         memory: Memory | None = None) -> np.ndarray:
    """``n_steps`` steps of ``h`` [s] by the Adams-Bashforth-Moulton predictor-corrector
    of order 4 (PECE: predict with AB4, evaluate, correct with AM4, evaluate), started by
    three RK4 steps; one right-hand side evaluation per stage at the step points only, so
    with ``memory`` the convolution is needed at the step points (``mu`` with the
    predicted velocity at the new step). Returns the states (n_steps, n)."""
    y = np.asarray(y0, float).copy()
    out = np.empty((n_steps, y.size))
    start = min(3, n_steps)
    if start:
        out[:start] = rk4(f, t0, y, h, start, memory)

    def call(t, z, c2):
        if memory is None:
            return f(t, z)
        return f(t, z, memory.force(c2, memory.velocity(z)))

    if n_steps <= 3:
        return out
    states = [y, *out[:3]]
    if memory is not None:  # the derivatives at the four step points taken so far
        derivs = [f(t0 + k * h, z, _mu_at(memory, k, z)) for k, z in enumerate(states)]
    else:
        derivs = [f(t0 + k * h, z) for k, z in enumerate(states)]
    y = states[-1]
    for k in range(3, n_steps):
        t = t0 + k * h
        hist = derivs[-1:-5:-1]  # f_n, f_{n-1}, f_{n-2}, f_{n-3}
        pred = y + h * sum(w * d for w, d in zip(AB4, hist, strict=True))
        f_pred = call(t + h, pred, 2)
        y = y + h * (AM4[0] * f_pred + sum(w * d for w, d in zip(AM4[1:], hist[:3],
                                                                  strict=True)))
        if memory is not None:
            memory.append(memory.velocity(y))
            derivs.append(f(t + h, y, memory.force(0, memory.velocity(y))))
        else:
            derivs.append(f(t + h, y))
        derivs = derivs[-4:]
        out[k] = y
    return out


def _mu_at(memory: Memory, k: int, z: np.ndarray) -> np.ndarray:
    """The memory force at the k-th of the last four step points already in the history
    (the latest is the last one), for the start-up derivatives."""
    saved = memory.count
    memory.count = saved - (3 - k)
    try:
        return memory.force(0, memory.velocity(z))
    finally:
        memory.count = saved
