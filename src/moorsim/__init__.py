"""moorsim: statics, stability and dynamics of moored vessels.

One frozen case -> ``assemble`` -> a system with ``rhs``/``residual``/``jacobian`` ->
analyses (equilibria, stability, simulate) returning labelled ``xarray.Dataset`` results.
"""

from .api import load
from .errors import CaseError, ConvergenceError, MoorsimError, SimulationError, Unsupported
from .system import assemble

__all__ = ["CaseError", "ConvergenceError", "MoorsimError", "SimulationError", "Unsupported",
           "assemble", "load"]
__version__ = "0.1.0"
