"""The integrator (DOP853) converges at its nominal order 8 on the SPM equations.

Steps are fixed by capping ``max_step`` at h with tolerances too loose to reject any step;
the end-point error against a tight reference must fall as h^8.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from moorsim.analysis.equilibria import find_equilibria


def test_dop853_order(spm):
    system = spm(4).system
    eq, _ = find_equilibria(system)
    y0 = eq[0] + np.array([0.0, 2.0, 0.03, 0.0, 0.0, 0.0])
    t_end = 600.0
    ref = solve_ivp(system.rhs, (0, t_end), y0, method="DOP853", rtol=1e-13,
                    atol=1e-13 * system.state_scales()).y[:, -1]
    scale = system.state_scales()
    errors, steps = [], [20.0, 10.0, 5.0]
    for h in steps:
        sol = solve_ivp(system.rhs, (0, t_end), y0, method="DOP853", first_step=h,
                        max_step=h, rtol=1e3, atol=1e3 * scale)
        assert np.all(np.diff(sol.t)[:-1] > 0.99 * h)  # really fixed steps
        errors.append(np.max(np.abs(sol.y[:, -1] - ref) / scale))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    # measured: orders 8.2 and 8.3 (errors 2.4e-6, 7.8e-9, 2.5e-11)
    assert np.all(orders > 7.5), (errors, orders)
