"""Exception hierarchy of moorsim.

Every error a user can cause derives from :class:`MoorsimError` and from the builtin that
fits it, so callers may catch either. The CLI prints ``str(err)`` on one line and exits 2.
"""

from __future__ import annotations


class MoorsimError(Exception):
    """Base class of all moorsim errors."""


class CaseError(MoorsimError, ValueError):
    """A case file or override is invalid: names the field, the value and what is allowed."""


class ConvergenceError(MoorsimError, RuntimeError):
    """A numerical method did not converge; the message says what was tried."""


class SimulationError(ConvergenceError):
    """A time integration failed or blew up (never returned as NaN output)."""


class Unsupported(MoorsimError, NotImplementedError):
    """A valid request that this version cannot carry out."""


class ResultFileError(MoorsimError, ValueError):
    """A result file is missing, unreadable or not of the expected kind."""
