"""Published tables of Bernitsas & Papoulias (1986), Applied Ocean Research 8(1):49-58.

Fitted and predicted entries
----------------------------
The bundled cases carry settings that the paper does not print (marked RECONSTRUCTED in
the case files). Each was fixed on the fewest printed entries it needs; those entries are
FITTED (or SELECTED: a discrete model choice, no number tuned) and are tested on their
own in ``test_table*_fitted_entries``. Every other entry of Tables 1-2 was used for no
setting and is a PREDICTION of the printed data (Table 3, eqs. 48-57) plus those settings:

============================  ==================================================  ========
setting (case files)          fitted / selected on                                 test
============================  ==================================================  ========
barge R' = 0.001387           Table 2 case 3, 1st point, Re lambda_1,2 = -0.0755   fitted
                              (= -R'/(m - X_udot), one entry, one number)
X_vv = -0.00081 (barge)       Table 1 case 3, 2nd/3rd point, y/L = +-0.7131        fitted
                              (a refit on it alone gives -0.000811)
X_vr = -m (no m v r term)     Table 2 case 3, 2nd/3rd point, lambda_3, lambda_4    selected
                              (kept, lambda_4 = -0.806 against -0.660 printed)
Y0 out of the sway balance    Table 1 case 6, y/L = -0.0710 (kept: -0.147)         selected
skeg R' = 1.40 R'_barge       the text ("+40 %"), no table entry                   --
skeg rope constant x 1.40     Table 1 case 4, l/L = 1.0099 (x 1.0: 1.0118)         fitted
tanker R' = 0.000586          Table 1 case 6, T' = 0.00064                         fitted
tanker rope x 1.414,          Table 1 case 6, l/L = 0.1859, and Table 2 case 6,    fitted
lw/L = 0.1800                 Im lambda_1,2 = 3.5840 (two numbers, two entries;
                              lw = 58.5 m is the text's, over Table 3's 0.1796 L)
============================  ==================================================  ========

A refit of X_vr on one entry would not give -m (-0.0163 on lambda_4, -0.0152 on
lambda_3 of case 3, 2nd point): the setting is the structural choice "no m v r term in
surge", which puts both within 1 %, and is kept. The cases 1-2 oblique points, all 1st
points of cases 1-5 and the slow modes of case 6 are therefore predictions; they are not
independent of the settings' *form* (chosen by the original reproduction on all of
Tables 1-2), only of their fitted values.

Tolerances are about twice the measured agreement of each group (measured values in the
comments), never below one unit of the printed 4th decimal (1e-4: the print is rounded to
half of that). Table 2 is tested in Re and Im separately, and the stability class and
the sign of every real part exactly. The skeg cases 4 and 5 come out as the mirror image
(y, psi negated) of the printed point: with a1 fixed by cases 1-2 the model's single root
is negative; eigenvalues are mirror-invariant (data notes, section 5.7).
"""

from __future__ import annotations

import numpy as np
import pytest

from moorsim.analysis.equilibria import equilibria
from moorsim.analysis.stability import classify, eigenvalues, stability

CASE_KEYS = {1: "1 barge, propeller, nylon", 2: "2 barge, propeller, polyester",
             3: "3 barge, nylon (no propeller)", 4: "4 barge, skegs, propeller, nylon",
             5: "5 barge, skegs, propeller, polyester", 6: "6 tanker, propeller, nylon"}
MIRRORED = {4, 5}
PRINT = 1e-4  # one unit of the printed 4th decimal (the print is within half of it)

# -- Table 1 -----------------------------------------------------------------------------
COLUMNS = ("y", "psi", "x", "l", "T")
# entries that fixed a setting: (case, point label) -> columns (see the module docstring)
T1_FITTED = {(3, "2nd,3rd"): {"y"}, (4, "1st"): {"l"}, (6, "1st"): {"y", "l", "T"}}
# predicted entries, tolerance per column. Measured over the 11 points (all predicted
# entries): |dy/L| <= 3.6e-5, |dpsi| <= 4.5e-5, |dx/L| <= 1.04e-4 (case 1, 3rd point),
# |dl/L| <= 7.0e-5 (case 1, 3rd point); T' see _tension_tolerance. Old tolerances: x, y,
# psi 2e-3, l 2e-4.
T1_TOL = {"y": PRINT, "psi": PRINT, "x": 2e-4, "l": 1.5e-4}
# fitted entries: measured |dy/L| 3.0e-6 (case 3), 6.2e-6 (case 6), |dl/L| 1.2e-5
# (case 4), 2.7e-5 (case 6), |dT'| 4.7e-6 (case 6, printed to 5 decimals); each held to
# half a unit of its printed last decimal
T1_FITTED_TOL = {"y": 5e-5, "l": 5e-5, "T": 5e-6}


