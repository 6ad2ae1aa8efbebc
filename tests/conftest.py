"""Shared fixtures; numpy floating-point errors (not underflow) raise under test."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from moorsim import api

DATA = Path(__file__).parent / "data"


@pytest.fixture(autouse=True)
def _numpy_errors_raise():
    with np.errstate(divide="raise", over="raise", invalid="raise"):
        yield


@pytest.fixture(scope="session")
def paper_tables() -> dict:
    """Tables 1-2 of Bernitsas & Papoulias (1986) as cleaned from the seed OCR."""
    return json.loads((DATA / "bernitsas1986_tables.json").read_text())


@pytest.fixture(scope="session")
def spm():
    """Loaded bundled SPM case n (1-6), cached per session."""
    cache: dict[int, api.Loaded] = {}

    def get(n: int) -> api.Loaded:
        if n not in cache:
            cache[n] = api.load(f"bernitsas1986-spm{n}")
        return cache[n]

    return get
