"""The far-field (energy flux) damping of moorsim.hydro.energy."""

from __future__ import annotations

import capytaine as cpt
import numpy as np
import pytest
from capytaine.post_pro import compute_kochin

from moorsim.hydro import energy, hulls, panel


@pytest.mark.parametrize("depth", [np.inf, 8.0, 400.0])
def test_far_field_map_is_capytaines_kochin_function(depth):
    # moorsim builds the source -> Kochin map once per frequency (six products instead of
    # six Capytaine calls); with lid, symmetric mesh, finite depth and kh > 20 (400 m)
    mesh = hulls.box_barge(20.0, 8.0, 3.0, symmetry=True)
    prep = panel.prepare_body(mesh, water_depth=depth, lid=True, omega_max=1.0)
    options = panel.SolverOptions()
    freq = panel.plan_frequencies(np.array([1.0]), depth, 9.81, options)[0]
    solver = panel.Solvers(options)[freq.green_function]
    field = energy.FarField(prep.body, 1.0, freq.wavenumber, freq.depth, 1025.0, 9.81)
    for dof in ("Heave", "Roll"):
        pb = cpt.RadiationProblem(body=prep.body, omega=1.0, radiating_dof=dof,
                                  water_depth=freq.depth)
        res = panel.run_problem(solver, pb, freq, keep_details=True)
        ref = compute_kochin(res, energy.THETA)
        np.testing.assert_allclose(field.kochin(res.sources), ref, rtol=1e-10,
                                   atol=1e-12 * np.abs(ref).max())


def test_far_field_coefficient_tends_to_deep_water():
    w, g = 1.0, 9.81
    deep = energy.far_field_coefficient(w, w**2 / g, np.inf, 1025.0, g)
    k = hulls.wavenumber(w, 60.0, g)  # kh 6.1
    assert energy.far_field_coefficient(w, k, 60.0, 1025.0, g) == pytest.approx(deep,
                                                                                 rel=1e-4)
    assert energy.kochin_scale(k, 60.0) == pytest.approx(1.0, rel=1e-4)
    assert energy.kochin_scale(k, np.inf) == 1.0
