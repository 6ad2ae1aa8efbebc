"""A vessel case reads its database from a moorsim NetCDF by a path relative to the
case file, derives and caches the time-domain products, and refuses a missing one."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from moorsim import api
from moorsim.analysis.frequency import rao
from moorsim.errors import CaseError

DB = (Path(__file__).resolve().parents[2] / "src" / "moorsim" / "cases" / "data"
      / "vanoortmerssen-tanker-quay.nc")
CASE = {"kind": "vessel", "name": "tanker-at-quay",
        "hydro": {"database": "db.nc", "kernel_t_max_s": 60.0, "kernel_dt_s": 0.2,
                  "state_space_error": 0.05},
        "body": {"mass_kg": 2.40875e8, "radii_of_gyration_m": [16.5, 77.5, 77.5],
                 "fixed": ["surge", "sway", "yaw"], "length_m": 310.0}}


def test_database_relative_to_the_case_file(tmp_path):
    shutil.copy(DB, tmp_path / "db.nc")
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(CASE))
    loaded = api.load(str(path))
    db = loaded.case.body.database
    assert {"retardation", "added_mass_inf", "ss_A"} <= set(db.data_vars)
    r = rao(loaded.system, np.array([0.3, 0.6, 1.0]), np.pi)
    assert np.all(np.isfinite(r)) and np.all(np.abs(r[:, [0, 1, 5]]) == 0)  # fixed DOFs
    assert np.all(np.abs(r[:, 2]) > 0)
    again = api.load(str(path))  # from the cache: the same products
    assert np.array_equal(again.case.body.database.ss_A.values, db.ss_A.values)


def test_a_missing_database_is_one_line(tmp_path):
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(CASE))
    with pytest.raises(CaseError, match="hydro.database: .* not found"):
        api.load(str(path))


def test_free_floating_mass_from_the_displaced_volume(tmp_path):
    shutil.copy(DB, tmp_path / "db.nc")
    doc = {**CASE, "body": {**CASE["body"], "displaced_volume_m3": 235000.0}}
    del doc["body"]["mass_kg"]
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(doc))
    body = api.load(str(path)).case.body
    rho = float(body.database.attrs["rho"])
    assert body.mass_kg == pytest.approx(rho * 235000.0, rel=1e-12)
    both = {**CASE, "body": {**CASE["body"], "displaced_volume_m3": 1.0}}
    path.write_text(yaml.safe_dump(both))
    with pytest.raises(CaseError, match="give one of mass_kg, displaced_volume_m3"):
        api.load(str(path))
