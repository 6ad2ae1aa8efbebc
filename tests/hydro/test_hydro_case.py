"""A ``kind: hydro`` case end to end: mesh, panel method (cached), time-domain products."""

from __future__ import annotations

import time

import numpy as np
import pytest

from moorsim.errors import CaseError
from moorsim.io.hydro_case import load_spec, run_case

SMALL = ["hull.length_m=20", "hull.beam_m=8", "hull.draft_m=3", "water_depth_m=30",
         "frequencies.omega_min_radps=0.3", "frequencies.omega_max_radps=1.5",
         "frequencies.count=6", "headings_deg=[180.0, 90.0]", "retardation.t_max_s=30"]


def test_bundled_hydro_cases_validate():
    for name in ("hydro-barge", "vanoortmerssen-tanker-shallow", "vanoortmerssen-tanker-quay"):
        spec = load_spec(name)
        assert spec.hull.draft_m < (spec.water_depth_m or np.inf)
    quay = load_spec("vanoortmerssen-tanker-quay").quay
    assert quay is not None and quay.distance_m == pytest.approx(47.17 / 2 + 16.5)


def test_hull_deeper_than_the_water_is_refused():
    with pytest.raises(CaseError, match="draft 3 m is not less than water_depth_m 2"):
        load_spec("hydro-barge", [*SMALL, "water_depth_m=2"])


def test_small_barge_case_end_to_end_and_cached(tmp_path):
    t0 = time.perf_counter()
    ds, name = run_case("hydro-barge", SMALL, tmp_path)
    first = time.perf_counter() - t0
    assert name == "hydro-barge" and ds.attrs["analysis"] == "hydro"
    assert np.isinf(ds.omega.values[-1]) and ds.sizes["omega"] == 7
    a = ds.added_mass.sel(radiating_dof="Heave", influenced_dof="Heave").values
    b = ds.radiation_damping.sel(radiating_dof="Heave", influenced_dof="Heave").values
    assert np.all(a > 0) and np.all(b[:-1] > 0)
    assert {"retardation", "added_mass_inf", "ss_A", "consistency_damping"} <= set(ds)
    # every pair's state-space model stable: the flag is 1 (0 would be an unstable fit,
    # -1 "not applicable"; an unfitted pair, order 0, is trivially stable and flagged 1),
    # and independently of the flag every stored A has all its eigenvalues in Re < 0
    assert np.all(ds.ss_stable.values == 1)
    order = ds.ss_order.values
    assert order.max() > 0  # at least the diagonal was fitted, so the check is not empty
    for i, j in zip(*np.nonzero(order), strict=True):
        n = int(order[i, j])
        assert np.linalg.eigvals(ds.ss_A.values[i, j, :n, :n]).real.max() < 0, (i, j)
    t0 = time.perf_counter()
    again, _ = run_case("hydro-barge", SMALL, tmp_path)
    second = time.perf_counter() - t0
    np.testing.assert_array_equal(again.added_mass.values, ds.added_mass.values)
    np.testing.assert_array_equal(again.excitation_force.values, ds.excitation_force.values)
    print(f"small barge: first run {first:.1f} s, cached rerun {second:.1f} s")
