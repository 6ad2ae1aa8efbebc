"""The case-kind registry and the one loader: every case kind is resolved here, once.

``load(name_or_path, overrides)`` reads a bundled case, a YAML file or a MoorDyn input
file, applies ``--set`` overrides, validates it against its kind's schema, builds the
frozen model and assembles its System. Analyses then vary case fields through
``system.with_params``: a field that maps onto a system parameter (an *alias*, e.g.
``current.speed_kn`` -> ``current_speed``) is set as that parameter; any other field is
set, as a number, in the validated case mapping, which is validated again and rebuilt
(:class:`CaseRebuilder`, cached) -- never through text.
"""

from __future__ import annotations

import copy
import math
from collections import OrderedDict
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..conventions import KNOT
from ..errors import CaseError
from . import casefile

DEG = math.pi / 180.0
_CURRENT = {"current.speed_mps": ("current_speed", 1.0),
            "current.speed_kn": ("current_speed", KNOT),
            "current.direction_deg": ("current_direction", DEG)}


@dataclass(frozen=True)
class Kind:
    """One case kind: its schema, how a validated spec becomes (model, system), and
    which case fields are system parameters (field -> (parameter, SI factor or 'L'))."""

    name: str
    schema: Callable[[], type]
    build: Callable[[Any, str], tuple[Any, Any]]
    aliases: dict[str, tuple[str, float | str]] = field(default_factory=dict)
    description: str = ""


def _spm_schema():
    from .schema import CaseSpec

    return CaseSpec


def _turret_schema():
    from .turret_schema import TurretCaseSpec

    return TurretCaseSpec


def _mooring_schema():
    from .mooring_schema import MooringCaseSpec

    return MooringCaseSpec


def _hydro_schema():
    from .hydro_schema import HydroCaseSpec

    return HydroCaseSpec


def _build_spm(spec, source: str):
    from ..system.spm import SPMSystem

    case = casefile.spm_model(spec, source)
    return case, SPMSystem(case)


def _build_moored(to_model):
    def build(spec, source: str):
        from ..system.moored import MooredSystem

        case = to_model(spec, source)
        return case, MooredSystem(case)
    return build


def _to_turret(spec, source: str):
    from .turret_case import to_turret

    return to_turret(spec, source)


def _to_mooring(spec, source: str):
    from .mooring_case import to_mooring

    return to_mooring(spec)


def _vessel_schema():
    from .vessel_schema import VesselCaseSpec

    return VesselCaseSpec


def _build_vessel(spec, source: str):
    from ..system.vessel import VesselSystem
    from .vessel_case import to_vessel

    case = to_vessel(spec, source)
    return case, VesselSystem(case)


def _no_system(spec, source: str):
    raise CaseError(f"case {source!r} is a hydro case: run it with 'moorsim hydro'; "
                    "the dynamical commands need a spm, turret or mooring case")


KINDS: dict[str, Kind] = {
    "spm": Kind("spm", _spm_schema, _build_spm,
                {**_CURRENT, "hawser.working_length_m": ("working_length", 1.0)},
                "a vessel on one elastic hawser (single point mooring)"),
    "turret": Kind("turret", _turret_schema, _build_moored(_to_turret),
                   {**_CURRENT, "turret.x_L": ("turret_x", "L"), "turret.x_m": ("turret_x", 1.0),
                    "wind.speed_mps": ("wind_speed", 1.0),
                    "wind.direction_deg": ("wind_direction", DEG),
                    "waves.hs_m": ("wave_hs", 1.0),
                    "waves.direction_deg": ("wave_direction", DEG)},
                   "a turret-moored vessel in current (catenary legs)"),
    "mooring": Kind("mooring", _mooring_schema, _build_moored(_to_mooring), {},
                    "a vessel on catenary lines (spread or turret) under steady loads"),
    "vessel": Kind("vessel", _vessel_schema, _build_vessel, _CURRENT,
                   "a vessel in waves: the 6-DOF Cummins time domain"),
    "hydro": Kind("hydro", _hydro_schema, _no_system, {},
                  "a panel-method run (moorsim hydro)"),
}


def kind_of(raw: Mapping[str, Any]) -> str:
    """The kind of a raw case mapping (no ``kind`` key: an SPM case)."""
    kind = raw.get("kind", "spm")
    if not isinstance(kind, str) or kind not in KINDS:
        raise CaseError(f"field 'kind' has value {casefile.excerpt(kind)}; allowed: "
                        f"{', '.join(KINDS)}")
    return kind


def schema_of(kind: str):
    """The pydantic schema of a case kind; one-line error for an unknown kind."""
    if kind not in KINDS:
        raise CaseError(f"--kind {kind!r} is not a case kind; allowed: {', '.join(KINDS)}")
    return KINDS[kind].schema()


@dataclass(frozen=True)
class Loaded:
    """A validated case: its SI model, its assembled system, its hash, kind and schema
    object."""

    case: Any
    system: Any
    case_hash: str
    kind: str = "spm"
    spec: Any = None


