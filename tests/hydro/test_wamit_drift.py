"""WAMIT second-order files (moorsim.io.wamit_drift): the IEA-15 MW UMaine semi's real
``.12d`` (WAMIT 7, Apache-2.0, tests/data/iea15_wamit) against its raw rows, its
Hermitian symmetry, its diagonal read back through the ``.9`` path and the short-wave
physics; the ``.9``/``.8`` reader on a hand-written file; the phase convention on a tiny
``.12d`` against WAMIT's own definition of the difference-frequency force."""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
import pytest
from hydro_helpers import IEA

from moorsim.errors import ResultFileError
from moorsim.io.wamit import read_wamit
from moorsim.io.wamit_drift import read_mean_drift, read_qtf
from moorsim.physics.wave_loads import qtf_drift
from moorsim.physics.waves import wavenumber

NAME = "IEA-15-240-RWT-UMaineSemi"
RHO, G = 1025.0, 9.80665
RHO_G = RHO * G  # ULEN = 1 m: forces rho g L, moments rho g L^2, both rho g here
needs_12d = pytest.mark.skipif(not (IEA / f"{NAME}.12d").is_file(),
                               reason="IEA-15 .12d file absent")


@pytest.fixture(scope="module")
def iea():
    return read_wamit(IEA / NAME)


def _linked_set(tmp_path: Path, kinds: tuple[str, ...]) -> Path:
    """The IEA first-order files (and the run inputs) linked into ``tmp_path``, without
    the second-order ones."""
    for f in IEA.iterdir():
        if f.suffix not in (".12d", ".md") and f.name != "LICENSE":
            (tmp_path / f.name).symlink_to(f.resolve())
    return tmp_path / NAME


@needs_12d
def test_iea_qtf_values_are_the_raw_rows_redimensionalised(iea):
    # WAMIT rows "PER_i PER_j BETA_i BETA_j I Mod Pha Re Im", nondimensional by rho g L
    # (forces) and rho g L^2 (moments), ULEN = 1 m (the .out header); moorsim's qtf is
    # the conjugate. Lines 1, 5 and 7 of the file, by hand: 1e-12 relative.
    q = iea.qtf.sel(qtf_direction=0.0)
    w25, w30 = 2 * np.pi / 25.13274, 2 * np.pi / 20.94395  # 0.25 and 0.30 rad/s

    def at(w1, w2, dof):
        return complex(q.sel(omega1=w1, omega2=w2, method="nearest").sel(influenced_dof=dof))

    # line 1: 25.133 25.133 0 0 1 ... Re 4.01132E-01 Im 0 (surge mean drift, 0.25 rad/s)
    assert at(w25, w25, "Surge") == pytest.approx(0.401132 * RHO_G, rel=1e-12)
    # line 3: 25.133 25.133 0 0 5 ... Re 4.42218E+01 Im -9.53674E-07 (pitch, N m/m^2)
    assert at(w25, w25, "Pitch") == pytest.approx(complex(44.2218, 9.53674e-7) * RHO_G,
                                                  rel=1e-12)
    # line 7: 20.944 25.133 0 0 1 ... Re 7.66843E-01 Im -2.80962E-01, and its transpose
    t12 = complex(0.766843, 0.280962) * RHO_G
    assert at(w30, w25, "Surge") == pytest.approx(t12, rel=1e-12)
    assert at(w25, w30, "Surge") == pytest.approx(np.conj(t12), rel=1e-12)
    assert q.omega1.size == 46 and iea.qtf.attrs["units"].startswith("N/m^2")


@needs_12d
def test_iea_qtf_is_hermitian(iea):
    # off the diagonal exactly (the file gives omega_i >= omega_j, the rest is its
    # conjugate); on it the file's imaginary parts are round-off: below 1e-6 of the DOF's
    # largest mean drift for surge, heave and pitch (measured 1.3e-8, 1.4e-8, 5.1e-8;
    # sway, roll and yaw, zero by symmetry in head seas, are noise of ~1e-2 N/m^2)
    q = iea.qtf.values[:, :, 0]
    off = ~np.eye(q.shape[0], dtype=bool)
    assert np.array_equal(q[off], np.conj(np.swapaxes(q, 0, 1))[off])
    diag = np.einsum("iid->id", q)
    rel = np.abs(diag.imag).max(axis=0) / np.abs(diag.real).max(axis=0)
    assert np.all(rel[[0, 2, 4]] < 1e-6)


