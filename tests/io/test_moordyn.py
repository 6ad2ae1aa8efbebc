"""MoorDyn input files: reading (v1 and v2 layouts), writing, round trips."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from moorsim import CaseError, Unsupported, api
from moorsim.io.moordyn import read_moordyn, write_moordyn
from moorsim.lines.system import line_loads

OC3 = Path(__file__).parents[1] / "data" / "oc3_hywind_moordyn_v1.txt"


def test_read_oc3_hywind_v1_file():
    # MoorDyn tests/Mooring/lines.txt (OC3-Hywind); static line-1 solution with g 9.80665:
    # H 736.94 kN, V 535.73 kN (shared/data/peers reference file, section 6)
    ms = read_moordyn(OC3)
    assert len(ms.lines) == 3 and ms.depth == 320.0 and ms.rho == 1025.0
    lt = ms.lines[0].line_type
    assert (lt.d_vol, lt.mass_per_m, lt.ea, lt.cd_normal) == (0.09, 77.7066, 384.243e6, 1.6)
    loads = line_loads(ms, [0.0, 0.0, 0.0])
    # measured -0.0011 / -0.0022 kN; held to 0.005 kN (half the printed 0.01 kN; was 0.01)
    assert loads.catenary.HF[0] / 1e3 == pytest.approx(736.94, abs=0.005)
    assert loads.catenary.VF[0] / 1e3 == pytest.approx(535.73, abs=0.005)


@pytest.mark.parametrize("case", ["spread3-chain-200m", "turret4-chain-200m",
                                  "wang2007-spm-buoy-line"])
def test_round_trip_through_moordyn(case, tmp_path):
    mooring = api.load(case).case
    path = write_moordyn(mooring.mooring, tmp_path / "lines.dat", title=case)
    back = read_moordyn(path)
    if mooring.mooring.turret is None:
        assert back.lines == mooring.mooring.lines  # names, types, segments, buoys
    assert back.depth == mooring.mooring.depth and back.g == mooring.mooring.g
    again = read_moordyn(write_moordyn(back, tmp_path / "again.dat"))
    assert again.lines == back.lines


def test_moordyn_file_through_the_cli_reader(tmp_path):
    mooring = api.load(str(OC3)).case
    assert mooring.name == OC3.stem and len(mooring.mooring.lines) == 3
    q = np.zeros(3)
    # symmetric, to the rounding of the file's coordinates
    assert np.allclose(line_loads(mooring.mooring, q).total[:2], 0.0, atol=200.0)


def test_bad_moordyn_files(tmp_path):
    text = OC3.read_text()
    bad = tmp_path / "bad.txt"
    bad.write_text(text.replace("1     main      902.2", "1     rope      902.2"))
    with pytest.raises(CaseError, match="line 1 uses unknown type 'rope'"):
        read_moordyn(bad)
    bad.write_text(text.replace("320      WtrDpth", ""))
    with pytest.raises(CaseError, match="OPTIONS has no WtrDpth"):
        read_moordyn(bad)
    row2, row3 = "2     main      902.2     20       2", "3     main      902.2     20       "
    bridle = text.replace("4     Vessel  5.2", "4     Free    5.2").replace(
        row2 + "         5", row2 + "         4").replace(row3 + "3         6",
                                                     row3 + "4         6")
    bad.write_text(bridle)
    with pytest.raises(Unsupported, match="free point 4 joins 3 lines"):
        read_moordyn(bad)
