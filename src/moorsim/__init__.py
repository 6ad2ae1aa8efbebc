"""moorsim: statics, stability and dynamics of moored vessels.

One frozen case -> ``assemble`` -> a system with ``rhs``/``residual``/``jacobian`` ->
analyses (equilibria, stability, simulate) returning labelled ``xarray.Dataset`` results.
``moorsim.catenary`` solves elastic catenaries, vectorised.
"""

from .api import load
from .errors import CaseError, ConvergenceError, MoorsimError, SimulationError, Unsupported
from .physics.catenary import CatenaryResult, catenary
from .system import assemble

__all__ = ["CaseError", "CatenaryResult", "ConvergenceError", "MoorsimError",
           "SimulationError", "Unsupported", "assemble", "catenary", "load"]
__version__ = "0.1.0"
