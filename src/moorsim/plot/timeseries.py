"""Figures of simulation and equilibrium datasets, written to PNG."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from ..errors import ResultFileError


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _finish(fig, out: Path, suffix: str) -> Path:
    """Lay out, save next to ``out`` as ``<stem><suffix>.png`` and close a figure."""
    import matplotlib.pyplot as plt

    fig.tight_layout()
    path = out.with_name(out.stem + suffix + ".png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _series(ds: xr.Dataset) -> list[tuple[str, str]]:
    """What a simulation plot shows: offset and distance over L, heading, tension."""
    rows = [("y_L", "offset y/L"), ("x_L", "distance x/L"), ("psi", "heading psi [rad]")]
    if "tension_nd" in ds:
        rows.append(("tension_nd", "tension T/(rho/2 L^2 Uc^2)"))
    elif "fairlead_tension" in ds:
        rows.append(("fairlead_tension", "fairlead tension [N]"))
    return [r for r in rows if r[0] in ds]


def plot_waves_run(ds: xr.Dataset, out: Path) -> list[Path]:
    """A vessel in waves: every moving DOF and the wave elevation against time, and
    their Welch spectra (where the run has statistics)."""
    plt = _pyplot()
    rows = [(n, f"{n} [{ds[n].attrs.get('units', '')}]") for n in
            ("x", "y", "z", "roll", "pitch", "psi", "wave_elevation")
            if n in ds and np.ptp(ds[n].values) > 0]
    fig, axes = plt.subplots(len(rows), 1, figsize=(9, 1.5 * len(rows) + 1.5), sharex=True,
                             squeeze=False)
    for ax, (name, label) in zip(axes[:, 0], rows, strict=True):
        ax.plot(ds.time.values, ds[name].values, lw=0.6)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("time [s]")
    axes[0, 0].set_title(f"{ds.attrs.get('case', '')}: {ds.attrs.get('verdict_message', '')}",
                         fontsize=9)
    paths = [_finish(fig, out, "_timeseries")]
    if "spectrum" in ds:
        fig, ax = plt.subplots(figsize=(8, 4.5))
        for name in ds.channel.values:
            spec = ds.spectrum.sel(channel=name).values
            if np.any(spec > 0):
                line, = ax.semilogy(ds.omega_welch.values, spec, lw=0.8, label=str(name))
            if "spectrum_linear" in ds and np.any(ds.spectrum_linear.sel(channel=name) > 0):
                lin = ds.spectrum_linear.sel(channel=name).values
                ax.semilogy(ds.omega_welch.values, np.where(lin > 0, lin, np.nan), ".",
                            ms=2.5, color=line.get_color(),
                            label=f"{name}, frequency domain (same components)")
        ax.set_xlabel("omega [rad/s]")
        ax.set_ylabel("S [unit^2 s/rad]")
        ax.set_xlim(0, min(4.0, float(ds.omega_welch.values.max())))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        ax.set_title(f"{ds.attrs.get('case', '')}: Welch spectra", fontsize=9)
        paths.append(_finish(fig, out, "_spectra"))
    return paths


def plot_rao(ds: xr.Dataset, out: Path) -> list[Path]:
    """|RAO| of the moving DOFs and, with a sea, the response spectra."""
    plt = _pyplot()
    moving = [k for k in range(ds.sizes["dof"]) if np.any(ds.rao_amplitude.values[:, k] > 0)]
    sea = bool(np.any(ds.wave_spectrum.values > 0))
    fig, axes = plt.subplots(2 if sea else 1, 1, figsize=(8, 7 if sea else 4), squeeze=False)
    for k in moving:
        axes[0, 0].plot(ds.omega.values, ds.rao_amplitude.values[:, k], label=str(
            ds.dof.values[k]))
        if sea:
            axes[1, 0].plot(ds.omega.values, ds.response_spectrum.values[:, k],
                            label=str(ds.dof.values[k]))
    axes[0, 0].set_ylabel("|RAO| [m/m, rad/m]")
    axes[0, 0].set_title(f"{ds.attrs.get('case', '')}: frequency-domain response", fontsize=9)
    if sea:
        axes[1, 0].set_ylabel("response spectrum")
    for ax in axes[:, 0]:
        ax.set_xlabel("omega [rad/s]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    return [_finish(fig, out, "_rao")]


def plot_simulation(ds: xr.Dataset, out: Path) -> list[Path]:
    """Offset y/L, distance x/L, heading psi and tension against nondimensional time
    (the SPM paper's Figs. 2-12; every line's tension for a catenary mooring), and the
    x-y trajectory with the equilibria (when stored); a vessel in waves: see
    :func:`plot_waves_run`."""
    if "z" in ds:
        return plot_waves_run(ds, out)
    plt = _pyplot()
    t = ds.time_nd.values
    title = f"{ds.attrs.get('case', '')}: {ds.attrs.get('verdict_message', '')}"
    series = _series(ds)
    fig, axes = plt.subplots(len(series), 1, figsize=(8, 9), sharex=True)
    for ax, (name, label) in zip(np.atleast_1d(axes), series, strict=True):
        values = ds[name].values
        for row in np.atleast_2d(values):
            ax.plot(t, row, lw=0.8)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    np.atleast_1d(axes)[-1].set_xlabel("dimensionless time t / time scale")
    np.atleast_1d(axes)[0].set_title(title, fontsize=9)
    first = _finish(fig, out, "_timeseries")
    fig, ax = plt.subplots(figsize=(6, 5))
    ax.plot(ds.x_L.values, ds.y_L.values, lw=0.7)
    ax.plot(ds.x_L.values[:1], ds.y_L.values[:1], "go", label="start")
    ax.plot(ds.x_L.values[-1:], ds.y_L.values[-1:], "rs", label="end")
    if "equilibrium_x_L" in ds:
        stable = ds.equilibrium_stable.values.astype(bool)
        ex, ey = ds.equilibrium_x_L.values, ds.equilibrium_y_L.values
        ax.plot(ex[stable], ey[stable], "k*", ms=10, label="stable equilibrium")
        ax.plot(ex[~stable], ey[~stable], "kx", ms=9, label="unstable equilibrium")
    ax.set_xlabel("distance x/L")
    ax.set_ylabel("offset y/L")
    ax.set_title(f"{ds.attrs.get('case', '')}: trajectory", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend()
    second = _finish(fig, out, "_trajectory")
    return [first, second]


def plot_stability(ds: xr.Dataset, out: Path) -> list[Path]:
    """Equilibria in the x-y plane (stable filled) and their eigenvalues (units Uc/L)."""
    plt = _pyplot()
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.5))
    has_eig = "eigenvalue_nd_real" in ds
    for k in ds.equilibrium.values:
        e = ds.sel(equilibrium=k)
        stable = bool(e.stable) if "stable" in ds else True
        ax1.plot(float(e.x_L), float(e.y_L), "o" if stable else "x", ms=9,
                 label=f"{k}: {str(e.type.values) if 'type' in ds else ''}")
        if has_eig:
            ax2.plot(e.eigenvalue_nd_real.values, e.eigenvalue_nd_imag.values, "o" if stable
                     else "x", label=f"equilibrium {k}")
    ax1.plot(0, 0, "k^", label="terminal")
    ax1.set_xlabel("x/L")
    ax1.set_ylabel("y/L")
    ax1.legend(fontsize=8)
    ax1.grid(alpha=0.3)
    ax2.axvline(0, color="k", lw=0.8)
    ax2.set_xlabel("Re lambda (Uc/L)")
    ax2.set_ylabel("Im lambda (Uc/L)")
    ax2.grid(alpha=0.3)
    if has_eig:
        ax2.legend(fontsize=8)
    fig.suptitle(f"{ds.attrs.get('case', '')}: equilibria and eigenvalues", fontsize=10)
    return [_finish(fig, out, "_equilibria")]


def plot_statics(ds: xr.Dataset, out: Path) -> list[Path]:
    """Plan and elevation views of a moored vessel's lines at equilibrium."""
    plt = _pyplot()
    fig, (plan, elev) = plt.subplots(1, 2, figsize=(12, 5))
    depth = float(ds.attrs.get("depth_m", 0.0))
    for i, name in enumerate(ds.line.values):
        pts = ds.shape.values[i]
        plan.plot(pts[:, 0], pts[:, 1], lw=1.2, label=str(name))
        radial = np.hypot(pts[:, 0] - pts[-1, 0], pts[:, 1] - pts[-1, 1])
        elev.plot(-radial, pts[:, 2], lw=1.2, label=str(name))
        plan.plot(*ds.anchor.values[i, :2], "kv")
    fair = ds.fairlead.values
    plan.plot(fair[:, 0], fair[:, 1], "r.", ms=8)
    plan.set_aspect("equal", adjustable="datalim")
    plan.set_xlabel("x [m]")
    plan.set_ylabel("y [m]")
    plan.set_title("plan view (anchors v, fairleads .)", fontsize=9)
    elev.axhline(-depth, color="saddlebrown", lw=1.5)
    elev.axhline(0.0, color="tab:blue", lw=0.8)
    elev.set_xlabel("horizontal distance from the fairlead [m]")
    elev.set_ylabel("z [m]")
    elev.set_title("elevation of each line in its own plane", fontsize=9)
    for ax in (plan, elev):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"{ds.attrs.get('case', '')}: static equilibrium", fontsize=10)
    return [_finish(fig, out, "_lines")]


