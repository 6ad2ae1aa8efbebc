"""Command-line interface: thin parsing around the library; errors as one line, exit 2."""

from __future__ import annotations

import json
import logging
import sys
from contextlib import contextmanager
from pathlib import Path
from typing import Annotated

import numpy as np
import typer
from rich.console import Console
from rich.markup import escape
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from . import api
from .errors import MoorsimError
from .io import casefile, registry
from .io.results import read_dataset, write_dataset
from .io.schema import degree_values, grid_values
from .results.records import equilibrium_records

try:  # typer >= 0.20 carries its own copy of click
    from typer._click import exceptions as click_errors
except ImportError:  # pragma: no cover - older typer on click
    from click import exceptions as click_errors

app = typer.Typer(add_completion=False, no_args_is_help=True, pretty_exceptions_enable=False,
                  help="moorsim: statics, stability and dynamics of moored vessels.")
out = Console(width=None if sys.stdout.isatty() else 200)
err = Console(stderr=True)

CaseArg = Annotated[str, typer.Argument(help="bundled case name (see 'moorsim cases'), "
                                             "path to a YAML case file, or (mooring "
                                             "commands) a MoorDyn input file")]
SetOpt = Annotated[list[str] | None, typer.Option(
    "--set", help="override a case field: dotted.key=value (repeatable)")]


@contextmanager
def _progress(label: str, counted: bool = False):
    """The one progress display (stderr, transient): a bar of counts or of fractions, or
    a spinner; yields ``update(done, total=None)``."""
    columns = ([TextColumn("{task.description}"), BarColumn(),
                TextColumn("{task.completed}/{task.total}" if counted
                           else "{task.percentage:>5.1f}%"), TimeElapsedColumn()])
    with Progress(*columns, console=err, transient=True) as bar:
        task = bar.add_task(label, total=None if counted else 1.0)

        def update(done: float, total: float | None = None, label: str | None = None
                   ) -> None:
            bar.update(task, completed=done, **({"total": total} if total else {}),
                       **({"description": escape(label)} if label else {}))
        yield update


def _with_progress(job, label: str):
    with _progress(f"simulating {label}") as update:
        return job(update)


@app.command()
def cases(show: Annotated[str | None, typer.Option(help="print this case as YAML")] = None,
          fields: Annotated[bool, typer.Option(help="document every case-file field")] = False,
          kind: Annotated[str, typer.Option(
              help="--fields of: spm, mooring, turret, vessel or hydro")] = "spm"
          ) -> None:
    """List the bundled cases, print one, or document the case-file fields."""
    if show:
        out.print(casefile.case_text(show), markup=False, highlight=False, end="")
        return
    if fields:
        table = Table(title="case-file fields (SI; _deg, _kn only where the key says)")
        for col in ("key", "type", "meaning [unit]"):
            table.add_column(escape(col))
        for row in casefile.field_docs(registry.schema_of(kind)):
            table.add_row(*(escape(cell) for cell in row))
        out.print(table)
        return
    table = Table(title="bundled cases")
    table.add_column("name")
    table.add_column("description")
    for name, desc in casefile.bundled_cases().items():
        table.add_row(name, desc)
    out.print(table)


def _columns(ds) -> list[tuple[str, str]]:
    """Table columns of an equilibria dataset: positions and the main outputs, as
    (variable, record key)."""
    from .results.records import _key

    wanted = ["x_L", "y_L", "psi", "theta", "line_length_L", "tension_nd", "tension",
              "utilisation"]
    return [(c, _key(c, ds[c].attrs.get("units", ""))) for c in wanted if c in ds]


def _equilibria_table(ds, title: str, with_stability: bool) -> Table:
    table = Table(title=title)
    cols = _columns(ds)
    for col in ("#", "", *(f"{c} [{ds[c].attrs.get('units', '')}]" for c, _ in cols)):
        table.add_column(escape(col), justify="right")
    if with_stability:
        for col in ("type", "unstable", "eigenvalues (nondimensional)"):
            table.add_column(col, justify="right" if col == "unstable" else "left")
    for rec in equilibrium_records(ds):
        row = [str(rec["index"]), rec["label"], *(f"{rec[k]:.6g}" for _, k in cols)]
        if with_stability:
            lam = ", ".join(f"{a:.4f}{b:+.4f}i" if b else f"{a:.4f}"
                            for a, b in rec["eigenvalues_nd"] if b >= 0)
            row += [rec["type"], str(rec["unstable_count"]), lam]
        table.add_row(*row)
    return table


