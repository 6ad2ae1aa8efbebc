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

    def elevation_along(self, t, x, y, block: int = 2048) -> np.ndarray:
        """Wave elevation [m] at the moving earth points (x[i], y[i]) at times t[i] [s]
        (in blocks of ``block`` samples: bounded memory)."""
        t, x, y = (np.asarray(a, float) for a in (t, x, y))
        kx, ky = self.wavenumber * np.cos(self.direction), self.wavenumber * np.sin(
            self.direction)
        out = np.empty(t.size)
        for i in range(0, t.size, block):
            sl = slice(i, i + block)
            ph = (np.outer(x[sl], kx) + np.outer(y[sl], ky) - np.outer(t[sl], self.omega)
                  + self.phase)
            out[sl] = np.cos(ph) @ self.amplitude
        return out * self.ramp(t)

    def hs(self) -> float:
        """Significant height of the components, ``4 sqrt(sum a^2 / 2)`` [m]."""
        return 4.0 * math.sqrt(0.5 * float(np.sum(self.amplitude**2)))
