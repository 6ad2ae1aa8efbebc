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
from rich.progress import BarColumn, Progress, SpinnerColumn, TextColumn, TimeElapsedColumn
from rich.table import Table

from . import api
from .errors import MoorsimError
from .io import casefile
from .io.results import read_dataset, write_dataset
from .results.records import equilibrium_records

app = typer.Typer(add_completion=False, no_args_is_help=True, pretty_exceptions_enable=False,
                  help="moorsim: statics, stability and dynamics of moored vessels.")
out = Console(width=None if sys.stdout.isatty() else 200)
err = Console(stderr=True)

CaseArg = Annotated[str, typer.Argument(help="bundled case name (see 'moorsim cases'), "
                                             "path to a YAML case file, or (mooring "
                                             "commands) a MoorDyn input file")]
SetOpt = Annotated[list[str] | None, typer.Option(
    "--set", help="override a case field: dotted.key=value (repeatable)")]


def _fmt(x: float, digits: int = 4) -> str:
    return f"{x:.{digits}f}"


@app.command()
def cases(show: Annotated[str | None, typer.Option(help="print this case as YAML")] = None,
          fields: Annotated[bool, typer.Option(help="document every case-file field")] = False,
          kind: Annotated[str, typer.Option(
              help="--fields of: spm, mooring, turret or hydro")] = "spm"
          ) -> None:
    """List the bundled cases, print one, or document the case-file fields."""
    if show:
        out.print(casefile.case_text(show), markup=False, highlight=False, end="")
        return
    if fields:
        table = Table(title="case-file fields (SI; _deg, _kn only where the key says)")
        for col in ("key", "type", "meaning [unit]"):
            table.add_column(escape(col))
        for row in casefile.field_docs(_schema_of(kind)):
            table.add_row(*(escape(cell) for cell in row))
        out.print(table)
        return
    table = Table(title="bundled cases")
    table.add_column("name")
    table.add_column("description")
    for name, desc in casefile.bundled_cases().items():
        table.add_row(name, desc)
    out.print(table)


def _schema_of(kind: str):
    """The case-file schema of a case kind."""
    if kind == "spm":
        return None
    if kind == "mooring":
        from .io.mooring_schema import MooringCaseSpec

        return MooringCaseSpec
    if kind == "turret":
        from .io.turret_schema import TurretCaseSpec

        return TurretCaseSpec
    if kind == "hydro":
        from .io.hydro_schema import HydroCaseSpec

        return HydroCaseSpec
    raise MoorsimError(f"--kind {kind!r} is not a case kind; allowed: spm, mooring, turret, "
                       "hydro")


def _equilibria_table(ds, title: str, with_stability: bool) -> Table:
    table = Table(title=title)
    for col in ("#", "x/L", "y/L", "psi [rad]", "l/L", "T'", "T [kN]", "line [deg]"):
        table.add_column(escape(col), justify="right")
    if with_stability:
        table.add_column("type")
        table.add_column("unstable", justify="right")
        table.add_column("eigenvalues (Uc/L)")
    for rec in equilibrium_records(ds):
        row = [str(rec["index"]), _fmt(rec["x_L"]), _fmt(rec["y_L"]), _fmt(rec["psi_rad"]),
               _fmt(rec["line_length_L"]), f"{rec['tension_nd']:.5f}",
               f"{rec['tension_N'] / 1e3:.1f}", f"{np.degrees(rec['line_angle_rad']):.2f}"]
        if with_stability:
            lam = ", ".join(f"{a:.4f}{b:+.4f}i" if b else f"{a:.4f}"
                            for a, b in rec["eigenvalues_nd"] if b >= 0)
            row += [rec["type"], str(rec["unstable_count"]), lam]
        table.add_row(*row)
    return table


@app.command()
def equilibria(case: CaseArg, set_: SetOpt = None,
               format: Annotated[str, typer.Option(help="table or json")] = "table",
               output: Annotated[Path | None, typer.Option("-o", "--output",
                                                           help="write NetCDF")] = None) -> None:
    """Every equilibrium of the case, found without guesses."""
    from .analysis.equilibria import equilibria as run

    loaded = api.load(case, set_)
    ds = run(loaded.system, case_hash=loaded.case_hash)
    _emit(ds, loaded.case.name, format, output, with_stability=False)


