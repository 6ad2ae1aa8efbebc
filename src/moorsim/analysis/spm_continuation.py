"""Continuation of SPM equilibria in one system parameter, as a labelled dataset."""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..errors import CaseError
from ..results.provenance import provenance
from ..system.spm import SPMSystem
from .continuation import Branch, Problem, continue_branch
from .equilibria import find_equilibria


def spm_problem(system: SPMSystem, param: str) -> Problem:
    """``F(x, mu)``: the SPM residual with parameter ``param`` set to ``mu``."""
    if param not in system.param_names:
        raise CaseError(f"continuation parameter {param!r} is not a parameter of this case; "
                        f"allowed: {', '.join(system.param_names)}")
    mu0 = system.params()[param]
    return Problem(lambda x, mu: np.real(system.residual(x, {param: mu})), 6,
                   fx=lambda x, mu: system.jacobian(x, {param: mu}),
                   x_scale=system.state_scales(), mu_scale=max(abs(mu0), 1e-3))


def _on(branch: Branch, x: np.ndarray, scale: np.ndarray) -> bool:
    return any(np.max(np.abs(p.x - x) / scale) < 1e-6 for p in branch.points)


def continuation(system: SPMSystem, param: str, mu_range: tuple[float, float],
                 step: float = 0.01, max_points: int = 3000,
                 case_hash: str | None = None) -> xr.Dataset:
    """Branches of equilibria through every equilibrium of the case, continued both ways
    in ``param`` over ``mu_range``, with folds, branch points and Hopf points."""
    lo, hi = sorted(mu_range)
    mu0 = system.params()[param] if param in system.param_names else None
    prob = spm_problem(system, param)
    if not lo <= mu0 <= hi:
        raise CaseError(f"continuation range {lo:g}..{hi:g} of {param!r} must contain the "
                        f"case's value {mu0:g}")
    starts, _ = find_equilibria(system)
    scale = system.state_scales()
    branches: list[Branch] = []
    for x0 in starts:
        if any(_on(b, x0, scale) for b in branches):
            continue  # already traced from another start
        for direction in (1.0, -1.0):
            branches.append(continue_branch(prob, x0, mu0, (lo, hi), step=step,
                                            max_points=max_points, direction=direction))
    return _dataset(system, param, branches, case_hash, (lo, hi))


def _dataset(system, param, branches, case_hash, mu_range) -> xr.Dataset:
    rows = [(i, p) for i, b in enumerate(branches) for p in b.points]
    sp: list = []
    scale = system.state_scales()
    for i, b in enumerate(branches):  # a point reached from two sides is listed once
        for p in b.special:
            if not any(q.kind == p.kind and np.max(np.abs(q.x - p.x) / scale) < 1e-6
                       for _, q in sp):
                sp.append((i, p))
    big_l = system.length_m
    x = np.array([p.x for _, p in rows]).reshape(-1, 6)
    xs = np.array([p.x for _, p in sp]).reshape(-1, 6)
    ds = xr.Dataset(
        {
            "branch": ("point", np.array([i for i, _ in rows], int)),
            "mu": ("point", np.array([p.mu for _, p in rows]), {"long_name": param}),
            **{n: ("point", x[:, k]) for k, n in enumerate(system.state_names)},
            "x_L": ("point", x[:, 0] / big_l), "y_L": ("point", x[:, 1] / big_l),
            "unstable_count": ("point", np.array([p.unstable for _, p in rows], int)),
            "special_kind": ("special", np.array([p.kind for _, p in sp], dtype=object)),
            "special_mu": ("special", np.array([p.mu for _, p in sp], float)),
            "special_psi": ("special", xs[:, 2]),
            "special_branch": ("special", np.array([i for i, _ in sp], int)),
            "branch_stopped": ("branch", np.array([b.stopped for b in branches], dtype=object)),
        })
    ds.attrs.update(provenance("continuation", system.case.name, case_hash, parameter=param,
                               range=list(mu_range)))
    ds.attrs.update(parameter=param, length_m=big_l)
    return ds
