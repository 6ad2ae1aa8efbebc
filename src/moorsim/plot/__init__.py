"""Plots of result datasets; the only package that imports matplotlib (lazily)."""

from .timeseries import plot_dataset

__all__ = ["plot_dataset"]