def _table1_points(tables: dict, n: int) -> list[tuple[str, dict[str, float]]]:
    rows = tables["table1_critical_points"]["cases"][CASE_KEYS[n]]
    points = []
    for label, row in rows.items():
        if not isinstance(row, list):
            continue  # "complex conjugate" / "at infinity": no finite point
        y, psi, x, ell, ten = row
        if isinstance(y, str):  # "+-0.7131": a symmetric pair
            for sign in (1.0, -1.0):
                points.append((label, dict(zip(COLUMNS, (sign * float(y[2:]),
                                                         sign * float(psi[2:]), x, ell, ten),
                                               strict=True))))
        else:
            points.append((label, dict(zip(COLUMNS, row, strict=True))))
    return points


def _table1_matched(spm, paper_tables, n: int) -> list[tuple[str, dict, dict]]:
    """(label, printed, ours) for every printed point, ours mirrored back for 4-5."""
    ds = equilibria(spm(n).system)
    sign = -1.0 if n in MIRRORED else 1.0
    ours = [dict(zip(COLUMNS, (sign * y, sign * p, x, ell, t), strict=True)) for y, p, x, ell, t
            in zip(ds.y_L.values, ds.psi.values, ds.x_L.values, ds.line_length_L.values,
                   ds.tension_nd.values, strict=True)]
    published = _table1_points(paper_tables, n)
    assert len(ours) == len(published)
    out = []
    for label, row in published:
        match = min(ours, key=lambda o: abs(o["y"] - row["y"]) + abs(o["psi"] - row["psi"]))
        out.append((label, row, match))
    return out


@pytest.mark.parametrize("n,count", [(1, 3), (2, 3), (3, 3), (4, 1), (5, 1), (6, 1)])
def test_number_of_finite_equilibria_predicted(spm, n, count):
    # Table 1 / Section II: three real roots for the barge, one (plus a complex pair) with
    # skegs, one finite point (two at infinity) for the tanker. Predicted: the roots of the
    # heading balance (39) depend only on printed data and a1 = N0 - xp Y0 (eq. 40).
    assert equilibria(spm(n).system).sizes["equilibrium"] == count


@pytest.mark.parametrize("n", range(1, 7))
def test_table1_predicted_critical_points(spm, paper_tables, n):
    for label, row, match in _table1_matched(spm, paper_tables, n):
        fitted = T1_FITTED.get((n, label), set())
        for col, tol in T1_TOL.items():
            if col not in fitted:
                assert match[col] == pytest.approx(row[col], abs=tol), (n, label, col)
        if "T" not in fitted:
            assert match["T"] == pytest.approx(row["T"], abs=_tension_tolerance(n, label))


@pytest.mark.parametrize("n,label", sorted(T1_FITTED))
def test_table1_fitted_entries(spm, paper_tables, n, label):
    rows = [(row, match) for lab, row, match in _table1_matched(spm, paper_tables, n)
            if lab == label]
    assert rows
    for row, match in rows:
        for col in T1_FITTED[(n, label)]:
            assert match[col] == pytest.approx(row[col], abs=T1_FITTED_TOL[col]), (n, col)


def _tension_tolerance(n: int, label: str) -> float:
    """Predicted T': 5e-5 (half a unit of the printed 4th decimal; measured <= 3.2e-5),
    except where the printed T' disagrees with the printed l/L.

    Case 1/2, 1st point: T' = 0.0014 is printed with l/L = 1.0101 / 1.0019, a length that
    needs T' = 0.00145 under eqs. (15)-(17); we get 0.0014502 (5.02e-5 off the print).
    Cases 4/5: the print 0.0020 is 1.40 x 0.0014 (text: skegs add 40 % resistance) while
    l/L repeats the bare-barge value; with R' = 1.40 R'_barge we get 0.0019464
    (5.36e-5 off the print). Both are allowed 5.5e-5.
    """
    if (n in (1, 2) and label == "1st") or n in MIRRORED:
        return 5.5e-5
    return 5e-5