def _emit(ds, name: str, format: str, output: Path | None, with_stability: bool) -> None:
    if format not in ("table", "json"):
        raise MoorsimError(f"--format {format!r} is not allowed; use table or json")
    if output is not None:
        write_dataset(ds, output)
    if format == "json":
        doc = {"case": name, **{k: ds.attrs[k] for k in ("length_m", "time_scale_s",
                                                         "current_speed_mps", "region")
                                if k in ds.attrs},
               "equilibria": equilibrium_records(ds)}
        sys.stdout.write(json.dumps(doc, indent=2) + "\n")
        return
    region = f" (region {ds.attrs['region']})" if ds.attrs.get("region") else ""
    out.print(_equilibria_table(ds, f"{name}: equilibria{region}", with_stability))
    if with_stability:
        out.print(_modes_table(ds))


def _modes_table(ds) -> Table:
    table = Table(title="modes: eigenvalue, damped period, damping ratio, dominant DOF")
    for col in ("#", "mode", "lambda (nd)", "lambda [1/s]", "period [s]", "zeta", "DOF"):
        table.add_column(escape(col), justify="right")
    for rec in equilibrium_records(ds):
        for j, ((a, b), (c, d)) in enumerate(zip(rec["eigenvalues_nd"],
                                                 rec["eigenvalues_per_s"], strict=True)):
            if b < 0:
                continue  # the conjugate of the row above
            period = rec["natural_periods_s"][j]
            table.add_row(str(rec["index"]), str(j + 1), f"{a:.4f}{b:+.4f}i",
                          f"{c:.3e}{d:+.3e}i", "-" if period is None else f"{period:.1f}",
                          f"{rec['damping_ratios'][j]:+.3f}", rec["mode_dofs"][j])
    return table


@app.command()
def equilibria(case: CaseArg, set_: SetOpt = None,
               format: Annotated[str, typer.Option(help="table or json")] = "table",
               output: Annotated[Path | None, typer.Option("-o", "--output",
                                                           help="write NetCDF")] = None) -> None:
    """Every equilibrium of the case (the SPM: all of them, found without guesses)."""
    from .analysis.equilibria import equilibria as run

    loaded = api.load(case, set_)
    ds = run(loaded.system, case_hash=loaded.case_hash)
    _emit(ds, loaded.system.name, format, output, with_stability=False)


@app.command()
def stability(case: CaseArg, set_: SetOpt = None,
              format: Annotated[str, typer.Option(help="table or json")] = "table",
              output: Annotated[Path | None, typer.Option("-o", "--output",
                                                          help="write NetCDF")] = None) -> None:
    """Equilibria with eigenvalues, natural periods, damping and classification (and the
    region I-V of a turret in current)."""
    from .analysis.stability import stability as run

    loaded = api.load(case, set_)
    ds = run(loaded.system, case_hash=loaded.case_hash)
    _emit(ds, loaded.system.name, format, output, with_stability=True)


def _with_drag(system, drag: bool):
    if not drag:
        return system
    if not hasattr(system, "with_line_drag"):
        raise MoorsimError("--drag applies to cases with catenary lines")
    return system.with_line_drag()


@app.command()
def simulate(case: CaseArg, set_: SetOpt = None,
             t_end: Annotated[float | None, typer.Option(help="end time [s]")] = None,
             t_end_nd: Annotated[float | None, typer.Option(
                 help="end time in units of the time scale (L/Uc with a current)")] = None,
             initial: Annotated[str | None, typer.Option(
                 help="initial condition, e.g. 'x_m=-88.5,y_m=0,psi_deg=5' or "
                      "'from_equilibrium=1,dpsi_deg=3' or 'dx_m=5'")] = None,
             output: Annotated[Path | None, typer.Option("-o", "--output",
                                                         help="write NetCDF")] = None,
             plot: Annotated[bool, typer.Option(help="also write PNG plots")] = False,
             drag: Annotated[bool, typer.Option(help="quasi-static line drag on (cases "
                                                     "with catenary lines)")] = False,
             method: Annotated[str | None, typer.Option(
                 help="integrator: DOP853, Radau, LSODA or RK45 (default: the "
                      "system's)")] = None) -> None:
    """Time simulation with error control, events and a verdict on the long-run
    behaviour, from an equilibrium (offset by --initial) or an absolute state."""
    from .analysis.simulate import simulate as run

    loaded = api.load(case, set_)
    system = _with_drag(loaded.system, drag)
    init = api.parse_initial(initial) if initial else None
    if t_end_nd is not None:
        t_end = t_end_nd * system.time_scale()
    path = output or api.default_output(system.name, "simulation")
    ckpt = path.with_name(path.name + ".checkpoint.npz") if system.resumable() else None
    ds = _with_progress(lambda cb: run(system, t_end_s=t_end, initial=init, progress=cb,
                                       checkpoint=ckpt, case_hash=loaded.case_hash,
                                       method=method), system.name)
    write_dataset(ds, path)
    out.print(f"[bold]{system.name}[/]{' (line drag on)' if drag else ''}: "
              f"{ds.attrs['verdict_message']}")
    for rec in json.loads(ds.attrs.get("failures", "[]")):
        out.print(f"{rec['component']} broke at t = {rec['time_s']:.6g} s: "
                  f"{escape(rec['reason'])}")
    out.print(f"wrote {path}")
    if plot:
        from .plot import plot_dataset

        for png in plot_dataset(ds, path):
            out.print(f"wrote {png}")


