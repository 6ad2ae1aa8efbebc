"""Linear stability of the equilibria of any system: eigenvalues, eigenvectors, periods,
damping ratios, dominant DOF of each mode and a classification.

For the SPM the Jacobian at an equilibrium is the paper's ``B^-1 A`` (eq. 47, Appendix B)
in other state coordinates; eigenvalues do not depend on that choice. Eigenvalues are
given in 1/s and nondimensional, in units of the system's time scale (L/Uc with a
current).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..conventions import DOF_OF_STATE
from .equilibria import equilibrium_dataset, find_equilibria

#: Real parts within this fraction of the largest |lambda| count as zero (marginal).
MARGINAL = 1e-9


def _sorted_eig(jac: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    lam, vec = np.linalg.eig(jac)
    order = sorted(range(lam.size), key=lambda i: (-abs(lam[i].imag), -lam[i].imag,
                                                    lam[i].real))
    return lam[order], vec[:, order]


def classify(lam: np.ndarray) -> tuple[str, int]:
    """Type of a hyperbolic equilibrium from its eigenvalues and its unstable count.

    ``stable node`` (all real), ``stable spiral`` (all complex), ``stable node-spiral``;
    ``unstable node``/``unstable spiral`` when every eigenvalue is unstable; otherwise a
    ``saddle`` (unstable real directions only), ``unstable spiral`` (an unstable complex
    pair only, the paper's SPM 6) or ``saddle-spiral`` (both, the paper's SPM 1, 1st point).
    """
    tol = MARGINAL * max(float(np.max(np.abs(lam))), 1e-300)
    unstable = lam.real > tol
    complex_ = np.abs(lam.imag) > tol
    n_unst = int(unstable.sum())
    if np.any(np.abs(lam.real) <= tol):
        return "non-hyperbolic", n_unst
    if n_unst == 0:
        kind = ("stable spiral" if complex_.all() else
                "stable node" if not complex_.any() else "stable node-spiral")
        return kind, 0
    if n_unst == lam.size:
        return ("unstable spiral" if complex_.any() else "unstable node"), n_unst
    unst_complex = bool((unstable & complex_).any())
    unst_real = bool((unstable & ~complex_).any())
    if unst_complex and unst_real:
        return "saddle-spiral", n_unst
    return ("unstable spiral" if unst_complex else "saddle"), n_unst


def mode_dof(vec: np.ndarray, system) -> str:
    """Dominant degree of freedom of an eigenvector: positions over their scales
    (x/L, y/L, angles in rad)."""
    pos = system.positions()
    scales = system.state_scales()[:len(pos)]
    mag = np.abs(vec[:len(pos)]) / scales
    return DOF_OF_STATE[pos[int(np.argmax(mag))]]


def mode_behaviour(lam: complex, dof: str) -> str:
    """Plain name of an unstable mode: fishtailing (oscillatory yaw), galloping (oscillatory
    sway), an oscillation of any other DOF (e.g. an undamped roll mode that round-off
    makes slightly unstable), or a divergence in its dominant DOF."""
    if lam.imag != 0.0:
        return {"yaw": "fishtailing", "sway": "galloping"}.get(dof, f"{dof} oscillation")
    return f"{dof} divergence"


def _eigen(system, states: list[np.ndarray], p=None):
    n = len(system.state_names)
    lams = np.zeros((len(states), n), complex)
    vecs = np.zeros((len(states), n, n), complex)
    kinds, counts, dofs, behaviours = [], [], [], []
    for k, x in enumerate(states):
        lam, vec = _sorted_eig(system.jacobian(x, p))
        lams[k], vecs[k] = lam, vec
        kind, count = classify(lam)
        kinds.append(kind)
        counts.append(count)
        dofs.append([mode_dof(vec[:, j], system) for j in range(n)])
        behaviours.append(", ".join(sorted({mode_behaviour(lam[j], dofs[-1][j])
                                            for j in range(n) if lam[j].real > 0})) or "none")
    return lams, vecs, kinds, counts, dofs, behaviours


def stability(system, p=None, case_hash: str | None = None) -> xr.Dataset:
    """Every equilibrium with its eigen-analysis: the variables of
    :func:`~moorsim.analysis.equilibria.equilibria` plus eigenvalues (1/s and in units of
    the time scale), eigenvectors, natural periods, damping ratios, dominant DOF of each
    mode, the behaviour of unstable modes, the classification and the unstable count."""
    states, rejected = find_equilibria(system, p)
    return stability_of(system, states, p, rejected, case_hash)


def stability_of(system, states: list[np.ndarray], p=None, rejected: int = 0,
                 case_hash: str | None = None) -> xr.Dataset:
    """The stability dataset of equilibria already found."""
    tscale = system.time_scale(p)
    n = len(system.state_names)
    lams, vecs, kinds, counts, dofs, behaviours = _eigen(system, states, p)
    lams, vecs = lams.reshape(-1, n), vecs.reshape(-1, n, n)
    em, esm, eq = ("equilibrium", "mode"), ("equilibrium", "state", "mode"), ("equilibrium",)
    with np.errstate(divide="ignore", invalid="ignore"):
        period = np.where(np.abs(lams.imag) > 0, 2 * np.pi / np.abs(lams.imag), np.inf)
        zeta = np.where(np.abs(lams) > 0, -lams.real / np.abs(lams), 0.0)
    extra = dict(
        eigenvalue_real=(em, lams.real, _a("1/s", "real part of eigenvalue (growth rate)")),
        eigenvalue_imag=(em, lams.imag, _a("rad/s", "imaginary part of eigenvalue")),
        eigenvalue_nd_real=(em, lams.real * tscale, _a("1", "Re lambda times the time scale")),
        eigenvalue_nd_imag=(em, lams.imag * tscale, _a("1", "Im lambda times the time scale")),
        natural_period=(em, period, _a("s", "damped period 2 pi/|Im lambda| (inf: none)")),
        damping_ratio=(em, zeta, _a("1", "damping ratio -Re lambda/|lambda| (negative: "
                                         "growing)")),
        eigenvector_real=(esm, vecs.real, _a("1", "real part of unit eigenvector (SI)")),
        eigenvector_imag=(esm, vecs.imag, _a("1", "imaginary part of unit eigenvector")),
        mode_dof=(em, np.array(dofs, dtype=object).reshape(lams.shape),
                  _a("", "dominant degree of freedom of the mode")),
        stable=(eq, np.array([c == 0 for c in counts], dtype=bool), _a("", "all Re < 0")),
        unstable_count=(eq, np.array(counts, dtype=int), _a("1", "eigenvalues with Re > 0")),
        type=(eq, np.array(kinds, dtype=object), _a("", "classification")),
        unstable_behaviour=(eq, np.array(behaviours, dtype=object),
                            _a("", "fishtailing, galloping, divergence ...")),
    )
    ds = equilibrium_dataset(system, states, p, rejected, "stability", case_hash, extra,
                             jacobian="system")
    return ds.assign_coords(mode=np.arange(1, n + 1))


def _a(units: str, long_name: str) -> dict[str, str]:
    return {"units": units, "long_name": long_name}


def eigenvalues(ds: xr.Dataset, k: int, nondimensional: bool = True) -> np.ndarray:
    """Complex eigenvalues of equilibrium number ``k`` (1-based) from a stability dataset."""
    pre = "eigenvalue_nd" if nondimensional else "eigenvalue"
    sel = ds.sel(equilibrium=k)
    return sel[f"{pre}_real"].values + 1j * sel[f"{pre}_imag"].values
