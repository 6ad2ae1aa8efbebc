"""Every equilibrium is found, including nearly coincident ones near a fold.

For the barge without propeller plus a yaw moment a1 (prime units), the heading balance is
the cubic (39) of Bernitsas & Papoulias (1986), a5 s^3 + a3 s + a1 = 0 with s = sin(psi),
a3 = xp'Y_v' - N_v', a5 = (xp'Y_vvv' - N_vvv')/6 (X terms do not enter). Its roots are the
closed-form reference; near the fold (discriminant 0) two roots come closer than the
heading scan's grid cell.
"""

from __future__ import annotations

import numpy as np
import pytest

from moorsim import api
from moorsim.analysis.equilibria import equilibria
from moorsim.system.spm_scan import GRID

_VESSEL = api.load("bernitsas1986-spm3").case.vessel
XP = _VESSEL.fairlead_x_m / _VESSEL.length_m  # 0.505 (Table 3) as rounded in the case file
YV, NV, YVVV, NVVV = -0.01153, -0.007285, -0.3005, -0.009669
A3, A5 = XP * YV - NV, (XP * YVVV - NVVV) / 6.0
A1_FOLD = np.sqrt(-4.0 * A3**3 / (27.0 * A5))  # double root where a1 = +-A1_FOLD


def _expected(a1: float) -> np.ndarray:
    s = np.roots([A5, 0.0, A3, a1])
    s = np.sort(s[np.abs(s.imag) < 1e-12].real)
    return np.arcsin(s[np.abs(s) < 1.0])


@pytest.mark.parametrize("fraction", [0.0, 0.5, 0.9, 0.99, 0.9999, 0.999999, 1.0001, 1.5])
def test_cubic_roots_all_found(fraction):
    a1 = float(-fraction * A1_FOLD)
    loaded = api.load("bernitsas1986-spm3", [f"vessel.manoeuvring.propeller.N.0={a1!r}"])
    ds = equilibria(loaded.system)
    expected = _expected(a1)
    ours = np.sort(ds.psi.values)
    assert ours.size == expected.size, (fraction, ours, expected)
    assert np.allclose(ours, expected, atol=1e-9)
    if fraction == 0.999999:  # two roots closer together than one scan cell
        gap = np.min(np.diff(expected))
        assert gap < 2 * np.pi / GRID
