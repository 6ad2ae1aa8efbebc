"""Capytaine -> WAMIT files -> moorsim import gives the original database back."""

from __future__ import annotations

import capytaine as cpt
import numpy as np
import pytest
import xarray as xr
from capytaine.io.wamit import export_to_wamit

from moorsim.hydro import hulls, panel
from moorsim.io.wamit import read_wamit, write_wamit

OMEGA = np.array([0.4, 0.8, 1.2, 1.6])
BETA = np.radians([180.0, 90.0])


@pytest.fixture(scope="module")
def barge(tmp_path_factory):
    mesh = hulls.box_barge(20.0, 8.0, 3.0, omega_max=1.6)
    return mesh, panel.solve(mesh, OMEGA, BETA, reference_point=(0, 0, 0),
                             center_of_mass=(0, 0, 0), lid=None,
                             cache_dir=tmp_path_factory.mktemp("cache"))


def _rel(a, b):
    a, b = np.nan_to_num(np.asarray(a)), np.nan_to_num(np.asarray(b))
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


def test_panel_database_through_moorsims_wamit_files(barge, tmp_path):
    _, ds = barge
    back = read_wamit(write_wamit(ds, tmp_path / "barge"))
    for name in ("added_mass", "radiation_damping", "excitation_force",
                 "hydrostatic_stiffness"):
        assert _rel(back[name].values, ds[name].values) < 1e-6, name


def test_capytaines_own_wamit_export_is_read_back(barge, tmp_path):
    mesh, ds = barge
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)),
                            center_of_mass=(0, 0, 0))
    body.inertia_matrix = body.compute_rigid_body_inertia()
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness()
    test = xr.Dataset(coords={"omega": OMEGA, "wave_direction": BETA,
                              "radiating_dof": list(body.dofs), "water_depth": [np.inf],
                              "rho": [1025.0], "g": [9.81]})
    cds = cpt.BEMSolver().fill_dataset(test, body, progress_bar=False,
                                       hydrostatics=True)
    export_to_wamit(cds, str(tmp_path / "capy"), exports=("1", "3", "hst"))
    back = read_wamit(tmp_path / "capy", rho=1025.0, g=9.81, ulen=1.0)
    order3 = ("omega", "wave_direction", "influenced_dof")
    assert _rel(back.excitation_force.transpose(*order3).values,
                cds.excitation_force.transpose(*order3).values) < 1e-6
    hst = ("influenced_dof", "radiating_dof")
    assert _rel(back.hydrostatic_stiffness.transpose(*hst).values,
                cds.hydrostatic_stiffness.transpose(*hst).values) < 1e-6
    # Capytaine 3.0.0 writes the .1 with I the moving mode (WAMIT: I the force mode), so
    # its matrices come back transposed; transposed back they are the original to 1e-6
    rad = ("omega", "radiating_dof", "influenced_dof")
    for name in ("added_mass", "radiation_damping"):
        swapped = back[name].transpose("omega", "influenced_dof", "radiating_dof").values
        assert _rel(swapped, cds[name].transpose(*rad).values) < 1e-6, name
    # and the panel database of moorsim is Capytaine's (the same solve)
    assert _rel(ds.added_mass.transpose(*rad).values, cds.added_mass.transpose(*rad).values
                ) < 1e-12


def test_capytaine_netcdf_is_imported(barge, tmp_path):
    from capytaine.io.xarray import save_dataset_as_netcdf

    from moorsim.io.hydro_sources import from_source

    mesh, ds = barge
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)),
                            center_of_mass=(0, 0, 0))
    test = xr.Dataset(coords={"omega": OMEGA, "wave_direction": BETA,
                              "radiating_dof": list(body.dofs), "water_depth": [np.inf],
                              "rho": [1025.0], "g": [9.81]})
    cds = cpt.BEMSolver().fill_dataset(test, body, progress_bar=False, hydrostatics=False)
    path = tmp_path / "capy.nc"
    save_dataset_as_netcdf(path, cds)  # Capytaine's own NetCDF writer
    back = from_source(str(path))
    rad = ("omega", "radiating_dof", "influenced_dof")
    for name in ("added_mass", "radiation_damping"):
        assert _rel(back[name].transpose(*rad).values, ds[name].transpose(*rad).values) < 1e-12
    order3 = ("omega", "wave_direction", "influenced_dof")
    assert _rel(back.excitation_force.transpose(*order3).values,
                ds.excitation_force.transpose(*order3).values) < 1e-12
    assert back.attrs["rho"] == 1025.0 and np.isinf(back.attrs["water_depth"])
