"""WAMIT import/export: the IEA-15 MW UMaine semi files (WAMIT 7.311) against their own
``.out`` text output and physics, write -> read round trips, and bad input."""

from __future__ import annotations

import logging
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from hydro_helpers import IEA

from moorsim.errors import CaseError, ResultFileError, Unsupported
from moorsim.hydro.database import DOFS, empty_database
from moorsim.io.wamit import read_wamit, write_wamit

FOLDER = IEA
needs_iea = pytest.mark.skipif(not FOLDER.is_dir(), reason="IEA-15 WAMIT files absent")
NAME = "IEA-15-240-RWT-UMaineSemi"
RHO, G = 1025.0, 9.80665
ROT = np.array([0, 0, 0, 1, 1, 1])  # rotational modes, for the L**k exponents


@pytest.fixture(scope="module")
def iea():
    return read_wamit(FOLDER / NAME)


@pytest.fixture(scope="module")
def out_lines() -> list[str]:
    return next(FOLDER.glob("*.out.wamit")).read_text().splitlines()


def _out_matrix(lines: list[str], title: str) -> dict[tuple[int, int], tuple[float, ...]]:
    """The ``I J A(I,J) [B(I,J)]`` table printed after the line holding ``title``."""
    start = next(k for k, line in enumerate(lines) if title in line)
    rows: dict[tuple[int, int], tuple[float, ...]] = {}
    for line in lines[start + 1:]:
        fields = line.split()
        if re.fullmatch(r"\d+ \d+( \S+){1,2}", " ".join(fields)):
            rows[int(fields[0]), int(fields[1])] = tuple(map(float, fields[2:]))
        elif rows:
            return rows
    return rows


def _out_excitation(lines: list[str], period: str, heading: int) -> dict[int, tuple]:
    """``I -> (Mod, Pha)`` printed for ``period`` (as in the file) and ``heading`` [deg]."""
    start = next(k for k, line in enumerate(lines) if f"Wave period (sec) =  {period}" in line)
    at = next(k for k in range(start, len(lines))
              if re.fullmatch(rf"\s*Wave Heading \(deg\) :\s+{heading}", lines[k]))
    rows = [lines[k].split() for k in range(at + 1, at + 12) if re.match(r"\s+\d\s", lines[k])]
    return {int(r[0]): (float(r[1]), float(r[2])) for r in rows[:6]}


def _omega_index(ds, omega: float) -> int:
    if not np.isfinite(omega):
        return int(np.flatnonzero(np.isinf(ds.omega.values))[0])
    finite = np.where(np.isfinite(ds.omega.values), ds.omega.values, 0.0)
    k = int(np.argmin(np.abs(finite - omega)))
    assert np.isclose(ds.omega.values[k], omega, rtol=1e-9)
    return k


# --------------------------------------------------------------------- the IEA-15 files


@needs_iea
def test_iea_grids_match_the_pot_file(iea):
    # .pot: NPER = -102 from -0.05 step 0.05 rad/s: the zero frequency (< 0), the infinite
    # frequency (0) and 0.05 ... 5.00 rad/s; 37 headings -180 ... 180 deg
    omega = iea.omega.values
    assert omega.size == 102 and omega[0] == 0.0 and np.isinf(omega[-1])
    assert np.all(np.diff(omega) > 0)
    np.testing.assert_allclose(omega[1:-1], 0.05 * np.arange(1, 101), rtol=1e-6)
    np.testing.assert_allclose(np.rad2deg(iea.wave_direction.values),
                               np.arange(-180.0, 181.0, 10.0), atol=1e-12)
    assert iea.attrs["water_depth"] == 200.0 and iea.attrs["wamit_ulen"] == 1.0
    assert (iea.attrs["rho"], iea.attrs["g"]) == (RHO, G)


@needs_iea
def test_iea_zero_and_infinite_frequency_rows(iea):
    x = iea.excitation_force.values
    assert np.isnan(x[[0, -1]]).all() and np.isfinite(x[1:-1]).all()
    assert np.isfinite(iea.added_mass.values).all()
    assert np.all(iea.radiation_damping.values[[0, -1]] == 0.0)
    # the -1 rows continue the 0.05 rad/s values (0.1 %), the 0 rows are 24 % lower
    a11 = iea.added_mass.sel(radiating_dof="Surge", influenced_dof="Surge").values
    assert a11[0] == pytest.approx(a11[1], rel=2e-3)
    assert a11[-1] < 0.8 * a11[1]


@needs_iea
@pytest.mark.parametrize(("title", "omega"), [
    ("Wave period = infinite", 0.0),   # the .1 rows with PER = -1
    ("Wave period = zero", np.inf),    # the .1 rows with PER = 0
    ("Wave period (sec) =  1.047197E+01", 2 * np.pi / 10.47197),
    ("Wave period (sec) =  1.256637E+00", 2 * np.pi / 1.256637)])
