"""The linear frequency-domain response of a vessel in waves: RAOs, response spectra and
significant values, and the free decay by inverse transform -- the screening tool and
the oracle of the time domain, from the same System.

About an equilibrium (calm water, mean loads on) the motions ``xi`` of the free DOFs
obey, with Capytaine's time dependence ``Re(xi exp(-i omega t))``,

    [C + K - omega^2 (M + A(omega)) - i omega (B(omega) + B_lin)] xi = X(omega, beta)

with ``C + K`` and ``B_lin`` the linearised restoring (hydrostatics, mooring lines and
springs) and damping (linear viscous, current and wind terms) of the System's own loads
at the equilibrium (central differences), ``A`` and ``B`` the database's added mass and
radiation damping and ``X`` its excitation per unit wave amplitude. Quadratic viscous
damping has no linear part at rest: :func:`response` linearises it for its sea state
(stochastic linearisation, :func:`equivalent_damping`); a bare RAO leaves it out.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..conventions import DOF6
from ..hydro.transfer import excitation_table, heading_weights, radiation_at
from ..numerics.jacobian import central_jacobian
from ..results.provenance import provenance
from .equilibria import find_equilibria


def linearised(system, x_eq: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Restoring ``K`` and damping ``B_lin`` (6, 6) of every load but inertia and
    radiation, linearised about ``x_eq`` (default: the first equilibrium)."""
    if x_eq is None:
        x_eq = find_equilibria(system)[0][0]
    pv = {**system.params(), "wave_scale": 0.0}
    zero = np.zeros(6)

    def loads(z):
        y = np.asarray(x_eq, float).copy()
        y[:12] = z
        return system.forces(0.0, y, pv, zero)

    jac = -central_jacobian(loads, np.asarray(x_eq, float)[:12],
                            1e-6 * system.state_scales()[:12])
    return jac[:, :6], jac[:, 6:]


def radiation(system, omega) -> tuple[np.ndarray, np.ndarray]:
    """Added mass [kg ...] and radiation damping [N s/m ...] (n, 6, 6) at ``omega``
    [rad/s]: the database's, or with ``radiation: none`` A_inf and no damping (the
    time domain's model then)."""
    w = np.atleast_1d(np.asarray(omega, float))
    body = system.case.body
    if system.case.radiation == "none":
        a_inf = body.added_mass_inf()
        return np.broadcast_to(a_inf, (w.size, 6, 6)), np.zeros((w.size, 6, 6))
    return radiation_at(body.database, w)


def transfer(system, omega, x_eq: np.ndarray | None = None,
             extra_damping: np.ndarray | None = None, lin=None) -> np.ndarray:
    """The admittance ``H(omega)`` (n, 6, 6): motion per unit force of the free DOFs
    (zero rows and columns for fixed ones); ``extra_damping`` (6,) [N s/m, N m s/rad]:
    added to the diagonal (the linearised quadratic damping); ``lin``: ``(K, B_lin)`` of
    :func:`linearised` when already computed."""
    w = np.atleast_1d(np.asarray(omega, float))
    body = system.case.body
    k, b_lin = linearised(system, x_eq) if lin is None else lin
    if extra_damping is not None:
        b_lin = b_lin + np.diag(extra_damping)
    a, b = radiation(system, w)
    m = body.rigid_mass()
    free = body.free
    idx = np.ix_(free, free)
    z = (k[None] - (w**2)[:, None, None] * (m[None] + a)
         - 1j * w[:, None, None] * (b + b_lin[None]))
    h = np.zeros((w.size, 6, 6), complex)
    h[(slice(None), *idx)] = np.linalg.inv(z[(slice(None), *idx)])  # all at once
    return h


def excitation_at(system, omega, heading) -> np.ndarray:
    """The database's excitation (n, 6) at ``omega`` and the body-relative ``heading``
    [rad] (one, or one per frequency): periodic linear interpolation over the headings,
    or, for an axisymmetric body, its one heading turned onto ``heading`` (as the time
    domain's :mod:`moorsim.physics.wave_loads`)."""
    body = system.case.body
    table = excitation_table(body.database, body.axisymmetric)
    w = np.atleast_1d(np.asarray(omega, float))
    vals = table.at_frequencies(w)
    beta = np.broadcast_to(np.asarray(heading, float), w.shape)
    table.check(beta, f"case {system.name!r}: wave heading (waves.direction_deg, or rao "
                      "--heading-deg)")
    if body.axisymmetric:
        return _turned(vals[:, 0], beta - table.heading[0])
    i0, i1, wt = heading_weights(table.heading, beta)
    rows = np.arange(w.size)
    return (1.0 - wt)[:, None] * vals[rows, i0] + wt[:, None] * vals[rows, i1]


