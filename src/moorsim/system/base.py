"""The one System interface that every case kind implements, and its shared machinery.

A system is a frozen, assembled model with labelled states and named parameters:

* ``state_names`` (from :data:`moorsim.conventions.STATES`), ``param_names``, ``p0``;
* ``rhs(t, y, p)``, ``residual(x, p)``, ``jacobian(x, p)``;
* ``params(p)`` -> mapping, ``with_params(values)`` -> a new system;
* optional hooks: ``outputs(y, p)`` (labelled derived quantities), ``events(p)``,
  ``equilibrium_guesses(p)``, ``equilibrium_labels(states)``, ``region(states, p)``.

``p`` is always optional: ``None`` (the defaults), a mapping of parameter names to values
or an array in the order of ``param_names``. ``with_params`` also takes case fields (dotted
case-file keys such as ``depth_m`` or ``turret.x_L``): a field that maps onto a parameter
is set as that parameter, any other rebuilds the system from the validated case through the
:class:`Rebuilder` that the loader attached (never through text).
"""

from __future__ import annotations

import copy
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, NamedTuple, Protocol, runtime_checkable

import numpy as np

from ..conventions import STATES
from ..errors import CaseError
from ..numerics.jacobian import complex_step_jacobian, finite_difference_jacobian


class Output(NamedTuple):
    """A labelled derived quantity: values (shape of the state's trailing axes, or with
    a leading axis ``dim``), units and long name."""

    values: Any
    units: str
    long_name: str
    dim: str | None = None


@dataclass(frozen=True)
class Guess:
    """A starting point for an equilibrium; ``required``: its failure is an error (else
    the guess is dropped); ``rejected``: why the guess is not a valid equilibrium (it is
    counted, not solved); ``converged``: ``x`` is already an equilibrium, solved by the
    system's own Newton options (not polished again)."""

    x: np.ndarray
    required: bool = True
    label: str = ""
    rejected: str = ""
    converged: bool = False


class Rebuilder(Protocol):
    """Rebuilds a system with case fields changed (made by the loader in ``io``)."""

    def rebuild(self, fields: Mapping[str, float]) -> Any: ...

    def value(self, key: str) -> float: ...

    def validate(self, fields: Mapping[str, float]) -> None: ...

    def alias(self, key: str) -> tuple[str, float] | None: ...


@runtime_checkable
class System(Protocol):
    """What every analysis may use (see the module docstring)."""

    name: str
    state_names: tuple[str, ...]
    param_names: tuple[str, ...]
    p0: np.ndarray
    length_m: float

    def params(self, p=None) -> dict[str, float]: ...

    def with_params(self, values: Mapping[str, float]) -> System: ...

    def rhs(self, t, y, p=None): ...

    def residual(self, x, p=None): ...

    def jacobian(self, x, p=None) -> np.ndarray: ...

    def state_scales(self, p=None) -> np.ndarray: ...


