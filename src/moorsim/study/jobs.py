"""The analyses of a study, one function per kind: each calls the library's analysis of
a System (no physics here) and returns its dataset. ``check`` functions refuse bad input
before anything is computed."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import xarray as xr

from ..errors import CaseError
from ..io.study_schema import AnalysisSpec

#: progress of one run: ``update(fraction)`` with 0 <= fraction <= 1
Progress = Callable[[float], None]


def _counts(progress: Progress):
    return lambda done, total: progress(done / max(total, 1))


def check(system, spec: AnalysisSpec, removed: str | None = None) -> None:
    """:class:`CaseError` (one line, naming the analysis) for keys the system does not
    have or settings it refuses (``removed``: the line the condition removes)."""
    if removed == "hawser" and spec.kind != "simulate":
        # the SPM's equilibria are the roots of its heading scan, which holds the hawser
        raise CaseError(f"analysis {spec.name!r} ({spec.kind}): remove_line 'hawser': a "
                        "single point mooring without its hawser has no equilibrium; "
                        "allowed with kind simulate only (the vessel drifting off)")
    keys = list(spec.params or {}) + ([spec.param] if spec.param else [])
    for key in keys:
        try:
            system.field_value(key)
        except CaseError as err:
            raise CaseError(f"analysis {spec.name!r}: {err}") from None
    if spec.kind == "simulate" and spec.method is not None:
        from ..analysis.simulate import check_method

        check_method(spec.method)
    if spec.kind == "simulate" and spec.drag and not hasattr(system, "with_line_drag"):
        raise CaseError(f"analysis {spec.name!r}: drag applies to cases with catenary lines")


def statics(loaded, system, spec, work: Path, progress: Progress, removed: str | None
            ) -> xr.Dataset:
    """The static equilibrium of the system (its condition applied): its lines' under
    the steady load where it has a hull-less line statics (mooring and turret cases),
    else its equilibria (:func:`moorsim.analysis.statics.static_equilibrium`)."""
    from ..analysis.statics import static_equilibrium

    return static_equilibrium(system, loaded.case_hash)


def equilibria(loaded, system, spec, work, progress, removed) -> xr.Dataset:
    """Every equilibrium of the system."""
    from ..analysis.equilibria import equilibria as run

    return run(system, case_hash=loaded.case_hash)


def stability(loaded, system, spec, work, progress, removed) -> xr.Dataset:
    """Equilibria with eigenvalues, natural periods and damping."""
    from ..analysis.stability import stability as run

    return run(system, case_hash=loaded.case_hash)


def continuation(loaded, system, spec, work, progress, removed) -> xr.Dataset:
    """Branches of equilibria in one parameter with their bifurcations."""
    from ..analysis.branches import continuation as run

    lo, hi = spec.range
    return run(system, spec.param, (lo, hi), spec.step or 0.01, case_hash=loaded.case_hash)


def chart(loaded, system, spec, work, progress, removed) -> xr.Dataset:
    """The two-parameter classification grid, with the bifurcation loci traced."""
    from ..analysis.chart import chart_grid

    (ka, va), (kb, vb) = ((k, np.asarray(v, float)) for k, v in spec.params.items())
    if va.size < 2 or vb.size < 2:
        raise CaseError(f"analysis {spec.name!r} (chart): each grid needs >= 2 values")
    ds = chart_grid(system, (ka, kb), va, vb, loaded.case_hash,
                    lambda d, n: progress(0.7 * d / max(n, 1)))
    if spec.loci is False:
        return ds
    from ..analysis.bifurcation_loci import chart_with_loci

    return chart_with_loci(ds, system)


def sweep(loaded, system, spec, work, progress, removed) -> xr.Dataset:
    """The sweep over the grid (its own Zarr store in the work folder: resumable point
    by point)."""
    from ..analysis.sweep import sweep as run

    params = {k: np.asarray(v, float) for k, v in spec.params.items()}
    return run(system, params, work.with_name(work.name + ".nc"),
               spec.analysis or "stability", None, _counts(progress),
               case_hash=loaded.case_hash)


def simulate(loaded, system, spec, work, progress, removed) -> xr.Dataset:
    """A time simulation (checkpointed in the work folder where the system can resume)."""
    from ..analysis.simulate import simulate as run

    if spec.drag:
        system = system.with_line_drag()
    initial = None
    if spec.initial is not None:
        from ..io.casefile import initial_condition

        initial = initial_condition(spec.initial)
    ckpt = work.with_name(work.name + ".checkpoint.npz") if system.resumable() else None
    return run(system, t_end_s=spec.t_end_s, initial=initial, progress=progress,
               checkpoint=ckpt, case_hash=loaded.case_hash, method=spec.method)


JOBS = {"statics": statics, "equilibria": equilibria, "stability": stability,
        "continuation": continuation, "chart": chart, "sweep": sweep, "simulate": simulate}
