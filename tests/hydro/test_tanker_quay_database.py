"""The van Oortmerssen tanker beside a quay: the time-domain products and their
consistency from the stored frequency-domain database of the bundled case
(src/moorsim/cases/data/vanoortmerssen-tanker-quay.nc, bundled: written by ``moorsim hydro
vanoortmerssen-tanker-quay``: 1560 panels + lid, 22.68 m depth, wall 16.5 m from the
ship's side, 90 frequencies 0.02-1.2 rad/s plus infinity; the solve takes ~20 min on 2
cores, so CI derives from the stored solution; the short-grid solve is in
test_vanoortmerssen_tanker.py)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from moorsim.hydro.database import read_database
from moorsim.hydro.pipeline import derive
from moorsim.hydro.retardation import rebuild

DATA = (Path(__file__).parents[2] / "src" / "moorsim" / "cases" / "data"
        / "vanoortmerssen-tanker-quay.nc")
MAT = ("influenced_dof", "radiating_dof")


@pytest.fixture(scope="module")
def quay():
    db = read_database(DATA)
    return derive(db, t_max=300.0, dt=0.2)


def test_every_frequency_passes_the_energy_check(quay):
    assert quay.damping_check.values.all()
    assert quay.attrs["retardation_frequencies_dropped"] == 0
    b = np.einsum("wii->wi", quay.radiation_damping.values)
    assert np.all(b[np.isfinite(quay.omega.values)] >= 0.0)


def test_consistency_meets_van_oortmerssens_two_percent_above_kh_015(quay):
    # A and B rebuilt from (A_inf, K(t <= 300 s)) against the panel values, max over
    # omega / max |.|, diagonal, surge..yaw. Measured over the whole grid: A 7.9 / 1.4 /
    # 14.8 / 0.7 / 4.9 / 1.7 %, B 0.6 / 0.8 / 0.9 / 1.1 / 0.3 / 0.3 %; the A misses are at
    # 0.02 rad/s (kh 0.03), where the Prony Green function's added masses scatter
    # (moorsim.hydro.panel). From 0.1 rad/s up: A within 1.5 %. With K cut at 120 s the
    # B figure was 5.9 % (the gap resonances ring for minutes); the uniform 0.02 rad/s grid
    # (no refinement through 0.2-0.4 rad/s) gave 9.4 % with K to 120 s, 3.8 % to 300 s.
    d = np.diagonal
    assert np.all(d(quay.consistency_damping.values) < 0.015)
    assert np.all(d(quay.consistency_added_mass.values) < 0.16)
    fin = np.isfinite(quay.omega.values)
    w = quay.omega.values[fin]
    a = quay.added_mass.transpose("omega", *MAT).values[fin]
    k = quay.retardation.transpose("time", *MAT).values
    a_re, _ = rebuild(w, quay.added_mass_inf.transpose(*MAT).values, quay.time.values, k)
    above = w >= 0.1 - 1e-9
    err = np.abs(np.einsum("wii->wi", a_re - a)) / np.abs(np.einsum("wii->wi", a)).max(axis=0)
    print("A error from 0.1 rad/s:", np.round(err[above].max(axis=0), 4).tolist())
    assert np.all(err[above].max(axis=0) < 0.02)


def test_ogilvie_matches_the_direct_infinite_frequency_solve(quay):
    # measured Ogilvie / direct, surge..yaw: 1.031 / 1.071 / 1.052 / 1.004 / 0.994 / 1.064
    ratio = np.diag(quay.added_mass_inf_ogilvie.values) / np.diag(quay.added_mass_inf.values)
    assert np.all(np.abs(ratio - 1.0) < 0.08)


def test_the_wall_couples_the_modes_and_the_state_space_is_stable_and_passive(quay):
    # the wall breaks port-starboard symmetry: sway-heave, surge-yaw... are coupled
    a = quay.added_mass.sel(omega=0.1)
    scale = np.sqrt(abs(float(a.sel(influenced_dof="Sway", radiating_dof="Sway"))
                        * float(a.sel(influenced_dof="Heave", radiating_dof="Heave"))))
    assert abs(float(a.sel(influenced_dof="Sway", radiating_dof="Heave"))) > 0.05 * scale
    assert bool(quay.ss_stable.values.all()) and bool(quay.ss_passive.values.all())
    assert np.all(np.diag(quay.ss_error.values) <= 0.05)
