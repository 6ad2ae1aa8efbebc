"""Real WAMIT run folders of five bodies moorsim was not written against (OC3 spar, OC4
semi, WEC-Sim sphere, ellipsoid and cylinder; ``../shared/data/external/wamit/``, each
folder's SOURCE.md gives origin and license), end to end through ``moorsim hydro FILE.1
-o db.nc``: exit 0, the frequencies the run has, and the warnings a user needs.

The sets are copied unchanged in ``tests/data/external_wamit`` (each folder's
``SOURCE.md`` gives repository, commit and licence); ``$MOORSIM_EXTERNAL_WAMIT`` points
elsewhere.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from moorsim.hydro.database import read_database
from moorsim.io.wamit import read_wamit

EXTERNAL = Path(os.environ.get(
    "MOORSIM_EXTERNAL_WAMIT", Path(__file__).resolve().parents[1] / "data" / "external_wamit"))
needs_external = pytest.mark.skipif(not EXTERNAL.is_dir(),
                                    reason=f"external WAMIT sets absent ({EXTERNAL})")

# set: (.1 file, omega rows incl. the 0 and inf rows, headings). The WAMIT .pot NPER
# (sphere 422, cylinder 527, ellipsoid 310) and the SOURCE.md counts (spar 100, semi 498
# finite frequencies, plus the -1 and 0 rows) give them.
SETS = {
    "wecsim_sphere": ("sphere.1", 422, 1),
    "wecsim_cylinder": ("cyl.1", 527, 1),
    "wecsim_ellipsoid": ("ellipsoid.1", 310, 1),
    "oc3_hywind_spar": ("spar.1", 102, 37),
    "oc4_deepcwind_semi": ("marin_semi.1", 500, 0),
}


def hydro(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "moorsim", "hydro", *args],
                          capture_output=True, text=True, timeout=300)


def _warnings(stderr: str) -> list[str]:
    return [line for line in stderr.splitlines() if line.startswith("warning:")]


@needs_external
@pytest.mark.parametrize("folder", list(SETS))
def test_every_external_set_through_the_cli(folder, tmp_path):
    name, n_omega, n_beta = SETS[folder]
    out = tmp_path / "db.nc"
    res = hydro(str(EXTERNAL / folder / name), "-o", str(out))
    assert res.returncode == 0, res.stderr
    assert "Traceback" not in res.stderr
    assert f"{n_omega} frequencies, {n_beta} headings" in res.stdout
    ds = read_database(out)
    assert ds.sizes["omega"] == n_omega and ds.sizes["wave_direction"] == n_beta
    finite = np.isfinite(ds.omega.values) & (ds.omega.values > 0)
    assert int(finite.sum()) == n_omega - 2
    for var in ("added_mass", "radiation_damping"):
        assert np.isfinite(ds[var].values[finite]).all(), var
    if n_beta:
        assert np.isfinite(ds.excitation_force.values[finite]).all()
    assert np.isfinite(ds.retardation.values).all()
    if folder != "oc4_deepcwind_semi":  # axisymmetric: the yaw damping is rounding noise
        assert not [w for w in _warnings(res.stderr) if "(Yaw, Yaw)" in w]
    else:
        assert any("radiation-only database" in w for w in _warnings(res.stderr))


@needs_external
@pytest.mark.parametrize("folder", ["wecsim_sphere", "wecsim_cylinder"])
def test_six_digit_periods_are_the_same_frequencies(folder):
    """WAMIT 7.2 writes the period with 6 digits in .3fk/.3sc and 7 in .1/.3: one grid,
    and every excitation variable filled at every finite frequency."""
    name, n_omega, _ = SETS[folder]
    with _no_warning_about_frequency_sets():
        ds = read_wamit(EXTERNAL / folder / name.removesuffix(".1"))
    assert ds.sizes["omega"] == n_omega
    finite = np.isfinite(ds.omega.values) & (ds.omega.values > 0)
    for var in ("excitation_force", "Froude_Krylov_force", "diffraction_force"):
        values = ds[var].values[finite]
        assert np.isfinite(values).all(), var
    total = ds.Froude_Krylov_force + ds.diffraction_force
    scale = float(np.abs(ds.excitation_force).max())
    assert float(np.abs(total - ds.excitation_force)[finite].max()) < 1e-5 * scale


class _no_warning_about_frequency_sets:
    """Context: the reader logs no 'different frequencies' warning."""

    def __enter__(self):
        import logging

        self.records: list[logging.LogRecord] = []
        handler = logging.Handler()
        handler.emit = self.records.append
        self.handler = handler
        logging.getLogger("moorsim.io.wamit").addHandler(handler)
        return self

    def __exit__(self, *exc):
        import logging

        logging.getLogger("moorsim.io.wamit").removeHandler(self.handler)
        assert not [r for r in self.records if "different frequencies" in r.getMessage()]
        return False


@needs_external
@pytest.mark.parametrize(("folder", "first_line", "count"), [
    ("wecsim_sphere", 14848, 10), ("wecsim_ellipsoid", 10888, 8)])
def test_negative_heave_damping_is_named(folder, first_line, count, caplog):
    name = SETS[folder][0]
    with caplog.at_level("WARNING", logger="moorsim.io.wamit"):
        read_wamit(EXTERNAL / folder / name.removesuffix(".1"))
    text = " ".join(r.getMessage() for r in caplog.records if "negative" in r.getMessage())
    assert f"negative Heave damping B(3,3) at {count} frequencies" in text
    assert f"lines {first_line}," in text
    assert "tail above omega_max is left out" in text
    line = (EXTERNAL / folder / name).read_text().splitlines()[first_line - 1].split()
    assert line[1:3] == ["3", "3"] and float(line[4]) < 0


@needs_external
def test_sphere_tail_warning_ranks_surge_not_noise_yaw():
    from moorsim.hydro.retardation import add_retardation

    ds = read_wamit(EXTERNAL / "wecsim_sphere" / "sphere")
    import logging

    records: list[logging.LogRecord] = []
    handler = logging.Handler()
    handler.emit = records.append
    logger = logging.getLogger("moorsim.hydro.retardation")
    logger.addHandler(handler)
    try:
        out = add_retardation(ds, np.arange(0.0, 60.1, 0.2))
    finally:
        logger.removeHandler(handler)
    text = " ".join(r.getMessage() for r in records)
    assert "fitted tail" in text and "(Yaw, Yaw)" not in text
    assert "(Surge, Surge)" in text
    # the negative heave tail is left out: K_33 is the transform of the data alone
    k33 = out.retardation.sel(influenced_dof="Heave", radiating_dof="Heave").values
    assert np.isfinite(k33).all()


@needs_external
def test_cli_run_settings_match_the_python_reader(tmp_path):
    """--rho, --g, --ulen reach the reader: the CLI's database is read_wamit's."""
    out = tmp_path / "db.nc"
    prefix = EXTERNAL / "wecsim_cylinder" / "cyl"
    res = hydro(f"{prefix}.1", "--rho", "1000", "--g", "9.81", "--ulen", "2", "-o", str(out))
    assert res.returncode == 0, res.stderr
    assert "ULEN = 2 m given, but" in res.stderr  # the run's .cfg/.gdf say 1
    ds = read_database(out)
    ref = read_wamit(prefix, rho=1000.0, g=9.81, ulen=2.0)
    assert ds.attrs["rho"] == 1000.0 and ds.attrs["g"] == 9.81
    finite = np.isfinite(ds.omega.values) & (ds.omega.values > 0)
    for var in ("added_mass", "radiation_damping"):
        np.testing.assert_allclose(ds[var].values[finite], ref[var].values[finite],
                                   rtol=1e-12, atol=0)


@pytest.mark.parametrize("args,fragment", [
    (("--rho", "nan"), "rho = nan: must be a positive finite number"),
    (("--g", "-9.81"), "g = -9.81: must be a positive finite number"),
    (("--ulen", "inf"), "ULEN = inf: must be a positive finite number"),
])
def test_bad_run_settings_are_one_line(args, fragment, tmp_path):
    from moorsim.hydro.database import empty_database
    from moorsim.io.wamit import write_wamit

    omega = np.linspace(0.2, 2.0, 10)
    ds = empty_database(omega, [0.0])
    ds["added_mass"].values[:] = np.eye(6) * 1e3
    ds["radiation_damping"].values[:] = np.eye(6) * (omega * np.exp(-omega))[:, None, None]
    ds["excitation_force"].values[:] = 1.0 + 0j
    files = write_wamit(ds, tmp_path / "run")
    res = hydro(str(files["1"]), *args, "-o", str(tmp_path / "db.nc"))
    assert res.returncode == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], res.stderr


def test_run_settings_are_refused_for_a_case_and_a_netcdf(tmp_path):
    res = hydro("hydro-barge", "--rho", "1000")
    assert res.returncode == 2 and "--rho: for imported WAMIT files" in res.stderr
    fake = tmp_path / "capy.nc"
    import xarray as xr

    xr.Dataset({"added_mass": ("omega", [1.0]), "radiation_damping": ("omega", [1.0])}
               ).to_netcdf(fake)
    res = hydro(str(fake), "--ulen", "2")
    assert res.returncode == 2 and "--ulen apply to WAMIT files only" in res.stderr


def test_radiation_only_prefix_is_read_with_a_note(tmp_path, caplog):
    """A prefix with a .1 and no .3 is a radiation-only database: read, with a warning
    naming what is missing."""
    from moorsim.hydro.database import empty_database
    from moorsim.io.wamit import write_wamit

    omega = np.linspace(0.2, 2.0, 10)
    ds = empty_database(omega, [0.0])
    ds["added_mass"].values[:] = np.eye(6) * 1e3
    ds["radiation_damping"].values[:] = np.eye(6) * 10.0
    ds = ds.drop_vars("excitation_force")
    files = write_wamit(ds, tmp_path / "run")
    assert "3" not in files
    with caplog.at_level("WARNING", logger="moorsim.io.wamit"):
        back = read_wamit(tmp_path / "run", ulen=1.0)
    assert back.sizes["wave_direction"] == 0
    assert any("radiation-only database" in r.getMessage() and "excitation_force" in
               r.getMessage() for r in caplog.records)
