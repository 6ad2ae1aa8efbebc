"""Model layer: frozen, validated descriptions of vessels, lines and environment (SI)."""

from .case import InitialCondition, SimulationSettings, SPMCase, Terminal
from .environment import Current, Drift, Wind
from .hawser import Hawser, PowerLawHawser, TabulatedHawser
from .monomial import Monomial, parse_key
from .vessel import ForceExpansion, ManoeuvringModel, Vessel

__all__ = [
    "Current", "Drift", "ForceExpansion", "Hawser", "InitialCondition", "ManoeuvringModel",
    "Monomial", "PowerLawHawser", "SPMCase", "SimulationSettings", "TabulatedHawser",
    "Terminal", "Vessel", "Wind", "parse_key",
]