def _turned(x: np.ndarray, turn: np.ndarray) -> np.ndarray:
    """Loads (n, 6) of an axisymmetric body turned by ``turn`` (n,) [rad]: the
    horizontal force and the roll-pitch moment rotate."""
    c, s = np.cos(turn), np.sin(turn)
    out = x.copy()
    for a, b in ((0, 1), (3, 4)):
        out[:, a], out[:, b] = c * x[:, a] - s * x[:, b], s * x[:, a] + c * x[:, b]
    return out


def rao(system, omega, heading: float = 0.0, x_eq: np.ndarray | None = None,
        extra_damping: np.ndarray | None = None, lin=None) -> np.ndarray:
    """Motion per unit wave amplitude (n, 6), complex (``Re(xi exp(-i omega t))`` with the
    wave crest at the body's reference point at t = 0) [m/m, rad/m]."""
    h = transfer(system, omega, x_eq, extra_damping, lin)
    return np.einsum("nij,nj->ni", h, excitation_at(system, omega, heading))


def equivalent_damping(system, omega, spectrum, heading: float = 0.0,
                       tol: float = 1e-6, max_iter: int = 100, lin=None) -> np.ndarray:
    """The quadratic viscous damping linearised for the sea state (6,) [N s/m, N m s/rad]:
    stochastic linearisation of a Gaussian response, ``B_eq = sqrt(8/pi) sigma_v B_q``
    with ``sigma_v`` the velocity standard deviation of the linear response with
    ``B_eq`` itself (fixed-point iteration to ``tol`` relative)."""
    bq = np.asarray(system.case.body.quadratic_damping, float)
    w, s = np.asarray(omega, float), np.asarray(spectrum, float)
    beq = np.zeros(6)
    if not np.any(bq > 0) or not np.any(s > 0):
        return beq
    lin = linearised(system) if lin is None else lin
    force = excitation_at(system, w, heading)
    for _ in range(max_iter):
        r = np.einsum("nij,nj->ni", transfer(system, w, extra_damping=beq, lin=lin), force)
        sigma_v = np.sqrt(np.trapezoid((w[:, None] ** 2) * np.abs(r) ** 2 * s[:, None], w,
                                       axis=0))
        new = np.sqrt(8.0 / np.pi) * sigma_v * bq
        if np.all(np.abs(new - beq) <= tol * np.maximum(np.abs(new), 1e-300)):
            return new
        beq = 0.5 * (beq + new)  # damped: the iteration can overshoot
    return beq


def response(system, omega, spectrum: np.ndarray, heading: float = 0.0) -> xr.Dataset:
    """RAOs, response spectra ``|RAO|^2 S`` and significant values (4 sigma) of every DOF
    in a long-crested sea of spectrum ``spectrum`` [m^2 s/rad] on ``omega`` [rad/s]; the
    quadratic viscous damping linearised for that sea (:func:`equivalent_damping`; none
    without a sea)."""
    w = np.asarray(omega, float)
    s = np.asarray(spectrum, float)
    lin = linearised(system)
    beq = equivalent_damping(system, w, s, heading, lin=lin)
    r = rao(system, w, heading, extra_damping=beq, lin=lin)
    resp = np.abs(r) ** 2 * s[:, None]
    m0 = np.trapezoid(resp, w, axis=0)
    m2 = np.trapezoid(resp * w[:, None] ** 2, w, axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):
        tz = np.where(m2 > 0, 2.0 * np.pi * np.sqrt(m0 / np.where(m2 > 0, m2, 1.0)), np.nan)
    ds = xr.Dataset(
        {"rao_amplitude": (("omega", "dof"), np.abs(r), {"long_name": "|RAO|",
                                                          "units": "m/m or rad/m"}),
         "rao_phase": (("omega", "dof"), np.angle(r), {
             "long_name": "RAO phase (Re(xi exp(-i omega t)), crest at the body at t=0)",
             "units": "rad"}),
         "wave_spectrum": (("omega",), s, {"units": "m^2 s/rad"}),
         "response_spectrum": (("omega", "dof"), resp, {"units": "m^2 s/rad or rad^2 s/rad"}),
         "significant": (("dof",), 4.0 * np.sqrt(m0), {
             "long_name": "significant double amplitude 4 sigma", "units": "m or rad"}),
         "std": (("dof",), np.sqrt(m0), {"long_name": "standard deviation"}),
         "zero_crossing_period": (("dof",), tz, {"units": "s"}),
         "equivalent_damping": (("dof",), beq, {
             "long_name": "quadratic damping linearised for the sea state",
             "units": "N s/m or N m s/rad"})},
        coords={"omega": ("omega", w, {"units": "rad/s"}), "dof": list(DOF6)})
    ds.attrs.update(provenance("rao", system.name, "", heading_rad=float(heading)))
    return ds


