"""Compiled (numba) current and wind loads on a hull, for compiled time-domain loops.

Each kernel is the real-arithmetic twin of a Python reference model, evaluated operation
by operation in the same order (the same moduli, branch rules and zero-speed guards), so
that it equals the reference to rounding:

* :func:`current_loads` -- ``model.loads(wx, wy, r)`` of
  :class:`~moorsim.physics.current_loads.LeiteCurrentModel`,
  :class:`~moorsim.physics.current_models.CrossFlowStripModel`,
  :class:`~moorsim.physics.current_models.DerivativeCurrentModel` and
  :class:`~moorsim.physics.hull_damping.LinearDamping`: water velocity ``(wx, wy)``
  relative to the hull at midship [m/s] and yaw rate ``r`` [rad/s], body axes (x forward,
  y to port); surge, sway force [N] and yaw moment about midship [N m].
* :func:`wind_loads` -- ``model.loads(speed, direction, heading)`` of
  :class:`~moorsim.physics.wind_coefficients.OcimfWindModel` (periodic cubic spline of the
  table) and :class:`~moorsim.physics.wind_coefficients.BlendermannWindModel`: wind speed
  [m/s], direction the wind blows towards (earth, counter-clockwise from x) [rad], heading
  [rad]; X, Y [N] and N [N m] about midship in body axes.
* :func:`gust_at` -- :meth:`moorsim.physics.wind.Gusts.at`.

The kernels use numba's numpy error model (a division by zero gives inf/NaN as numpy
does, never an exception), like the reference models' numpy arithmetic.

A model is packed once on the Python side by :func:`current_data` / :func:`wind_data`
into a :class:`CurrentData` / :class:`WindData` whose fields have the same numba types for
every model kind, so one compiled specialisation serves all of them.

``CurrentData.par`` layouts (SI):

* kind 0 (none): empty;
* kind 1 (Leite): ``[L, B, T, C_B, S, C_Y, l_Y/L, rho, nu]``;
* kind 2 (cross-flow strip): ``[L, B, T, C_B, S, C_D, lift (1.0 or 0.0), rho, nu]`` with
  ``C_D`` the coefficient the model uses (given, or Hoerner's at B/2T);
* kind 3 (derivative expansion): ``[L]``; the terms are in ``coef`` (coefficient divided
  by the Taylor factorial, zero terms dropped), ``powers`` (exponents of
  ``u, v, r, d, |u|, |v|, |r|``, the seven factors of
  :class:`~moorsim.model.monomial.Monomial`) and ``row`` (0 X, 1 Y, 2 N), in the order of
  the X, Y, N expansions;
* kind 4 (linear damping): ``[b11, b22, b66]``.

``WindData.par`` layouts (SI):

* kind 0 (none): empty;
* kind 1 (OCIMF table): ``[rho_air, A_T, A_L, L]``; ``knots`` (n+1,) and ``c`` (4, n, 3),
  the piecewise coefficients of the C_X, C_Y, C_N splines (scipy's ``CubicSpline.c``);
* kind 2 (Blendermann): ``[rho_air, A_F, A_L, L_oa, C_Dt, C_DlAF_bow, C_DlAF_stern,
  delta, kappa, s_L]``.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba
import numpy as np

from ..errors import CaseError
from ..model.vessel import ForceExpansion
from .current_loads import LeiteCurrentModel
from .current_models import CrossFlowStripModel, DerivativeCurrentModel
from .hull_damping import LinearDamping
from .wind_coefficients import BlendermannWindModel, OcimfWindModel, _ocimf_splines

TWO_PI = 2.0 * math.pi
N_FACTORS = 7  # u, v, r, d, |u|, |v|, |r|

CURRENT_NONE, CURRENT_LEITE, CURRENT_STRIP, CURRENT_DERIVATIVES, CURRENT_LINEAR = range(5)
WIND_NONE, WIND_TABLE, WIND_BLENDERMANN = range(3)


class CurrentData(NamedTuple):
    """A current (hull) load model for :func:`current_loads` (see the module docstring
    for ``kind`` and the layout of ``par``)."""

    kind: int
    par: np.ndarray  # float64 (p,)
    coef: np.ndarray  # float64 (m,)
    powers: np.ndarray  # int64 (m, 7)
    row: np.ndarray  # int64 (m,)


class WindData(NamedTuple):
    """A wind load model for :func:`wind_loads` (see the module docstring for ``kind``
    and the layout of ``par``)."""

    kind: int
    par: np.ndarray  # float64 (p,)
    knots: np.ndarray  # float64 (n+1,)
    c: np.ndarray  # float64 (4, n, 3)


def _f64(values: object) -> np.ndarray:
    return np.ascontiguousarray(np.asarray(values, dtype=np.float64).reshape(-1))


def _current(kind: int, par: object, coef: object = (), powers: object = None,
             row: object = ()) -> CurrentData:
    pw = (np.zeros((0, N_FACTORS), np.int64) if powers is None
          else np.ascontiguousarray(np.asarray(powers, np.int64).reshape(-1, N_FACTORS)))
    return CurrentData(int(kind), _f64(par), _f64(coef), pw,
                       np.ascontiguousarray(np.asarray(row, np.int64).reshape(-1)))


def _leite(m: LeiteCurrentModel) -> CurrentData:
    return _current(CURRENT_LEITE, [m.length_m, m.beam_m, m.draft_m, m.block_coefficient,
                                    m.wetted_area_m2, m.cross_flow_cy, m.cross_flow_lever_L,
                                    m.water_density_kgpm3, m.viscosity_m2ps])


def _strip(m: CrossFlowStripModel) -> CurrentData:
    return _current(CURRENT_STRIP, [m.length_m, m.beam_m, m.draft_m, m.block_coefficient,
                                    m.wetted_area_m2, m.cd, 1.0 if m.lift else 0.0,
                                    m.water_density_kgpm3, m.viscosity_m2ps])


def _derivatives(m: DerivativeCurrentModel) -> CurrentData:
    coef, powers, row = [], [], []
    for i, exp in enumerate((m.X, m.Y, m.N)):
        if not isinstance(exp, ForceExpansion):
            raise CaseError(f"DerivativeCurrentModel: expansion {'XYN'[i]} is a "
                            f"{type(exp).__name__}, not a ForceExpansion")
        for t in exp.terms:  # as manoeuvring.expansion: coefficient / factorial, no zeros
            if t.coefficient:
                if len(t.powers) != N_FACTORS:
                    raise CaseError(f"DerivativeCurrentModel: monomial {t!r} has "
                                    f"{len(t.powers)} powers, expected {N_FACTORS}")
                coef.append(t.coefficient / t.factorial)
                powers.append(t.powers)
                row.append(i)
    return _current(CURRENT_DERIVATIVES, [m.length_m], coef,
                    np.asarray(powers, np.int64).reshape(-1, N_FACTORS), row)


def _linear(m: LinearDamping) -> CurrentData:
    return _current(CURRENT_LINEAR, [m.surge_Nspm, m.sway_Nspm, m.yaw_Nmsprad])


_CURRENT_BUILDERS = {LeiteCurrentModel: _leite, CrossFlowStripModel: _strip,
                     DerivativeCurrentModel: _derivatives, LinearDamping: _linear}


def current_data(model: object | None) -> CurrentData:
    """The :class:`CurrentData` of a current model (Leite, cross-flow strip, derivative
    expansion, linear damping; None: no load). Exact class match: a subclass (which may
    override ``loads``) or any other object raises :class:`CaseError` naming its class."""
    return _built("current", _CURRENT_BUILDERS, model, lambda: _current(CURRENT_NONE, []))


def _built(what: str, builders: dict, model: object | None, none):
    """``builders[type(model)](model)``, ``none()`` for None, else one CaseError naming
    the class and what is allowed."""
    if model is None:
        return none()
    build = builders.get(type(model))
    if build is None:
        raise CaseError(f"{what} model {type(model).__name__} has no compiled kernel; "
                        f"allowed: None, {', '.join(c.__name__ for c in builders)}")
    return build(model)


def _wind(kind: int, par: object, knots: object = (), c: object = None) -> WindData:
    cc = (np.zeros((4, 0, 3)) if c is None
          else np.ascontiguousarray(np.asarray(c, np.float64)))
    return WindData(int(kind), _f64(par), _f64(knots), cc)


def _ocimf(m: OcimfWindModel) -> WindData:
    splines = _ocimf_splines(m.condition)
    knots = splines[0].x
    for s in splines:
        if s.extrapolate != "periodic" or not np.array_equal(s.x, knots) or s.c.shape[0] != 4:
            raise CaseError(f"OcimfWindModel {m.condition!r}: splines are not periodic "
                            "cubics on common knots")
    return _wind(WIND_TABLE, [m.air_density_kgpm3, m.A_T, m.A_L, m.length_m], knots,
                 np.stack([s.c for s in splines], axis=-1))


def _blendermann(m: BlendermannWindModel) -> WindData:
    return _wind(WIND_BLENDERMANN, [m.air_density_kgpm3, m.A_F, m.A_L, m.L_oa, m.C_Dt,
                                    m.C_DlAF_bow, m.C_DlAF_stern, m.delta, m.kappa, m.s_L])


_WIND_BUILDERS = {OcimfWindModel: _ocimf, BlendermannWindModel: _blendermann}


def wind_data(model: object | None) -> WindData:
    """The :class:`WindData` of a wind model (OCIMF table, Blendermann; None: no load).
    Exact class match: anything else raises :class:`CaseError` naming its class."""
    return _built("wind", _WIND_BUILDERS, model, lambda: _wind(WIND_NONE, []))


# ---------------------------------------------------------------------------------------
# current kernels
# ---------------------------------------------------------------------------------------

@numba.njit(cache=True, error_model="numpy")
def _ittc_friction(speed, length, viscosity):
    """ITTC-57 C_F with form factor 1.25 at ``speed`` [m/s] (Re floored at 1e3)."""
    re = max(speed * length / viscosity, 1e3)
    return 0.09375 / (math.log10(re) - 2.0) ** 2


@numba.njit(cache=True, error_model="numpy")
def _leite_loads(par, wx, wy, r, out):
    """Leite et al. (1998) X, Y [N], N [N m] about midship (par: see module docstring)."""
    big_l, beam, t, cb, area, cy, lever_l, rho, nu = (par[0], par[1], par[2], par[3],
                                                      par[4], par[5], par[6], par[7],
                                                      par[8])
    k = math.pi * t / big_l
    lift_slope = k * (1 + 0.4 * cb * beam / t)
    half_rho = 0.5 * rho
    u = math.sqrt(wx * wx + wy * wy)
    u_safe = u if u > 0 else 1.0
    awx, awy = abs(wx), abs(wy)
    cf = _ittc_friction(u, big_l, nu)
    x = half_rho * big_l * t * (cf * area / (big_l * t) * u * wx
                                - 0.5 * k * wx * wy * wy / u_safe)
    y = half_rho * big_l * t * ((cy - 0.5 * k) * wy * awy + 0.5 * k * math.pow(wy, 3.0)
                                / u_safe + lift_slope * wy * awx)
    lever = ((u + awx) / (2.0 * u_safe)) ** 2
    n = half_rho * big_l * big_l * t * (-lever_l * (cy - 0.5 * k) * wy * awy
                                        - k * wx * wy
                                        - lever * k * (0.5 - 2.4 * t / big_l) * wy * awx)
    c_r = 0.5 * k * (1 - 4.4 * beam / big_l + 0.16 * beam / t)
    c_n = 0.25 * k * (1 + 0.16 * beam / t - 2.2 * beam / big_l)
    y = y + half_rho * t * big_l * big_l * c_r * (-wx) * r
    n = n - half_rho * t * math.pow(big_l, 3.0) * c_n * awx * r
    out[0], out[1], out[2] = x, y, n


@numba.njit(cache=True, error_model="numpy")
def _strip_integrals(v, r, length):
    """``int w|w| dx`` and ``int x w|w| dx`` over -L/2..L/2 for ``w = v + x r`` [m^3/s^2,
    m^4/s^2] (the branches of :func:`moorsim.physics.current_models.strip_integrals`)."""
    half = 0.5 * length
    a, b = v + r * half, v - r * half
    l3 = math.pow(length, 3.0)
    if a * b >= 0:  # no sign change along the hull: a polynomial
        sv = 1.0 if v >= 0 else -1.0
        return (sv * (v * v * length + r * r * l3 / 12.0), sv * v * r * l3 / 6.0)
    aa, ab = abs(a), abs(b)  # a sign change inside: r != 0
    aa3, ab3 = math.pow(aa, 3.0), math.pow(ab, 3.0)
    fa = a * aa3 / 4.0 - v * aa3 / 3.0
    fb = b * ab3 / 4.0 - v * ab3 / 3.0
    return (aa3 - ab3) / (3.0 * r), (fa - fb) / r**2


@numba.njit(cache=True, error_model="numpy")
def _strip_loads(par, wx, wy, r, out):
    """Cross-flow strip X, Y [N], N [N m] about midship (par: see module docstring)."""
    big_l, beam, t, cb, area, cd, lift, rho, nu = (par[0], par[1], par[2], par[3],
                                                   par[4], par[5], par[6], par[7], par[8])
    half_rho = 0.5 * rho
    u = math.sqrt(wx * wx + wy * wy)
    x = half_rho * area * _ittc_friction(u, big_l, nu) * u * wx
    i0, i1 = _strip_integrals(-wy, r, big_l)  # ship's sway velocity relative to water
    y = -half_rho * t * cd * i0
    n = -half_rho * t * cd * i1
    if lift != 0.0:
        k = math.pi * t / big_l
        slope = k * (1 + 0.4 * cb * beam / t)
        awx = abs(wx)
        y = y + half_rho * big_l * t * slope * wy * awx
        n = n + half_rho * big_l**2 * t * (-k * wx * wy
                                           - k * (0.5 - 2.4 * t / big_l) * wy * awx)
    out[0], out[1], out[2] = x, y, n


@numba.njit(cache=True, error_model="numpy")
def _expansion_loads(coef, powers, row, wx, wy, r, out):
    """Taylor expansions at ``u = -wx``, ``v = -wy``, ``r``, rudder ``d = 0 u``:
    X, Y [N], N [N m], summed term by term in the order of the expansions."""
    u, v = -wx, -wy
    d = 0.0 * u
    out[0], out[1], out[2] = 0.0, 0.0, 0.0
    for j in range(coef.shape[0]):
        value = coef[j]
        for i in range(N_FACTORS):
            p = powers[j, i]
            if p:
                if i == 0:
                    factor = u
                elif i == 1:
                    factor = v
                elif i == 2:
                    factor = r
                elif i == 3:
                    factor = d
                elif i == 4:
                    factor = abs(u)
                elif i == 5:
                    factor = abs(v)
                else:
                    factor = abs(r)
                value = value * (factor if p == 1 else math.pow(factor, float(p)))
        out[row[j]] += value


@numba.njit(cache=True, error_model="numpy")
def current_loads(d, wx, wy, r, out):
    """Current (hull) loads of the model ``d`` (:class:`CurrentData`) for the water
    velocity ``(wx, wy)`` relative to the hull at midship [m/s] and the yaw rate ``r``
    [rad/s], body axes: ``out[0] = X`` [N], ``out[1] = Y`` [N], ``out[2] = N`` [N m]
    about midship; ``out`` float64 of at least 3. Equals ``model.loads(wx, wy, r)``."""
    kind = d.kind
    if kind == CURRENT_LEITE:
        _leite_loads(d.par, wx, wy, r, out)
    elif kind == CURRENT_STRIP:
        _strip_loads(d.par, wx, wy, r, out)
    elif kind == CURRENT_DERIVATIVES:
        _expansion_loads(d.coef, d.powers, d.row, wx, wy, r, out)
    elif kind == CURRENT_LINEAR:
        out[0] = d.par[0] * wx
        out[1] = d.par[1] * wy
        out[2] = -d.par[2] * r
    else:
        out[0], out[1], out[2] = 0.0, 0.0, 0.0


# ---------------------------------------------------------------------------------------
# wind kernels
# ---------------------------------------------------------------------------------------

@numba.njit(cache=True, error_model="numpy")
def _interval(knots, x):
    """Index i of the piece holding ``x`` as scipy's PPoly without extrapolation:
    ``knots[i] <= x < knots[i+1]``, the last piece at the last knot, -1 outside or NaN."""
    n = knots.shape[0]
    if not (knots[0] <= x <= knots[n - 1]):
        return -1
    if x == knots[n - 1]:
        return n - 2
    low, high = 0, n - 2
    while low < high:
        mid = (low + high) // 2
        if x < knots[mid]:
            high = mid
        elif x >= knots[mid + 1]:
            low = mid + 1
        else:
            return mid
    return low


@numba.njit(cache=True, error_model="numpy")
def _piece(c, i, j, s):
    """Cubic piece ``i`` of spline ``j`` at ``s`` past its left knot, summed in scipy's
    order: c3 + c2 s + c1 s^2 + c0 s^3."""
    z = s * s
    res = c[3, i, j] + c[2, i, j] * s + c[1, i, j] * z
    return res + c[0, i, j] * (z * s)


@numba.njit(cache=True, error_model="numpy")
def _table_coefficients(knots, c, alpha, out):
    """C_X, C_Y, C_N of periodic splines at the angle of attack ``alpha`` [rad] (any
    real): ``np.mod(alpha, 2 pi)``, then the periodic map of ``CubicSpline``."""
    x = alpha % TWO_PI
    x0 = knots[0]
    x = x0 + (x - x0) % (knots[knots.shape[0] - 1] - x0)
    i = _interval(knots, x)
    if i < 0:
        out[0], out[1], out[2] = np.nan, np.nan, np.nan
        return
    s = x - knots[i]
    for j in range(3):
        out[j] = _piece(c, i, j, s)


@numba.njit(cache=True, error_model="numpy")
def _blendermann_coefficients(par, alpha, out):
    """Blendermann (1994) C_X (on A_F), C_Y (on A_L), C_N (on A_L L_oa) in moorsim axes
    at the angle of attack ``alpha`` [rad] (par: see the module docstring)."""
    a_f, a_l, l_oa = par[1], par[2], par[3]
    c_dt, bow, stern, delta, s_l = par[4], par[5], par[6], par[7], par[9]
    a = alpha + (((alpha + math.pi) % TWO_PI - math.pi) - alpha)  # as _wrap
    abs_a = abs(a)
    cdl_af = bow if abs_a <= 0.5 * math.pi else stern
    cdl = cdl_af * a_f / a_l
    den = 1.0 - 0.5 * delta * (1.0 - cdl / c_dt) * math.sin(2.0 * a) ** 2
    cy = -c_dt * math.sin(a) / den
    out[0] = -cdl_af * math.cos(a) / den
    out[1] = cy
    out[2] = (s_l / l_oa - 0.18 * (abs_a - 0.5 * math.pi)) * cy


@numba.njit(cache=True, error_model="numpy")
def wind_loads(d, speed, direction, heading, out):
    """Wind loads of the model ``d`` (:class:`WindData`) for a wind of ``speed`` [m/s]
    blowing towards ``direction`` [rad] (earth, counter-clockwise from x) on a hull
    heading ``heading`` [rad]: ``out[0] = X``, ``out[1] = Y`` [N], ``out[2] = N`` [N m]
    about midship, body axes; ``out`` float64 of at least 3 (its three entries are used
    for the coefficients first). Equals ``model.loads(speed, direction, heading)``."""
    kind = d.kind
    if kind != WIND_TABLE and kind != WIND_BLENDERMANN:
        out[0], out[1], out[2] = 0.0, 0.0, 0.0
        return
    alpha = direction - heading - math.pi  # attack_angle
    if kind == WIND_TABLE:
        _table_coefficients(d.knots, d.c, alpha, out)
    else:
        _blendermann_coefficients(d.par, alpha, out)
    rho, a_x, a_l, length = d.par[0], d.par[1], d.par[2], d.par[3]
    q = 0.5 * rho * (speed * speed)
    out[0] = q * a_x * out[0]
    out[1] = q * a_l * out[1]
    out[2] = q * a_l * length * out[2]


@numba.njit(cache=True, error_model="numpy")
def gust_at(t, omega, amplitude, phase):
    """Gust [m/s] at time ``t`` [s] of components ``omega`` [rad/s], ``amplitude`` [m/s],
    ``phase`` [rad]: ``sum a cos(omega t + phase)`` (as :meth:`Gusts.at`)."""
    total = 0.0
    for i in range(omega.shape[0]):
        total += amplitude[i] * math.cos(omega[i] * t + phase[i])
    return total