def _mooring(case: str, set_: list[str] | None):
    """A loaded case with catenary lines (its model has a ``mooring``)."""
    loaded = api.load(case, set_)
    if getattr(loaded.case, "mooring", None) is None:
        raise MoorsimError(_no_lines(case))
    return loaded


def _no_lines(case: str) -> str:
    return (f"case {case!r} has no catenary lines; this command needs a mooring or turret "
            "case (or a MoorDyn file)")


@app.command()
def lines(case: CaseArg, set_: SetOpt = None) -> None:
    """Each line at the static equilibrium: fairlead tension, angle, touchdown length and
    utilisation against its breaking strength."""
    from .analysis.statics import static_equilibrium

    loaded = _mooring(case, set_)
    ds = static_equilibrium(loaded.system, loaded.case_hash)
    table = Table(title=f"{loaded.case.name}: lines at equilibrium")
    for col in ("line", "T fairlead [kN]", "H [kN]", "V [kN]", "angle [deg]",
                "on seabed [m]", "T anchor [kN]", "MBL [kN]", "utilisation"):
        table.add_column(escape(col), justify="right" if col != "line" else "left")
    for i, name in enumerate(ds.line.values):
        u = float(ds.utilisation[i])
        table.add_row(str(name), f"{float(ds.fairlead_tension[i]) / 1e3:.1f}",
                      f"{float(ds.horizontal_tension[i]) / 1e3:.1f}",
                      f"{float(ds.vertical_tension[i]) / 1e3:.1f}",
                      f"{float(ds.fairlead_angle[i]):.2f}",
                      f"{float(ds.touchdown_length[i]):.1f}",
                      f"{float(ds.anchor_tension[i]) / 1e3:.1f}",
                      f"{float(ds.mbl[i]) / 1e3:.0f}",
                      f"{u:.3f}" + (" BREAKS" if u > 1 else ""))
    out.print(table)


def _stiffness_table(title: str, names, k) -> Table:
    table = Table(title=title)
    table.add_column("")
    for n in names:
        table.add_column(n, justify="right")
    for i, n in enumerate(names):
        table.add_row(n, *(f"{float(v):.4e}" for v in k[i]))
    return table


# a static equilibrium's analysis -> its header and the title of its stiffness table
STATICS = {"statics": ("equilibrium under load ({0:.4g} N, {1:.4g} N, {2:.4g} N m)",
                       "stiffness K = -d(Fx, Fy, Mz[, Mt])/d(x, y, psi[, theta])"),
           "statics6": ("6-DOF equilibrium ({iterations} Newton steps)",
                        "stiffness K = -dF/dq (mooring and hydrostatics)"),
           "equilibria": ("6-DOF equilibrium under the mean loads",
                          "stiffness K = -dF/dq (lines, springs and hydrostatics)")}
ANGLES = ("psi", "theta", "roll", "pitch", "yaw")


@app.command()
def statics(case: CaseArg, set_: SetOpt = None,
            output: Annotated[Path | None, typer.Option("-o", "--output",
                                                        help="write NetCDF")] = None,
            dof: Annotated[int, typer.Option(help="3 (horizontal) or 6 (with the case's "
                                                  "hydrostatics)")] = 3) -> None:
    """Static equilibrium of a moored vessel under its steady load, and the stiffness (a
    vessel case: the 6-DOF equilibrium of its System under every mean load)."""
    from .analysis.statics import static_equilibrium

    if dof not in (3, 6):
        raise MoorsimError(f"--dof {dof} is not allowed; use 3 or 6")
    loaded = api.load(case, set_)
    ds = static_equilibrium(loaded.system, loaded.case_hash, dof, stiffness=True)
    if ds is None:
        raise MoorsimError(_no_lines(case))
    header, title = STATICS[ds.attrs["analysis"]]
    out.print(f"[bold]{ds.attrs['case']}[/]: "
              + header.format(*ds.attrs.get("load_N", ()), iterations=ds.attrs.get("iterations")))
    names = [str(d) for d in ds.dof.values]
    for n, v in zip(names, ds.position.values, strict=True):
        deg = n in ANGLES
        out.print(f"  {n:6s} = {np.degrees(v) if deg else v:14.6f} {'deg' if deg else 'm'}")
    out.print(_stiffness_table(title, names, ds.stiffness.values))
    if output is not None:
        write_dataset(ds, output)
        out.print(f"wrote {output}")


