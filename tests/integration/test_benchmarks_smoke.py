"""Every script in ``benchmarks/`` still runs: each at its ``--smoke`` size (a few
seconds, see ``benchmarks/_timing.py``) in a fresh interpreter, exits 0 and prints its
ratio line. A script whose optional peer (MoorPy, MoorDyn) is not installed says so in
one line and exits with ``PEER_MISSING``: the test is skipped with that line."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

BENCHMARKS = Path(__file__).resolve().parents[2] / "benchmarks"
PEER_MISSING = 3  # benchmarks/_timing.py

# script -> the ratio line it prints (a regular expression searched in its stdout)
RATIO = {
    "against_baseline.py": r"speed-up over the baseline: loci [\d.]+x, grid [\d.]+x",
    "catenary_vs_moorpy.py": r"speed-up per line: \d+x",
    "chart.py": r"continuation [\d.]+ s; \d+x\d+ grid [\d.]+ s; speed-up [\d.]+x",
    "hydro_overhead.py": r"30 m: bare Capytaine [\d.]+ s, moorsim [\d.]+ s, overhead "
                         r"[-+][\d.]+ %",
    "jetty_storm.py": r"quasi-static / MoorDyn cost ratio \d+x",
    "spm_stability.py": r"worst ratio stability/simulation = [\d.]+",
    "statics_vs_moorpy.py": r"turret +moorsim .* speed-up +[\d.]+x",
    "vessel_cases.py": r"ratio to \S+ [\d.]+",
    "vessel_screening.py": r"screen: \d+ sea states/s .*, \d+x the loop",
    "vessel_storm.py": r"simulate: \d+x real time .*; [\d.]+x the floor",
}
SLOW: set[str] = set()  # none: each smoke run is a few seconds to half a minute
SCRIPTS = sorted(p.name for p in BENCHMARKS.glob("*.py") if not p.name.startswith("_"))


def test_every_script_has_its_ratio_line():
    """A new benchmark script gets its ratio line here (and a ``--smoke`` size)."""
    assert not set(SCRIPTS) - set(RATIO), "benchmarks without a ratio line in RATIO"


@pytest.mark.parametrize("script", [pytest.param(s, marks=pytest.mark.slow) if s in SLOW
                                    else s for s in SCRIPTS])
def test_smoke(script: str, tmp_path: Path) -> None:
    done = subprocess.run([sys.executable, str(BENCHMARKS / script), "--smoke"],
                          cwd=tmp_path, capture_output=True, text=True, timeout=600)
    if done.returncode == PEER_MISSING:
        said = done.stderr.strip().splitlines()
        assert len(said) == 1 and said[0].startswith("peer missing:"), done.stderr
        pytest.skip(said[0])
    assert done.returncode == 0, f"{script} --smoke failed:\n{done.stderr[-4000:]}"
    assert re.search(RATIO[script], done.stdout), (
        f"{script} --smoke printed no ratio line:\n{done.stdout[-4000:]}")
