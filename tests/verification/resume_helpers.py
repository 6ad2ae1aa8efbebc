"""A simulation interrupted part-way and resumed from its checkpoint (shared by the
failure tests of every System)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest


class Stop(Exception):
    """Raised by the progress callback to interrupt a run."""


def interrupted_and_resumed(run: Callable, checkpoint: Path, at: float = 0.6):
    """``run(progress=..., checkpoint=...)`` stopped once its progress reaches ``at``
    (a fraction of the run), then run again from the checkpoint: (the resumed result,
    the progress fractions the resumed run reported)."""

    def interrupt(frac: float) -> None:
        if frac >= at:
            raise Stop

    with pytest.raises(Stop):
        run(progress=interrupt, checkpoint=checkpoint)
    seen: list[float] = []
    return run(progress=seen.append, checkpoint=checkpoint), seen