@app.command()
def stability(case: CaseArg, set_: SetOpt = None,
              format: Annotated[str, typer.Option(help="table or json")] = "table",
              output: Annotated[Path | None, typer.Option("-o", "--output",
                                                          help="write NetCDF")] = None) -> None:
    """Equilibria with eigenvalues, natural periods, damping and classification (turret
    cases: A, B and B' with the region I-V of the point)."""
    from .analysis.stability import stability as run

    if casefile.case_kind(case) == "turret":
        _turret_stability(case, set_, format, output)
        return
    loaded = api.load(case, set_)
    ds = run(loaded.system, case_hash=loaded.case_hash)
    _emit(ds, loaded.case.name, format, output, with_stability=True)


def _turret_stability(case: str, set_, format: str, output: Path | None) -> None:
    from .analysis.turret_stability import turret_stability

    if format not in ("table", "json"):
        raise MoorsimError(f"--format {format!r} is not allowed; use table or json")
    loaded = api.load_turret(case, set_)
    ds = turret_stability(loaded.system, loaded.case_hash)
    if output is not None:
        write_dataset(ds, output)
    if format == "json":
        doc = {"case": loaded.case.name, "region": ds.attrs["region"], "equilibria": [
            {"name": str(n), "state": ds.state.values[i].tolist(),
             "unstable_count": int(ds.unstable_count.values[i]),
             "eigenvalues": [[float(a), float(b)] for a, b in zip(
                 ds.eigenvalue_real.values[i], ds.eigenvalue_imag.values[i], strict=True)]}
            for i, n in enumerate(ds.equilibrium.values)]}
        sys.stdout.write(json.dumps(doc, indent=2) + "\n")
        return
    table = Table(title=f"{loaded.case.name}: equilibria (region {ds.attrs['region']})")
    for col in ("", "x [m]", "y [m]", "psi [deg]", "unstable", "least stable [1/s]",
                "period [s]"):
        table.add_column(escape(col), justify="right")
    for i, name in enumerate(ds.equilibrium.values):
        x = ds.state.values[i]
        re, im = ds.eigenvalue_real.values[i, 0], ds.eigenvalue_imag.values[i, 0]
        table.add_row(str(name), f"{x[0]:.2f}", f"{x[1]:.2f}", f"{np.degrees(x[2]):.3f}",
                      str(int(ds.unstable_count.values[i])), f"{re:.3e}{im:+.3e}i",
                      f"{ds.damped_period.values[i, 0]:.1f}")
    out.print(table)


def _emit(ds, name: str, format: str, output: Path | None, with_stability: bool) -> None:
    if format not in ("table", "json"):
        raise MoorsimError(f"--format {format!r} is not allowed; use table or json")
    if output is not None:
        write_dataset(ds, output)
    if format == "json":
        doc = {"case": name, "length_m": ds.attrs["length_m"],
               "current_speed_mps": ds.attrs["current_speed_mps"],
               "time_scale_s": ds.attrs["time_scale_s"],
               "equilibria": equilibrium_records(ds)}
        sys.stdout.write(json.dumps(doc, indent=2) + "\n")
        return
    out.print(_equilibria_table(ds, f"{name}: equilibria", with_stability))
    if with_stability:
        out.print(_modes_table(ds))


def _modes_table(ds) -> Table:
    table = Table(title="modes: eigenvalue, damped period, damping ratio, dominant DOF")
    for col in ("#", "mode", "lambda L/Uc", "lambda [1/s]", "period [s]", "zeta", "DOF"):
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
def simulate(case: CaseArg, set_: SetOpt = None,
             t_end: Annotated[float | None, typer.Option(help="end time [s]")] = None,
             t_end_nd: Annotated[float | None, typer.Option(
                 help="end time in units of L/Uc")] = None,
             initial: Annotated[str | None, typer.Option(
                 help="initial condition, e.g. 'x_m=-88.5,y_m=0,psi_deg=5' or "
                      "'from_equilibrium=1,dpsi_deg=3'")] = None,
             output: Annotated[Path | None, typer.Option("-o", "--output",
                                                         help="write NetCDF")] = None,
             plot: Annotated[bool, typer.Option(help="also write PNG plots")] = False,
             drag: Annotated[bool, typer.Option(help="mooring cases: quasi-static line "
                                                     "drag on")] = False) -> None:
    """Time simulation with error control, events and a verdict on the long-run behaviour
    (a mooring case: free motions from an offset equilibrium, line drag with --drag)."""
    from .analysis.simulate import simulate as run

    if api.is_moordyn(case) or casefile.case_kind(case) == "mooring":
        _simulate_mooring(case, set_, t_end, initial, output, drag)
        return
    loaded = api.load(case, set_)
    init = api.parse_initial(initial) if initial else None
    if t_end_nd is not None:
        t_end = t_end_nd * loaded.system.length_m / loaded.case.current.speed_mps
    path = output or api.default_output(loaded.case.name, "simulation")
    ckpt = path.with_name(path.name + ".checkpoint.npz")
    ds = _with_progress(lambda cb: run(loaded.system, t_end_s=t_end, initial=init,
                                       progress=cb, checkpoint=ckpt,
                                       case_hash=loaded.case_hash), loaded.case.name)
    write_dataset(ds, path)
    out.print(f"[bold]{loaded.case.name}[/]: {ds.attrs['verdict_message']}")
    out.print(f"wrote {path}")
    if plot:
        from .plot import plot_dataset

        for png in plot_dataset(ds, path):
            out.print(f"wrote {png}")


