"""Library entry points: the one loader (:func:`load`, from the case-kind registry in
:mod:`moorsim.io.registry`), initial conditions from text and default output paths."""

from __future__ import annotations

from pathlib import Path

from pydantic import ValidationError

from .errors import CaseError
from .io import casefile
from .io.registry import Loaded, case_kind, is_moordyn, load
from .io.schema import InitialSpec

__all__ = ["Loaded", "case_kind", "default_output", "is_moordyn", "load", "parse_initial"]


def parse_initial(text: str):
    """An initial condition from ``key=value,key=value`` (keys of ``simulation.initial``)."""
    fields = {}
    for item in filter(None, (s.strip() for s in text.split(","))):
        if "=" not in item:
            raise CaseError(f"--initial {text!r}: expected key=value pairs separated by ','")
        key, value = item.split("=", 1)
        fields[key.strip()] = casefile.load_yaml(value, f"--initial {key.strip()}")
    try:
        spec = InitialSpec.model_validate(fields)
    except ValidationError as err:
        e = err.errors()[0]
        loc = ".".join(map(str, e["loc"]))
        allowed = ", ".join(InitialSpec.model_fields)
        what = f"field {loc!r}: " if loc else ""
        raise CaseError(f"--initial: {what}{e['msg'].removeprefix('Value error, ')} "
                        f"(allowed keys: {allowed})") from None
    return casefile.initial_condition(spec)


def default_output(case_name: str, analysis: str, out_dir: str | Path = "out") -> Path:
    """Default result path ``out/<case>_<analysis>.nc``."""
    return Path(out_dir) / f"{Path(case_name).stem}_{analysis}.nc"