class BaseSystem:
    """Shared machinery of the systems: parameters, Jacobians, default hooks.

    A subclass sets ``name``, ``state_names``, ``param_names``, ``p0`` and ``length_m``
    and implements ``rhs`` and ``state_scales``.
    """

    name: str = ""
    state_names: tuple[str, ...] = ()
    param_names: tuple[str, ...] = ()
    p0: np.ndarray
    length_m: float = 1.0
    rebuilder: Rebuilder | None = None
    _fast: dict[str, float]

    # -- parameters ---------------------------------------------------------------------
    def params(self, p=None) -> dict[str, float]:
        """Parameter values by name: the defaults, updated by ``p`` (mapping or array)."""
        values = dict(zip(self.param_names, self.p0, strict=True))
        if p is None:
            return values
        if isinstance(p, Mapping):
            unknown = set(p) - set(values)
            if unknown:
                raise CaseError(f"unknown system parameter(s) {sorted(unknown)}; "
                                f"allowed: {', '.join(self.param_names)}")
            values.update(p)
            return values
        return dict(zip(self.param_names, np.asarray(p), strict=True))

    def with_params(self, values: Mapping[str, float]) -> BaseSystem:
        """A new system with parameters and/or case fields set (see the module doc)."""
        fast = {k: float(v) for k, v in values.items() if k in self.param_names}
        fields = {k: float(v) for k, v in values.items() if k not in self.param_names}
        system: BaseSystem = self
        for key in list(fields):
            alias = self.rebuilder.alias(key) if self.rebuilder is not None else None
            if alias is not None:
                fast.setdefault(alias[0], fields.pop(key) * alias[1])
        if fields:
            if self.rebuilder is None:
                raise CaseError(f"unknown parameter(s) {sorted(fields)}; allowed: "
                                f"{', '.join(self.param_names)} (case fields need a system "
                                "loaded from a case file)")
            system = self.rebuilder.rebuild(fields)
            fast = {**getattr(self, "_fast", {}), **fast}
        return system._set_fast(fast) if fast else system

    def _set_fast(self, fast: Mapping[str, float]) -> BaseSystem:
        new = copy.copy(self)
        new.__dict__.pop("_jacobians", None)  # a memo of the original's Jacobians
        pv = new.params(dict(fast))
        new.p0 = np.array([pv[n] for n in new.param_names], float)
        new._fast = {**getattr(self, "_fast", {}), **fast}
        return new

    def field_value(self, key: str) -> float:
        """The current value of a parameter or a numeric case field."""
        if key in self.param_names:
            return float(self.params()[key])
        if self.rebuilder is None:
            raise CaseError(f"parameter {key!r} unknown; allowed: {', '.join(self.param_names)}")
        self.rebuilder.check(key)
        alias = self.rebuilder.alias(key)
        if alias is not None and alias[0] in getattr(self, "_fast", {}):
            return float(self.params()[alias[0]] / alias[1])
        return self.rebuilder.value(key)

    # -- the one signature --------------------------------------------------------------
    def rhs(self, t, y, p=None):  # pragma: no cover - every system implements it
        raise NotImplementedError

    def residual(self, x, p=None):
        """Equilibrium residual: the state derivative, zero at an equilibrium."""
        return self.rhs(0.0, x, p)

    def jacobian(self, x, p=None, method: str = "complex-step") -> np.ndarray:
        """d rhs / d y at ``x``: ``complex-step`` (exact to rounding, needs a
        complex-safe ``rhs``) or ``central`` differences."""
        def f(z):
            return self.rhs(0.0, z, p)

        x = np.asarray(x, dtype=float)
        if method == "complex-step":
            return complex_step_jacobian(f, x)
        if method == "central":
            return finite_difference_jacobian(f, x, self.state_scales(p))
        raise CaseError(f"jacobian method {method!r} unknown; allowed: complex-step, central")

    def state_scales(self, p=None) -> np.ndarray:  # pragma: no cover
        raise NotImplementedError

    # -- optional hooks -----------------------------------------------------------------
    def time_scale(self, p=None) -> float:
        """Characteristic time [s] of nondimensional eigenvalues and times."""
        return 1.0

    def outputs(self, y, p=None) -> dict[str, Output]:
        """Labelled derived quantities at state(s) ``y`` (state axis first)."""
        return {}

    def time_outputs(self, t: np.ndarray, y: np.ndarray) -> dict[str, Output]:
        """Derived quantities along a run that depend on time itself (e.g. the wave
        elevation), at times ``t`` (n,) and states ``y`` (n, m)."""
        return {}

    def has_frequency_domain(self) -> bool:
        """True when :mod:`moorsim.analysis.frequency` can linearise the system (a body
        with a hydrodynamic database)."""
        return False

    def line_statics(self, p=None):
        """The hull-less statics of the system's catenary lines: ``(mooring, load)``, the
        :class:`~moorsim.model.lines.MooringSystem` and the steady load ``(Fx, Fy [N],
        Mz [N m])`` (earth) they hold; None (default) where the system has no such
        statics (its static equilibria are those of its own residual)."""
        return None

    def forced(self) -> bool:
        """True when the system is driven by a time-varying load (waves): a simulation
        then reports statistics rather than a verdict on its long-run behaviour."""
        return False

    def events(self, p=None, **options) -> list:
        """Event functions ``g(t, y)`` for simulations (``terminal`` attribute optional;
        ``options`` such as ``tension_limit_N`` override the case's settings)."""
        return []

    def output_step(self, p=None) -> float:
        """Default output step of a simulation [s]: 1/20 of the time scale."""
        return self.time_scale(p) / 20.0

    def integrator(self) -> str:
        """Default integration method (a name of :data:`moorsim.numerics.integrate.METHODS`)."""
        return "DOP853"

    def resumable(self) -> bool:
        """Whether a simulation of this system can be checkpointed and resumed (default:
        yes; a system with state outside its state vector, such as MoorDyn's lines,
        cannot)."""
        return True

    def check_run(self, method: str, checkpoint: bool) -> None:
        """Refuse (CaseError) a simulation with integrator ``method`` (with a
        checkpoint: ``checkpoint``) that this system cannot run (default: any runs)."""

    def memory_kernel(self, dt: float):
        """A convolution's kernel K(t) sampled every ``dt`` [s]; None: the system has
        no convolution memory."""
        return None

    def memory_step_limit(self):
        """(The longest fixed step [s] of a convolution, why); None without one."""
        return None

    def stepper(self, method: str):
        """A compiled fixed-step sweep ``step(t0, y0, h, n) -> states (n, m)`` of
        :meth:`rhs` for ``method`` (one of ``FIXED``; with a convolution memory it takes
        it as a fifth argument), or None (default: the Python scheme calls :meth:`rhs`)."""
        return None

    def equilibrium_guesses(self, p=None) -> list[Guess]:
        """Starting points of the equilibria (default: the origin at rest)."""
        return [Guess(np.zeros(len(self.state_names)))]

    def order_equilibria(self, states: list[np.ndarray], p=None) -> list[np.ndarray]:
        """Equilibria in their presentation order (default: as found)."""
        return states

    def equilibrium_labels(self, states: list[np.ndarray], p=None) -> list[str]:
        """A label per equilibrium (default: its number)."""
        return [str(k) for k in range(1, len(states) + 1)]

    def newton_options(self, p=None) -> dict:
        """Options of :func:`moorsim.numerics.newton.newton` for this system's
        equilibria (default: scaled steps below 1e-11, minimum-norm steps)."""
        return {"scales": self.state_scales(p), "tol": 1e-11, "max_iter": 50,
                "minimum_norm": True}

    def check_equilibrium(self, x: np.ndarray, p=None) -> None:
        """Raise :class:`CaseError` where the system's data cannot describe the
        equilibrium ``x`` (default: they always can)."""

    def utilisation_warnings(self, states: list[np.ndarray], p=None) -> list[str]:
        """Warnings for equilibria whose line loads exceed their breaking strength."""
        return []

    def result_attrs(self, p=None) -> dict:
        """Attributes of result datasets: scales of nondimensional values."""
        return {"length_m": self.length_m, "time_scale_s": self.time_scale(p)}

    def output_coords(self) -> dict[str, list[str]]:
        """Coordinates of the extra dimensions of the outputs (e.g. ``line``)."""
        return {}

    def region(self, states: list[np.ndarray], p=None) -> str:
        """A qualitative region of the parameter space from the equilibria ('' if the
        kind defines none)."""
        return ""

    def rest_state(self, position, p=None) -> np.ndarray:
        """The state at rest over ground at the given positions (default: zero
        velocities)."""
        n = len(self.state_names)
        y = np.zeros(n)
        y[:len(position)] = position
        return y

    def positions(self) -> tuple[str, ...]:
        """The position states (those with a DOF name)."""
        from ..conventions import DOF_OF_STATE

        return tuple(s for s in self.state_names if s in DOF_OF_STATE)

    def state_units(self) -> dict[str, tuple[str, str]]:
        """Unit and long name of every state."""
        from ..conventions import RADIATION_STATE

        return {s: STATES.get(s, RADIATION_STATE) for s in self.state_names}