@app.command()
def export(case: CaseArg, output: Annotated[Path, typer.Option(
               "-o", "--output", help="MoorDyn input file to write")],
           set_: SetOpt = None) -> None:
    """Write a mooring case (or a MoorDyn file read back) as a MoorDyn v2 input file."""
    from .io.moordyn import write_moordyn

    loaded = _mooring(case, set_)
    write_moordyn(loaded.case.mooring, output, title=loaded.case.name)
    out.print(f"wrote {output}")


def parse_range(spec: str) -> tuple[str, np.ndarray]:
    """``dotted.key=start:stop:n`` to the key and its values."""
    key, _, rng = spec.partition("=")
    try:
        values = grid_values(rng)
    except ValueError:
        values = None
    if values is None or not key:
        raise MoorsimError(f"--param {spec!r}: expected dotted.key=start:stop:n with "
                           "finite ends and 1 <= n <= 10000")
    return key.strip(), np.asarray(values)


def _param_range(param: str) -> tuple[str, float, float]:
    try:
        name, lo_text, hi_text = param.rsplit(":", 2)
        return name, float(lo_text), float(hi_text)
    except ValueError:
        raise MoorsimError(f"--param {param!r}: expected name:start:stop, e.g. "
                           "working_length:40:80") from None


@app.command(name="continue")
def continue_(case: CaseArg,
              param: Annotated[str, typer.Option(help="name:start:stop, e.g. "
                                                      "working_length:40:80 (SI units)")],
              set_: SetOpt = None,
              step: Annotated[float, typer.Option(help="initial arclength step "
                                                       "(scaled variables)")] = 0.01,
              cycles: Annotated[bool, typer.Option(
                  help="also continue the limit cycles born at each Hopf point")] = False,
              max_orbits: Annotated[int, typer.Option(
                  help="limit cycles: at most this many orbits per branch")] = 40,
              output: Annotated[Path | None, typer.Option("-o", "--output",
                                                          help="write NetCDF")] = None) -> None:
    """Continue every equilibrium in one parameter (a system parameter such as
    working_length or current_speed, or any numeric case field such as depth_m or
    turret.x_L): folds, branch points (with the branches leaving them) and Hopf points,
    stability along the branches, and the bifurcation diagram (NetCDF and PNG)."""
    from .analysis.branches import continuation
    from .plot import plot_dataset

    name, lo, hi = _param_range(param)
    loaded = api.load(case, set_)
    with _progress(f"continuing {case} in {name}"):
        ds = continuation(loaded.system, name, (lo, hi), step, case_hash=loaded.case_hash)
    table = Table(title=f"{loaded.system.name}: bifurcations in {name}")
    for col in ("kind", name, "psi [rad]", "branch"):
        table.add_column(col)
    for k, mu, psi, b in zip(ds.special_kind.values, ds.special_mu.values,
                             ds.special_psi.values, ds.special_branch.values, strict=True):
        table.add_row(str(k), f"{mu:.8g}", f"{psi:.6f}", str(int(b)))
    out.print(table)
    for b, why in enumerate(ds.branch_stopped.values):
        out.print(f"branch {b}: {why}")
    path = output or api.default_output(loaded.system.name, f"continuation_{name}")
    write_dataset(ds, path)
    for png in plot_dataset(ds, path):
        out.print(f"wrote {png}")
    out.print(f"wrote {path}")
    if cycles:
        _cycles(loaded, name, (lo, hi), ds, max_orbits, path)