class CaseRebuilder:
    """Rebuilds a case's system with case fields set to numbers (cached, LRU)."""

    def __init__(self, kind: str, raw: dict, source: str, fields: dict | None = None,
                 cache: OrderedDict | None = None, cache_size: int = 64) -> None:
        self.kind, self.raw, self.source = kind, raw, source
        self.fields = dict(fields or {})
        self._cache = OrderedDict() if cache is None else cache
        self._size = cache_size
        self._length: float | None = None

    def alias(self, key: str) -> tuple[str, float] | None:
        """(parameter, SI factor) of a field that is a system parameter, else None."""
        entry = KINDS[self.kind].aliases.get(key)
        if entry is None:
            return None
        name, factor = entry
        if name.startswith("wind") and self.raw.get("wind") is None:
            return None  # no wind model in the case: the field needs a rebuild
        if name.startswith("wave_") and self.raw.get("waves") is None:
            return None  # no sea state in the case: the field needs a rebuild
        if factor == "L":
            factor = self._hull_length()
        return name, float(factor)

    def _hull_length(self) -> float:
        if self._length is None:
            self._length = float(self.rebuild({}).length_m)
        return self._length

    def value(self, key: str) -> float:
        """The case's own numeric value of a field (after overrides and set fields)."""
        node: Any = self._mapping(self.fields)
        for part in key.split("."):
            node = node[int(part)] if isinstance(node, list) else (node or {}).get(part)
        if isinstance(node, str):  # YAML 1.1 reads 2.0e5 (no exponent sign) as text
            try:
                node = float(node)
            except ValueError:
                pass
        if isinstance(node, bool) or not isinstance(node, int | float):
            raise CaseError(f"parameter {key!r}: the case gives it no numeric value "
                            f"({str(node)[:40]!r}); set one with --set {key}=VALUE")
        return float(node)

    def check(self, key: str) -> None:
        """CaseError unless ``key`` is a field of the case's schema."""
        try:
            casefile._check_path([k for k in key.split(".") if not k.isdigit()], key,
                                 schema_of(self.kind))
        except CaseError as err:
            raise CaseError(str(err).replace("--set ", "parameter ", 1)) from None

    def _mapping(self, fields: Mapping[str, float]) -> dict:
        data = copy.deepcopy(self.raw)
        for key, value in fields.items():
            self.check(key)
            node = data
            parts = key.split(".")
            for part in parts[:-1]:
                node = node[int(part)] if isinstance(node, list) else node.setdefault(part, {})
            last = parts[-1]
            node[int(last) if isinstance(node, list) else last] = float(value)
        return data

    def validate(self, fields: Mapping[str, float]) -> None:
        """CaseError unless the case with ``fields`` set is valid (aliased fields too)."""
        _validate(self.kind, self._mapping({**self.fields, **fields}), self.source)

    def rebuild(self, fields: Mapping[str, float]) -> Any:
        """The system with ``fields`` set (on top of this rebuilder's own)."""
        merged = {**self.fields, **{k: float(v) for k, v in fields.items()}}
        key = tuple(sorted(merged.items()))
        if key in self._cache:
            self._cache.move_to_end(key)
            return self._cache[key]
        spec = _validate(self.kind, self._mapping(merged), self.source)
        _, system = KINDS[self.kind].build(spec, self.source)
        system.rebuilder = CaseRebuilder(self.kind, self.raw, self.source, merged,
                                         self._cache, self._size)
        self._cache[key] = system
        if len(self._cache) > self._size:
            self._cache.popitem(last=False)
        return system


def _validate(kind: str, raw: dict, source: str):
    if kind == "spm":
        return casefile.validate(raw, f"case {source}")
    from pydantic import ValidationError

    schema = schema_of(kind)
    try:
        return schema.model_validate(raw)
    except ValidationError as err:
        raise CaseError(casefile._format_error(err, f"case {source}", schema)) from None


def is_moordyn(name_or_path: str) -> bool:
    """True for an existing file that looks like a MoorDyn input file."""
    path = Path(name_or_path)
    if not path.is_file() or path.suffix in (".yaml", ".yml"):
        return False
    with path.open("rb") as f:
        head = f.read(4000).decode("utf-8", errors="replace").upper()
    return "LINE TYPES" in head or "LINE DICTIONARY" in head


def _load_moordyn(path: str, overrides) -> Loaded:
    from ..model.moored import MooredCase
    from ..system.moored import MooredSystem
    from .moordyn import read_moordyn

    if overrides:
        raise CaseError("--set does not apply to a MoorDyn file; convert it with "
                        "'moorsim export' or edit the file")
    case = MooredCase(Path(path).stem, None, read_moordyn(path))
    return Loaded(case, MooredSystem(case), "", "mooring", None)


def load(name_or_path: str, overrides: list[str] | None = None,
         raw: dict | None = None, kinds: tuple[str, ...] | None = None) -> Loaded:
    """Read a case (bundled name, YAML path or MoorDyn file), apply ``--set`` overrides,
    validate, build and assemble it. ``kinds``: the kinds the caller accepts."""
    if raw is None and is_moordyn(name_or_path):
        loaded = _load_moordyn(name_or_path, overrides)
    else:
        raw = casefile.read_raw(name_or_path) if raw is None else raw
        kind = kind_of(raw)
        data = casefile.apply_overrides(raw, overrides, schema_of(kind))
        spec = _validate(kind, data, name_or_path)
        case, system = KINDS[kind].build(spec, name_or_path)
        system.rebuilder = CaseRebuilder(kind, data, name_or_path)
        loaded = Loaded(case, system, casefile.case_hash(spec), kind, spec)
    if kinds is not None and loaded.kind not in kinds:
        raise CaseError(f"case {name_or_path!r} is a {loaded.kind} case; this command needs "
                        f"a {' or '.join(kinds)} case")
    return loaded


def case_kind(name_or_path: str) -> str:
    """The kind of a bundled case, YAML file or MoorDyn file."""
    if is_moordyn(name_or_path):
        return "mooring"
    return kind_of(casefile.read_raw(name_or_path))
