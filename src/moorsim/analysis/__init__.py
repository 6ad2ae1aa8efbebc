"""Analyses on any System: equilibria, stability, simulate, continuation, charts, loci,
sweeps; each returns a labelled xarray.Dataset."""
