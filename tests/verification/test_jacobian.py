"""Complex-step Jacobian against central finite differences (and the reverse check)."""

from __future__ import annotations

import numpy as np
import pytest

from moorsim.analysis.equilibria import find_equilibria


def _states(system, rng, count=5):
    eqs, _ = find_equilibria(system)
    scale = system.state_scales()
    out = list(eqs)
    for _ in range(count):
        base = eqs[rng.integers(len(eqs))]
        out.append(base + rng.normal(0.0, 0.02, 6) * scale)
    return out


@pytest.mark.parametrize("n", range(1, 7))
def test_complex_step_matches_central_differences(spm, n):
    system = spm(n).system
    rng = np.random.default_rng(n)
    for x in _states(system, rng):
        cs = system.jacobian(x, method="complex-step")
        fd = system.jacobian(x, method="central")
        scale = np.abs(cs).max(axis=1, keepdims=True)
        # central differences with relative step 1e-6: truncation ~1e-12, rounding ~1e-10
        assert np.all(np.abs(cs - fd) <= 1e-6 * scale + 1e-12), (n, x)


def test_jacobian_with_wind_and_drift(spm):
    from moorsim import api

    loaded = api.load("bernitsas1986-spm4", [
        "wind={speed_mps: 15, direction_deg: 160, transverse_area_m2: 300,"
        " lateral_area_m2: 900, coefficients: {attack_deg: [0, 90, 180, 270],"
        " cx: [-0.8, 0.0, 0.6, 0.0], cy: [0.0, 0.9, 0.0, -0.9], cz: [0.0, 0.05, 0.0, -0.05]}}",
        "drift={force_N: 20000, direction_deg: 200, moment_Nm: 1.0e5}",
    ])
    system = loaded.system
    eqs, _ = find_equilibria(system)
    assert len(eqs) >= 1
    for x in eqs:
        assert np.abs(system.residual(x)).max() < 1e-8
        cs = system.jacobian(x)
        fd = system.jacobian(x, method="central")
        assert np.allclose(cs, fd, rtol=1e-5, atol=1e-10 * np.abs(cs).max())
