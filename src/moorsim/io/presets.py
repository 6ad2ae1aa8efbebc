"""Preset: the turret FPSO tanker of Garza-Rios & Bernitsas (1997), built for a water
depth, horizontal pretension and turret position (their Fig. 3 set-up); the bundled case
``garzarios1997-fpso`` describes the same vessel as a case file.

Data (shared/data/garzarios1997/tms_data.json): L_wl 259.4 m, B 43.1 m (medium
confidence), T 16.13 m, C_B 0.83, displacement 153 740 t, turret diameter 22.5 m (medium);
4 legs 90 deg apart at +-45 deg to the current (the paper's alpha = 0), length 5 h,
w = 1510 N/m, ABS 5159 kN, current 2 kn. The paper's fifth-order derivatives are not
public: the hull loads are Leite et al. (1998) with C_Y = 0.754 (Hoerner's curve at
B/2T = 1.336), l_Y = 0.05 L and S = 16 393 m^2 (an estimate). ASSUMED (not in the paper):
added masses and yaw inertia from Clarke (1983) and the radius of gyration 0.25 L, legs
with EA = 1e10 N (stiff, as the paper's inextensible legs), fairleads at the keel,
turret inertia 1e9 kg m^2 and bearing damping 1e9 N m s/rad (the paper neglects tau).
The pretension P_H sets each anchor's radius so that the as-moored leg carries HF = P_H.
"""

from __future__ import annotations

import math

import numpy as np

from ..conventions import KNOT
from ..lines.legs import spread_legs
from ..model.hull import HullInertia
from ..model.lines import LineType
from ..model.moored import MooredCase
from ..physics.added_mass import clarke_added_masses
from ..physics.current_loads import LeiteCurrentModel
from ..system.moored import MooredSystem

L, B, T, CB = 259.4, 43.1, 16.13, 0.83
MASS = 153_740e3
ABS_N = 5159e3
W = 1510.0
EA = 1e10
RHO = 1025.0
CURRENT = LeiteCurrentModel(L, B, T, CB, 16393.0, 0.754, 0.05, RHO)


def fpso_case(depth_m: float, pretension_pct_abs: float, turret_x_L: float,
              current_kn: float = 2.0) -> MooredCase:
    """The FPSO at depth [m], horizontal pretension [% ABS], turret position [x/L from
    midship = CG]; current towards -x (the ship aligned heads +x)."""
    a22, a66 = clarke_added_masses(L, B, T, CB)
    hull = HullInertia(MASS, MASS * (0.25 * L) ** 2, 0.05 * MASS, a22, a66)
    leg = LineType("GR97 leg", 0.1, 0.1, W / 9.80665 + RHO * math.pi / 4 * 0.01, EA, ABS_N)
    fair_z, radius = -T, 11.25
    angles = [math.radians(d) for d in (45.0, 135.0, 225.0, 315.0)]
    mooring = spread_legs(depth_m, angles, 5.0 * depth_m, leg,
                          pretension_pct_abs / 100.0 * ABS_N, turret_x_L * L, radius, fair_z,
                          RHO, turret_inertia_kgm2=1e9, turret_damping_Nmsprad=1e9)
    return MooredCase(f"garzarios1997-fpso h={depth_m:g} PH={pretension_pct_abs:g}%",
                      hull, mooring, CURRENT, current_kn * KNOT, np.pi)


def fpso_system(depth_m: float, pretension_pct_abs: float, turret_x_L: float,
                current_kn: float = 2.0) -> MooredSystem:
    """The assembled system of :func:`fpso_case`."""
    return MooredSystem(fpso_case(depth_m, pretension_pct_abs, turret_x_L, current_kn))


def classify_point(depth: float, pretension: float, turret_x_L: float) -> tuple[str, float]:
    """Region label (I-V) of the paper's FPSO and the off-axis heading of B [rad]."""
    from ..analysis.equilibria import find_equilibria
    from ..system.regions import classify_equilibria

    system = fpso_system(depth, pretension, turret_x_L)
    return classify_equilibria(system, find_equilibria(system)[0])


def hopf_test(turret_x_L: float, depth: float, pretension: float) -> float:
    """Real part [1/s] of the aligned equilibrium A's least stable complex eigenvalue
    pair: the test function of the FPSO's Hopf boundary."""
    from ..analysis.equilibria import find_equilibria

    system = fpso_system(depth, pretension, turret_x_L)
    a = find_equilibria(system)[0][0]
    lam = np.linalg.eigvals(system.jacobian(a))
    pairs = lam[np.abs(lam.imag) > 1e-9 * np.abs(lam).max()]
    return float(pairs.real.max())