def test_iea_radiation_matches_out_file(iea, out_lines, title, omega):
    printed = _out_matrix(out_lines, title)
    k = _omega_index(iea, omega)
    a, b = iea.added_mass.values[k], iea.radiation_damping.values[k]
    assert len(printed) == 18  # WAMIT leaves out the pairs that vanish by y = 0 symmetry
    for (i, j), values in printed.items():
        norm = RHO * 1.0 ** (3 + ROT[i - 1] + ROT[j - 1])
        # I is the force (influenced) mode, J the motion (radiating) mode
        assert a[j - 1, i - 1] / norm == pytest.approx(values[0], rel=1e-6)
        if len(values) == 2:
            assert b[j - 1, i - 1] / (norm * omega) == pytest.approx(values[1], rel=1e-6)
    absent = [(i, j) for i in range(1, 7) for j in range(1, 7) if (i, j) not in printed]
    assert all(a[j - 1, i - 1] == 0.0 and b[j - 1, i - 1] == 0.0 for i, j in absent)


@needs_iea
def test_iea_radiation_nearly_symmetric(iea):
    # not symmetric to the 7 printed digits: the panel solution's own asymmetry, measured
    # 8.4e-4 (A, omega <= 3 rad/s), 1.3e-2 (A, 4.35 rad/s), 1.5e-2 (B, omega <= 2 rad/s)
    omega = iea.omega.values
    a, b = iea.added_mass.values, iea.radiation_damping.values

    def asymmetry(m, floor=0.0):
        d = np.abs(np.einsum("kii->ki", m))
        d = np.maximum(d, floor * d.max(axis=0))
        return (np.abs(m - np.swapaxes(m, 1, 2)) / np.sqrt(d[:, :, None] * d[:, None, :]))

    assert asymmetry(a[omega <= 3.0]).max() < 1e-3
    assert asymmetry(a).max() < 2e-2
    assert asymmetry(b[(omega > 0) & (omega <= 2.0)], floor=1e-3).max() < 2e-2


@needs_iea
def test_iea_hydrostatics_match_out_header(iea):
    # .out: "C(3,3),C(3,4),C(3,5): 443.05 0.0000 -0.40123", "C(4,4),C(4,5),C(4,6):
    # 0.21824E+06 0.0000 -9.0830", "C(5,5),C(5,6): 0.21822E+06 0.0000"
    c = iea.hydrostatic_stiffness  # (influenced_dof, radiating_dof)
    printed = {(3, 3): 443.05, (3, 5): -0.40123, (4, 4): 0.21824e6, (4, 6): -9.0830,
               (5, 5): 0.21822e6}
    for (i, j), value in printed.items():
        got = c.values[i - 1, j - 1] / (RHO * G * 1.0 ** (2 + ROT[i - 1] + ROT[j - 1]))
        assert got == pytest.approx(value, rel=1e-4)
    # C(4,6) = -rho g V x_b (V = 20148.4 m^3, x_b = 0.000451 m in the .out): the roll
    # moment of a yaw rotation, and C(6,4) = 0: row I is the force mode
    assert c.sel(influenced_dof="Roll", radiating_dof="Yaw") == pytest.approx(
        -RHO * G * 20148.4 * 0.000451, rel=2e-3)
    assert c.sel(influenced_dof="Yaw", radiating_dof="Roll") == 0.0
    # C33 = rho g A_wp: three 12.5 m outer columns and the 10 m centre column (faceted)
    a_wp = 3 * np.pi * 6.25**2 + np.pi * 5.0**2
    assert c.sel(influenced_dof="Heave", radiating_dof="Heave") / (RHO * G) == \
        pytest.approx(a_wp, rel=1e-2)


@needs_iea
@pytest.mark.parametrize(("period", "heading"), [
    ("1.256637E+02", 0), ("1.256637E+02", 180), ("1.256637E+02", -90),
    ("1.047197E+01", 30), ("1.047197E+01", -150)])
def test_iea_excitation_matches_out_file(iea, out_lines, period, heading):
    printed = _out_excitation(out_lines, period, heading)
    k = _omega_index(iea, 2 * np.pi / float(period))
    m = int(np.argmin(np.abs(iea.wave_direction.values - np.deg2rad(heading))))
    x = iea.excitation_force.values[k, m] / (RHO * G * 1.0 ** (2 + ROT))
    biggest = max(mod for mod, _ in printed.values())
    for i, (mod, pha) in printed.items():
        assert abs(x[i - 1]) == pytest.approx(mod, rel=2e-6, abs=1e-12)
        if mod > 1e-3 * biggest:  # WAMIT prints whole degrees; exp(+i w t) -> conjugate
            diff = (np.angle(x[i - 1], deg=True) + pha + 180.0) % 360.0 - 180.0
            assert abs(diff) <= 0.5 + 1e-6