def decay(system, x0, t, omega_max: float = 40.0, n_omega: int = 40001) -> np.ndarray:
    """Free decay of the free DOFs from the offsets ``x0`` (6,) at rest, by inverse
    transform of the linear transfer function: ``x(t) = (2/pi) int_0^inf Re X(omega)
    cos(omega t) d omega`` with ``Z(omega) X = [i omega (M + A) + B] x0`` and
    ``Z = C + K - omega^2 (M + A) + i omega (B + B_lin)`` (the Fourier transform of the
    causal response of Cummins' equation; A, B linear between the database's frequencies,
    constant above its last one). Returns (n_t, 6)."""
    w = np.linspace(1e-6, omega_max, n_omega)
    a, b = radiation(system, w)
    k, b_lin = linearised(system)
    free = system.case.body.free
    ix = np.ix_(free, free)
    m = system.case.body.rigid_mass()[ix]
    x0 = np.asarray(x0, float)[free]
    xw = np.empty((w.size, free.size), complex)
    for n, wn in enumerate(w):
        mass, damp = m + a[n][ix], b[n][ix] + b_lin[ix]
        z = k[ix] - wn**2 * mass + 1j * wn * damp
        xw[n] = np.linalg.solve(z, (1j * wn * mass + damp) @ x0)
    t = np.atleast_1d(np.asarray(t, float))
    re = np.real(xw)
    out = np.zeros((t.size, 6))
    for i in range(0, t.size, 64):  # blocks of times: bounded memory
        c = np.cos(np.outer(t[i:i + 64], w))
        out[i:i + 64, free] = np.trapezoid(c[:, :, None] * re[None], w, axis=1)
    return 2.0 / np.pi * out


def component_response(system, x_eq: np.ndarray | None = None) -> np.ndarray:
    """Complex motion amplitudes (n_components, 6) of the free DOFs in the case's sea,
    component by component (each at its own frequency and its heading relative to the
    equilibrium heading), in the phase convention of the components: the linear response
    the time domain must reproduce."""
    w = system.case.waves
    if x_eq is None:
        x_eq = find_equilibria(system)[0][0]
    h = transfer(system, w.omega, x_eq)
    force = excitation_at(system, w.omega, w.direction - x_eq[5])
    return np.einsum("nij,nj->ni", h, force) * w.complex_amplitudes(x_eq[0], x_eq[1])[:, None]


def linear_spectra(system, omega_bins: np.ndarray,
                   x_eq: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The linear response of the case's own components about ``x_eq`` (default: the
    first equilibrium): standard deviation (6,) of each DOF and its spectral density
    (6, n_bins) on the Welch frequencies ``omega_bins`` [rad/s] (each component's variance
    in the bin that holds it)."""
    w = system.case.waves
    var = 0.5 * np.abs(component_response(system, x_eq)) ** 2  # (n, 6)
    edges = np.concatenate([[0.0], 0.5 * (omega_bins[1:] + omega_bins[:-1]),
                            [omega_bins[-1] + 0.5 * (omega_bins[-1] - omega_bins[-2])]])
    k = np.clip(np.searchsorted(edges, w.omega) - 1, 0, omega_bins.size - 1)
    dens = np.zeros((6, omega_bins.size))
    for d in range(6):
        np.add.at(dens[d], k, var[:, d])
    return np.sqrt(var.sum(axis=0)), dens / np.diff(edges)[None, :]