def _simulate_mooring(case, set_, t_end, initial, output, drag) -> None:
    from .analysis.moored import simulate_mooring

    mooring, digest = api.load_mooring(case, set_)
    offsets = {}
    for item in filter(None, (s.strip() for s in (initial or "").split(","))):
        key, _, value = item.partition("=")
        if key not in ("dx_m", "dy_m", "dpsi_deg"):
            raise MoorsimError(f"--initial {item!r}: a mooring case takes dx_m, dy_m, dpsi_deg "
                               "(offsets from the static equilibrium)")
        offsets[key] = float(value)
    ds = simulate_mooring(mooring, t_end or 1800.0, offsets, drag, digest)
    path = output or api.default_output(mooring.name, "simulation")
    write_dataset(ds, path)
    out.print(f"[bold]{mooring.name}[/]: simulated {float(ds.time[-1]):.0f} s "
              f"(drag {'on' if drag else 'off'}); wrote {path}")


@contextmanager
def _spinner(label: str):
    """A transient spinner with elapsed time on stderr while a job runs."""
    with Progress(SpinnerColumn(), TextColumn("{task.description}"), TimeElapsedColumn(),
                  console=err, transient=True) as bar:
        bar.add_task(label, total=None)
        yield


def _with_progress(job, label: str):
    with Progress(TextColumn("{task.description}"), BarColumn(),
                  TextColumn("{task.percentage:>5.1f}%"), TimeElapsedColumn(),
                  console=err, transient=True) as bar:
        task = bar.add_task(f"simulating {label}", total=1.0)
        return job(lambda frac: bar.update(task, completed=frac))


def _statics(case: str, set_: list[str] | None):
    from .analysis.statics import statics as run

    mooring, digest = api.load_mooring(case, set_)
    return run(mooring.system, mooring.load, mooring.name, digest), mooring


@app.command()
def lines(case: CaseArg, set_: SetOpt = None) -> None:
    """Each line at the static equilibrium: fairlead tension, angle, touchdown length and
    utilisation against its breaking strength."""
    ds, mooring = _statics(case, set_)
    table = Table(title=f"{mooring.name}: lines at equilibrium")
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


def _statics6(case: str, set_: list[str] | None) -> None:
    from .lines.statics6 import solve_statics6

    mooring, _ = api.load_mooring(case, set_)
    hs = mooring.spec.hydrostatics if mooring.spec is not None else None
    if hs is None:
        raise MoorsimError(f"case {case!r}: 6-DOF statics needs a 'hydrostatics' block "
                           "(c33_Npm, c44_Nmprad, c55_Nmprad)")
    c = np.zeros((6, 6))
    c[2, 2], c[3, 3], c[4, 4] = hs.c33_Npm, hs.c44_Nmprad, hs.c55_Nmprad
    c[2, 4] = c[4, 2] = hs.c35_Nprad
    fx, fy, mz = mooring.load
    res = solve_statics6(mooring.system, c, np.array([fx, fy, 0.0, 0.0, 0.0, mz]))
    out.print(f"[bold]{mooring.name}[/]: 6-DOF equilibrium ({res.iterations} Newton steps)")
    for n, v, unit in zip(("x", "y", "z", "roll", "pitch", "yaw"), res.q,
                          ("m", "m", "m", "deg", "deg", "deg"), strict=True):
        out.print(f"  {n:6s} = {np.degrees(v) if unit == 'deg' else v:14.6f} {unit}")
    table = Table(title="stiffness K = -dF/dq (mooring and hydrostatics)")
    names = ("x", "y", "z", "roll", "pitch", "yaw")
    table.add_column("")
    for n in names:
        table.add_column(n, justify="right")
    for i, n in enumerate(names):
        table.add_row(n, *(f"{v:.3e}" for v in res.stiffness[i]))
    out.print(table)