@needs_iea
def test_iea_long_wave_phases_follow_capytaine_convention(iea):
    # 0.05 rad/s (kh = 0.23): surge force ~ (rho V + A11) du/dt with u in phase with the
    # elevation at x = 0 for waves towards +x: Re(X exp(-i w t)) gives -90 deg at beta = 0,
    # +90 deg at beta = pi; heave force ~ C33 times the elevation, in phase
    x = iea.excitation_force.sel(omega=iea.omega.values[1])
    surge = x.sel(influenced_dof="Surge").values
    assert np.angle(surge[18], deg=True) == pytest.approx(-90.0, abs=1.0)  # beta = 0
    assert np.angle(surge[36], deg=True) == pytest.approx(90.0, abs=1.0)   # beta = pi
    heave = x.sel(influenced_dof="Heave").values
    c33 = float(iea.hydrostatic_stiffness.sel(influenced_dof="Heave", radiating_dof="Heave"))
    assert np.abs(np.angle(heave, deg=True)).max() < 1.0
    np.testing.assert_allclose(np.abs(heave), c33, rtol=3e-2)


# ------------------------------------------------------------------------- round trips


def _random_database(seed: int = 7):
    rng = np.random.default_rng(seed)
    omega = [0.0, 0.3, 0.8, 1.9, 3.1, np.inf]
    ds = empty_database(omega, [-np.pi, -1.2, 0.0, 0.4, np.pi], rho=1000.0, g=9.81,
                        water_depth=350.0, source="synthetic")
    shape = ds.added_mass.shape
    ds["added_mass"].values[:] = rng.normal(size=shape) * 10.0 ** rng.uniform(-3, 7, shape)
    damping = rng.normal(size=shape) * 10.0 ** rng.uniform(-3, 7, shape)
    damping[[0, -1]] = 0.0
    ds["radiation_damping"].values[:] = damping
    xshape = ds.excitation_force.shape
    for name in ("excitation_force", "Froude_Krylov_force", "diffraction_force"):
        x = (rng.normal(size=xshape) + 1j * rng.normal(size=xshape)) * 1e5
        x[[0, -1]] = np.nan
        ds[name] = (ds.excitation_force.dims, x)
    ds["hydrostatic_stiffness"].values[:] = rng.normal(size=(6, 6)) * 1e6
    return ds


def _assert_same(got, want, rtol: float) -> None:
    np.testing.assert_allclose(got.omega.values, want.omega.values, rtol=rtol)
    np.testing.assert_allclose(got.wave_direction.values, want.wave_direction.values,
                               rtol=rtol)
    for name in want.data_vars:
        np.testing.assert_allclose(got[name].values, want[name].values, rtol=rtol,
                                   atol=0.0, err_msg=name)
    for key in ("rho", "g", "water_depth"):
        assert got.attrs[key] == want.attrs[key]


@pytest.mark.parametrize(("ulen", "column"), [(1.0, "period"), (3.7, "period"),
                                              (0.25, "omega")])
def test_round_trip_synthetic(tmp_path, ulen, column):
    ds = _random_database()
    files = write_wamit(ds, tmp_path / "run", ulen=ulen, period_column=column)
    assert sorted(files) == ["1", "3", "3fk", "3sc", "hst"]
    first = files["1"].read_text().split()
    assert float(first[0]) == -1.0 and len(files["1"].read_text().splitlines()[0].split()) == 4
    back = read_wamit(files)
    # the issue asks 1e-6; ten significant digits give about 1e-9
    _assert_same(back, ds, rtol=1e-8)


@needs_iea
def test_round_trip_iea(tmp_path, iea):
    # the first-order files (write_wamit does not write the .12d's qtf and drift_force)
    back = read_wamit(write_wamit(iea, tmp_path / "iea", ulen=2.5))
    _assert_same(back, iea.drop_vars(["qtf", "drift_force"], errors="ignore"), rtol=1e-8)


def test_seven_digit_tab_separated_files_read_to_1e6(tmp_path):
    # text as Capytaine's exporter writes it (tabs, %12.6e): 1e-6 relative at worst
    ds = _random_database(seed=11)
    files = write_wamit(ds, tmp_path / "full")
    number = re.compile(r"[-+]?\d\.\d+E[-+]\d+")
    for path in files.values():
        path.write_text(number.sub(lambda mt: f"{float(mt.group()):12.6e}",
                                   path.read_text()).replace(" ", "\t"))
    _assert_same(read_wamit(files), ds, rtol=1e-6)


def test_write_refuses_partial_nan_and_bad_arguments(tmp_path):
    ds = _random_database()
    with pytest.raises(CaseError, match="period_column"):
        write_wamit(ds, tmp_path / "x", period_column="frequency")
    ds["added_mass"].values[2, 0, 1] = np.nan
    with pytest.raises(CaseError, match="added_mass has NaN at omega 0.8"):
        write_wamit(ds, tmp_path / "x")