def _cycles(loaded, name, mu_range, ds, max_orbits, path: Path) -> None:
    """Limit-cycle branches from the Hopf points of a continuation, written and plotted."""
    from .analysis.branches import cycles
    from .plot import plot_dataset

    with _progress(f"continuing limit cycles in {name}"):
        branches = cycles(loaded.system, name, mu_range, ds, max_orbits, loaded.case_hash)
    if not branches:
        out.print("no Hopf point: no limit cycles to continue")
    for k, cyc in enumerate(branches):
        cpath = path.with_name(f"{path.stem}_cycles{k}.nc")
        write_dataset(cyc, cpath)
        plot_dataset(cyc, cpath)
        stable = "stable" if bool(cyc.stable.values[-1]) else "unstable"
        out.print(f"cycles from the Hopf point at {name} = {cyc.attrs['hopf_mu']:.6g}: "
                  f"{cyc.sizes['orbit']} orbits, last at {float(cyc.mu[-1]):.6g} with period "
                  f"{float(cyc.period_s[-1]):.6g} s ({stable}); {cyc.attrs['stopped']}; "
                  f"wrote {cpath}")


@app.command()
def chart(case: CaseArg,
          param: Annotated[list[str], typer.Option(
              "--param", help="two dotted.key=start:stop:n grids, e.g. "
                              "turret.x_L=0.30:0.50:11 and depth_m=400:2000:9")],
          set_: SetOpt = None,
          loci: Annotated[bool, typer.Option(
              help="trace the bifurcation loci (exact boundaries) by continuation")] = True,
          output: Annotated[Path | None, typer.Option("-o", "--output",
                                                      help="write NetCDF")] = None) -> None:
    """A two-parameter chart: a grid classification (numbers of equilibria and of stable
    ones, and the regions I-V of a turret in current) with the fold, pitchfork and Hopf
    loci traced through it by two-parameter continuation."""
    from .analysis.chart import chart_grid
    from .plot import plot_dataset

    if len(param) != 2:
        raise MoorsimError(f"chart: give exactly two --param dotted.key=start:stop:n "
                           f"(got {len(param)})")
    (ka, va), (kb, vb) = (parse_range(p) for p in param)
    if len(va) < 2 or len(vb) < 2:
        raise MoorsimError("chart: each --param grid needs n >= 2 points")
    loaded = api.load(case, set_)
    path = output or api.default_output(Path(case).stem, "chart")
    with _progress(f"classifying {case}", counted=True) as update:
        ds = chart_grid(loaded.system, (ka, kb), va, vb, loaded.case_hash, update)
    regions = sorted({str(r) for r in ds.region.values.ravel()} - {""})
    counts = sorted({int(v) for v in np.nan_to_num(ds.n_equilibria.values, nan=-1).ravel()})
    summary = (f"regions found: {', '.join(regions)}" if regions
               else f"numbers of equilibria found: {counts}")
    if loci:
        from .analysis.bifurcation_loci import chart_with_loci

        with _progress("tracing bifurcation loci"):
            ds = chart_with_loci(ds, loaded.system)
        summary += f"; {ds.sizes['locus']} bifurcation loci traced"
    write_dataset(ds, path)
    for png in plot_dataset(ds, path):
        out.print(f"wrote {png}")
    out.print(f"{summary}; wrote {path}")


@app.command()
def sweep(case: CaseArg,
          param: Annotated[list[str], typer.Option(
              "--param", help="dotted.key=start:stop:n (repeatable): the grid")],
          set_: SetOpt = None,
          analysis: Annotated[str, typer.Option(help="stability or simulate")] = "stability",
          scheduler: Annotated[str | None, typer.Option(
              help="Dask scheduler address; default: run here")] = None,
          output: Annotated[Path | None, typer.Option("-o", "--output",
                                                      help="NetCDF result")] = None) -> None:
    """Sweep parameters or case fields over a grid, every point an analysis; filled point
    by point on disk (a rerun resumes), locally or on a Dask cluster."""
    from .analysis.sweep import sweep as run

    params = dict(parse_range(p) for p in param)
    loaded = api.load(case, set_)
    path = output or api.default_output(Path(case).stem, "sweep")
    with _progress(f"sweeping {case}", counted=True) as update:
        ds = run(loaded.system, params, path, analysis, scheduler, update,
                 case_hash=loaded.case_hash)
    write_dataset(ds, path)
    failed = int((ds.status.values != "ok").sum())
    out.print(f"[bold]{case}[/]: {ds.status.size} points, {failed} failed; wrote {path}")


