"""Continuation of the equilibria of any system in one parameter, as a labelled dataset:
a parameter of the system (fast: ``working_length``, ``current_speed``, ``turret_x`` ...)
or any numeric case field (``depth_m``, ``turret.x_L``, ``legs.pretension.percent_mbl``
...), reached through ``system.with_params`` (the case rebuilt, cached, where the field is
not a parameter)."""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..errors import CaseError
from ..results.provenance import provenance
from .continuation import Branch, Problem, continue_branch, switch_branch
from .equilibria import find_equilibria


def parameter_problem(system, param: str, span: float = 0.0) -> tuple[Problem, float]:
    """``F(x, mu)``: the system's residual with ``param`` (a parameter or a case field)
    set to ``mu``; and the system's own value of it. The parameter's scale (which sets
    the arclength steps) is its value, or a tenth of the range ``span`` where that is
    larger (a start at zero, such as calm water, Hs = 0)."""
    if param in system.param_names:
        def member_p(mu):
            return system, {param: mu}
    else:
        if getattr(system, "rebuilder", None) is None:
            raise CaseError(f"continuation parameter {param!r} is not a parameter of this "
                            f"case; allowed: {', '.join(system.param_names)} or a case field")
        system.rebuilder.check(param)

        def member_p(mu):
            return system.with_params({param: mu}), None
    mu0 = system.field_value(param)

    def f(x, mu):
        s, p = member_p(mu)
        return np.real(s.residual(x, p))

    def fx(x, mu):
        s, p = member_p(mu)
        return s.jacobian(x, p)

    return Problem(f, len(system.state_names), fx=fx, x_scale=system.state_scales(),
                   mu_scale=max(abs(mu0), 0.1 * abs(span), 1e-3)), mu0


def _on(branch: Branch, x: np.ndarray, scale: np.ndarray) -> bool:
    return any(np.max(np.abs(p.x - x) / scale) < 1e-6 for p in branch.points)


def continuation(system, param: str, mu_range: tuple[float, float], step: float = 0.01,
                 max_points: int = 3000, case_hash: str | None = None,
                 start_inside: bool = False) -> xr.Dataset:
    """Branches of equilibria through every equilibrium of the system, continued both
    ways in ``param`` over ``mu_range``, with folds, branch points and Hopf points; the
    start is the system's value of ``param`` or, when the range does not contain it
    and ``start_inside``, the middle of the range. A branch that cannot go on stops with
    its reason in ``branch_stopped``; its points are kept."""
    lo, hi = sorted(mu_range)
    prob, mu0 = parameter_problem(system, param, hi - lo)
    if not lo <= mu0 <= hi:
        if not start_inside:
            raise CaseError(f"continuation range {lo:g}..{hi:g} of {param!r} must contain "
                            f"the case's value {mu0:g}")
        mu0 = 0.5 * (lo + hi)
    start, p0 = ((system, {param: mu0}) if param in system.param_names
                 else (system.with_params({param: mu0}), None))
    scale = system.state_scales()
    branches: list[Branch] = []
    for x0 in find_equilibria(start, p0)[0]:
        if any(_on(b, x0, scale) for b in branches):
            continue  # already traced from another start
        for direction in (1.0, -1.0):
            branches.append(continue_branch(prob, x0, mu0, (lo, hi), step=step,
                                            max_points=max_points, direction=direction))
    _switch_at_branch_points(prob, branches, (lo, hi), step, max_points, scale)
    return _dataset(system, param, branches, case_hash, (lo, hi))


def _direction(prob: Problem, branch: Branch, sp) -> np.ndarray:
    """Scaled direction of ``branch`` at its special point ``sp``: the chord between the
    two branch points nearest to it in the parameter."""
    mus = np.array([q.mu for q in branch.points])
    i, j = np.argsort(np.abs(mus - sp.mu))[:2]
    ya, yb = (np.concatenate([branch.points[k].x / prob.x_scale,
                              [branch.points[k].mu / prob.mu_scale]]) for k in (i, j))
    return yb - ya


def _switch_at_branch_points(prob, branches, mu_range, step, max_points, scale) -> None:
    """Follow the branches that leave each branch point (B and B' at a pitchfork of A),
    unless they were traced already; appended to ``branches``."""
    for b in list(branches):
        for sp in b.special:
            if sp.kind != "branch point":
                continue
            for new in switch_branch(prob, sp, mu_range, step, _direction(prob, b, sp),
                                     max_points=max_points):
                if len(new.points) > 1 and not any(_on(o, new.points[1].x, scale)
                                                   for o in branches):
                    branches.append(new)


def _dataset(system, param, branches, case_hash, mu_range) -> xr.Dataset:
    rows = [(i, p) for i, b in enumerate(branches) for p in b.points]
    sp: list = []
    scale = system.state_scales()
    names = system.state_names
    for i, b in enumerate(branches):  # a point reached from two sides is listed once
        for p in b.special:
            if not any(q.kind == p.kind and np.max(np.abs(q.x - p.x) / scale) < 1e-6
                       for _, q in sp):
                sp.append((i, p))
    big_l = system.length_m
    x = np.array([p.x for _, p in rows]).reshape(-1, len(names))
    xs = np.array([p.x for _, p in sp]).reshape(-1, len(names))
    ds = xr.Dataset(
        {
            "branch": ("point", np.array([i for i, _ in rows], int)),
            "mu": ("point", np.array([p.mu for _, p in rows]), {"long_name": param}),
            **{n: ("point", x[:, k]) for k, n in enumerate(names)},
            "x_L": ("point", x[:, 0] / big_l), "y_L": ("point", x[:, 1] / big_l),
            "unstable_count": ("point", np.array([p.unstable for _, p in rows], int)),
            "special_kind": ("special", np.array([p.kind for _, p in sp], dtype=object)),
            "special_mu": ("special", np.array([p.mu for _, p in sp], float)),
            "special_psi": ("special", xs[:, 2]),
            "special_state": (("special", "state"), xs),
            "special_branch": ("special", np.array([i for i, _ in sp], int)),
            "branch_stopped": ("branch", np.array([b.stopped for b in branches], dtype=object)),
        }, coords={"state": list(names)})
    ds.attrs.update(provenance("continuation", system.name, case_hash, parameter=param,
                               range=list(mu_range)))
    ds.attrs.update(parameter=param, length_m=big_l)
    return ds


def cycles(system, param: str, mu_range: tuple[float, float], ds: xr.Dataset,
           max_orbits: int = 60, case_hash: str | None = None) -> list[xr.Dataset]:
    """Limit cycles from every Hopf point of a continuation dataset ``ds`` of the system,
    continued in ``param`` over ``mu_range``: one dataset per Hopf point."""
    from .cycles import continue_cycles, cycles_dataset, orbit_from_hopf

    if param in system.param_names:
        def member(mu):
            return system, {param: mu}
    else:
        def member(mu):
            return system.with_params({param: mu}), None

    def rhs_mu(t, y, mu):
        s, p = member(mu)
        return np.real(s.rhs(t, y, p))

    def jac_mu(y, mu):
        s, p = member(mu)
        return s.jacobian(y, p)

    out = []
    scales = system.state_scales()
    for kind, mu, x in zip(ds.special_kind.values, ds.special_mu.values,
                           ds.special_state.values, strict=True):
        if kind != "hopf":
            continue
        start = orbit_from_hopf(rhs_mu, jac_mu, np.asarray(x, float), float(mu), scales)
        branch = continue_cycles(rhs_mu, jac_mu, start, mu_range, max_orbits=max_orbits)
        out.append(cycles_dataset(branch, param, system.state_names, system.name, case_hash))
    return out
