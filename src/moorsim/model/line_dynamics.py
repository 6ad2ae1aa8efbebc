"""Frozen settings of dynamic mooring lines: a vessel case's catenary and jetty lines
run in MoorDyn (the lumped-mass model of Hall & Goupee 2015, its own Python package),
coupled to the vessel at every outer time step (:mod:`moorsim.system.moordyn_lines`).
"""

from __future__ import annotations

from dataclasses import dataclass

ENGINES = ("quasi-static", "moordyn")


@dataclass(frozen=True)
class LineDynamics:
    """MoorDyn settings: ``segments`` per catenary segment and ``jetty_segments`` per
    jetty-line element (wire, tail) [-]; ``time_step_s`` MoorDyn's internal step dtM
    [s]; ``damping_ratio`` the lines' internal axial damping as a fraction of critical
    per segment [-]; the jetty lines' ``jetty_mass_kgpm`` [kg/m] and
    ``jetty_diameter_m`` [m] of one branch (moorsim's jetty lines are massless; MoorDyn
    needs a mass); ``ic_time_s``: the longest dynamic relaxation of MoorDyn's initial
    condition [s]."""

    segments: int = 20
    jetty_segments: int = 4
    time_step_s: float = 1.0e-3
    damping_ratio: float = 0.8
    jetty_mass_kgpm: float = 5.0
    jetty_diameter_m: float = 0.05
    ic_time_s: float = 120.0
