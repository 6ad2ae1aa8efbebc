"""Linear stability of equilibria: eigenvalues, eigenvectors, periods, classification.

The Jacobian of the state equations at an equilibrium is the paper's ``B^-1 A`` (eq. 47,
Appendix B) in other state coordinates; eigenvalues do not depend on that choice.
Eigenvalues are given in 1/s and nondimensional, in units of Uc/L (time scale L/Uc).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..results.provenance import provenance
from ..system.spm import SPMSystem
from .equilibria import equilibria as find_all

DOF_NAMES = ("surge", "sway", "yaw")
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


def mode_dof(vec: np.ndarray, length: float) -> str:
    """Dominant degree of freedom of an eigenvector: positions as x/L, y/L, psi."""
    mag = np.abs(vec[:3]) / np.array([length, length, 1.0])
    return DOF_NAMES[int(np.argmax(mag))]


def mode_behaviour(lam: complex, dof: str) -> str:
    """Plain name of an unstable mode: fishtailing (oscillatory yaw), galloping (oscillatory
    sway), surge oscillation, or a divergence in its dominant DOF."""
    if lam.imag != 0.0:
        return {"yaw": "fishtailing", "sway": "galloping", "surge": "surge oscillation"}[dof]
    return f"{dof} divergence"


def stability(system: SPMSystem, p=None, eq: xr.Dataset | None = None,
              case_hash: str | None = None) -> xr.Dataset:
    """Equilibria plus eigen-analysis at each: the equilibria dataset extended by
    eigenvalues (1/s and nondimensional), eigenvectors, natural periods, damping ratios,
    mode DOF and behaviour, the classification and the unstable count."""
    ds = find_all(system, p, case_hash) if eq is None else eq.copy()
    n_eq, n = ds.sizes["equilibrium"], len(system.state_names)
    tscale = float(ds.attrs["time_scale_s"])
    lams = np.zeros((n_eq, n), complex)
    vecs = np.zeros((n_eq, n, n), complex)
    kinds, counts, dofs, behaviours = [], [], [], []
    states = np.stack([ds[s].values for s in system.state_names], axis=-1)
    for k in range(n_eq):
        x = states[k]
        lam, vec = _sorted_eig(system.jacobian(x, p))
        lams[k], vecs[k] = lam, vec
        kind, count = classify(lam)
        kinds.append(kind)
        counts.append(count)
        dofs.append([mode_dof(vec[:, j], system.length_m) for j in range(n)])
        behaviours.append(", ".join(sorted({mode_behaviour(lam[j], dofs[-1][j])
                                            for j in range(n) if lam[j].real > 0})) or "none")
    new: dict[str, xr.DataArray] = {}
    _put(new, "eigenvalue_real", ("equilibrium", "mode"), lams.real, "1/s",
         "real part of eigenvalue (growth rate)")
    _put(new, "eigenvalue_imag", ("equilibrium", "mode"), lams.imag, "rad/s",
         "imaginary part of eigenvalue (angular frequency)")
    _put(new, "eigenvalue_nd_real", ("equilibrium", "mode"), lams.real * tscale, "1",
         "real part of eigenvalue in units of Uc/L")
    _put(new, "eigenvalue_nd_imag", ("equilibrium", "mode"), lams.imag * tscale, "1",
         "imaginary part of eigenvalue in units of Uc/L")
    with np.errstate(divide="ignore"):
        period = np.where(np.abs(lams.imag) > 0, 2 * np.pi / np.abs(lams.imag), np.inf)
    _put(new, "natural_period", ("equilibrium", "mode"), period, "s",
         "damped natural period 2 pi/|Im lambda| (inf: not oscillatory)")
    _put(new, "damping_ratio", ("equilibrium", "mode"), -lams.real / np.abs(lams), "1",
         "damping ratio -Re lambda/|lambda| (negative: growing)")
    _put(new, "eigenvector_real", ("equilibrium", "state", "mode"), vecs.real, "1",
         "real part of unit eigenvector (SI state units)")
    _put(new, "eigenvector_imag", ("equilibrium", "state", "mode"), vecs.imag, "1",
         "imaginary part of unit eigenvector")
    eqd = ("equilibrium",)
    new["mode_dof"] = xr.DataArray(np.array(dofs, dtype=object).reshape(n_eq, n),
                                   dims=("equilibrium", "mode"))
    new["stable"] = xr.DataArray(np.array([c == 0 for c in counts], dtype=bool), dims=eqd)
    new["unstable_count"] = xr.DataArray(np.array(counts, dtype=int), dims=eqd)
    new["type"] = xr.DataArray(np.array(kinds, dtype=object), dims=eqd)
    new["unstable_behaviour"] = xr.DataArray(np.array(behaviours, dtype=object), dims=eqd)
    ds = ds.assign_coords(mode=np.arange(1, n + 1), state=list(system.state_names))
    ds = ds.assign(new)
    ds.attrs.update(provenance("stability", system.case.name, case_hash,
                               jacobian="complex-step"))
    return ds


def _put(out: dict, name: str, dims, values, units: str, long_name: str) -> None:
    out[name] = xr.DataArray(values, dims=dims, attrs={"units": units, "long_name": long_name})


def eigenvalues(ds: xr.Dataset, k: int, nondimensional: bool = True) -> np.ndarray:
    """Complex eigenvalues of equilibrium number ``k`` (1-based) from a stability dataset."""
    pre = "eigenvalue_nd" if nondimensional else "eigenvalue"
    sel = ds.sel(equilibrium=k)
    return sel[f"{pre}_real"].values + 1j * sel[f"{pre}_imag"].values
