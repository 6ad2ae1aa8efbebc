"""Limit cycles born at a Hopf point, continued in one parameter by single shooting.

Unknowns are ``z = (y0 / s, T / T_H, mu / mu_s)``: a point of the orbit, its period and the
parameter, scaled by the state scales ``s``, the Hopf period ``T_H = 2 pi / omega`` and a
parameter scale. The equations are

* return:  ``(phi_T(y0; mu) - y0) / s = 0`` (n equations);
* phase:   ``n_k . (y0 - y0_k) / s = 0``, a Poincare section through the previous orbit's
  point ``y0_k``, normal to the flow there. The section moves with the branch, so it stays
  transversal however much the orbit grows or changes shape;
* arclength: ``t_k . (z - z_k) = h`` (pseudo-arclength along the tangent ``t_k``).

The tangent is the null vector of the (n+1) x (n+2) Jacobian of return and phase, oriented
continuously; it needs the monodromy matrix ``M = d phi_T / d y0`` and ``d phi_T / d mu``,
integrated as variational equations alongside the orbit (DOP853). The corrector is a
Newton-chord iteration: it reuses the variational Jacobian of the last converged orbit
(only the period column ``f(phi_T)`` is updated) and recomputes it when contraction is slow,
so most iterations integrate the bare orbit.

Start (:func:`orbit_from_hopf`): at a Hopf point with critical eigenvalue ``i omega`` and
eigenvector ``v`` (phase chosen so that Re v and Im v are orthogonal in scaled coordinates,
``|Re v| = 1``), the cycles leave the equilibrium along ``x_H + eps Re(v e^{i omega t})``:
to first order in the amplitude ``eps`` neither T nor mu changes, so the first arclength
step from ``(x_H, T_H, mu_H)`` along ``(Re v, 0, 0)`` is an amplitude condition, and the
section through ``x_H`` normal to ``Im v`` (the linear flow direction at t = 0) is the phase
condition.

Floquet multipliers: the non-trivial ones are the eigenvalues of the Poincare map
derivative ``B = U^T (I - f e^T / e.f) M U`` (``e = f / |f|``, ``U`` an orthonormal basis of
``e``'s complement, all in scaled coordinates); the trivial multiplier 1 is removed exactly.
Special points, by sign changes between consecutive orbits, located by Illinois (regula
falsi) along the chord, each trial corrected onto the branch:

* ``fold`` (of cycles): the mu-component of the tangent;
* ``branch point``: ``det(B - I)`` without a fold (a multiplier through +1);
* ``period doubling``: ``det(B + I)`` (a multiplier through -1);
* ``neimark-sacker``: ``prod_{i<j} (l_i l_j - 1)`` with a complex pair on the unit circle.

The branch stops, keeping what it computed and saying why, when the corrector fails at the
smallest step, mu reaches an end of its range (the last orbit is computed at that end), the
orbit shrinks back to an equilibrium, the period grows beyond ``max_period`` (a homoclinic
approach) or ``max_orbits`` is reached.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
import xarray as xr

from ..errors import ConvergenceError
from ..numerics.integrate import integrate
from ..results.provenance import provenance
from .continuation import _illinois

RhsMu = Callable[[float, np.ndarray, float], np.ndarray]
JacMu = Callable[[np.ndarray, float], np.ndarray]
N_SAMPLES = 400  # samples per orbit for amplitudes (parabolic peak refinement)


@dataclass(frozen=True)
class HopfStart:
    """Start of a cycle branch: Hopf equilibrium ``x`` at parameter ``mu``, the critical
    frequency ``omega`` [rad/s] and eigenvector ``eigvec`` (unscaled; in scaled coordinates
    Re and Im are orthogonal and |Re| = 1), with the state scales used."""

    x: np.ndarray
    mu: float
    omega: float
    eigvec: np.ndarray
    scales: np.ndarray

    @property
    def period(self) -> float:
        """Period of the linear oscillation at the Hopf point, 2 pi / omega [s]."""
        return 2.0 * np.pi / self.omega

    def shape(self, eps: float, t: np.ndarray) -> np.ndarray:
        """First-order orbit ``x_H + eps Re(v e^{i omega t})`` at times ``t`` [s], shape
        (len(t), n); ``eps`` is the amplitude along Re v in scaled units."""
        t = np.atleast_1d(np.asarray(t, float))
        return self.x + eps * np.real(np.exp(1j * self.omega * t)[:, None] * self.eigvec)


@dataclass
class CycleOrbit:
    """One periodic orbit of a branch: parameter, period [s], point ``y0`` on the orbit,
    half peak-to-peak amplitude of every state, non-trivial Floquet multipliers (sorted by
    modulus, largest first), stability, the orbit sampled over one period and, for a
    special point, its kind (``located`` False: the bracketing orbit, not refined)."""

    mu: float
    period: float
    y0: np.ndarray
    amplitude: np.ndarray
    multipliers: np.ndarray
    stable: bool
    times: np.ndarray
    states: np.ndarray
    kind: str = ""
    located: bool = True

    @property
    def floquet_max_modulus(self) -> float:
        """Largest modulus of the non-trivial multipliers (< 1: stable)."""
        return float(np.max(np.abs(self.multipliers))) if self.multipliers.size else np.nan


@dataclass
class CycleBranch:
    """Orbits of one branch, its special points, why it stopped, the Hopf start and the
    settings used."""

    hopf: HopfStart
    orbits: list[CycleOrbit] = field(default_factory=list)
    special: list[CycleOrbit] = field(default_factory=list)
    stopped: str = ""
    settings: dict = field(default_factory=dict)


@dataclass
class _Section:
    """Poincare section ``normal . (w - w0) = 0`` in scaled states."""

    w0: np.ndarray
    normal: np.ndarray


@dataclass
class _State:
    """A converged orbit with what the next step needs."""

    z: np.ndarray
    tangent: np.ndarray
    jac: np.ndarray
    section: _Section
    tests: dict[str, float]
    orbit: CycleOrbit


# -- start at the Hopf point ---------------------------------------------------------------
def orbit_from_hopf(rhs_mu: RhsMu, jac_mu: JacMu, x_hopf, mu_hopf: float,
                    scales=None, polish: bool = True) -> HopfStart:
    """Hopf start at ``(x_hopf, mu_hopf)``: the equilibrium polished by Newton at fixed mu
    (when ``polish``), the critical pair ``+-i omega`` (the complex pair nearest the
    imaginary axis) and its eigenvector, phase-normalised in scaled coordinates."""
    x = np.asarray(x_hopf, float).copy()
    scales = np.ones(x.size) if scales is None else np.asarray(scales, float)
    if polish:
        x = _polish(rhs_mu, jac_mu, x, float(mu_hopf), scales)
    a = jac_mu(x, mu_hopf) * scales[None, :] / scales[:, None]
    lam, vec = np.linalg.eig(a)
    upper = np.flatnonzero(lam.imag > 1e-12 * max(np.abs(lam).max(), 1e-300))
    if upper.size == 0:
        raise ConvergenceError(f"no complex eigenvalue pair at the Hopf point mu = {mu_hopf}")
    k = upper[np.argmin(np.abs(lam.real[upper]))]
    v = vec[:, k] * np.exp(-0.5j * np.angle(np.dot(vec[:, k], vec[:, k])))
    v = v / np.linalg.norm(v.real)
    return HopfStart(x, float(mu_hopf), float(lam[k].imag), v * scales, scales)


def _polish(rhs_mu: RhsMu, jac_mu: JacMu, x: np.ndarray, mu: float, scales: np.ndarray,
            tol: float = 1e-13) -> np.ndarray:
    """Newton on f(x, mu) = 0 at fixed mu (returns the input when it does not converge)."""
    y = x.copy()
    for _ in range(20):
        step = np.linalg.solve(jac_mu(y, mu), -np.asarray(rhs_mu(0.0, y, mu), float))
        y = y + step
        if np.max(np.abs(step) / scales) < tol:
            return y
    return x


# -- shooting in scaled variables ------------------------------------------------------------
class _Shooting:
    """Flows, return residual and Jacobians in the scaled unknowns ``z``."""

    def __init__(self, rhs_mu: RhsMu, jac_mu: JacMu, scales: np.ndarray, t_scale: float,
                 mu_scale: float, rtol: float, var_rtol: float) -> None:
        self.rhs, self.jac = rhs_mu, jac_mu
        self.s, self.ts, self.ms = scales, t_scale, mu_scale
        self.n = scales.size
        self.rtol, self.var_rtol = rtol, var_rtol

    def unpack(self, z: np.ndarray) -> tuple[np.ndarray, float, float]:
        """State y0, period [s] and parameter of ``z``."""
        return z[:self.n] * self.s, float(z[self.n] * self.ts), float(z[self.n + 1] * self.ms)

    def dfdmu(self, t: float, y: np.ndarray, mu: float) -> np.ndarray:
        """d f / d mu by central differences."""
        h = 1e-6 * self.ms
        return (np.asarray(self.rhs(t, y, mu + h)) - np.asarray(self.rhs(t, y, mu - h))) / (2 * h)

    def _check_start(self, y0: np.ndarray, period: float, mu: float) -> None:
        """ConvergenceError unless the period is positive and f(y0) finite (a NaN first
        derivative makes solve_ivp loop for ever)."""
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            f0 = np.asarray(self.rhs(0.0, y0, mu))
        if not (period > 0.0 and np.all(np.isfinite(f0))):
            raise ConvergenceError(f"no orbit from this point: period {period:.6g} s, "
                                   f"f(y0) finite: {bool(np.all(np.isfinite(f0)))}")

    def flow(self, z: np.ndarray) -> np.ndarray:
        """phi_T(y0; mu), the bare orbit."""
        y0, period, mu = self.unpack(z)
        self._check_start(y0, period, mu)
        sol = integrate(lambda t, y: self.rhs(t, y, mu), (0.0, period), y0, "DOP853",
                        rtol=self.rtol, atol=self.rtol * self.s)
        if sol.status != 0 or not np.all(np.isfinite(sol.y[-1])):
            raise ConvergenceError(f"orbit integration failed: {sol.message}")
        return sol.y[-1]

    def flow_var(self, z: np.ndarray, dense: bool = False):
        """phi_T, the monodromy M, d phi_T / d mu and the solution (for dense output)."""
        y0, period, mu = self.unpack(z)
        self._check_start(y0, period, mu)
        n = self.n

        def aug(t, w):
            y = w[:n]
            a = self.jac(y, mu)
            m = a @ w[n:n + n * n].reshape(n, n)
            return np.concatenate([self.rhs(t, y, mu), m.ravel(),
                                   a @ w[n + n * n:] + self.dfdmu(t, y, mu)])

        w0 = np.concatenate([y0, np.eye(n).ravel(), np.zeros(n)])
        atol = np.concatenate([self.rtol * self.s, self.var_rtol * np.outer(self.s, 1 / self.s)
                               .ravel(), self.var_rtol * self.s / self.ms])
        rtol = np.r_[np.full(n, self.rtol), np.full(n * n + n, self.var_rtol)]
        sol = integrate(aug, (0.0, period), w0, "DOP853", rtol=rtol, atol=atol, dense=dense)
        end = sol.y[-1]
        if sol.status != 0 or not np.all(np.isfinite(end)):
            raise ConvergenceError(f"orbit integration failed: {sol.message}")
        return end[:n], end[n:n + n * n].reshape(n, n), end[n + n * n:], sol

    def residual(self, z: np.ndarray, end: np.ndarray) -> np.ndarray:
        """Scaled return residual."""
        return end / self.s - z[:self.n]

    def period_column(self, z: np.ndarray, end: np.ndarray) -> np.ndarray:
        """d residual / d (T / T_H)."""
        return np.asarray(self.rhs(0.0, end, self.unpack(z)[2])) / self.s * self.ts

    def jacobian(self, z: np.ndarray, end, mono, dmu) -> np.ndarray:
        """n x (n+2) Jacobian of the scaled return residual."""
        m_s = mono * self.s[None, :] / self.s[:, None] - np.eye(self.n)
        return np.column_stack([m_s, self.period_column(z, end), dmu / self.s * self.ms])


# -- corrector ---------------------------------------------------------------------------
def _correct(sh: _Shooting, z_pred: np.ndarray, direction: np.ndarray, sec: _Section,
             jac: np.ndarray | None, tol: float, target: float | None = None,
             max_iter: int = 15) -> tuple[np.ndarray, int] | None:
    """Newton on [return; phase; arclength] (or mu = target) with a reused return Jacobian
    ``jac`` (None: computed at the predictor) kept up to date by Broyden updates, and
    recomputed when contraction is slow; (z, iterations) or None."""
    n = sh.n
    z = z_pred.copy()
    last_row = direction if target is None else np.r_[np.zeros(n + 1), 1.0]
    fresh, prev, dz, r_old = jac is None, np.inf, None, None
    jac = None if jac is None else jac.copy()
    for it in range(1, max_iter + 1):
        try:
            if fresh:
                end, mono, dmu, _ = sh.flow_var(z)
                jac, fresh = sh.jacobian(z, end, mono, dmu), False
                r = sh.residual(z, end)
            else:
                end = sh.flow(z)
                r = sh.residual(z, end)
                if dz is not None:  # Broyden: jac dz = change of the residual
                    jac += np.outer(r - r_old - jac @ dz, dz) / (dz @ dz)
                jac[:, n] = sh.period_column(z, end)
            last = z[n + 1] - target if target is not None else direction @ (z - z_pred)
            res = np.concatenate([r, [sec.normal @ (z[:n] - sec.w0), last]])
            a = np.vstack([jac, np.r_[sec.normal, 0.0, 0.0], last_row])
            dz = np.linalg.solve(a, -res)
        except (ConvergenceError, FloatingPointError, np.linalg.LinAlgError):
            return None
        z, r_old = z + dz, r
        size = float(np.max(np.abs(dz)))
        if not np.isfinite(size) or size > 1e3 * max(prev, tol) and it > 2:
            return None
        if size < tol or it > 1 and size < 0.1 * prev and size * size < tol * prev:
            return z, it
        fresh, prev = size > 0.5 * prev, size
        dz = None if fresh else dz
    return None


# -- evaluation of a converged orbit -----------------------------------------------------------
def _evaluate(sh: _Shooting, z: np.ndarray, previous: np.ndarray, tol: float) -> _State:
    """Multipliers, amplitudes, tangent (oriented along ``previous``), next section and
    test functions of the converged orbit ``z``; ConvergenceError if its return residual
    exceeds 1e3 ``tol``."""
    n = sh.n
    end, mono, dmu, sol = sh.flow_var(z, dense=True)
    jac = sh.jacobian(z, end, mono, dmu)
    miss = float(np.max(np.abs(sh.residual(z, end))))
    if miss > 1e3 * tol:  # a false convergence: the orbit does not close
        raise ConvergenceError(f"orbit does not close: scaled return residual {miss:.2e}")
    y0, period, mu = sh.unpack(z)
    f_s = np.asarray(sh.rhs(0.0, y0, mu)) / sh.s
    normal = f_s / np.linalg.norm(f_s)
    _, _, vt = np.linalg.svd(np.vstack([jac, np.r_[normal, 0.0, 0.0]]))
    tangent = vt[-1] if vt[-1] @ previous >= 0 else -vt[-1]
    mult = _nontrivial(mono * sh.s[None, :] / sh.s[:, None], f_s)
    times = np.linspace(0.0, period, N_SAMPLES, endpoint=False)
    states = sol.dense(times)[:n].T
    orbit = CycleOrbit(mu, period, y0, _half_range(states), mult,
                       bool(np.all(np.abs(mult) < 1.0)), times, states)
    return _State(z, tangent, jac, _Section(z[:n].copy(), normal),
                  _tests(tangent[n + 1], mult), orbit)


def _nontrivial(mono_s: np.ndarray, f_s: np.ndarray) -> np.ndarray:
    """Eigenvalues of the Poincare map derivative on the complement of f (scaled)."""
    n = f_s.size
    e = f_s / np.linalg.norm(f_s)
    q, _ = np.linalg.qr(np.column_stack([e, np.eye(n)]))
    u = q[:, 1:n]
    proj = np.eye(n) - np.outer(f_s, e) / (e @ f_s)
    mult = np.linalg.eigvals(u.T @ proj @ mono_s @ u)
    return mult[np.argsort(-np.abs(mult))]


def _tests(t_mu: float, mult: np.ndarray) -> dict[str, float]:
    """Test functions: fold, multiplier through +1, through -1, complex pair on |l| = 1."""
    pairs = [mult[i] * mult[j] - 1.0 for i in range(mult.size) for j in range(i + 1, mult.size)]
    return {"fold": float(t_mu),
            "branch point": float(np.real(np.prod(mult - 1.0))),
            "period doubling": float(np.real(np.prod(mult + 1.0))),
            "neimark-sacker": float(np.real(np.prod(pairs))) if pairs else 1.0}


def _half_range(states: np.ndarray) -> np.ndarray:
    """Half peak-to-peak of each column of periodic equispaced samples (parabolic peaks)."""
    return 0.5 * (_peak(states) + _peak(-states))


def _peak(y: np.ndarray) -> np.ndarray:
    """Maximum of each column, refined by the parabola through the largest sample and its
    periodic neighbours."""
    k = np.argmax(y, axis=0)
    cols = np.arange(y.shape[1])
    ym, y0, yp = y[k - 1, cols], y[k, cols], y[(k + 1) % y.shape[0], cols]
    curv = ym - 2.0 * y0 + yp
    safe = np.where(curv < 0.0, curv, -1.0)
    return y0 - np.where(curv < 0.0, (yp - ym) ** 2 / (8.0 * safe), 0.0)


# -- continuation ---------------------------------------------------------------------------
def continue_cycles(rhs_mu: RhsMu, jac_mu: JacMu, hopf_point, mu_range: tuple[float, float],
                    scales=None, mu_scale: float | None = None, amplitude0: float = 0.01,
                    step: float = 0.02, max_step: float = 0.2, min_step: float = 1e-5,
                    max_orbits: int = 300, max_period: float | None = None,
                    rtol: float = 1e-10, var_rtol: float | None = None, tol: float = 1e-8,
                    locate_tol: float = 1e-9) -> CycleBranch:
    """Follow the limit cycles born at ``hopf_point`` in mu over ``mu_range``.

    ``rhs_mu(t, y, mu)``, ``jac_mu(y, mu)``: the vector field and its state Jacobian.
    ``hopf_point``: a :class:`HopfStart`, or any object with ``x`` and ``mu`` (such as a
    'hopf' :class:`~moorsim.analysis.continuation.Point`). ``scales``: state scales;
    ``mu_scale``: parameter scale (default max(|mu_H|, 1)); ``amplitude0``: the first
    orbit's amplitude and ``step``..``max_step`` the arclength steps, all in scaled units;
    ``max_period`` [s] (default 50 T_H); ``rtol``: integration tolerance of the orbit,
    ``var_rtol`` of the variational equations (default 100 rtol); ``tol``: corrector tolerance
    on the scaled unknowns; ``locate_tol``: special points, in arclength.
    """
    hopf = (hopf_point if isinstance(hopf_point, HopfStart)
            else orbit_from_hopf(rhs_mu, jac_mu, hopf_point.x, hopf_point.mu, scales))
    mu_s = float(mu_scale or max(abs(hopf.mu), 1.0))
    sh = _Shooting(rhs_mu, jac_mu, hopf.scales, hopf.period, mu_s, rtol,
                   var_rtol or min(100.0 * rtol, 1e-6))
    lo, hi = sorted(mu_range)
    branch = CycleBranch(hopf, settings=dict(mu_range=[lo, hi], mu_scale=mu_s, rtol=rtol,
                                             amplitude0=amplitude0, max_step=max_step))
    state = _first(sh, hopf, amplitude0, tol)
    if state is None:
        branch.stopped = (f"no periodic orbit of amplitude {amplitude0:g} (scaled) converged "
                          f"at the Hopf point mu = {hopf.mu:.6g}")
        return branch
    branch.orbits.append(state.orbit)
    if not lo <= state.orbit.mu <= hi:
        branch.stopped = (f"the cycles bifurcate out of the parameter range (first orbit at "
                          f"mu = {state.orbit.mu:.6g})")
        return branch
    _march(sh, state, branch, (lo, hi), step, max_step, min_step, max_orbits,
           max_period or 50.0 * hopf.period, 0.5 * np.max(state.orbit.amplitude / sh.s), tol,
           locate_tol)
    return branch


def _first(sh: _Shooting, hopf: HopfStart, eps: float, tol: float) -> _State | None:
    """The first orbit: arclength eps from the Hopf point along (Re v, 0, 0)."""
    n = sh.n
    v_s = hopf.eigvec / hopf.scales
    z_h = np.r_[hopf.x / hopf.scales, 1.0, hopf.mu / sh.ms]
    t0 = np.r_[v_s.real, 0.0, 0.0]
    sec = _Section(z_h[:n], v_s.imag / np.linalg.norm(v_s.imag))
    out = _correct(sh, z_h + eps * t0, t0, sec, None, tol)
    if out is None:
        return None
    try:
        return _evaluate(sh, out[0], t0, tol)
    except (ConvergenceError, FloatingPointError):
        return None


def _march(sh: _Shooting, state: _State, branch: CycleBranch, bounds, h: float,
           max_step: float, min_step: float, max_orbits: int, max_period: float,
           min_amplitude: float, tol: float, locate_tol: float) -> None:
    """Predictor-corrector steps until a stop; fills ``branch``. ``min_amplitude``: the
    largest scaled amplitude below which the orbit counts as shrunk to an equilibrium."""
    lo, hi = bounds
    while len(branch.orbits) < max_orbits:
        new, its = _step(sh, state, h, tol)
        if new is None:
            h *= 0.5
            if h < min_step:
                branch.stopped = (f"corrector failed with step {h:.2e} at mu = "
                                  f"{state.orbit.mu:.6g}")
                return
            continue
        at_end = not lo <= new.orbit.mu <= hi
        if at_end:
            new = _at_bound(sh, state, new, hi if new.orbit.mu > hi else lo, tol)
            if new is None:
                branch.stopped = (f"left the parameter range after mu = {state.orbit.mu:.6g}"
                                  " (no orbit converged at the end of the range)")
                return
        branch.special += _detect(sh, state, new, locate_tol, tol)
        branch.orbits.append(new.orbit)
        state = new
        reason = _stop_reason(new.orbit, at_end, max_period, min_amplitude, sh.s)
        if reason:
            branch.stopped = reason
            return
        h = min(h * 1.5, max_step) if its <= 4 else h * 0.5 if its >= 8 else h
    branch.stopped = f"reached {max_orbits} orbits"


def _step(sh: _Shooting, state: _State, h: float, tol: float):
    """One predictor-corrector step; (new state, iterations) or (None, 0)."""
    out = _correct(sh, state.z + h * state.tangent, state.tangent, state.section,
                   state.jac, tol)
    if out is None:
        return None, 0
    try:
        return _evaluate(sh, out[0], state.tangent, tol), out[1]
    except (ConvergenceError, FloatingPointError):
        return None, 0


def _at_bound(sh: _Shooting, state: _State, new: _State, bound: float, tol: float):
    """The orbit at mu = bound, between ``state`` and ``new`` (None if it fails)."""
    m_a, m_b, target = state.z[-1], new.z[-1], bound / sh.ms
    z_pred = state.z + (target - m_a) / (m_b - m_a) * (new.z - state.z)
    out = _correct(sh, z_pred, state.tangent, state.section, state.jac, tol, target=target)
    if out is None:
        return None
    try:
        return _evaluate(sh, out[0], state.tangent, tol)
    except (ConvergenceError, FloatingPointError):
        return None


def _stop_reason(orbit: CycleOrbit, at_end: bool, max_period: float, min_amplitude: float,
                 scales: np.ndarray) -> str:
    """Why the branch ends at ``orbit`` ('' to go on)."""
    if at_end:
        return f"reached the end of the parameter range at mu = {orbit.mu:.6g}"
    if orbit.period > max_period:
        return (f"period {orbit.period:.6g} s exceeds {max_period:.6g} s at mu = "
                f"{orbit.mu:.6g} (approaching a homoclinic orbit?)")
    if np.max(orbit.amplitude / scales) < min_amplitude:
        return f"the orbit shrank back to an equilibrium (a Hopf point) near mu = {orbit.mu:.6g}"
    return ""


# -- special points ------------------------------------------------------------------------------
def _detect(sh: _Shooting, a: _State, b: _State, locate_tol: float,
            tol: float) -> list[CycleOrbit]:
    """Special points between consecutive orbits a and b, located along the chord."""
    found = []
    changed = {k for k in a.tests if a.tests[k] * b.tests[k] < 0}
    if "fold" in changed:
        changed.discard("branch point")  # the multiplier through +1 of the fold itself
    for kind in sorted(changed):
        point = _locate(sh, a, b, kind, locate_tol, tol)
        if kind == "neimark-sacker" and point is not None and not _on_circle(point):
            continue  # a real pair with l_i l_j = 1 (neutral saddle), not a bifurcation
        if point is None:
            point = CycleOrbit(**{**b.orbit.__dict__, "located": False})
        point.kind = kind
        found.append(point)
    return found


def _on_circle(orbit: CycleOrbit, tol: float = 1e-3) -> bool:
    m = orbit.multipliers
    return bool(np.any((np.abs(m.imag) > 1e-8) & (np.abs(np.abs(m) - 1.0) < tol)))


def _locate(sh: _Shooting, a: _State, b: _State, kind: str, tol_s: float,
            tol: float) -> CycleOrbit | None:
    """Zero of test function ``kind`` between a and b (Illinois on the chord length)."""
    chord = b.z - a.z
    length = float(np.linalg.norm(chord))
    d = chord / length

    def at(s: float):
        out = _correct(sh, a.z + s * d, d, a.section, a.jac, tol)
        if out is None:
            return None, np.nan
        try:
            st = _evaluate(sh, out[0], a.tangent, tol)
        except (ConvergenceError, FloatingPointError):
            return None, np.nan
        return st, st.tests[kind]

    found = _illinois(at, 0.0, length, tol_s, 60, ends=(a.tests[kind], b.tests[kind]))
    return None if found is None or found[0] is None else found[0].orbit


# -- dataset -----------------------------------------------------------------------------------
def cycles_dataset(branch: CycleBranch, parameter: str, state_names: Sequence[str],
                   case_name: str = "", case_hash: str | None = None) -> xr.Dataset:
    """The branch as a dataset: per orbit (dim ``orbit``) mu, period, stability and the
    largest non-trivial Floquet modulus, per orbit and state the amplitude and y0, the
    multipliers (dim ``multiplier``), and the special points (dim ``special``)."""
    orbits, sp = branch.orbits, branch.special
    n = len(state_names)
    mult = np.array([o.multipliers for o in orbits]).reshape(len(orbits), n - 1)
    ds = xr.Dataset(
        {
            "mu": ("orbit", np.array([o.mu for o in orbits]), {"long_name": parameter}),
            "period_s": ("orbit", np.array([o.period for o in orbits]),
                         {"units": "s", "long_name": "period"}),
            "amplitude": (("orbit", "state"), np.array([o.amplitude for o in orbits])
                          .reshape(-1, n), {"long_name": "half peak-to-peak over the orbit"}),
            "y0": (("orbit", "state"), np.array([o.y0 for o in orbits]).reshape(-1, n),
                   {"long_name": "a point of the orbit (on its phase section)"}),
            "stable": ("orbit", np.array([o.stable for o in orbits], bool)),
            "floquet_max_modulus": ("orbit", np.array([o.floquet_max_modulus for o in orbits]),
                                    {"long_name": "largest non-trivial Floquet modulus"}),
            "floquet_real": (("orbit", "multiplier"), mult.real),
            "floquet_imag": (("orbit", "multiplier"), mult.imag),
            "special_kind": ("special", np.array([p.kind for p in sp], dtype=object)),
            "special_mu": ("special", np.array([p.mu for p in sp], float)),
            "special_period_s": ("special", np.array([p.period for p in sp], float)),
            "special_located": ("special", np.array([p.located for p in sp], bool)),
            "special_amplitude": (("special", "state"), np.array([p.amplitude for p in sp])
                                  .reshape(-1, n)),
        },
        coords={"state": list(state_names)})
    hopf = branch.hopf
    ds.attrs.update(provenance("cycle-continuation", case_name, case_hash, parameter=parameter,
                               **branch.settings))
    ds.attrs.update(parameter=parameter, stopped=branch.stopped, hopf_mu=hopf.mu,
                    hopf_period_s=hopf.period)
    return ds
