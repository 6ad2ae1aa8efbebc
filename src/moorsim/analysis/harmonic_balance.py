"""Periodic response of a forced 1-DOF oscillator by harmonic balance, with Floquet stability.

The oscillator is ``m x'' + c x' + f(x) = F cos(omega t)`` (x [m], t [s], m [kg],
c [N s/m], f and F [N]) with a general restoring force ``f`` given as a function that
returns ``f(x)`` and ``df/dx``: a polynomial ``a x + b x^2 + c3 x^3`` (:func:`polynomial`),
a table (:func:`tabulated`) or any piecewise force such as a ship on lines and fenders
(:func:`moorsim.physics.sway_restoring.line_fender_sway`).

Method (harmonic balance, Nayfeh & Mook 1979, *Nonlinear Oscillations*, sec. 4.1-4.2;
with the alternating frequency-time scheme of Cameron & Griffin 1989, J. Appl. Mech. 56,
149-154): a solution of period ``T = n 2 pi / omega`` (``n = 1`` harmonic, ``n = 2, 3``
the 1/2 and 1/3 sub-harmonic) is sought as the truncated Fourier series in
``tau = nu t``, ``nu = omega / n``::

    x(tau) = a_0 + sum_{k=1..H} (a_k cos k tau + b_k sin k tau)

The constant ``a_0`` carries the mean offset an asymmetric restoring makes. Inertia and
damping are balanced exactly in the frequency domain; ``f(x)`` is evaluated in the time
domain at ``N`` equally spaced samples and projected back onto the ``2H + 1`` basis
functions (AFT). The residual ``R(z)`` of ``z = (a_0, a_1, b_1, ..., a_H, b_H)`` is solved
by moorsim's Newton (:func:`moorsim.numerics.newton.newton`) with the analytic Jacobian
``L + P diag(f'(x(tau_j))) E`` (``E`` the basis at the samples, ``P`` the projection);
where ``f`` has kinks the slope is one-sided and Newton converges linearly near the end.

Stability: the Floquet multipliers of the variational equation
``dy/dt = [[0, 1], [-f'(x(t))/m, -c/m]] y`` along the balanced orbit over one period
``T`` (DOP853, :func:`moorsim.numerics.integrate.integrate`); the solution is stable when
both lie inside the unit circle. Their product is ``exp(-c T / m)`` (Liouville), a check
of the integration. The multipliers are those of the truncated orbit: they converge with
``H`` like the orbit itself.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import xarray as xr

from ..errors import ConvergenceError
from ..numerics.integrate import integrate
from ..numerics.newton import newton
from ..results.provenance import provenance

#: a restoring force: x [m] (array) -> (f(x) [N], df/dx [N/m])
Restoring = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]
METHOD = ("harmonic balance (Nayfeh & Mook 1979, sec. 4.1-4.2), alternating frequency-time "
          "evaluation of f(x) (Cameron & Griffin 1989), Newton on the Fourier coefficients "
          "with the analytic Jacobian; Floquet multipliers of the variational equation")


@dataclass(frozen=True)
class Oscillator:
    """``mass`` [kg] x'' + ``damping`` [N s/m] x' + ``restoring``(x) [N] =
    ``force`` [N] cos(omega t)."""

    mass: float
    damping: float
    restoring: Restoring
    force: float


def polynomial(a: float, b: float = 0.0, c3: float = 0.0) -> Restoring:
    """f(x) = a x + b x^2 + c3 x^3 [N] with a [N/m], b [N/m^2], c3 [N/m^3]."""
    def f(x):
        x = np.asarray(x, float)
        return a * x + b * x**2 + c3 * x**3, a + 2.0 * b * x + 3.0 * c3 * x**2
    return f


def tabulated(x_table: Sequence[float], f_table: Sequence[float]) -> Restoring:
    """f(x) [N] linearly interpolated in a table (x [m] increasing), extrapolated with the
    end slopes; df/dx is the slope of the segment holding x."""
    xt, ft = np.asarray(x_table, float), np.asarray(f_table, float)
    slopes = np.diff(ft) / np.diff(xt)

    def f(x):
        x = np.asarray(x, float)
        seg = np.clip(np.searchsorted(xt, x, side="right") - 1, 0, slopes.size - 1)
        return ft[seg] + slopes[seg] * (x - xt[seg]), slopes[seg]
    return f


@dataclass(frozen=True)
class Basis:
    """Fourier basis of H harmonics at N samples of tau in [0, 2 pi): ``E`` (N, 2H+1)
    maps coefficients to samples, ``P`` (2H+1, N) projects samples onto coefficients."""

    harmonics: int
    tau: np.ndarray
    E: np.ndarray
    P: np.ndarray

    @classmethod
    def build(cls, harmonics: int, samples: int) -> Basis:
        """Basis with ``samples`` >= 2 H + 1 time points (more for strong nonlinearity)."""
        if samples < 2 * harmonics + 1:
            raise ValueError(f"{samples} samples cannot resolve {harmonics} harmonics")
        tau = 2.0 * np.pi * np.arange(samples) / samples
        k = np.arange(1, harmonics + 1)
        e = np.empty((samples, 2 * harmonics + 1))
        e[:, 0] = 1.0
        e[:, 1::2] = np.cos(np.outer(tau, k))
        e[:, 2::2] = np.sin(np.outer(tau, k))
        p = (2.0 / samples) * e.T
        p[0] *= 0.5
        return cls(harmonics, tau, e, p)


def linear_operator(osc: Oscillator, nu: float, harmonics: int) -> np.ndarray:
    """Inertia and damping on the coefficients at base frequency ``nu`` [rad/s]: per
    harmonic k the block [[-m (k nu)^2, c k nu], [-c k nu, -m (k nu)^2]]."""
    size = 2 * harmonics + 1
    op = np.zeros((size, size))
    for k in range(1, harmonics + 1):
        w = k * nu
        i = 2 * k - 1
        op[i:i + 2, i:i + 2] = [[-osc.mass * w**2, osc.damping * w],
                                [-osc.damping * w, -osc.mass * w**2]]
    return op


def hb_system(osc: Oscillator, omega: float, order: int, basis: Basis):
    """Residual R(z) [N] and Jacobian dR/dz [N/m] of the balance for period
    ``order 2 pi / omega``."""
    op = linear_operator(osc, omega / order, basis.harmonics)
    load = np.zeros(op.shape[0])
    load[2 * order - 1] = osc.force

    def residual(z):
        return op @ z + basis.P @ osc.restoring(basis.E @ z)[0] - load

    def jacobian(z):
        slope = osc.restoring(basis.E @ z)[1]
        return op + basis.P @ (slope[:, None] * basis.E)
    return residual, jacobian


def coefficients(samples: np.ndarray, harmonics: int) -> np.ndarray:
    """Coefficients z (a_0, a_1, b_1, ...) of H harmonics from equally spaced samples of
    one period (the end point excluded)."""
    samples = np.asarray(samples, float)
    return Basis.build(harmonics, samples.size).P @ samples


def guess(harmonics: int, mean: float = 0.0, terms: dict[int, complex] | None = None
          ) -> np.ndarray:
    """A starting vector: ``mean`` [m] and harmonic k of amplitude and phase ``A_k``
    (complex, x = Re(A_k e^{i k tau}), so a_k = Re A_k, b_k = -Im A_k)."""
    z = np.zeros(2 * harmonics + 1)
    z[0] = mean
    for k, amp in (terms or {}).items():
        z[2 * k - 1], z[2 * k] = amp.real, -amp.imag
    return z


def solve(osc: Oscillator, omega: float, order: int, z0: np.ndarray, samples: int | None = None,
          tol: float = 1e-12, max_iter: int = 60) -> np.ndarray:
    """Fourier coefficients z [m] of a period-``order`` solution near ``z0`` (its length
    fixes H). ConvergenceError when Newton fails."""
    harmonics = (len(z0) - 1) // 2
    basis = Basis.build(harmonics, samples or max(8 * harmonics, 64))
    residual, jacobian = hb_system(osc, omega, order, basis)
    scale = max(float(np.max(np.abs(z0))), 1e-12)
    weights = np.full(len(z0), max(abs(osc.force), 1e-300))
    res = newton(residual, jacobian, z0, scales=np.full(len(z0), scale), tol=tol,
                 max_iter=max_iter, line_search=True, weights=weights,
                 what=f"harmonic balance (order {order}, omega {omega:.6g} rad/s)",
                 accept_tol=1e-9)
    return res.x


def orbit(z: np.ndarray, omega: float, order: int, t: np.ndarray) -> tuple[np.ndarray, ...]:
    """x(t) [m] and x'(t) [m/s] of the Fourier series z at times t [s]."""
    nu = omega / order
    k = np.arange(1, (len(z) - 1) // 2 + 1)
    ph = np.outer(np.asarray(t, float) * nu, k)
    a, b = z[1::2], z[2::2]
    x = z[0] + np.cos(ph) @ a + np.sin(ph) @ b
    v = nu * (np.cos(ph) @ (k * b) - np.sin(ph) @ (k * a))
    return x, v


def floquet(osc: Oscillator, z: np.ndarray, omega: float, order: int,
            rtol: float = 1e-10) -> np.ndarray:
    """Floquet multipliers (complex, largest modulus first) of the variational equation
    along the orbit z over its period ``order 2 pi / omega`` [s]."""
    period = order * 2.0 * np.pi / omega

    def rhs(t, y):
        x, _ = orbit(z, omega, order, np.array([t]))
        k = osc.restoring(x)[1][0] / osc.mass
        m = y.reshape(2, 2)
        return np.array([[0.0, 1.0], [-k, -osc.damping / osc.mass]]) @ m
    sol = integrate(lambda t, y: rhs(t, y).ravel(), (0.0, period), np.eye(2).ravel(),
                    "DOP853", None, rtol, 1e-12)
    if sol.status != 0 or not sol.finite:
        raise ConvergenceError(f"Floquet integration failed: {sol.message}")
    mult = np.linalg.eigvals(sol.y[-1].reshape(2, 2))
    return mult[np.argsort(-np.abs(mult))]


def harmonic_balance(osc: Oscillator, omega: float, order: int = 1, harmonics: int = 15,
                     z0: np.ndarray | None = None, samples: int | None = None,
                     stability: bool = True, tol: float = 1e-12) -> xr.Dataset:
    """Periodic solution of period ``order 2 pi / omega`` [s] with ``harmonics`` harmonics
    of ``omega / order`` [rad/s] (see the module docstring), as a dataset: per harmonic k
    the cosine, sine and amplitude [m] and the frequency k omega/order [rad/s]; the mean
    [m], the amplitude of the omega/order component [m], of the omega component [m], the
    Floquet multipliers and stability. ``z0`` (any length; padded or cut to H) starts
    Newton; by default the linearised response about x = 0 to the forcing harmonic."""
    z0 = _start(osc, omega, order, harmonics) if z0 is None else _fit(z0, harmonics)
    z = solve(osc, omega, order, z0, samples, tol)
    mult = floquet(osc, z, omega, order) if stability else np.full(2, np.nan + 0j)
    return _dataset(osc, z, omega, order, mult, samples)


def _fit(z0: np.ndarray, harmonics: int) -> np.ndarray:
    """z0 padded with zeros or cut to ``harmonics`` harmonics."""
    z = np.zeros(2 * harmonics + 1)
    n = min(len(z0), z.size)
    z[:n] = np.asarray(z0, float)[:n]
    return z


def _start(osc: Oscillator, omega: float, order: int, harmonics: int) -> np.ndarray:
    """Linear response about x = 0 to the forcing (harmonic ``order`` of tau)."""
    k0 = float(osc.restoring(np.zeros(1))[1][0])
    h = osc.force / (k0 - osc.mass * omega**2 + 1j * osc.damping * omega)
    return guess(harmonics, 0.0, {order: h})


def _dataset(osc: Oscillator, z: np.ndarray, omega: float, order: int, mult: np.ndarray,
             samples: int | None) -> xr.Dataset:
    """The labelled result of one balanced solution."""
    harmonics = (len(z) - 1) // 2
    k = np.arange(harmonics + 1)
    cos = np.concatenate([[z[0]], z[1::2]])
    sin = np.concatenate([[0.0], z[2::2]])
    amp = np.hypot(cos, sin)
    amp[0] = abs(z[0])
    basis = Basis.build(harmonics, samples or max(8 * harmonics, 64))
    residual, _ = hb_system(osc, omega, order, basis)
    x = basis.E @ z
    ds = xr.Dataset(
        {"cos": ("harmonic", cos, {"units": "m", "long_name": "cosine coefficient a_k"}),
         "sin": ("harmonic", sin, {"units": "m", "long_name": "sine coefficient b_k"}),
         "amplitude": ("harmonic", amp, {"units": "m"}),
         "multiplier_real": ("multiplier", mult.real), "multiplier_imag": ("multiplier",
                                                                          mult.imag),
         "multiplier_abs": ("multiplier", np.abs(mult))},
        coords={"harmonic": k, "frequency": ("harmonic", k * omega / order,
                                             {"units": "rad/s"}),
                "multiplier": [0, 1]})
    ds["mean"] = xr.DataArray(z[0], attrs={"units": "m"})
    ds["sub_amplitude"] = xr.DataArray(amp[1], attrs={
        "units": "m", "long_name": "amplitude of the omega/order component"})
    ds["forced_amplitude"] = xr.DataArray(amp[order], attrs={
        "units": "m", "long_name": "amplitude of the omega component"})
    ds["x_max"] = xr.DataArray(float(x.max()), attrs={"units": "m"})
    ds["x_min"] = xr.DataArray(float(x.min()), attrs={"units": "m"})
    ds["stable"] = xr.DataArray(bool(np.all(np.abs(mult) < 1.0)))
    ds.attrs.update(provenance("harmonic-balance", "oscillator", None, omega=omega,
                               order=order, harmonics=harmonics, samples=basis.tau.size))
    ds.attrs.update(method=METHOD, omega_rad_s=omega, order=order,
                    period_s=order * 2.0 * np.pi / omega,
                    residual_N=float(np.max(np.abs(residual(z)))))
    return ds


def vector(ds: xr.Dataset) -> np.ndarray:
    """The coefficient vector z (a_0, a_1, b_1, ...) [m] of a result dataset."""
    z = np.empty(2 * (ds.sizes["harmonic"] - 1) + 1)
    z[0] = float(ds["cos"][0])
    z[1::2], z[2::2] = ds["cos"].values[1:], ds["sin"].values[1:]
    return z


def search(osc: Oscillator, omega: float, order: int, harmonics: int,
           starts: Sequence[np.ndarray], min_sub: float = 1e-6,
           samples: int | None = None) -> list[xr.Dataset]:
    """Distinct genuine period-``order`` solutions (omega/order amplitude > ``min_sub``
    [m]) reached by Newton from each of ``starts``; copies shifted in time by a forcing
    period (same harmonic amplitudes) are kept once. Starts that fail are skipped."""
    found: list[xr.Dataset] = []
    for z0 in starts:
        try:
            ds = harmonic_balance(osc, omega, order, harmonics, z0, samples)
        except ConvergenceError:
            continue
        if float(ds["sub_amplitude"]) <= min_sub:
            continue
        if not any(np.allclose(ds["amplitude"], f["amplitude"], rtol=1e-6, atol=1e-9)
                   for f in found):
            found.append(ds)
    return found


def continuation(osc: Oscillator, omegas: Sequence[float], order: int, start: np.ndarray,
                 samples: int | None = None) -> xr.Dataset:
    """Natural-parameter continuation over ``omegas`` [rad/s] from ``start`` (a
    coefficient vector at the first frequency): each solution starts the next; stops at
    the first frequency where Newton fails (a fold or the end of the branch). The
    results concatenated along ``omega``."""
    harmonics = (len(start) - 1) // 2
    z, out = np.asarray(start, float), []
    for w in omegas:
        try:
            ds = harmonic_balance(osc, float(w), order, harmonics, z, samples)
        except ConvergenceError:
            break
        out.append(ds.expand_dims(omega=[float(w)]))
        z = vector(ds)
    if not out:
        raise ConvergenceError(f"continuation: no solution at omega {omegas[0]:.6g} rad/s")
    merged = xr.concat(out, "omega", data_vars="all", coords="minimal", compat="override",
                       combine_attrs="drop_conflicts")
    merged["omega"].attrs["units"] = "rad/s"
    return merged
