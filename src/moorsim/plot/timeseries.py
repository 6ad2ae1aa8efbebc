"""Figures of simulation and equilibrium datasets, written to PNG."""

from __future__ import annotations

from pathlib import Path

import xarray as xr

from ..errors import ResultFileError


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_simulation(ds: xr.Dataset, out: Path) -> list[Path]:
    """Offset y/L, distance x/L, drift angle psi and tension against nondimensional time,
    and the x-y trajectory with the equilibria (when stored), as the paper's Figs. 2-12."""
    plt = _pyplot()
    t = ds.time_nd.values
    title = f"{ds.attrs.get('case', '')}: {ds.attrs.get('verdict_message', '')}"
    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    series = [("y_L", "offset y/L"), ("x_L", "distance x/L"), ("psi", "drift angle psi [rad]"),
              ("tension_nd", "tension T/(rho/2 L^2 Uc^2)")]
    for ax, (name, label) in zip(axes, series, strict=True):
        ax.plot(t, ds[name].values, lw=0.8)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("dimensionless time t Uc/L")
    axes[0].set_title(title, fontsize=9)
    fig.tight_layout()
    first = out.with_name(out.stem + "_timeseries.png")
    fig.savefig(first, dpi=110)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(6, 5))
    ax.plot(ds.x_L.values, ds.y_L.values, lw=0.7)
    ax.plot(ds.x_L.values[:1], ds.y_L.values[:1], "go", label="start")
    ax.plot(ds.x_L.values[-1:], ds.y_L.values[-1:], "rs", label="end")
    ax.set_xlabel("distance x/L")
    ax.set_ylabel("offset y/L")
    ax.set_title(f"{ds.attrs.get('case', '')}: trajectory", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    second = out.with_name(out.stem + "_trajectory.png")
    fig.savefig(second, dpi=110)
    plt.close(fig)
    return [first, second]


def plot_dataset(ds: xr.Dataset, out: Path) -> list[Path]:
    """Plot a result dataset by its kind (``analysis`` attribute); returns the PNG paths."""
    kind = ds.attrs.get("analysis")
    if kind == "simulate":
        return plot_simulation(ds, Path(out))
    raise ResultFileError(f"cannot plot a dataset of analysis {kind!r}; "
                          "plottable: simulate")
