"""The regular components of a sea state (frozen data; built by
:mod:`moorsim.physics.waves`). Conventions in that module's docstring."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class WaveComponents:
    """Regular components of a sea state (arrays of one length) and a start-up ramp.

    ``omega`` [rad/s], ``amplitude`` [m], ``wavenumber`` [1/m], ``direction`` [rad,
    towards], ``phase`` [rad]; ``ramp_s`` [s]: the elevation (and every wave load) is
    multiplied by ``(1 - cos(pi t / ramp_s)) / 2`` before ``ramp_s``.
    """

    omega: np.ndarray
    amplitude: np.ndarray
    wavenumber: np.ndarray
    direction: np.ndarray
    phase: np.ndarray
    ramp_s: float = 0.0

    @property
    def size(self) -> int:
        return int(self.omega.size)

    def ramp(self, t) -> np.ndarray:
        """The ramp factor at times ``t`` [s] (1 after ``ramp_s``)."""
        t = np.asarray(t, float)
        if self.ramp_s <= 0:
            return np.ones_like(t)
        return np.where(t < self.ramp_s, 0.5 * (1.0 - np.cos(np.pi * np.clip(
            t, 0.0, None) / self.ramp_s)), 1.0)

    def complex_amplitudes(self, x: float = 0.0, y: float = 0.0) -> np.ndarray:
        """``a_j exp(i (phi_j + k_j (x cos beta_j + y sin beta_j)))`` at earth (x, y)."""
        kx = self.wavenumber * (x * np.cos(self.direction) + y * np.sin(self.direction))
        return self.amplitude * np.exp(1j * (self.phase + kx))

    def elevation(self, t, x: float = 0.0, y: float = 0.0) -> np.ndarray:
        """Wave elevation [m] at earth (x, y) at times ``t`` [s]."""
        t = np.atleast_1d(np.asarray(t, float))
        return self.elevation_along(t, np.full(t.shape, float(x)), np.full(t.shape, float(y)))

    def elevation_along(self, t, x, y) -> np.ndarray:
        """Wave elevation [m] at the moving earth points (x[i], y[i]) at times t[i] [s]
        (compiled: :func:`moorsim.numerics.trig.cosine_sum_along`; numpy's cosines
        beyond the vector cosine's exact range)."""
        from ..numerics.trig import LIMIT, cosine_sum_along

        t, x, y = (np.ascontiguousarray(a, float) for a in (t, x, y))
        out = np.empty(t.size)
        if t.size and float(np.max(np.abs(t))) * float(np.max(self.omega)) < 0.5 * LIMIT:
            cosine_sum_along(t, x, y, self.omega, self.amplitude, self.wavenumber,
                             self.direction, self.phase, out)
        else:
            for i in range(t.size):
                out[i] = np.cos(self.phase + self.wavenumber * (
                    x[i] * np.cos(self.direction) + y[i] * np.sin(self.direction))
                    - self.omega * t[i]) @ self.amplitude
        return out * self.ramp(t)

    def hs(self) -> float:
        """Significant height of the components, ``4 sqrt(sum a^2 / 2)`` [m]."""
        return 4.0 * math.sqrt(0.5 * float(np.sum(self.amplitude**2)))