def plot_continuation(ds: xr.Dataset, out: Path) -> list[Path]:
    """Bifurcation diagram: heading against the parameter, stable solid, unstable dashed,
    folds, branch points and Hopf points marked."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(8, 5))
    mu, psi, unst = ds.mu.values, ds.psi.values, ds.unstable_count.values
    for b in np.unique(ds.branch.values):
        sel = np.flatnonzero(ds.branch.values == b)
        for i, j in zip(sel[:-1], sel[1:], strict=True):
            stable = unst[i] == 0 and unst[j] == 0
            ax.plot(mu[[i, j]], psi[[i, j]], "-" if stable else "--",
                    color="tab:blue" if stable else "tab:red", lw=1.2)
    marks = {"fold": ("ks", "fold"), "branch point": ("k^", "branch point"),
             "hopf": ("mo", "Hopf")}
    for kind, (style, label) in marks.items():
        sel = ds.special_kind.values == kind
        if sel.any():
            ax.plot(ds.special_mu.values[sel], ds.special_psi.values[sel], style, ms=7,
                    label=label)
    ax.set_xlabel(str(ds.attrs.get("parameter", "parameter")))
    ax.set_ylabel("equilibrium heading psi [rad]")
    ax.set_title(f"{ds.attrs.get('case', '')}: stable solid, unstable dashed", fontsize=9)
    ax.grid(alpha=0.3)
    if ds.sizes.get("special", 0):
        ax.legend(fontsize=8)
    return [_finish(fig, out, "_diagram")]


def plot_cycles(ds: xr.Dataset, out: Path) -> list[Path]:
    """Limit-cycle branch: sway amplitude and period against the parameter, stable
    solid, unstable dashed, special points marked."""
    plt = _pyplot()
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    mu, stable = ds.mu.values, ds.stable.values
    amp = ds.amplitude.sel(state="y").values if "y" in ds.state.values else \
        ds.amplitude.values[:, 1]
    for i in range(len(mu) - 1):
        style = "-" if stable[i] and stable[i + 1] else "--"
        color = "tab:blue" if style == "-" else "tab:red"
        ax1.plot(mu[i:i + 2], amp[i:i + 2], style, color=color)
        ax2.plot(mu[i:i + 2], ds.period_s.values[i:i + 2], style, color=color)
    ax1.plot([ds.attrs.get("hopf_mu", np.nan)], [0.0], "mo", label="Hopf")
    for kind, smu in zip(ds.special_kind.values, ds.special_mu.values, strict=True):
        ax1.axvline(smu, color="0.5", lw=0.8, ls=":")
        ax1.text(smu, ax1.get_ylim()[1], str(kind), fontsize=7, rotation=90, va="top")
    ax1.set_ylabel("sway amplitude [m]")
    ax2.set_ylabel("period [s]")
    ax2.set_xlabel(str(ds.attrs.get("parameter", "parameter")))
    ax1.set_title(f"{ds.attrs.get('case', '')}: limit cycles from the Hopf point "
                  "(stable solid, unstable dashed)", fontsize=9)
    ax1.legend(fontsize=8)
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
    return [_finish(fig, out, "_cycles")]


def _draw_loci(ax, ds: xr.Dataset) -> None:
    """Bifurcation loci of a chart dataset (if traced): static solid, Hopf dashed."""
    if "locus_id" not in ds:
        return
    style = {"static": ("k", "-"), "pitchfork": ("k", "-"), "hopf": ("#b00020", "--")}
    shown = set()
    for i, kind in enumerate(ds.locus_kind.values):
        sel = ds.locus_id.values == i
        color, line = style.get(str(kind), ("0.3", ":"))
        label = None if kind in shown else f"{kind} locus"
        shown.add(kind)
        ax.plot(ds.locus_a.values[sel], ds.locus_b.values[sel], line, color=color, lw=1.6,
                label=label)
    if shown:
        ax.legend(fontsize=7, loc="best")


def plot_chart(ds: xr.Dataset, out: Path) -> list[Path]:
    """A chart: its regions where the system defines them, else the numbers of
    equilibria."""
    labels = np.asarray(ds.region.values) if "region" in ds else np.array([""])
    if any(str(x).rstrip("?") for x in labels.ravel()):
        return plot_regions(ds, out)
    return plot_spm_chart(ds, out)


def plot_regions(ds: xr.Dataset, out: Path) -> list[Path]:
    """Region chart over two case fields, each cell labelled by its dynamics, with the
    bifurcation loci where traced."""
    plt = _pyplot()
    from matplotlib.colors import ListedColormap

    names = ["I", "II", "III", "IV", "V"]
    labels = ds.region.values
    code = np.vectorize(lambda s: names.index(s.rstrip("?")) if s.rstrip("?") in names
                        else -1)(labels).astype(float)
    fig, ax = plt.subplots(figsize=(7, 5))
    colors = ListedColormap(["#cfe8cf", "#f7e3a1", "#f4b6b6", "#d0b3e0", "#a9c8ec"])
    ka, kb = ds.region.dims
    x, h = ds[ka].values, ds[kb].values
    ax.pcolormesh(x, h, code.T, cmap=colors, vmin=-0.5, vmax=4.5, shading="nearest")
    for i, xi in enumerate(x):
        for j, hj in enumerate(h):
            ax.text(xi, hj, labels[i, j], ha="center", va="center", fontsize=7)
    _draw_loci(ax, ds)
    ax.set_xlim(x.min(), x.max())
    ax.set_ylim(h.min(), h.max())
    ax.set_xlabel("turret position D_cc/L (from midship)" if ka == "turret_x_L" else ka)
    ax.set_ylabel("water depth h [m]" if kb == "depth" else kb)
    ax.set_title(f"{ds.attrs.get('case', '')}: regions I-V", fontsize=9)
    return [_finish(fig, out, "_chart")]


def plot_spm_chart(ds: xr.Dataset, out: Path) -> list[Path]:
    """Number of equilibria / stable equilibria over two case fields."""
    plt = _pyplot()
    a, b = list(ds.n_equilibria.dims)
    n = ds.n_equilibria.values
    fig, ax = plt.subplots(figsize=(7, 5))
    mesh = ax.pcolormesh(ds[a].values, ds[b].values, n.T, shading="nearest", cmap="viridis")
    for i, x in enumerate(ds[a].values):
        for j, y in enumerate(ds[b].values):
            if np.isfinite(n[i, j]):
                ax.text(x, y, f"{int(n[i, j])}/{int(ds.n_stable.values[i, j])}",
                        ha="center", va="center", fontsize=7, color="w")
    fig.colorbar(mesh, ax=ax, label="number of equilibria")
    _draw_loci(ax, ds)
    ax.set_xlim(ds[a].values.min(), ds[a].values.max())
    ax.set_ylim(ds[b].values.min(), ds[b].values.max())
    ax.set_xlabel(a)
    ax.set_ylabel(b)
    ax.set_title(f"{ds.attrs.get('case', '')}: equilibria / stable", fontsize=9)
    return [_finish(fig, out, "_chart")]


def plot_sweep(ds: xr.Dataset, out: Path) -> list[Path]:
    """A sweep over one key: every float field against it (failed points as gaps); over
    two keys: the numbers of equilibria and of stable ones as maps; more keys: refused."""
    import json

    settings = json.loads(ds.attrs.get("settings", "{}"))
    keys = list(ds.status.dims)
    if len(keys) > 2:
        raise ResultFileError(f"cannot plot a sweep over {len(keys)} keys; plottable: 1 or 2 "
                              "(select a slice in Python)")
    plt = _pyplot()
    if len(keys) == 1:
        shown = [v for v in ds.data_vars if ds[v].dtype.kind == "f"
                 and np.isfinite(ds[v].values).any()]
        fig, axes = plt.subplots(len(shown), 1, figsize=(7, 1.6 * len(shown) + 1),
                                 sharex=True, squeeze=False)
        for ax, name in zip(axes[:, 0], shown, strict=True):
            ax.plot(ds[keys[0]].values, ds[name].values, ".-", lw=1)
            ax.set_ylabel(name, fontsize=8)
        axes[-1, 0].set_xlabel(keys[0])
    else:
        fig, axes = plt.subplots(1, 2, figsize=(10, 4.5), squeeze=False)
        for ax, name in zip(axes[0], ("n_equilibria", "n_stable"), strict=True):
            mesh = ax.pcolormesh(ds[keys[0]].values, ds[keys[1]].values,
                                 ds[name].transpose(*keys).values.T, shading="nearest")
            fig.colorbar(mesh, ax=ax, label=name)
            ax.set_xlabel(keys[0])
            ax.set_ylabel(keys[1])
    fig.suptitle(f"{ds.attrs.get('case', '')}: sweep "
                 f"({settings.get('point_analysis', '')} at every point)", fontsize=9)
    return [_finish(fig, out, "_sweep")]


def plot_dataset(ds: xr.Dataset, out: Path) -> list[Path]:
    """Plot a result dataset by its analysis (``analysis`` attribute); the PNG paths."""
    kind = ds.attrs.get("analysis")
    plotters = {"simulate": plot_simulation, "stability": plot_stability,
                "equilibria": plot_stability, "statics": plot_statics,
                "continuation": plot_continuation, "chart": plot_chart,
                "regions": plot_regions, "cycle-continuation": plot_cycles,
                "sweep": plot_sweep, "rao": plot_rao}
    if kind == "hydro":
        from .hydro import plot_hydro

        return plot_hydro(ds, Path(out))
    if kind not in plotters:
        raise ResultFileError(f"cannot plot a dataset of analysis {kind!r}; plottable: "
                              f"{', '.join([*plotters, 'hydro'])}")
    return plotters[kind](ds, Path(out))