# -- Table 2 -----------------------------------------------------------------------------
# Predicted eigenvalues, per group: tolerance on |d Re| and on |d Im| each as a fraction
# of that printed part, never below PRINT. Measured (largest |d part| / |printed part|):
GROUP_REL = {
    # rope mode lambda_1,2 at every point: Re <= 0.15 % (case 2, 1st point);
    # Im 0.21-0.23 % low at every barge point (a systematic of the rope-mode frequency)
    ("rope", "re"): 0.003, ("rope", "im"): 0.005,
    # slow modes at the 1st points (near the current axis): Re <= 0.12 % (case 1,
    # lambda_4; case 5 Re lambda_5,6 is 4e-5 off -0.0240, inside the print's rounding),
    # Im lambda_5,6 <= 0.11 % (case 2)
    ("slow 1st", "re"): 0.0025, ("slow 1st", "im"): 0.0025,
    # slow modes at the oblique points of cases 1-2: Re <= 0.62 % (case 2, 2nd point,
    # lambda_4), Im of lambda_3,4 and lambda_5,6 at 2nd points <= 0.07 %
    ("slow oblique", "re"): 0.0125, ("slow oblique", "im"): 0.0015,
    # Im lambda_5,6 at the 3rd points of cases 1-2, a pair close to splitting into two
    # real roots (-0.525 +- 0.110 i): 5.8 % (case 1), 4.3 % (case 2)
    ("near-real pair", "im"): 0.12,
}
# Fitted or selected entries of Table 2 (case, point label, eigenvalue, part) with their
# tolerance: case 3 Re lambda_1,2 fixes R' (measured 4e-5 off -0.0755); case 6
# Im lambda_1,2 fixes the tanker rope (measured +0.05 %, held to 0.1 %); case 3 oblique
# lambda_3, lambda_4 selected X_vr = -m (no value tuned; measured +0.89 % and -0.98 %,
# held to 2 %; with the m v r term kept lambda_4 is 22 % off)
T2_FITTED = {(3, "1st", "l12", "re"): PRINT, (6, "1st", "l12", "im"): 0.001 * 3.584,
             (3, "2nd,3rd", "l3", "re"): 0.02 * 0.363,
             (3, "2nd,3rd", "l4", "re"): 0.02 * 0.66}
# the stability class of every printed point, read off the printed signs
T2_CLASS = {(1, "1st"): ("saddle-spiral", 3), (1, "2nd"): ("stable node-spiral", 0),
            (1, "3rd"): ("stable spiral", 0), (2, "1st"): ("saddle-spiral", 3),
            (2, "2nd"): ("stable node-spiral", 0), (2, "3rd"): ("stable spiral", 0),
            (3, "1st"): ("saddle-spiral", 3), (3, "2nd,3rd"): ("stable node-spiral", 0),
            (4, "1st"): ("stable node-spiral", 0), (5, "1st"): ("stable node-spiral", 0),
            (6, "1st"): ("unstable spiral", 2)}


def _table2(tables: dict, n: int) -> list[tuple[str, list[tuple[str, complex]]]]:
    """(point label, [(eigenvalue name, lambda)]) with both members of each pair."""
    out = []
    for label, entry in tables["table2_eigenvalues"]["cases"][str(n)].items():
        lam = []
        for name, value in entry.items():
            if isinstance(value, list):
                lam += [(name, complex(value[0], value[1])), (name, complex(value[0], -value[1]))]
            else:
                lam.append((name, complex(value)))
        out.append((label, lam))
    return out


def _points(ds, label: str) -> list[int]:
    """The equilibria of a Table 2 label ("2nd,3rd" in case 3: the mirror pair, both)."""
    return {"1st": [1], "2nd": [2], "3rd": [3], "2nd,3rd": [2, 3]}[label] \
        if ds.sizes["equilibrium"] > 1 else [1]


def _table2_matched(spm, paper_tables, n: int):
    """(point label, equilibrium, name, printed, ours) for every printed eigenvalue."""
    ds = stability(spm(n).system)
    out = []
    for label, published in _table2(paper_tables, n):
        for k in _points(ds, label):
            mine = list(eigenvalues(ds, k))
            assert len(mine) == len(published) == 6
            for name, lam in published:
                j = int(np.argmin([abs(m - lam) for m in mine]))
                out.append((label, k, name, lam, mine.pop(j)))
    return ds, out


