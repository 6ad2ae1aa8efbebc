"""Hull forms from a table of offsets (moorsim.hydro.offsets): the bundled BSRA C_B 0.80
parent read as its own sectional-area column says, Lackenby's variation, and the panel
mesh of the van Oortmerssen tanker on it (issue 13, item 5: the realistic hull)."""

from __future__ import annotations

import numpy as np
import pytest

from moorsim.errors import CaseError
from moorsim.hydro import offsets as of
from moorsim.hydro.hulls import check_mesh


@pytest.fixture(scope="module")
def bsra():
    return of.read_offsets("bsra-cb080")


def test_the_offsets_integrate_to_the_tables_own_sectional_areas(bsra):
    # an identity of the reading (half-breadths x MaxBm, stations from the FP): the
    # trapezoidal section areas over the midship one against the table's SAR column,
    # measured within 0.0055 (station 2) at every station but the AP, where the SAR
    # column says 0.10 and the offsets 0.02 (its immersed transom: a slip of the
    # table or an area that includes the rudder; not used)
    area = of.section_areas(bsra) / of.coefficients(bsra)["midship"]
    assert np.max(np.abs(area[:-1] - bsra.sar[:-1])) < 0.007
    assert area[-1] == pytest.approx(0.02, abs=0.005) and bsra.sar[-1] == 0.1


def test_the_parent_is_the_series_c_b_0_80_form(bsra):
    # the series' nominal C_B 0.80: measured 0.7957 (trapezoidal rule over the 25
    # stations), C_M 0.9906, the LCB 2.51 % L forward of midships
    c = of.coefficients(bsra)
    assert c["block"] == pytest.approx(0.80, abs=0.006)
    assert c["midship"] == pytest.approx(0.9906, abs=1e-4)
    assert c["lcb"] == pytest.approx(0.0251, abs=5e-4)


def test_lackenbys_variation_sets_the_prismatic_and_keeps_the_sections(bsra):
    # 1 - C_P variation: exact for the trapezoidal rule (the station map is linear in
    # each half-body); measured C_P to 1e-15, C_M unchanged, the LCB 2.51 -> 1.86 % L
    fuller = of.with_prismatic(bsra, 0.85804)
    c = of.coefficients(fuller)
    assert c["prismatic"] == pytest.approx(0.85804, abs=1e-12)
    assert c["midship"] == of.coefficients(bsra)["midship"]
    assert c["block"] == pytest.approx(0.85, abs=1e-5)
    assert np.all(np.diff(fuller.station) > 0)
    with pytest.raises(CaseError, match="prismatic_coefficient"):
        of.with_prismatic(bsra, 0.99)


def test_the_tanker_mesh_is_closed_and_displaces_table_i(bsra):
    # the thesis's particulars (310 x 47.17 x 18.9 m, OTC Table I 235 000 m^3): the
    # panelled volume against L B T C_B of the table, measured +0.02 % (6 m panels);
    # closed, consistently oriented, port/starboard symmetric
    fuller = of.with_prismatic(bsra, 0.85804)
    mesh = of.offsets_hull(fuller, 310.0, 47.17, 18.9, panel_size=6.0)
    report = check_mesh(mesh)
    expect = 310.0 * 47.17 * 18.9 * of.coefficients(fuller)["block"]
    assert report.volume == pytest.approx(expect, rel=2e-3)
    assert report.volume == pytest.approx(235_000.0, rel=5e-3)
    v = mesh.vertices
    assert v[:, 0].max() == pytest.approx(155.0) and v[:, 0].min() == pytest.approx(-155.0)
    assert v[:, 2].min() == pytest.approx(-18.9) and v[:, 2].max() <= 1e-9
    assert np.allclose(np.sort(v[:, 1]), np.sort(-v[:, 1]))


def test_bad_offsets_are_refused_in_one_line(tmp_path):
    with pytest.raises(CaseError, match="neither a bundled table"):
        of.read_offsets("no-such-table")
    bad = tmp_path / "bad.csv"
    bad.write_text("station,0,1\n0,0,0\n2,0.5,0.5\n1,1,1\n")  # stations not increasing
    with pytest.raises(CaseError, match="must increase"):
        of.read_offsets(str(bad))
    bad.write_text("station,0,1\n0,0,x\n")
    with pytest.raises(CaseError, match="not an offsets table"):
        of.read_offsets(str(bad))


def test_the_bundled_hydro_case_builds_its_hull():
    from moorsim.io.hydro_case import hull_mesh, load_spec

    spec = load_spec("vanoortmerssen-tanker-bsra")
    mesh = hull_mesh(spec, "vanoortmerssen-tanker-bsra", 1.2)
    assert check_mesh(mesh).volume == pytest.approx(235_000.0, rel=5e-3)