@app.command()
def statics(case: CaseArg, set_: SetOpt = None,
            output: Annotated[Path | None, typer.Option("-o", "--output",
                                                        help="write NetCDF")] = None,
            dof: Annotated[int, typer.Option(help="3 (horizontal) or 6 (with the case's "
                                                  "hydrostatics)")] = 3) -> None:
    """Static equilibrium of a moored vessel under its steady load, and the stiffness."""
    if dof not in (3, 6):
        raise MoorsimError(f"--dof {dof} is not allowed; use 3 or 6")
    if dof == 6:
        _statics6(case, set_)
        return
    ds, mooring = _statics(case, set_)
    q = ds.position.values
    names = [str(d) for d in ds.dof.values]
    out.print(f"[bold]{mooring.name}[/]: equilibrium under load "
              f"({mooring.load[0]:.4g} N, {mooring.load[1]:.4g} N, {mooring.load[2]:.4g} N m)")
    units = {"x": "m", "y": "m", "psi": "deg", "theta": "deg"}
    for n, v in zip(names, q, strict=True):
        val = np.degrees(v) if units[n] == "deg" else v
        out.print(f"  {n:6s} = {val:14.6f} {units[n]}")
    table = Table(title="stiffness K = -d(Fx, Fy, Mz[, Mt])/d(x, y, psi[, theta])")
    table.add_column("")
    for n in names:
        table.add_column(n, justify="right")
    for i, n in enumerate(names):
        table.add_row(n, *(f"{float(v):.4e}" for v in ds.stiffness.values[i]))
    out.print(table)
    if output is not None:
        write_dataset(ds, output)
        out.print(f"wrote {output}")


@app.command()
def export(case: CaseArg, output: Annotated[Path, typer.Option(
               "-o", "--output", help="MoorDyn input file to write")],
           set_: SetOpt = None) -> None:
    """Write a mooring case (or a MoorDyn file read back) as a MoorDyn v2 input file."""
    from .io.moordyn import write_moordyn

    mooring, _ = api.load_mooring(case, set_)
    write_moordyn(mooring.system, output, title=mooring.name)
    out.print(f"wrote {output}")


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
    from .analysis.spm_continuation import case_continuation
    from .plot import plot_dataset

    try:
        name, lo_text, hi_text = param.rsplit(":", 2)
        lo, hi = float(lo_text), float(hi_text)
    except ValueError:
        raise MoorsimError(f"--param {param!r}: expected name:start:stop, e.g. "
                           "working_length:40:80") from None
    with _spinner(f"continuing {case} in {name}"):
        ds = case_continuation(case, name, (lo, hi), set_, step)
    case_name = str(ds.attrs["case"])
    table = Table(title=f"{case_name}: bifurcations in {name}")
    for col in ("kind", name, "psi [rad]", "branch"):
        table.add_column(col)
    for k, mu, psi, b in zip(ds.special_kind.values, ds.special_mu.values,
                             ds.special_psi.values, ds.special_branch.values, strict=True):
        table.add_row(str(k), f"{mu:.8g}", f"{psi:.6f}", str(int(b)))
    out.print(table)
    for b, why in enumerate(ds.branch_stopped.values):
        out.print(f"branch {b}: {why}")
    path = output or api.default_output(case_name, f"continuation_{name}")
    write_dataset(ds, path)
    for png in plot_dataset(ds, path):
        out.print(f"wrote {png}")
    out.print(f"wrote {path}")
    if cycles:
        _cycles(case, name, (lo, hi), ds, set_, max_orbits, path)


