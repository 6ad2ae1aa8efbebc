"""Provenance attributes attached to every result dataset."""

from __future__ import annotations

import datetime as _dt
import json
from functools import lru_cache
from importlib.metadata import PackageNotFoundError, version


@lru_cache(maxsize=1)
def moorsim_version() -> str:
    """Installed moorsim version (``unknown`` when run from a source tree)."""
    try:
        return version("moorsim")
    except PackageNotFoundError:  # pragma: no cover - source checkout without install
        return "unknown"


def provenance(analysis: str, case_name: str, case_hash: str | None = None,
               **settings) -> dict[str, str]:
    """Attributes: analysis, case name and hash, moorsim version, UTC time, settings."""
    return {
        "analysis": analysis,
        "case": case_name,
        "case_hash": case_hash or "",
        "moorsim_version": moorsim_version(),
        "created_utc": _dt.datetime.now(_dt.UTC).isoformat(timespec="seconds"),
        "settings": json.dumps(settings, sort_keys=True, default=str),
    }