@needs_12d
def test_iea_mean_drift_has_the_sign_and_size_of_short_wave_reflection(iea):
    # head seas (waves towards +x): the surge mean drift pushes the semi down-wave
    # (positive) at every frequency from 0.4 rad/s (at 0.35 rad/s, by the 20 s heave
    # resonance, it is -142 N/m^2: the motions' share changes sign there). Short waves:
    # each vertical column reflects like a wall, (2/3) rho g R per unit amplitude squared
    # (Faltinsen 1990, Sea Loads on Ships and Offshore Structures, ch. 5, the wall-sided
    # short-wave drift integrated over a circle's lit half); the three outer columns
    # (R 6.25 m from the .gdf) take the waves, the 5 m centre column lies in the lee of the
    # up-wave one (same y, larger radius). Mean over 2.0-2.5 rad/s within 15 % of
    # (2/3) rho g 3 x 6.25 = 1.257e5 N/m^2 (measured 1.271e5, +1.2 %).
    d = iea.drift_force.sel(wave_direction=0.0, influenced_dof="Surge")
    d = d[np.isfinite(d.values)]
    assert np.all(d.sel(omega=slice(0.39, None)).values > 0)
    short = float(d.sel(omega=slice(1.99, 2.51)).mean())
    assert short == pytest.approx(2 / 3 * RHO_G * 3 * 6.25, rel=0.15)
    assert iea.attrs["drift_method"] == "WAMIT .12d"


@needs_12d
def test_iea_diagonal_reads_back_through_the_9_layout(iea, tmp_path):
    # the .12d diagonal written as a .9 file (PER BETA1 BETA2 I Mod Pha Re Im, the
    # file's own numbers) gives the same drift_force: exactly, NaN where neither has data
    rows = [line.split() for line in (IEA / f"{NAME}.12d").read_text().splitlines()]
    diag = [r for r in rows if r[0] == r[1]]
    prefix = _linked_set(tmp_path, ())
    Path(f"{prefix}.9").write_text("".join(
        f"{r[0]} {r[2]} {r[3]} {r[4]} {r[5]} {r[6]} {r[7]} {r[8]}\n" for r in diag))
    nine = read_wamit(prefix)
    assert "qtf" not in nine and nine.attrs["drift_method"] == "WAMIT .9"
    np.testing.assert_array_equal(nine.drift_force.values, iea.drift_force.values)


def test_the_9_and_8_readers_on_a_hand_written_file(tmp_path, caplog):
    # two periods, two headings; a bidirectional row is left out; ULEN 2 m: forces
    # rho g L, moments rho g L^2 (1e-12); the old 7-column layout reads alike
    text = ("10.0 0.0 0.0 1 2.0 0.0 2.0 0.0\n"
            "10.0 0.0 0.0 5 3.0 180.0 -3.0 0.0\n"
            "10.0 90.0 90.0 2 1.5 0.0 1.5 0.0\n"
            "10.0 0.0 90.0 1 9.0 0.0 9.0 0.0\n"
            "5.0 0.0 0.0 1 4.0 0.0 4.0 0.0\n"
            "5.0 90.0 90.0 2 2.5 0.0 2.5 0.0\n")
    path = tmp_path / "run.9"
    path.write_text(text)
    with caplog.at_level(logging.INFO):
        w, _, betas, d = read_mean_drift(path, "period", RHO, G, 2.0)
    assert "1 bidirectional rows" in caplog.text
    assert np.allclose(w, 2 * np.pi / np.array([10.0, 5.0])) and list(betas) == [0.0, 90.0]
    assert d[0, 0, 0] == pytest.approx(2.0 * RHO_G * 2.0, rel=1e-12)
    assert d[0, 0, 4] == pytest.approx(-3.0 * RHO_G * 4.0, rel=1e-12)
    assert d[1, 1, 1] == pytest.approx(2.5 * RHO_G * 2.0, rel=1e-12)
    assert np.isnan(d[0, 0, 2]) and np.isnan(d[1, 0, 4])  # rows the file leaves out
    old = tmp_path / "old.8"
    old.write_text("".join(" ".join(r.split()[:2] + r.split()[3:]) + "\n"
                           for r in text.splitlines() if r.split()[1] == r.split()[2]))
    w8, _, b8, d8 = read_mean_drift(old, "period", RHO, G, 2.0)
    np.testing.assert_array_equal(d8, d)


