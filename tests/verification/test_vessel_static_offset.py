"""The long-run mean position of a moored vessel in waves, current and a steady load
(time domain, damped) is its static equilibrium: the same System's, as ``moorsim
statics`` gives it for a vessel case.

IEA-15 semi on its three catenaries; a current of 0.6 m/s towards -20 deg (loads: the
quadratic viscous damping 2e6 N s^2/m^2 in surge and sway and the linear damping on the
velocity relative to the water); a regular wave, 0.5 m high, 10 s, towards 30 deg, with
mean drift coefficients added to the database (surge 3.2e6 cos(beta), sway
3.2e6 sin(beta) N/m^2, yaw 1.6e7 sin(2 beta) N m/m^2, beta the relative heading); a
steady load (3e5 N, -2e5 N, 5e6 N m). Linear damping 30 % of critical in surge, sway and
yaw and 10 % in heave, roll and pitch, so the 100 s mooring transients die out in the
900 s run; the last 300 s (30 wave periods) are averaged.

What the mean does not share with the statics, and so bounds the tolerance: the
wave-frequency motion in the square-law current drag, mean(|U + u| (U + u)) = U^2 +
sigma_u^2 (and the lines' curvature), second order in the wave height: measured 0.016 m
in x of a 17.65 m offset with the 0.5 m wave, 0.25 m with a 2 m one (16 times).
"""

from __future__ import annotations

import dataclasses
import io
from contextlib import redirect_stderr, redirect_stdout

import numpy as np
import pytest
import xarray as xr

from moorsim import api, cli
from moorsim.analysis.equilibria import equilibria
from moorsim.analysis.frequency import linearised
from moorsim.analysis.simulate import simulate
from moorsim.io.results import read_dataset
from moorsim.physics.waves import regular
from moorsim.system.vessel import VesselSystem

pytestmark = pytest.mark.slow
CURRENT = ["current.speed_mps=0.6", "current.direction_deg=-20",
           "body.quadratic_damping.surge=2e6", "body.quadratic_damping.sway=2e6"]
POSITIONS = ("x", "y", "z", "roll", "pitch", "psi")


def _with_drift(db: xr.Dataset) -> xr.Dataset:
    beta = db.wave_direction.values
    coeff = np.zeros((db.sizes["omega"], beta.size, 6))
    coeff[:, :, 0], coeff[:, :, 1] = 3.2e6 * np.cos(beta), 3.2e6 * np.sin(beta)
    coeff[:, :, 5] = 1.6e7 * np.sin(2 * beta)
    table = xr.DataArray(coeff, dims=("omega", "wave_direction", "influenced_dof"),
                         coords={"omega": db.omega, "wave_direction": db.wave_direction,
                                 "influenced_dof": db.influenced_dof})
    return db.assign(drift_force=table)


@pytest.fixture(scope="module")
def moored() -> VesselSystem:
    loaded = api.load("iea15-semi-decay", CURRENT)
    semi = loaded.case
    k = np.abs(np.diag(linearised(loaded.system)[0]))
    m = np.diag(semi.body.rigid_mass() + semi.body.added_mass_inf())
    zeta = np.array([0.3, 0.3, 0.1, 0.1, 0.1, 0.3])
    body = dataclasses.replace(semi.body, database=_with_drift(semi.body.database),
                               linear_damping=np.diag(2 * zeta * np.sqrt(k * m)),
                               quadratic_damping=semi.body.quadratic_damping)
    waves = regular(0.5, 10.0, np.radians(30.0), 0.0, 200.0, 9.80665, ramp_s=20.0)
    settings = dataclasses.replace(semi.simulation, time_step_s=0.2)
    return VesselSystem(dataclasses.replace(semi, body=body, waves=waves,
                                            steady_load=(3e5, -2e5, 5e6),
                                            simulation=settings))


def _first(ds: xr.Dataset) -> np.ndarray:
    return np.array([float(ds[n].isel(equilibrium=0)) for n in POSITIONS])


def test_the_mean_position_is_the_static_equilibrium(moored):
    # Measured |mean - equilibrium|: x 0.0160 m, y 0.0058 m, z 5.0e-4 m, roll 5.4e-6,
    # pitch 8.6e-6, yaw 5.2e-5 rad (offset 17.65 m, -6.62 m, yaw 0.019 rad); the same
    # over 300-600 s (no transient left). Tolerances about twice these.
    x_eq = _first(equilibria(moored))
    assert np.hypot(x_eq[0], x_eq[1]) > 15.0 and abs(x_eq[5]) > 0.01  # a real offset
    ds = simulate(moored, t_end_s=900.0, output_step_s=0.2)
    last = ds.time.values > 600.0 + 1e-9
    mean = np.array([ds[n].values[last].mean() for n in POSITIONS])
    tol = np.array([0.03, 0.012, 1e-3, 1.1e-5, 1.7e-5, 1e-4])
    assert np.all(np.abs(mean - x_eq) < tol), (mean - x_eq)
    # the drift and the steady load move it: without them 4.1 m and 2.0 m away (measured)
    calm = VesselSystem(dataclasses.replace(moored.case, waves=None, steady_load=(0, 0, 0)))
    assert np.max(np.abs(_first(equilibria(calm)) - x_eq)[[0, 1]]) > 3.0


def test_moorsim_statics_of_a_vessel_case_is_its_system_equilibrium(tmp_path):
    # the CLI on a vessel case: the equilibrium of the one System interface (the same
    # residual the time domain integrates), here under the current's square-law drag
    # (measured x 11.8 m, y 5.4 m)
    out_file = tmp_path / "statics.nc"
    argv = ["statics", "iea15-semi-decay", *[a for s in CURRENT for a in ("--set", s)],
            "-o", str(out_file)]
    stdout, stderr = io.StringIO(), io.StringIO()
    with redirect_stdout(stdout), redirect_stderr(stderr):
        code = _main(argv)
    assert code == 0, stderr.getvalue()
    assert "6-DOF equilibrium" in stdout.getvalue()
    expected = _first(equilibria(api.load("iea15-semi-decay", CURRENT).system))
    assert np.array_equal(_first(read_dataset(out_file)), expected)
    assert expected[0] > 5.0


def _main(argv: list[str]) -> int:
    import sys

    saved, sys.argv = sys.argv, ["moorsim", *argv]
    try:
        cli.main()
    except SystemExit as stop:
        return int(stop.code or 0)
    finally:
        sys.argv = saved
    return 0
