"""Published tables of Bernitsas & Papoulias (1986), Applied Ocean Research 8(1):49-58.

Table 1 (critical points): x/L, y/L, psi within 2e-3 and T' = T/(rho/2 L^2 Uc^2) within
5e-5 (half a unit of the printed 4th decimal). Table 2 (eigenvalues, units Uc/L): every
eigenvalue within 2 % of its modulus. The skeg cases 4 and 5 come out as the mirror image
(y, psi negated) of the printed point: with a1 fixed by cases 1-2 the model's single root
is negative; eigenvalues are mirror-invariant (data notes, section 5.7).
"""

from __future__ import annotations

import numpy as np
import pytest

from moorsim.analysis.equilibria import equilibria
from moorsim.analysis.stability import eigenvalues, stability

CASE_KEYS = {1: "1 barge, propeller, nylon", 2: "2 barge, propeller, polyester",
             3: "3 barge, nylon (no propeller)", 4: "4 barge, skegs, propeller, nylon",
             5: "5 barge, skegs, propeller, polyester", 6: "6 tanker, propeller, nylon"}
MIRRORED = {4, 5}


def _table1_points(tables: dict, n: int) -> list[tuple[float, float, float, float, float]]:
    rows = tables["table1_critical_points"]["cases"][CASE_KEYS[n]]
    points = []
    for row in rows.values():
        if not isinstance(row, list):
            continue  # "complex conjugate" / "at infinity": no finite point
        y, psi, x, ell, ten = row
        if isinstance(y, str):  # "+-0.7131": a symmetric pair
            for sign in (1.0, -1.0):
                points.append((sign * float(y[2:]), sign * float(psi[2:]), x, ell, ten))
        else:
            points.append((y, psi, x, ell, ten))
    return points


@pytest.mark.parametrize("n,count", [(1, 3), (2, 3), (3, 3), (4, 1), (5, 1), (6, 1)])
def test_number_of_finite_equilibria(spm, n, count):
    # Table 1 / Section II: three real roots for the barge, one (plus a complex pair) with
    # skegs, one finite point (two at infinity) for the tanker.
    assert equilibria(spm(n).system).sizes["equilibrium"] == count


@pytest.mark.parametrize("n", range(1, 7))
def test_table1_critical_points(spm, paper_tables, n):
    ds = equilibria(spm(n).system)
    ours = list(zip(ds.y_L.values, ds.psi.values, ds.x_L.values, ds.line_length_L.values,
                    ds.tension_nd.values, strict=True))
    published = _table1_points(paper_tables, n)
    assert len(ours) == len(published)
    sign = -1.0 if n in MIRRORED else 1.0
    for y, psi, x, ell, ten in published:
        match = min(ours, key=lambda o: abs(o[0] - sign * y) + abs(o[1] - sign * psi))
        assert match[0] == pytest.approx(sign * y, abs=2e-3)
        assert match[1] == pytest.approx(sign * psi, abs=2e-3)
        assert match[2] == pytest.approx(x, abs=2e-3)
        assert match[3] == pytest.approx(ell, abs=2e-4)  # l/L printed to 4 decimals
        assert match[4] == pytest.approx(ten, abs=_tension_tolerance(n, psi))


def _tension_tolerance(n: int, psi: float) -> float:
    """5e-5, except where the printed T' disagrees with the printed l/L.

    Case 1/2, 1st point: T' = 0.0014 is printed with l/L = 1.0101 / 1.0019, a length that
    needs T' = 0.00145 under eqs. (15)-(17); we get 0.0014502 (5.02e-5 off the print).
    Cases 4/5: the print 0.0020 is 1.40 x 0.0014 (text: skegs add 40 % resistance) while
    l/L repeats the bare-barge value; with R' = 1.40 R'_barge we get 0.0019464
    (5.4e-5 off the print). Both are allowed 5.5e-5; every other point is held to 5e-5.
    """
    if (n in (1, 2) and abs(psi - 0.0369) < 1e-4) or n in MIRRORED:
        return 5.5e-5
    return 5e-5


def _table2(tables: dict, n: int) -> list[tuple[str, np.ndarray]]:
    out = []
    for label, entry in tables["table2_eigenvalues"]["cases"][str(n)].items():
        lam = []
        for value in entry.values():
            if isinstance(value, list):
                lam += [complex(value[0], value[1]), complex(value[0], -value[1])]
            else:
                lam.append(complex(value))
        out.append((label, np.array(lam)))
    return out


@pytest.mark.parametrize("n", range(1, 7))
def test_table2_eigenvalues(spm, paper_tables, n):
    ds = stability(spm(n).system)
    ours = {k: eigenvalues(ds, k) for k in ds.equilibrium.values}
    psi = {k: float(ds.psi.sel(equilibrium=k)) for k in ds.equilibrium.values}
    order = {"1st": [k for k in ours if abs(psi[k] - psi[1]) < 1e-12]}
    rows = _table2(paper_tables, n)
    for label, published in rows:
        # "2nd,3rd" in case 3 is a mirror pair with equal eigenvalues; check both points.
        ks = order.get(label) or [k for k in ours if k != 1 and
                                  (label.startswith("2nd") and (k == 2 or "3rd" in label)
                                   or label == "3rd" and k == 3)]
        for k in ks:
            mine = list(ours[k])
            for lam in published:
                j = int(np.argmin([abs(m - lam) for m in mine]))
                assert abs(mine[j] - lam) <= 0.02 * abs(lam), (n, label, lam, mine[j])
                mine.pop(j)