@app.command()
def rao(case: CaseArg, set_: SetOpt = None,
        heading_deg: Annotated[float | None, typer.Option(
            help="wave direction relative to the vessel [deg] (default: the case's waves "
                 "at the equilibrium heading)")] = None,
        omega: Annotated[str, typer.Option(
            help="frequencies start:stop:n [rad/s]")] = "0.05:2.5:246",
        output: Annotated[Path | None, typer.Option("-o", "--output",
                                                    help="write NetCDF")] = None) -> None:
    """Linear frequency-domain response of a vessel in waves: RAOs of the six DOFs,
    and with the case's spectrum the response spectra and significant values."""
    from .analysis.frequency import response
    from .io.vessel_case import sea_at

    loaded = api.load(case, set_, kinds=("vessel",))
    w = parse_grid("--omega", omega)
    s, beta, sea = sea_at(loaded.spec, w, heading_deg)
    ds = response(loaded.system, w, s, beta)
    ds.attrs["case_hash"] = loaded.case_hash
    path = output or api.default_output(loaded.system.name, "rao")
    write_dataset(ds, path)
    _rao_table(ds, sea)
    out.print(f"wrote {path}")


def _rao_table(ds, sea: bool) -> None:
    table = Table(title=f"{ds.attrs['case']}: response per DOF")
    for col in ("DOF", "peak |RAO|", "at omega [rad/s]",
                *(("4 sigma", "Tz [s]") if sea else ())):
        table.add_column(escape(col), justify="right")
    for k, dof in enumerate(ds.dof.values):
        amp = ds.rao_amplitude.values[:, k]
        i = int(np.argmax(amp))
        row = [str(dof), f"{amp[i]:.4g}", f"{ds.omega.values[i]:.3f}"]
        if sea:
            row += [f"{ds.significant.values[k]:.4g}", f"{ds.zero_crossing_period.values[k]:.3g}"]
        table.add_row(*row)
    out.print(table)


@app.command()
def screen(case: CaseArg, set_: SetOpt = None,
           hs: Annotated[str, typer.Option(help="significant heights start:stop:n [m]")]
           = "1:12:23",
           tp: Annotated[str, typer.Option(help="peak periods start:stop:n [s]")]
           = "4:20:33",
           heading_deg: Annotated[str, typer.Option(
               help="wave directions relative to the vessel, comma separated [deg]")]
           = "0",
           gamma: Annotated[float | None, typer.Option(
               help="JONSWAP peak enhancement (default: DNV's rule per sea state)")] = None,
           output: Annotated[Path | None, typer.Option("-o", "--output",
                                                       help="write NetCDF")] = None) -> None:
    """Frequency-domain screening of a vessel in waves: the significant motions of every
    long-crested JONSWAP sea state of a grid (Hs x Tp x heading), and the worst per DOF
    (the ones to simulate)."""
    from .analysis.screening import screen as screen_states

    loaded = api.load(case, set_, kinds=("vessel",))
    grids = np.meshgrid(parse_grid("--hs", hs), parse_grid("--tp", tp),
                        np.radians(_degrees("--heading-deg", heading_deg)), indexing="ij")
    if gamma is not None and not (1.0 <= gamma <= 7.0):
        raise MoorsimError(f"--gamma {gamma!r}: allowed 1 to 7 (DNV-RP-C205)")
    ds = screen_states(loaded.system, *(g.ravel() for g in grids), gamma=gamma)
    ds.attrs["case_hash"] = loaded.case_hash
    path = output or api.default_output(loaded.system.name, "screen")
    write_dataset(ds, path)
    _screen_table(ds)
    out.print(f"{ds.sea_state.size} sea states; wrote {path}")


def _degrees(option: str, text: str) -> np.ndarray:
    """Comma-separated finite angles [deg]; one-line error otherwise."""
    try:
        return np.array(degree_values(text))
    except ValueError as e:
        raise MoorsimError(f"{option} {text!r}: {e}") from None


def _screen_table(ds) -> None:
    table = Table(title=f"{ds.attrs['case']}: worst sea state per DOF")
    for col in ("DOF", "4 sigma", "Hs [m]", "Tp [s]", "heading [deg]", "Tz [s]"):
        table.add_column(escape(col), justify="right")
    for k, dof in enumerate(ds.dof.values):
        i = int(np.nanargmax(ds.significant.values[:, k]))
        table.add_row(str(dof), f"{ds.significant.values[i, k]:.4g}",
                      f"{ds.hs.values[i]:.3g}", f"{ds.tp.values[i]:.3g}",
                      f"{np.degrees(ds.heading.values[i]):.0f}",
                      f"{ds.zero_crossing_period.values[i, k]:.3g}")
    out.print(table)