# -------------------------------------------------------------------------- bad input


def _copy_iea(tmp_path: Path, kinds=("1", "3", "hst")) -> Path:
    for kind in kinds:
        shutil.copy(FOLDER / f"{NAME}.{kind}", tmp_path / f"{NAME}.{kind}")
    return tmp_path / NAME


def _drop_lines(path: Path, keep) -> None:
    lines = path.read_text().splitlines(keepends=True)
    path.write_text("".join(line for line in lines if keep(line.split())))


@needs_iea
def test_missing_row_names_file_and_frequency(tmp_path):
    prefix = _copy_iea(tmp_path)
    _drop_lines(Path(f"{prefix}.1"), lambda f: f[:3] != ["1.047197E+01", "3", "3"])
    with pytest.raises(ResultFileError) as err:
        read_wamit(prefix)
    text = str(err.value)
    assert "\n" not in text and f"{NAME}.1" in text
    assert "period 10.47197" in text and "(3,3)" in text and "line" in text


@needs_iea
def test_missing_heading_and_mode_in_3_file(tmp_path):
    prefix = _copy_iea(tmp_path)
    path = Path(f"{prefix}.3")
    original = path.read_text()
    _drop_lines(path, lambda f: f[:2] != ["6.283186E+01", "3.000000E+01"])
    with pytest.raises(ResultFileError, match=r"\.3: period 62\.83186 .* lacks heading.* 30"):
        read_wamit(prefix)
    path.write_text(original)
    _drop_lines(path, lambda f: f[:3] != ["6.283186E+01", "3.000000E+01", "4"])
    with pytest.raises(ResultFileError, match=r"heading 30 deg .* lacks mode\(s\) 4"):
        read_wamit(prefix)


def test_missing_files_are_named(tmp_path):
    with pytest.raises(ResultFileError, match=r"nothere\.1' not found"):
        read_wamit(tmp_path / "nothere")
    (tmp_path / "a.1").write_text("6.0 1 1 1.0 2.0\n")
    with pytest.raises(ResultFileError, match=r"gone\.hst' not found"):
        read_wamit({"1": tmp_path / "a.1", "hst": tmp_path / "gone.hst"})


@pytest.mark.parametrize(("text", "error", "match"), [
    ("6.0 1 1 1.0 2.0\n6.0 1 1 1.0 2.0\n", ResultFileError, r":2: \(I,J\) = \(1,1\) repeated"),
    ("6.0 1 1 1.0 2.0\n6.0 1 1 oops 2.0\n", ResultFileError, r":2: not a numeric row"),
    ("6.0 1 1 1.0\n", ResultFileError, r":1: period 6 has no damping column"),
    ("6.0 1 7 1.0 2.0\n", Unsupported, r":1: mode index 7 > 6"),
    ("6.0 1 1 nan 2.0\n", ResultFileError, r":1: non-finite"),
    ("-1.0 1 1 1.0\n-2.0 1 1 1.0\n", ResultFileError, r"same frequency"),
])
def test_bad_rows(tmp_path, text, error, match):
    path = tmp_path / "bad.1"
    path.write_text(text)
    with pytest.raises(error, match=match):
        read_wamit([path])


# ------------------------------------------------------------------------ run settings


@needs_iea
def test_ulen_default_warns_and_scales(tmp_path, caplog, iea):
    prefix = _copy_iea(tmp_path)
    with caplog.at_level(logging.WARNING, logger="moorsim.io.wamit"):
        ds = read_wamit(prefix)
    assert any("ULEN" in r.getMessage() for r in caplog.records)
    assert ds.attrs["wamit_ulen"] == 1.0 and ds.attrs["water_depth"] == np.inf
    (tmp_path / "run.gdf").write_text("mesh\n2.0 9.80665  ULEN GRAV\n")
    (tmp_path / "run.pot").write_text("header\n-1.0   (HBOT)\n")
    caplog.clear()
    with caplog.at_level(logging.WARNING, logger="moorsim.io.wamit"):
        scaled = read_wamit(prefix)
    assert not caplog.records and scaled.attrs["water_depth"] == np.inf
    power = 3 + ROT[:, None] + ROT[None, :]
    np.testing.assert_allclose(scaled.added_mass.values, iea.added_mass.values * 2.0**power)
    np.testing.assert_allclose(scaled.excitation_force.values,
                               iea.excitation_force.values * 2.0 ** (2 + ROT))
    np.testing.assert_allclose(scaled.hydrostatic_stiffness.values,
                               iea.hydrostatic_stiffness.values * 2.0 ** (power - 1))


def test_dof_names_are_wamit_modes():
    assert DOFS == ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")
