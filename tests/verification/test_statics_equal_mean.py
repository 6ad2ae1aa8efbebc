"""Statics of every bundled SPM and jetty case equal the time-domain mean under steady
loads (issue 12): the equilibrium of :mod:`moorsim.analysis.stability` (its Newton
solve of the calm-water residual) against the mean of a simulation released off it,
over the second half of the run (the transient decayed). Waves are switched off (and
gusts: the wind is steady); only stable equilibria have a mean to compare, so a case
whose equilibria are all unstable is skipped by name with the reason, and that reason
is checked (``test_skipped_cases_have_no_stable_equilibrium``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from moorsim import api
from moorsim.analysis.simulate import simulate
from moorsim.analysis.stability import stability
from moorsim.io import casefile, registry
from moorsim.model.case import InitialCondition

# tolerance on the mean - statics of x/L, y/L and psi [rad], about twice the measured
# difference after 200 L/Uc from 2 deg off (measured: 3.6e-8, 3.6e-6, 5.7e-8, 5.5e-5,
# 5.6e-5, 3.5e-8, the largest of the stable equilibria and the three coordinates; cases
# 4 and 5 decay slowest, in yaw)
SPM = {"bernitsas1986-spm1": 1e-7, "bernitsas1986-spm2": 8e-6, "bernitsas1986-spm3": 1.2e-7,
       "bernitsas1986-spm4": 1.2e-4, "bernitsas1986-spm5": 1.2e-4,
       "example-tanker-wind-drift": 7e-8}
JETTY = ("vanoortmerssen-tanker-jetty",)
UNSTABLE = {
    "bernitsas1986-spm6": "its one equilibrium is unstable (the tanker fishtails on a "
                          "limit cycle): no steady mean",
    "wang2007-spm-waves": "its calm-water equilibrium (heading into current and wind, "
                          "the one the statics finds) is unstable in sway-yaw (a real "
                          "root 1.7e-3 1/s and a slow pair of period 2.7e3 s): the run "
                          "leaves it"}


def _kind(name: str) -> str:
    return registry.kind_of(casefile.read_raw(name))


def test_every_bundled_spm_and_jetty_case_is_covered():
    # a case of kind spm, or a vessel on jetty lines or at an SPM, is compared or skipped
    # by name: a new bundled case must be added here
    wanted = set()
    for name in casefile.bundled_cases():
        raw = casefile.read_raw(name)
        kind = registry.kind_of(raw)
        jetty = kind == "vessel" and raw.get("mooring", {}).get("jetty_lines")
        if kind == "spm" or jetty or (kind == "vessel" and "spm" in name):
            wanted.add(name)
    assert wanted == set(SPM) | set(JETTY) | set(UNSTABLE)


def calm(tmp_path: Path, name: str) -> api.Loaded:
    """Bundled vessel case ``name`` without waves and with a steady wind, its file paths
    made absolute (the hydro database or WAMIT files beside the case)."""
    from moorsim.io.vessel_case import base_dir

    raw = casefile.read_raw(name)
    raw.pop("waves", None)
    if "wind" in raw:
        raw["wind"]["spectrum"] = "none"
    for key in ("database", "wamit"):
        if key in raw["hydro"]:
            raw["hydro"][key] = str(base_dir(name) / raw["hydro"][key])
    path = tmp_path / f"{name}-calm.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    return api.load(str(path))


def _cases(names, kind: str) -> list:
    """``names``, then the unstable cases of ``kind`` skipped with their reason."""
    skipped = [pytest.param(n, marks=pytest.mark.skip(reason=f"{n}: {why}"))
               for n, why in UNSTABLE.items() if _kind(n) == kind]
    return [*names, *skipped]


@pytest.mark.parametrize("name", _cases(SPM, "spm"))
def test_spm_statics_are_the_mean_of_a_run(name):
    system = api.load(name).system
    stab = stability(system)
    t_end = 200.0 * system.time_scale()
    stable = np.flatnonzero(stab.stable.values)
    assert stable.size
    scale = np.array([system.length_m, system.length_m, 1.0])
    for k in stable:
        ds = simulate(system, t_end_s=t_end, stab=stab, initial=InitialCondition(
            from_equilibrium=int(k) + 1, dpsi_rad=np.radians(2.0)))
        tail = ds.time.values > t_end / 2
        mean = np.array([ds[v].values[tail].mean() for v in ("x", "y", "psi")])
        eq = np.array([float(stab[v][k]) for v in ("x", "y", "psi")])
        assert np.all(np.abs(mean - eq) / scale < SPM[name]), (k, (mean - eq) / scale)
        assert np.ptp(ds.psi.values[tail]) < np.radians(2.0)  # it did settle


@pytest.mark.slow  # a cold cache derives the bundled database first (63 s in all here)
@pytest.mark.parametrize("name", _cases(JETTY, "vessel"))
def test_calm_vessel_statics_are_the_mean_of_a_run(tmp_path, name):
    # waves off, a steady load off the jetty (2e5 N surge, 1e6 N sway, 2e7 N m yaw: the
    # lines take it, the fenders are clear, so no friction creep); released 5 cm and
    # 5e-4 rad off the statics, 3600 s. Tolerances about twice the measured mean -
    # statics: 5e-5 m in surge and sway (measured 1.2e-5, 2.6e-5: the lightly damped
    # slow modes still swing 2 cm), 1e-7 m or rad in heave, roll, pitch, yaw (measured
    # 1.6e-8, 1.5e-8, 1.8e-9, 4.0e-8), line tensions 1.5e-4 relative (measured 6.5e-5)
    system = calm(tmp_path, name).system.with_params(
        {"steady_fx": 2e5, "steady_fy": 1e6, "steady_mz": 2e7})
    stab = stability(system)
    assert bool(stab.stable[0])
    eq = np.array([float(stab[v][0]) for v in system.state_names])
    ds = simulate(system, t_end_s=3600.0, stab=stab, initial=InitialCondition(
        from_equilibrium=1, dx_m=0.05, dy_m=0.05, dpsi_rad=5e-4))
    tail = ds.time.values > 1800.0
    mean = np.array([ds[v].values[tail].mean() for v in system.state_names[:6]])
    diff = np.abs(mean - eq[:6])
    assert np.all(diff[:2] < 5e-5) and np.all(diff[2:] < 1e-7), diff
    ten = system.outputs(eq[:, None])["jetty_tension"].values[:, 0]
    assert np.all(ten > 1e5) and float(ds.fender_force.max()) == 0.0
    np.testing.assert_allclose(ds.jetty_tension.values[:, tail].mean(axis=1), ten,
                               rtol=1.5e-4)


@pytest.mark.parametrize("name", list(UNSTABLE))
def test_skipped_cases_have_no_stable_equilibrium(tmp_path, name):
    system = (api.load(name) if _kind(name) == "spm" else calm(tmp_path, name)).system
    stab = stability(system)
    assert stab.stable.size and not bool(stab.stable.any()), UNSTABLE[name]
