"""Units, frames, state names and normalisations used throughout moorsim.

Frames
------
* Earth-fixed: x, y horizontal, z up; origin at the mooring terminal unless stated.
* Body-fixed: x forward, y to port, z up; origin at the centre of gravity (CG).
* Heading ``psi``: angle from earth x to body x, counter-clockwise positive [rad].
* Environmental directions (current, wind, drift) are the direction the flow or force goes
  *towards*, counter-clockwise from earth x [rad]. The seed SPM paper's current along -x is
  direction pi (180 deg).
* Relative velocities ``u``, ``v`` [m/s] are the vessel's velocity relative to the water,
  in body axes; ``r`` [rad/s] is the yaw rate.

Everything inside the library is SI. Case files may give degrees only in keys ending in
``_deg`` and knots only in keys ending in ``_kn``.
"""

from __future__ import annotations

import math

import numpy as np

KNOT = 1852.0 / 3600.0  # m/s per knot
FOOT = 0.3048  # m per foot
POUND_FORCE = 4.4482216152605  # N per lbf
G = 9.80665  # m/s^2

#: The one vocabulary of state names: name -> (unit, long name). Every system draws its
#: state layout from here, so results of every case kind share coordinates.
STATES: dict[str, tuple[str, str]] = {
    "x": ("m", "CG position along earth x"),
    "y": ("m", "CG position along earth y"),
    "psi": ("rad", "heading, counter-clockwise from earth x"),
    "theta": ("rad", "turret angle, counter-clockwise from earth x"),
    "u": ("m/s", "surge velocity relative to water (body axes)"),
    "v": ("m/s", "sway velocity relative to water (body axes)"),
    "r": ("rad/s", "yaw rate"),
    "r_T": ("rad/s", "turret yaw rate"),
    "z": ("m", "heave: reference point along earth z (up) from its rest position"),
    "roll": ("rad", "roll angle (small)"),
    "pitch": ("rad", "pitch angle (small)"),
    "w": ("m/s", "heave velocity"),
    "p": ("rad/s", "roll rate"),
    "q": ("rad/s", "pitch rate"),
}
#: Degree of freedom of each position state (dominant-DOF labels of modes).
DOF_OF_STATE: dict[str, str] = {"x": "surge", "y": "sway", "psi": "yaw", "theta": "turret",
                                "z": "heave", "roll": "roll", "pitch": "pitch"}
#: The six rigid-body DOFs in database order, with their position and velocity states.
DOF6: tuple[str, ...] = ("surge", "sway", "heave", "roll", "pitch", "yaw")
POSITIONS6: tuple[str, ...] = ("x", "y", "z", "roll", "pitch", "psi")
VELOCITIES6: tuple[str, ...] = ("u", "v", "w", "p", "q", "r")
#: Unit and long name of the k-th radiation state of a vessel in waves.
RADIATION_STATE = ("1", "radiation memory state (state-space fit of K(t))")

#: Horizontal-plane SPM state: earth position and heading, relative body velocities.
SPM_STATES: tuple[str, ...] = ("x", "y", "psi", "u", "v", "r")
SPM_STATE_UNITS: dict[str, str] = {k: STATES[k][0] for k in SPM_STATES}
SPM_STATE_LONG_NAMES: dict[str, str] = {k: STATES[k][1] for k in SPM_STATES}


def deg2rad(value: float) -> float:
    """Degrees to radians."""
    return math.radians(value)


def wrap_angle(angle):
    """Wrap an angle [rad] (scalar or array) to the interval [-pi, pi)."""
    return (np.asarray(angle) + np.pi) % (2.0 * np.pi) - np.pi


class PrimeScales:
    """Scales of the prime (nondimensional) system of Bernitsas & Papoulias (1986).

    Lengths by ``L``, velocities by ``U``, time by ``L/U``, forces by ``q L^2`` and moments
    by ``q L^3`` with ``q = rho U^2 / 2``. A Taylor coefficient of ``u^a v^b r^c d^e``
    (``d`` the rudder angle, dimensionless) in a force scales as
    ``rho/2 L^(2+c) U^(2-a-b-c)``; in a moment one more power of ``L``.
    """

    def __init__(self, length_m: float, speed_mps: float, density_kgpm3: float) -> None:
        self.L = float(length_m)
        self.U = float(speed_mps)
        self.rho = float(density_kgpm3)
        self.half_rho = 0.5 * self.rho

    @property
    def force(self) -> float:
        """Force scale [N]: rho/2 L^2 U^2."""
        return self.half_rho * self.L**2 * self.U**2

    @property
    def moment(self) -> float:
        """Moment scale [N m]: rho/2 L^3 U^2."""
        return self.force * self.L

    @property
    def time(self) -> float:
        """Time scale [s]: L/U."""
        return self.L / self.U

    def mass(self, length_power: int = 3) -> float:
        """Mass-like scale rho/2 L^p [kg, kg m, kg m^2 for p = 3, 4, 5]."""
        return self.half_rho * self.L**length_power

    def coefficient(self, n_uv: int, n_r: int, moment: bool) -> float:
        """Scale of a Taylor coefficient with ``n_uv`` factors of u or v and ``n_r`` of r."""
        power_l = 2 + n_r + (1 if moment else 0)
        return self.half_rho * self.L**power_l * self.U ** (2 - n_uv - n_r)
