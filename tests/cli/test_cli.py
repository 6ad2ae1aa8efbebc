"""The command line: outputs, JSON shape, and bad input as one line with exit code 2."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from moorsim.io.results import read_dataset


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "moorsim", *args], capture_output=True,
                          text=True, timeout=300)


def test_cases_list_and_show():
    res = run("cases")
    assert res.returncode == 0
    assert all(f"bernitsas1986-spm{n}" in res.stdout for n in range(1, 7))
    shown = run("cases", "--show", "bernitsas1986-spm6")
    assert shown.returncode == 0 and "supertanker" in shown.stdout
    import yaml

    assert yaml.safe_load(shown.stdout)["name"] == "bernitsas1986-spm6"


def test_stability_json_has_the_documented_fields():
    res = run("stability", "bernitsas1986-spm1", "--format", "json")
    assert res.returncode == 0, res.stderr
    doc = json.loads(res.stdout)
    assert len(doc["equilibria"]) == 3
    first = doc["equilibria"][0]
    for key in ("x_L", "y_L", "psi_rad", "line_length_L", "tension_nd", "x_m", "y_m",
                "tension_N", "eigenvalues_nd", "eigenvalues_per_s", "stable", "type"):
        assert key in first
    assert first["stable"] is False and first["type"] == "saddle-spiral"
    assert first["psi_rad"] == pytest.approx(0.0369, abs=2e-3)
    lam = [complex(*p) for p in first["eigenvalues_nd"]]
    per_s = [complex(*p) for p in first["eigenvalues_per_s"]]
    assert per_s[0] * doc["time_scale_s"] == pytest.approx(lam[0])


def test_equilibria_table_and_set_override():
    res = run("equilibria", "bernitsas1986-spm3", "--set", "current.direction_deg=195")
    assert res.returncode == 0, res.stderr
    assert "equilibria" in res.stdout
    # the override must act, and act as the physics says: turning the current by 15 deg
    # turns every equilibrium about the terminal by 15 deg (positions and heading) and
    # leaves line lengths and tensions as they were
    base = json.loads(run("equilibria", "bernitsas1986-spm3", "--format", "json").stdout)
    res = run("equilibria", "bernitsas1986-spm3", "--set", "current.direction_deg=195",
              "--format", "json")
    assert res.returncode == 0, res.stderr
    turned = json.loads(res.stdout)["equilibria"]
    assert len(turned) == len(base["equilibria"]) == 3
    a = np.radians(15.0)
    rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    for eq in base["equilibria"]:
        xy = rot @ np.array([eq["x_m"], eq["y_m"]])
        match = min(turned, key=lambda e: abs(e["psi_rad"] - eq["psi_rad"] - a))
        assert match["psi_rad"] == pytest.approx(eq["psi_rad"] + a, abs=1e-9)
        assert (match["x_m"], match["y_m"]) == pytest.approx(tuple(xy), abs=1e-6)
        assert match["tension_N"] == pytest.approx(eq["tension_N"], rel=1e-9)
        assert match["line_length_m"] == pytest.approx(eq["line_length_m"], rel=1e-12)
        assert abs(match["x_m"] - eq["x_m"]) > 1.0  # really moved


@pytest.mark.parametrize("args,fragment", [
    (("equilibria", "nosuchcase"), "unknown case 'nosuchcase'"),
    (("stability", "bernitsas1986-spm1", "--set", "hawser.pp=3"), "no field 'pp'"),
    (("stability", "bernitsas1986-spm1", "--set", "vessel.length_m=-1"), "greater than 0"),
    (("stability", "bernitsas1986-spm1", "--set", "current.speed_kn=2 kn"), "key suffix"),
    (("stability", "bernitsas1986-spm1", "--format", "xml"), "--format 'xml'"),
    (("simulate", "bernitsas1986-spm1", "--initial", "psi=3"), "--initial"),
    (("plot", "/nonexistent/result.nc"), "not found"),
])
def test_bad_input_one_line_exit_2(args, fragment):
    res = run(*args)
    assert res.returncode == 2
    assert fragment in res.stderr
    assert "Traceback" not in res.stderr
    assert len(res.stderr.strip().splitlines()) == 1


def test_simulate_writes_netcdf_and_plots(tmp_path):
    out = tmp_path / "s.nc"
    res = run("simulate", "bernitsas1986-spm4", "--t-end-nd", "30", "-o", str(out), "--plot")
    assert res.returncode == 0, res.stderr
    assert out.exists()
    assert (tmp_path / "s_timeseries.png").exists() and (tmp_path / "s_trajectory.png").exists()
    again = run("plot", str(out), "-o", str(tmp_path / "again.nc"))
    assert again.returncode == 0 and (tmp_path / "again_timeseries.png").exists()


def test_blowup_is_reported_not_nan(tmp_path):
    out = tmp_path / "b.nc"
    res = run("simulate", "bernitsas1986-spm4", "--set", "vessel.manoeuvring.hull.N.r=0.5",
              "--t-end", "20000", "-o", str(out))
    assert res.returncode == 0, res.stderr
    assert "velocities exceeded" in res.stdout


def test_lines_and_statics_of_mooring_cases(tmp_path):
    res = run("lines", "turret4-chain-200m")
    assert res.returncode == 0, res.stderr
    for name in ("T1", "T2", "T3", "T4"):
        assert name in res.stdout
    out = tmp_path / "st.nc"
    res = run("statics", "spread3-chain-200m", "-o", str(out))
    assert res.returncode == 0, res.stderr
    assert "stiffness" in res.stdout and out.exists()
    res = run("plot", str(out))
    assert res.returncode == 0 and (tmp_path / "st_lines.png").exists()


def test_a_line_that_would_break_is_reported():
    res = run("lines", "spread3-chain-200m", "--set", "loads.force_N=2e7")
    assert res.returncode == 0
    assert "BREAKS" in res.stdout and "would break" in res.stderr


@pytest.mark.parametrize("args,fragment", [
    (("lines", "bernitsas1986-spm1"), "has no catenary lines"),
    (("lines", "spread3-chain-200m", "--set", "lines.0.lenght_m=3"), "no field 'lenght_m'"),
    (("lines", "spread3-chain-200m", "--set", "lines.7.length_m=3"), "index 7 is out of range"),
    (("lines", "spread3-chain-200m", "--set", "lines.0.length_m=-3"), "greater than 0"),
    (("lines", "spread3-chain-200m", "--set", "lines.0.type=rope"), "type 'rope' is not in"),
    (("lines", "spread3-chain-200m", "--set", "depth_m=150"), "below the seabed"),
])
def test_bad_mooring_input_one_line_exit_2(args, fragment):
    res = run(*args)
    assert res.returncode == 2
    assert fragment in res.stderr and "Traceback" not in res.stderr
    assert len(res.stderr.strip().splitlines()) == 1


def test_dynamics_of_a_mooring_case_without_hull_is_refused(tmp_path):
    import yaml

    from moorsim.io.casefile import case_text

    doc = yaml.safe_load(case_text("spread3-chain-200m"))
    del doc["hull"]
    path = tmp_path / "nohull.yaml"
    path.write_text(yaml.safe_dump(doc))
    res = run("stability", str(path))
    assert res.returncode == 2 and "need a 'hull' block" in res.stderr
    assert len(res.stderr.strip().splitlines()) == 1


def test_six_dof_statics():
    res = run("statics", "spread3-chain-200m", "--dof", "6")
    assert res.returncode == 0, res.stderr
    assert "roll" in res.stdout and "pitch" in res.stdout
    bad = run("statics", "turret4-chain-200m", "--dof", "6")
    assert bad.returncode == 2 and "needs a 'hydrostatics' block" in bad.stderr


def test_simulate_a_mooring_case_with_drag(tmp_path):
    out = tmp_path / "m.nc"
    res = run("simulate", "spread3-chain-200m", "--initial", "dx_m=5", "--t-end", "300",
              "--drag", "-o", str(out))
    assert res.returncode == 0, res.stderr
    assert "drag on" in res.stdout and out.exists()
    ds = read_dataset(out)
    assert ds.attrs["analysis"] == "simulate" and ds.fairlead_tension.dims == ("line", "time")
    bad = run("simulate", "spread3-chain-200m", "--initial", "x_m=5")
    assert bad.returncode == 2 and "give x_m and y_m" in bad.stderr  # x_m without y_m


def test_continue_draws_the_bifurcation_diagram(tmp_path):
    out = tmp_path / "c.nc"
    res = run("continue", "bernitsas1986-spm1", "--param", "propeller_scale:0:4", "-o", str(out))
    assert res.returncode == 0, res.stderr
    assert "fold" in res.stdout and "hopf" in res.stdout
    assert out.exists() and (tmp_path / "c_diagram.png").exists()


@pytest.mark.parametrize("param,fragment", [
    ("hawser_length:40:80", "parameter hawser_length: the case has no field"),
    ("working_length:60:80", "must contain the case's value"),
    ("working_length:60", "expected name:start:stop"),
])
def test_continue_bad_input(param, fragment):
    res = run("continue", "bernitsas1986-spm1", "--param", param)
    assert res.returncode == 2 and fragment in res.stderr
    assert len(res.stderr.strip().splitlines()) == 1


def test_hydro_database_from_wamit_files(tmp_path):
    from pathlib import Path

    prefix = Path(__file__).resolve().parents[1] / "data" / "iea15_wamit" / \
        "IEA-15-240-RWT-UMaineSemi"
    out = tmp_path / "db.nc"
    res = run("hydro", str(prefix), "-o", str(out))
    assert res.returncode == 0, res.stderr
    assert "102 frequencies, 37 headings" in res.stdout
    from moorsim.hydro.database import read_database

    db = read_database(out)
    assert np.iscomplexobj(db.excitation_force.values)
    assert {"retardation", "added_mass_inf", "ss_A", "consistency_added_mass"} <= set(db)
    # A(omega) rebuilt from (A_inf, K) within 2 % of max|A| on the diagonal (measured 1.98 %)
    assert np.nanmax(np.diagonal(db.consistency_added_mass.values)) < 0.021
    for q in ("added_mass", "radiation_damping", "excitation_force", "retardation"):
        assert (tmp_path / f"db_{q}.png").exists()
    again = run("plot", str(out), "-o", str(tmp_path / "p.nc"))
    assert again.returncode == 0 and (tmp_path / "p_retardation.png").exists()
    bad = run("hydro", str(tmp_path / "nothing"))
    assert bad.returncode == 2 and "expected a hydro case, a WAMIT prefix" in bad.stderr


def test_stability_of_a_turret_case():
    res = run("stability", "garzarios1997-fpso", "--set", "turret.x_L=0.32", "--set",
              "depth_m=1600", "--format", "json")
    assert res.returncode == 0, res.stderr
    doc = json.loads(res.stdout)
    assert doc["region"] == "V"
    assert [e["label"] for e in doc["equilibria"]] == ["A", "B", "B'"]
    assert doc["equilibria"][1]["psi_rad"] == pytest.approx(-doc["equilibria"][2]["psi_rad"])


def test_continue_with_limit_cycles(tmp_path):
    out = tmp_path / "c.nc"
    res = run("continue", "bernitsas1986-spm6", "--param", "current_speed:1.1:1.3",
              "--cycles", "--max-orbits", "3", "-o", str(out))
    assert res.returncode == 0, res.stderr
    assert "cycles from the Hopf point at current_speed = 1.13962" in res.stdout
    cyc = read_dataset(tmp_path / "c_cycles0.nc")
    assert cyc.sizes["orbit"] == 3 and bool(cyc.stable.values.all())
    assert (tmp_path / "c_cycles0_cycles.png").exists()


def test_chart_of_the_turret_fpso(tmp_path):
    out = tmp_path / "ch.nc"
    res = run("chart", "garzarios1997-fpso", "--param", "turret.x_L=0.30:0.40:3",
              "--param", "depth_m=800:1200:2", "-o", str(out))
    assert res.returncode == 0, res.stderr
    assert (tmp_path / "ch_chart.png").exists() and "regions found" in res.stdout
    ds = read_dataset(out)
    assert set(ds.region.values.ravel()) <= {"I", "II", "III", "IV", "V"}
    assert "pitchfork" in set(ds.locus_kind.values) and "hopf" in set(ds.locus_kind.values)
    pitchfork = ds.locus_a.values[ds.locus_id.values == list(ds.locus_kind.values).index(
        "pitchfork")]
    assert np.allclose(pitchfork, 0.344036, atol=1e-5)  # the closed-form static limit
    bad = run("chart", "bernitsas1986-spm1", "--param", "current.speed_kn=1:2:3")
    assert bad.returncode == 2 and "exactly two --param" in bad.stderr
    bad = run("chart", "garzarios1997-fpso", "--param", "turret.nope=0.3:0.4:3",
              "--param", "depth_m=800:1200:2")
    assert bad.returncode == 2 and "turret has no field 'nope'" in bad.stderr


def test_chart_of_an_spm_case(tmp_path):
    out = tmp_path / "spm.nc"
    res = run("chart", "bernitsas1986-spm1", "--param", "vessel.fairlead_x_m=20:35:3",
              "--param", "current.speed_kn=1:3:3", "--no-loci", "-o", str(out))
    assert res.returncode == 0, res.stderr
    assert (tmp_path / "spm_chart.png").exists() and "numbers of equilibria" in res.stdout


def test_sweep_command(tmp_path):
    out = tmp_path / "sw.nc"
    res = run("sweep", "bernitsas1986-spm1", "--param", "current.speed_kn=2:3:2",
              "--param", "vessel.fairlead_x_m=25:30:2", "-o", str(out))
    assert res.returncode == 0, res.stderr
    assert "4 points, 0 failed" in res.stdout and out.exists()
    again = run("sweep", "bernitsas1986-spm1", "--param", "current.speed_kn=2:3:2",
                "--param", "vessel.fairlead_x_m=25:30:2", "-o", str(out))
    assert again.returncode == 0  # resumes: everything on disk already
    bad = run("sweep", "bernitsas1986-spm1", "--param", "vessel.beam_m=1:2:2")
    assert bad.returncode == 2 and "no field 'beam_m'" in bad.stderr


def test_every_documented_command_exists():
    res = run("--help")
    assert res.returncode == 0
    for command in ("cases", "equilibria", "stability", "simulate", "plot", "demo", "lines",
                    "statics", "export", "continue", "chart", "sweep"):
        assert command in res.stdout, command


def test_simulate_prints_a_line_failure(tmp_path):
    import yaml

    from moorsim.io import casefile

    raw = yaml.safe_load(casefile.case_text("iea15-semi-decay"))
    cases = Path(casefile.__file__).parent.parent / "cases"
    raw["hydro"]["wamit"] = str((cases / raw["hydro"]["wamit"]).resolve())
    raw["failures"] = [{"line": "L2", "at_s": 10.0}]
    case = tmp_path / "semi.yaml"
    case.write_text(yaml.safe_dump(raw))
    out = tmp_path / "sim.nc"
    res = run("simulate", str(case), "--t-end", "20", "-o", str(out))
    assert res.returncode == 0, res.stderr
    assert "L2 broke at t = 10 s: at 10 s" in res.stdout
    ds = read_dataset(out)
    assert list(ds.event_kind.values) == ["break_L2"]
    assert json.loads(ds.attrs["failures"])[0]["component"] == "L2"
    assert float(ds.fairlead_tension.sel(line="L2")[-1]) == 0.0


def test_simulate_writes_its_default_output_where_no_out_folder_exists(tmp_path):
    # the default result (and its checkpoint) go to out/, which a fresh folder lacks
    # (it crashed with FileNotFoundError on the checkpoint's temporary file)
    res = subprocess.run([sys.executable, "-m", "moorsim", "simulate", "bernitsas1986-spm1",
                          "--t-end", "20"], capture_output=True, text=True, cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    assert (tmp_path / "out" / "bernitsas1986-spm1_simulation.nc").exists()
    assert not list((tmp_path / "out").glob("*.checkpoint.npz*"))