def parse_grid(option: str, text: str) -> np.ndarray:
    """``start:stop:n`` as an array; one-line error otherwise."""
    try:
        grid = np.asarray(grid_values(text))
    except ValueError:
        raise MoorsimError(f"{option} {text!r}: expected start:stop:n (finite, "
                           "1 <= n <= 10000)") from None
    if grid.min() <= 0:
        raise MoorsimError(f"{option} {text!r}: need positive values")
    return grid


@app.command()
def hydro(source: Annotated[str, typer.Argument(
              help="a hydro case (bundled name or .yaml), WAMIT output (prefix or .1 file) "
                   "or a Capytaine NetCDF")],
          set_: SetOpt = None,
          output: Annotated[Path | None, typer.Option("-o", "--output",
                                                      help="database NetCDF")] = None,
          cache: Annotated[Path | None, typer.Option(
              help="panel-method cache folder (default ~/.cache/moorsim/hydro)")] = None,
          t_max: Annotated[float | None, typer.Option(
              help="imported data: last time of K(t) [s] (cases: retardation.t_max_s)")] = None,
          rho: Annotated[float | None, typer.Option(
              help="WAMIT files: water density [kg/m^3] (default: the run's files, else "
                   "1025)")] = None,
          g: Annotated[float | None, typer.Option(
              help="WAMIT files: gravity [m/s^2] (default: the run's files, else "
                   "9.80665)")] = None,
          ulen: Annotated[float | None, typer.Option(
              help="WAMIT files: length scale ULEN [m] (default: the run's files, else "
                   "1)")] = None
          ) -> None:
    """A frequency-domain hydrodynamic database: radiation, diffraction and hydrostatics
    (Capytaine, or imported), retardation functions, infinite-frequency added mass, its
    consistency check and state-space radiation; NetCDF and plots of A, B, |F| and K."""
    from .hydro.database import write_database
    from .io.hydro_case import database_from
    from .plot import plot_dataset

    with _progress(f"hydrodynamic database: {source}", counted=True) as update:
        ds, name = database_from(source, set_, cache, t_max, update, rho=rho, g=g,
                                 ulen=ulen)
    path = output or api.default_output(name, "hydro")
    write_database(ds, path)
    for png in plot_dataset(ds, path):
        out.print(f"wrote {png}")
    d = np.diagonal
    energy = ""
    if "damping_check" in ds:
        passed = ds.damping_check.values.astype(bool)
        energy = f"energy check {int(passed.sum())}/{passed.size} frequencies pass; "
    out.print(f"{name}: {ds.sizes['omega']} frequencies, {ds.sizes['wave_direction']} "
              f"headings; {energy}A rebuilt from (A_inf, K) within "
              f"{100 * float(np.nanmax(d(ds.consistency_added_mass.values))):.2f} %, B within "
              f"{100 * float(np.nanmax(d(ds.consistency_damping.values))):.2f} %; state-space "
              f"orders {d(ds.ss_order.values).tolist()}; wrote {path}")


@app.command()
def plot(result: Annotated[Path, typer.Argument(help="a moorsim NetCDF result file")],
         output: Annotated[Path | None, typer.Option(
             "-o", "--output", help="PNG path prefix (default: next to the result)")] = None
         ) -> None:
    """Plot a result file: a simulation (time series, trajectory), a stability analysis
    (equilibria, eigenvalues) or a mooring statics (plan and elevation views)."""
    from .plot import plot_dataset

    ds = read_dataset(result)
    for png in plot_dataset(ds, output or result):
        out.print(f"wrote {png}")


@app.command()
def demo(out_dir: Annotated[Path, typer.Option("--out", help="output folder")] = Path("out")
         ) -> None:
    """The main job: stability of the six Bernitsas & Papoulias cases and the simulations
    that show the paper's behaviours, as NetCDF, PNG and a summary in OUT."""
    from .demo import run_demo

    run_demo(out_dir, out, _with_progress)


