"""Result datasets: names, units, provenance and statistics."""

from .provenance import provenance

__all__ = ["provenance"]