def _cycles(case, name, mu_range, ds, set_, max_orbits, path: Path) -> None:
    """Limit-cycle branches from the Hopf points of a continuation, written and plotted."""
    from .analysis.spm_continuation import case_cycles
    from .plot import plot_dataset

    with _spinner(f"continuing limit cycles in {name}"):
        branches = case_cycles(case, name, mu_range, ds, set_, max_orbits)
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
    """A two-parameter chart: a grid classification (turret cases: regions I-V; SPM
    cases: numbers of equilibria and of stable ones) with the fold, pitchfork and Hopf
    loci traced through it by two-parameter continuation."""
    from .analysis.sweep import parse_range
    from .plot import plot_dataset

    if len(param) != 2:
        raise MoorsimError(f"chart: give exactly two --param dotted.key=start:stop:n "
                           f"(got {len(param)})")
    (ka, va), (kb, vb) = (parse_range(p) for p in param)
    if len(va) < 2 or len(vb) < 2:
        raise MoorsimError("chart: each --param grid needs n >= 2 points")
    kind = casefile.case_kind(case)
    path = output or api.default_output(Path(case).stem, "chart")
    if kind == "turret":
        from .analysis.regions import case_region_grid

        with Progress(TextColumn("{task.description}"), BarColumn(), TextColumn(
                "{task.completed}/{task.total}"), TimeElapsedColumn(), console=err,
                transient=True) as bar:
            task = bar.add_task(f"classifying {case}", total=va.size * vb.size)
            ds = case_region_grid(case, (ka, kb), va, vb, set_,
                                  lambda done, total: bar.update(task, completed=done))
        found = sorted({str(r) for r in ds.region.values.ravel()})
        summary = f"regions found: {', '.join(found)}"
    elif kind == "spm":
        from .analysis.sweep import sweep as run

        ds = run(case, {ka: va, kb: vb}, path, "stability", base_overrides=set_)
        ds.attrs["analysis"] = "chart-spm"
        counts = sorted({int(v) for v in np.nan_to_num(ds.n_equilibria.values, nan=-1).ravel()})
        summary = f"numbers of equilibria found: {counts}"
    else:
        raise MoorsimError(f"chart: case {case!r} is a {kind} case; charts need a turret "
                           "or an SPM case")
    if loci:
        from .analysis.bifurcation_loci import add_loci, case_loci

        box = ((float(va[0]), float(va[-1])), (float(vb[0]), float(vb[-1])))
        with _spinner("tracing bifurcation loci"):
            found_loci = case_loci(case, (ka, kb), box, set_)
        ds = add_loci(ds, found_loci, (ka, kb))
        summary += f"; {len(found_loci)} bifurcation loci traced"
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
    """Sweep case fields over a grid, every point an analysis; filled point by point on
    disk (a rerun resumes), locally or on a Dask cluster."""
    from .analysis.sweep import parse_range
    from .analysis.sweep import sweep as run

    params = dict(parse_range(p) for p in param)
    path = output or api.default_output(Path(case).stem, "sweep")
    with Progress(TextColumn("{task.description}"), BarColumn(), TextColumn(
            "{task.completed}/{task.total}"), TimeElapsedColumn(), console=err,
            transient=True) as bar:
        task = bar.add_task(f"sweeping {case}", total=None)
        ds = run(case, params, path, analysis, scheduler,
                 lambda done, total: bar.update(task, completed=done, total=total), set_)
    failed = int((ds.status.values != "ok").sum())
    out.print(f"[bold]{case}[/]: {ds.status.size} points, {failed} failed; wrote {path}")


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
              help="imported data: last time of K(t) [s] (cases: retardation.t_max_s)")] = None
          ) -> None:
    """A frequency-domain hydrodynamic database: radiation, diffraction and hydrostatics
    (Capytaine, or imported), retardation functions, infinite-frequency added mass, its
    consistency check and state-space radiation; NetCDF and plots of A, B, |F| and K."""
    from .hydro.database import write_database
    from .hydro.pipeline import derive, from_source
    from .plot import plot_dataset

    if Path(source).suffix in (".yaml", ".yml") or casefile_kind_safe(source) == "hydro":
        from .hydro.case import run_case

        with Progress(TextColumn("{task.description}"), BarColumn(), TextColumn(
                "{task.completed}/{task.total}"), TimeElapsedColumn(), console=err,
                transient=True) as bar:
            task = bar.add_task(f"panel method: {source}", total=None)
            ds, name = run_case(source, set_, cache,
                                lambda done, total: bar.update(task, completed=done,
                                                               total=total))
    else:
        if set_:
            raise MoorsimError("--set applies to hydro cases, not to imported files")
        with _spinner(f"reading {source}"):
            ds = derive(from_source(source), t_max or 60.0)
        name = Path(source).stem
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


def casefile_kind_safe(source: str) -> str:
    """The case kind of a bundled name or YAML path; '' for anything else."""
    try:
        return casefile.case_kind(source)
    except MoorsimError:
        return ""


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


def main() -> None:
    """Console entry point: user errors print one line and exit 2."""
    logging.basicConfig(level=logging.WARNING, format="warning: %(message)s")
    try:
        app()
    except MoorsimError as e:
        sys.stderr.write(f"error: {' '.join(str(e).split())}\n")
        sys.exit(2)


if __name__ == "__main__":  # pragma: no cover
    main()
