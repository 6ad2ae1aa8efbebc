"""Long-run behaviour of a simulated trajectory: equilibrium, limit cycle or divergence.

The judgement uses nondimensional states (lengths / L, velocities / Uc, r L/Uc). A limit
cycle is recognised on a Poincare section: upward crossings of the mean offset ``y`` with
hysteresis, so that the fast rope oscillation cannot fake a crossing; the period is the
spacing of the crossings and the amplitude half the peak-to-peak range over the last cycle.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

EQ_TOL = 2e-3  # nondimensional distance that counts as "at the equilibrium"
CYCLE_TOL = 0.02  # relative spread of periods and amplitudes over the last cycles


@dataclass
class Verdict:
    """Outcome of a simulation: ``kind`` is ``equilibrium``, ``converging``,
    ``limit cycle``, ``growing oscillation``, ``diverges`` or ``undetermined``."""

    kind: str
    message: str
    equilibrium: int = 0
    period_s: float = 0.0
    amplitudes: dict[str, float] = field(default_factory=dict)
    slow_cycles: int = 0

    def attrs(self, time_scale_s: float) -> dict[str, object]:
        """Dataset attributes describing the verdict."""
        out: dict[str, object] = {"verdict": self.kind, "verdict_message": self.message,
                                  "verdict_equilibrium": self.equilibrium,
                                  "verdict_slow_cycles": self.slow_cycles}
        if self.kind == "limit cycle":
            out["limit_cycle_period_s"] = self.period_s
            out["limit_cycle_period_nd"] = self.period_s / time_scale_s
            out.update({f"limit_cycle_amplitude_{k}": v for k, v in self.amplitudes.items()})
        return out


def _crossings(t: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Times of upward crossings of the mean of ``s``, with hysteresis of a quarter range."""
    mid = 0.5 * (s.max() + s.min())
    band = 0.25 * (s.max() - s.min())
    armed, out = False, []
    for i in range(1, s.size):
        if s[i] < mid - band:
            armed = True
        if armed and s[i - 1] < mid <= s[i]:
            frac = (mid - s[i - 1]) / (s[i] - s[i - 1])
            out.append(t[i - 1] + frac * (t[i] - t[i - 1]))
            armed = False
    return np.asarray(out)


def slow_cycles(s: np.ndarray, level: float, band: float) -> int:
    """Number of oscillations of ``s`` about ``level``: upward crossings, each counted only
    after the signal has been below ``level - band`` (so noise and the fast rope mode with
    amplitude under ``band`` do not count)."""
    armed, count = False, 0
    for a, b in zip(s[:-1], s[1:], strict=True):
        if b < level - band:
            armed = True
        elif armed and a < level <= b:
            count += 1
            armed = False
    return count


def _cycle_stats(t, signals: dict[str, np.ndarray], key: str):
    cross = _crossings(t, signals[key])
    if cross.size < 4:
        return None
    periods = np.diff(cross)
    amps = []
    for a, b in zip(cross[:-1], cross[1:], strict=True):
        sel = (t >= a) & (t <= b)
        seg = signals[key][sel]
        amps.append(0.5 * (seg.max() - seg.min()))
    return cross, periods, np.asarray(amps)


def judge(t: np.ndarray, nd_states: np.ndarray, nd_equilibria: np.ndarray,
          stable: np.ndarray, signals: dict[str, np.ndarray], diverged: str = "") -> Verdict:
    """Verdict from times [s], nondimensional states (n, 6), equilibria (k, 6), their
    stability flags, and physical signals (x, y, psi, tension) used for amplitudes."""
    if diverged:
        return Verdict("diverges", diverged)
    final = nd_states[-1]
    dist = (np.linalg.norm(nd_equilibria - final, axis=1) if len(nd_equilibria)
            else np.array([np.inf]))
    k = int(np.argmin(dist))
    if dist[k] < EQ_TOL:
        cycles = slow_cycles(nd_states[:, 1], nd_equilibria[k, 1], 1e-3)
        return Verdict("equilibrium", f"settles at equilibrium {k + 1} after {cycles} slow "
                       f"sway cycles (distance {dist[k]:.1e})", equilibrium=k + 1,
                       slow_cycles=cycles)
    tail = t >= t[0] + 0.5 * (t[-1] - t[0])
    stats = _cycle_stats(t[tail], {n: s[tail] for n, s in signals.items()}, "y")
    if stats is None:
        return Verdict("undetermined", "fewer than four slow cycles in the second half; "
                       "simulate longer", equilibrium=k + 1 if stable[k] else 0)
    cross, periods, amps = stats
    last = slice(-3, None)
    spread_p = np.ptp(periods[last]) / periods[last].mean()
    trend = amps[-1] / amps[-3] - 1.0
    if spread_p < CYCLE_TOL and abs(trend) < CYCLE_TOL:
        a, b = cross[-2], cross[-1]
        sel = (t >= a) & (t <= b)
        ampl = {n: float(0.5 * np.ptp(s[sel])) for n, s in signals.items()}
        return Verdict("limit cycle", f"limit cycle of period {b - a:.4g} s, sway "
                       f"amplitude {ampl['y']:.4g} m", 0, float(b - a), ampl)
    if trend < 0 and stable[k]:
        return Verdict("converging", f"oscillation decaying towards equilibrium {k + 1} "
                       f"(distance {dist[k]:.1e}); simulate longer to settle", k + 1)
    if trend > 0:
        return Verdict("growing oscillation", f"slow oscillation growing by {trend:.1%} "
                       "over two cycles")
    return Verdict("undetermined", f"neither settled (distance {dist[k]:.1e} from "
                   f"equilibrium {k + 1}) nor periodic")