@app.command(name="run")
def run_(study: Annotated[str, typer.Argument(
             help="a study file (YAML) or a bundled study name (turret-fpso, jetty-tanker)")],
         out_dir: Annotated[Path | None, typer.Option(
             "--out", "-o", help="results folder (default out/<study>)")] = None,
         only: Annotated[list[str] | None, typer.Option(
             "--only", help="run only this analysis (repeatable)")] = None,
         report: Annotated[bool, typer.Option(help="write report.html at the end")] = True
         ) -> None:
    """Run a study: its analyses on one case into one results folder (index.nc and a
    NetCDF file per run); a rerun computes only what is missing; then the report."""
    from .study.runner import plan_study, run_study, study_file

    path = study_file(study)
    folder = out_dir or Path("out") / path.stem
    plan = plan_study(path, only)  # bad input stops here, before the progress display
    try:
        with _progress(f"study {path.stem}") as update:
            index = run_study(plan, folder, lambda f, label: update(f, label=label))
    except KeyboardInterrupt:
        raise MoorsimError(f"interrupted: the finished runs are kept in {folder}; run the "
                           "same command again to complete the study") from None
    table = Table(title=f"study {path.stem}: {index.sizes['run']} runs in {folder}")
    for col in ("run", "kind", "status", "time [s]", "message"):
        table.add_column(escape(col), justify="right" if col == "time [s]" else "left")
    for k, name in enumerate(index.run.values):
        table.add_row(escape(str(name)), str(index.kind.values[k]),
                      str(index.status.values[k]), f"{float(index.elapsed_s.values[k]):.1f}",
                      escape(str(index.message.values[k])[:120]))
    out.print(table)
    _standards_summary(index)
    if report:
        from .report import write_report

        out.print(f"wrote {write_report(folder)}")
    failed = [str(n) for n, s in zip(index.run.values, index.status.values, strict=True)
              if s not in ("ok", "reused", "pending")]
    if failed:
        err.print(f"{len(failed)} run(s) failed: {', '.join(failed)} (see {folder / 'index.nc'})")
        raise typer.Exit(1)


def _standards_summary(index) -> None:
    """One line on the study's standards checks: how many line checks fail, the first;
    and each run that could not be checked."""
    for n in json.loads(index.attrs.get("standards_unchecked", "[]")):
        err.print(escape(f"standards: {n}"))
    fails = json.loads(index.attrs.get("standards_failures", "[]"))
    if fails:
        out.print(escape(f"standards: {len(fails)} line check(s) fail, e.g. {fails[0]} "
                         "(the report lists every one)"))


@app.command(name="report")
def report_(results: Annotated[Path, typer.Argument(help="a study's results folder")],
            output: Annotated[Path | None, typer.Option(
                "-o", "--output", help="HTML file (default RESULTS/report.html)")] = None
            ) -> None:
    """Write the HTML report of a study's results folder: one self-contained file (plots
    included, no network needed), with a printable view."""
    from .report import write_report

    out.print(f"wrote {write_report(results, output)}")


NUMERICAL = (ArithmeticError, np.linalg.LinAlgError, RecursionError)


def _where(tb) -> str:
    """``module.function`` of the innermost moorsim frame of a traceback."""
    where = "moorsim"
    while tb is not None:
        module = tb.tb_frame.f_globals.get("__name__", "")
        if module.startswith("moorsim"):
            where = f"{module}.{tb.tb_frame.f_code.co_name}"
        tb = tb.tb_next
    return where


def _fail(message: str) -> None:
    """Print ``error: message`` on one line of stderr and exit 2."""
    sys.stderr.write(f"error: {' '.join(str(message).split())}\n")
    sys.exit(2)


def _usage_error(e) -> None:
    """A command-line usage error (unknown option, missing argument) as one line."""
    if isinstance(e, click_errors.NoArgsIsHelpError):
        e.show()  # bare 'moorsim': the help text
        sys.exit(e.exit_code)
    path = e.ctx.command_path if e.ctx is not None else "moorsim"
    _fail(f"{e.format_message()} (see '{path} --help')")


def main() -> None:
    """Console entry point: user errors print one line and exit 2; so do numerical
    failures an out-of-range input causes (naming where they happened)."""
    logging.basicConfig(level=logging.WARNING, format="warning: %(message)s")
    try:
        code = app(standalone_mode=False)
    except MoorsimError as e:
        _fail(str(e))
    except click_errors.UsageError as e:
        _usage_error(e)
    except click_errors.ClickException as e:
        _fail(e.format_message())
    except typer.Abort:
        _fail("aborted")
    except KeyboardInterrupt:
        _fail("interrupted (finished work is kept: a study or a sweep resumes when the "
              "command is run again)")
    except NUMERICAL as e:
        _fail(f"numerical failure in {_where(e.__traceback__)} ({type(e).__name__}: {e}): "
              "an input is out of the range the model can solve; check the case's values "
              "against 'moorsim cases --fields'")
    except ValueError as e:
        if "math domain error" not in str(e):
            raise
        _fail(f"numerical failure in {_where(e.__traceback__)} (math domain error): an "
              "input is out of range; check the case's values against 'moorsim cases "
              "--fields'")
    if isinstance(code, int) and code:
        sys.exit(code)


if __name__ == "__main__":  # pragma: no cover
    main()
