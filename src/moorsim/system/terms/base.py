"""What every load term of a vessel is: its frozen data, its Python force, its compiled
kernel and its outputs (the shape of diffrax's ``AbstractTerm``; the sum over a list of
terms is :class:`moorsim.system.terms.assembly.Terms`).

A term is built once from the case (its frozen model data) and answers, for a state ``y``
(positions ``x, y, z, roll, pitch, psi``, body velocities ``u, v, w, p, q, r`` relative
to the water, then the radiation states) at time ``t`` [s] with the parameters ``pv``
(a mapping: current, wind, steady load, wave scale):

* :meth:`Term.force` -- the load (6,) [N, N m] in body axes, the readable reference
  (tests, the Jacobian, the frequency domain and every run that is not compiled);
* :meth:`Term.data` -- a :class:`typing.NamedTuple` of numbers and C-contiguous arrays,
  what the compiled kernel reads; :meth:`Term.empty` the same type with nothing in it;
* ``kernel(t, y, dy, d, f) -> int`` -- a numba function that ADDS the same load to ``f``
  (and may write the rates of its own internal states into ``dy``); it returns 1, or a
  negative code when it cannot answer (a line that cannot be solved: the step is then
  taken by the Python reference, which names what failed). ``kernel = None``: the term
  has no compiled form and a compiled run refuses, naming it;
* ``commit(t, y, d)`` -- optional numba function called after every accepted step (a
  convolution's history);
* :meth:`Term.outputs` -- labelled derived quantities (line tensions ...).

Every term of one kind yields data of one numba type, so one compiled right-hand side
serves every case.
"""

from __future__ import annotations

from typing import Any, ClassVar, NamedTuple

import numpy as np

from ..base import Output


class Term:
    """One load of a vessel; subclasses set :attr:`name`, :attr:`kernel` and implement
    :meth:`force`, :meth:`data` and :meth:`empty`."""

    name: ClassVar[str] = "term"
    kernel: ClassVar[Any] = None
    commit: ClassVar[Any] = None

    def force(self, t: float, y: np.ndarray, pv, mu: np.ndarray | None) -> np.ndarray:
        """The load (6,) [N, N m], body axes, at time ``t`` [s] and state ``y``; ``mu``
        (6,): a convolution's radiation force (None: none given)."""
        raise NotImplementedError

    def data(self, pv) -> NamedTuple:
        """The kernel's data at the parameters ``pv``."""
        raise NotImplementedError

    @classmethod
    def empty(cls) -> NamedTuple:
        """The kernel's data of a case without this term (same numba type, no load)."""
        raise NotImplementedError

    def rates(self, t: float, y: np.ndarray, pv, dy: np.ndarray) -> None:
        """Write the rates of the term's own internal states into ``dy`` (Python; none
        by default)."""

    def outputs(self, y: np.ndarray, pv) -> dict[str, Output]:
        """Labelled derived quantities at the states ``y`` (n, ...); none by default."""
        return {}

    def to_kernel(self, y: np.ndarray, d) -> None:
        """Map the term's internal states of ``y`` (in place) into the kernel's
        coordinates before a compiled sweep (identity by default)."""

    def from_kernel(self, states: np.ndarray, d) -> None:
        """The inverse of :meth:`to_kernel` on the rows of ``states`` (n, m), in place."""

    def before_sweep(self, d, memory, n_steps: int) -> NamedTuple:
        """The data for the next compiled sweep of ``n_steps`` (a warm start reset, a
        history attached); ``memory``: the convolution's
        :class:`moorsim.numerics.memory.Memory` or None."""
        return d

    def after_sweep(self, d, memory) -> None:
        """Hand back what a sweep changed (a history's length)."""


def f64(values, ndim: int = 1) -> np.ndarray:
    """A C-contiguous float64 array of ``ndim`` dimensions (empty when ``values`` is
    None)."""
    if values is None:
        return np.zeros((0,) * ndim)
    out = np.ascontiguousarray(values, dtype=np.float64)
    if out.ndim != ndim:
        raise ValueError(f"expected {ndim} dimensions, got shape {out.shape}")
    return out


def i64(values, ndim: int = 1) -> np.ndarray:
    """A C-contiguous int64 array of ``ndim`` dimensions."""
    if values is None:
        return np.zeros((0,) * ndim, np.int64)
    out = np.ascontiguousarray(values, dtype=np.int64)
    if out.ndim != ndim:
        raise ValueError(f"expected {ndim} dimensions, got shape {out.shape}")
    return out


def c128(values, ndim: int) -> np.ndarray:
    """A C-contiguous complex128 array of ``ndim`` dimensions."""
    if values is None:
        return np.zeros((0,) * ndim, np.complex128)
    return np.ascontiguousarray(values, dtype=np.complex128)