def _group(label: str, name: str, part: str) -> tuple[str, str]:
    if name == "l12":
        return "rope", part
    if label == "1st":
        return "slow 1st", part
    if label == "3rd" and name == "l56" and part == "im":
        return "near-real pair", part
    return "slow oblique", part


@pytest.mark.parametrize("n", range(1, 7))
def test_table2_predicted_eigenvalues_re_and_im(spm, paper_tables, n):
    _, rows = _table2_matched(spm, paper_tables, n)
    checked = 0
    for label, _k, name, lam, mine in rows:
        for part, pub, ours in (("re", lam.real, mine.real), ("im", lam.imag, mine.imag)):
            if (n, label, name, part) in T2_FITTED or (part == "im" and pub == 0.0):
                continue
            tol = max(GROUP_REL[_group(label, name, part)] * abs(pub), PRINT)
            assert ours == pytest.approx(pub, abs=tol), (n, label, name, part, pub, ours)
            checked += 1
    assert checked >= 8  # 6 Re and 4 Im per printed point, less the fitted ones


@pytest.mark.parametrize("entry", sorted(T2_FITTED))
def test_table2_fitted_entries(spm, paper_tables, entry):
    n, label, name, part = entry
    _, rows = _table2_matched(spm, paper_tables, n)
    hits = [(lam, mine) for lab, _k, nm, lam, mine in rows if lab == label and nm == name]
    assert hits
    for lam, mine in hits:
        pub, ours = (lam.real, mine.real) if part == "re" else (abs(lam.imag), abs(mine.imag))
        assert ours == pytest.approx(pub, abs=T2_FITTED[entry]), (entry, pub, ours)


@pytest.mark.parametrize("n", range(1, 7))
def test_table2_stability_class_and_real_part_signs(spm, paper_tables, n):
    # exact: the class and unstable count of every point, the sign of every real part
    # and which eigenvalues are real, as printed (a flipped damping fails here whatever
    # the tolerances above)
    ds, rows = _table2_matched(spm, paper_tables, n)
    for label, _k, name, lam, mine in rows:
        assert np.sign(mine.real) == np.sign(lam.real), (n, label, name, lam, mine)
        assert (abs(mine.imag) > 0) == (lam.imag != 0), (n, label, name, lam, mine)
    for label, published in _table2(paper_tables, n):
        expected = T2_CLASS[(n, label)]
        assert classify(np.array([lam for _, lam in published])) == expected  # the print
        for k in _points(ds, label):
            point = ds.sel(equilibrium=k)
            assert (str(point.type.item()), int(point.unstable_count)) == expected, (n, label)
            assert bool(point.stable) == (expected[1] == 0)


def test_reconstructed_settings_follow_from_their_fitted_entries(spm, paper_tables):
    """The fitted settings are what their one entry gives (the docstring's table)."""
    from pathlib import Path

    import yaml
    from scipy.optimize import brentq

    import moorsim.cases
    from moorsim import api

    text = (Path(moorsim.cases.__file__).parent / "bernitsas1986-spm3.yaml").read_text()
    data = yaml.safe_load(text)["vessel"]["manoeuvring"]
    t2 = paper_tables["table2_eigenvalues"]["cases"]
    # R' = -Re lambda_1,2 (m - X_udot) at the symmetric point of case 3 (prime system);
    # the printed -0.0755 is +-5e-5, so R' is known to +-9.2e-7
    m_x = data["mass"] - data["added_mass"]["X_udot"]
    r_prime = -t2["3"]["1st"]["l12"][0] * m_x
    assert -data["hull"]["X"]["u|u|"] == pytest.approx(r_prime, abs=0.5 * PRINT * m_x)

    # X_vv refitted on case 3, 2nd point y/L = 0.7131 alone: -0.000811 (case file -0.00081)
    def y2(xvv: float) -> float:
        loaded = api.load("bernitsas1986-spm3", [f"vessel.manoeuvring.hull.X.vv={xvv}"])
        return float(equilibria(loaded.system).y_L.values[1]) - 0.7131

    assert brentq(y2, -0.002, 0.0, xtol=1e-8) == pytest.approx(data["hull"]["X"]["vv"],
                                                               abs=2e-6)