def test_the_qtf_convention_matches_wamits_definition(tmp_path):
    # WAMIT (User Manual, second-order module): eta = Re sum_j A_j exp(i (w_j t - k_j x)),
    # F(t) = Re sum_i sum_j A_i conj(A_j) F-_ij exp(i (w_i - w_j) t). A tiny .12d with
    # the triangle w_i >= w_j only (the transpose is filled in as its conjugate), read and
    # evaluated by moorsim's kernel with a_j exp(i phi_j) = conj(A_j) (its component
    # convention), at a body 7 m down-wave: within 1e-10 of the largest force (measured
    # 3.3e-15; without the conjugation the force at t = 13 s would be 87 N, not 4585 N).
    f11, f22, f21 = 0.3 - 0.0j, 0.5 + 0.0j, 0.2 + 0.4j
    rows = [(8.0, 8.0, f11), (6.0, 8.0, f21), (6.0, 6.0, f22)]
    path = tmp_path / "run.12d"
    path.write_text("".join(f"{a} {b} 0.0 0.0 1 {abs(f)} {np.degrees(np.angle(f))} "
                            f"{f.real} {f.imag}\n" for a, b, f in rows))
    w, _, _, q = read_qtf(path, "period", RHO, G, 1.0)
    assert np.allclose(w, 2 * np.pi / np.array([8.0, 6.0]))
    amp, phi, x = np.array([0.7, 0.4]), np.array([0.5, -1.2]), 7.0
    k = wavenumber(w, np.inf, G)
    big_a = amp * np.exp(-1j * (phi + k * x))  # WAMIT's complex amplitude at the body
    fbar = np.array([[f11, np.conj(f21)], [f21, f22]]) * RHO_G
    for t in np.linspace(0.0, 60.0, 13):
        wamit = np.real(sum(big_a[i] * np.conj(big_a[j]) * fbar[i, j]
                            * np.exp(1j * (w[i] - w[j]) * t)
                            for i in range(2) for j in range(2)))
        ours = qtf_drift(t, x, 0.0, 0.0, w, amp, k, np.zeros(2), phi, q, np.zeros(1),
                         False, 1.0)[0]
        assert ours == pytest.approx(wamit, rel=1e-10, abs=1e-10 * abs(f21) * RHO_G)


def test_a_qtf_missing_a_pair_and_its_transpose_is_refused(tmp_path):
    path = tmp_path / "run.12d"
    path.write_text("8.0 8.0 0 0 1 1 0 1 0\n6.0 6.0 0 0 1 1 0 1 0\n"
                    "4.0 4.0 0 0 1 1 0 1 0\n6.0 8.0 0 0 1 1 0 1 0\n4.0 8.0 0 0 1 1 0 1 0\n")
    with pytest.raises(ResultFileError, match=r"no row for the frequency pair \(6, 4\)"):
        read_qtf(path, "period", RHO, G, 1.0)


def test_a_sum_frequency_file_is_completed_symmetrically(tmp_path):
    path = tmp_path / "run.12s"
    path.write_text("8.0 8.0 0 0 3 1 0 1 0\n6.0 8.0 0 0 3 1 0 0.2 0.4\n"
                    "6.0 6.0 0 0 3 1 0 2 0\n")
    _, _, _, q = read_qtf(path, "period", RHO, G, 1.0, kind="12s")
    assert q[0, 1, 0, 2] == q[1, 0, 0, 2] == pytest.approx((0.2 - 0.4j) * RHO_G)
