"""The 3-DOF mooring engine (``line_loads``) and the 6-DOF one (``mooring_load6``) agree
on a level vessel (z = roll = pitch = 0), for every bundled mooring case: the horizontal
load (Fx, Fy, Mz) and the horizontal stiffness in (x, y, yaw).

Turrets: ``mooring_load6`` treats a turret as locked. A free turret's 3-DOF state is
``(x, y, psi, theta)``; with ``theta = psi`` its geometry is the locked one, but the 3-DOF
``total[2]`` is then the moment on the hull through the (frictionless) bearing and
``total[3]`` the moment about the turret axis: the locked hull moment is their sum. So the
locked load is ``S @ total`` and the locked stiffness ``-S @ jacobian @ S.T`` with ``S``
summing the psi and theta rows (moment) and columns (theta = psi moves with psi). The same
case with the turret locked is also compared directly (3 DOF, ``total[:3]``).
"""

from __future__ import annotations

import numpy as np
import pytest

from moorsim import api
from moorsim.io import casefile
from moorsim.lines.statics6 import mooring_load6
from moorsim.lines.system import MooringSystem, line_loads
from moorsim.model.lines import Turret

CASES = sorted(n for n in casefile.bundled_cases() if casefile.case_kind(n) == "mooring")
OFFSETS = [(0.0, 0.0), (3.0, -2.0), (-10.0, 5.0), (25.0, -15.0), (-40.0, 20.0)]  # m
HEADINGS = [0.0, 10.0, -10.0, 30.0, -30.0]  # deg
MAX_UTILISATION = 0.5  # keep a grid point only if every line is below half its MBL

# Loads: measured agreement <= 1e-14 of the horizontal force (moment: of it times the
# system size); rounding only, the same catenary / multi-segment solves in both.
LOAD_RTOL = 1e-9
# Stiffness: 6-DOF central differences (STEP_M, STEP_RAD) against the 3-DOF analytic
# Jacobian (itself central differences with 1e-4 m for multi-segment lines). Measured
# max |K6 - K3| / max |K3| over the kept points: 1.4e-10 (spread), 1.2e-9 (turret, free
# and locked), 5.7e-8 (Wang buoyed line); tolerance 3e-7, about 5 times the worst.
STIFF_RTOL = 3e-7
STEP_M, STEP_RAD = 1e-3, 1e-5


def _sum_turret(n_dof: int) -> np.ndarray:
    """(3, n_dof) map from the 3-DOF state/loads to the locked (x, y, psi) ones."""
    s = np.zeros((3, n_dof))
    s[0, 0] = s[1, 1] = 1.0
    s[2, 2:] = 1.0
    return s


def _grid(ms: MooringSystem) -> list[tuple[float, float, float]]:
    """Level-vessel states (x [m], y [m], psi [rad]) where every line is well within reach."""
    mbl = ms.arrays()["mbl"]
    out = []
    for x, y in OFFSETS:
        for hd in HEADINGS:
            psi = np.radians(hd)
            q = [x, y, psi] + [psi] * (ms.n_dof - 3)
            if np.all(line_loads(ms, q).catenary.fairlead_tension < MAX_UTILISATION * mbl):
                out.append((x, y, psi))
    return out


def _three(ms: MooringSystem, x: float, y: float, psi: float):
    """3-DOF (Fx, Fy, Mz) [N, N m] and stiffness (3, 3) of the locked geometry."""
    ll = line_loads(ms, [x, y, psi] + [psi] * (ms.n_dof - 3))  # theta = psi
    s = _sum_turret(ms.n_dof)
    return s @ ll.total, -s @ ll.jacobian @ s.T


def _six(ms: MooringSystem, x: float, y: float, psi: float):
    """6-DOF (Fx, Fy, Mz) and central-difference (x, y, yaw) stiffness, level vessel."""
    q = np.array([x, y, 0.0, 0.0, 0.0, psi])
    k = np.empty((3, 3))
    for j, (i, h) in enumerate(((0, STEP_M), (1, STEP_M), (5, STEP_RAD))):
        e = np.zeros(6)
        e[i] = h
        k[:, j] = -(mooring_load6(ms, q + e) - mooring_load6(ms, q - e))[[0, 1, 5]] / (2 * h)
    return mooring_load6(ms, q)[[0, 1, 5]], k


def _systems(name: str) -> list[MooringSystem]:
    """The case's system and, with a free turret, the same one with the turret locked."""
    ms = api.load(name).case.mooring
    if ms.turret is None or ms.turret.locked:
        return [ms]
    locked = MooringSystem(ms.depth, ms.lines, Turret(ms.turret.position, locked=True),
                           ms.rho, ms.g)
    return [ms, locked]


def test_every_mooring_case_is_covered():
    assert {"spread3-chain-200m", "turret4-chain-200m", "wang2007-spm-buoy-line"} <= set(CASES)


@pytest.mark.parametrize("name", CASES)
def test_3dof_and_6dof_loads_agree(name):
    for ms in _systems(name):
        grid = _grid(ms)
        assert len(grid) >= 8 and {p[2] for p in grid} - {0.0}  # headings other than 0 too
        size = max(np.abs(ms.arrays()["anchor"][:, :2]).max(), 1.0)
        for x, y, psi in grid:
            three, _ = _three(ms, x, y, psi)
            six, _ = _six(ms, x, y, psi)
            scale = np.hypot(three[0], three[1])
            err = np.abs(six - three) / (scale * np.array([1.0, 1.0, size]))
            assert err.max() <= LOAD_RTOL, (name, ms.turret, x, y, psi, six, three)


@pytest.mark.parametrize("name", CASES)
def test_3dof_and_6dof_stiffness_agree(name):
    for ms in _systems(name):
        for x, y, psi in _grid(ms):
            _, k3 = _three(ms, x, y, psi)
            _, k6 = _six(ms, x, y, psi)
            err = np.abs(k6 - k3).max() / np.abs(k3).max()
            assert err <= STIFF_RTOL, (name, ms.turret, x, y, psi, k6, k3)


def test_free_turret_moment_is_split_between_hull_and_turret():
    # Why the free turret's checks sum the psi and theta rows: total[2] alone is not the
    # locked moment (the lines' moment about the turret axis, total[3], is not zero here).
    ms = api.load("turret4-chain-200m").case.mooring
    assert ms.n_dof == 4
    psi = np.radians(10.0)
    ll = line_loads(ms, [3.0, -2.0, psi, psi])
    six = mooring_load6(ms, [3.0, -2.0, 0.0, 0.0, 0.0, psi])
    assert abs(ll.total[3]) > 1e-3 * abs(ll.total[2])
    assert six[5] == pytest.approx(ll.total[2] + ll.total[3], rel=1e-9)
