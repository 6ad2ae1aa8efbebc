"""WAMIT numeric output files (``.1``, ``.3``, ``.3fk``, ``.3sc``, ``.hst``) to and from the
hydrodynamic database of :mod:`moorsim.hydro.database`; the second-order files beside them
(``.8``, ``.9`` mean drift, ``.12d``, ``.12s`` QTF) are read by :mod:`moorsim.io.wamit_drift`.

Conventions (checked on the IEA-15 MW UMaine semi-submersible files, WAMIT 7.311, and
OpenFAST HydroDyn's reader; see ``tests/hydro/test_wamit.py``):

* **Rows.** ``.1``: ``PER I J Abar(I,J) Bbar(I,J)``; ``.3``: ``PER BETA I Mod Pha Re Im``;
  ``.hst``: ``I J Cbar(I,J)``. ``I`` is the mode of the force (``influenced_dof``), ``J``
  the mode of the motion (``radiating_dof``); modes 1-6 are Surge, Sway, Heave, Roll,
  Pitch, Yaw. Rows WAMIT leaves out (pairs that vanish by symmetry, modes not computed)
  read as 0; a frequency lacking rows that other frequencies have is an error.
* **Normalisation** (ULEN = L, densities and gravity as used by the run), with
  ``n_rot`` the number of rotational indices (4, 5, 6) among ``I, J``:

  ============================  =======================================
  added mass                    ``A = Abar * rho * L**(3 + n_rot)``
  radiation damping             ``B = Bbar * rho * omega * L**(3 + n_rot)``
  excitation (per unit ampl.)   ``X = Xbar * rho * g * L**(2 + n_rot)``
  hydrostatic stiffness         ``C = Cbar * rho * g * L**(2 + n_rot)``
  ============================  =======================================

  i.e. k = 3, 4, 5 for translation-translation, mixed and rotation-rotation added mass
  and damping, m = 2, 3 for forces and moments, k = 2, 3, 4 for (3,3), (3,4..5), (4..5,
  4..6) stiffness.
* **First column.** The wave period ``T`` [s] by default (WAMIT's ``IPEROUT=1``; it is
  not ``IPERIN``: the IEA run has ``IPERIN=2`` and its files list periods), or omega
  [rad/s] (``period_column="omega"``, ``IPEROUT=2``). Special values: ``PER < 0`` (WAMIT
  writes -1) is the infinite period, omega = 0, and ``PER = 0`` the zero period, omega =
  inf; only added mass is given there and the damping is 0. With
  ``period_column="omega"`` the same two marks are used (they are WAMIT's marks in every
  ``IPERIN`` mode of the ``.pot``; not checked on an ``IPEROUT=2`` file).
* **Phase.** WAMIT's complex amplitudes use ``Re(X exp(+i omega t))``, the database uses
  Capytaine's ``Re(X exp(-i omega t))``: the reader takes ``conj(Re + i Im)``.
* **Heading.** WAMIT's ``BETA`` [deg] is the direction the waves travel towards, from +x
  counter-clockwise, the same angle as Capytaine's ``wave_direction`` [rad].
* **Run settings.** ``ULEN``, water depth, ``rho`` and ``g`` come from the arguments, else
  from the run's input/output files beside the data (``.gdf`` line 2 ``ULEN GRAV``,
  ``.pot`` line 2 ``HBOT`` with a negative value for infinite depth, ``.cfg``
  ``IPEROUT``/``ULEN``, the ``.out`` header), else ULEN = 1 (logged warning), infinite
  depth, 1025 kg/m^3 and 9.80665 m/s^2.

Only one body with the six rigid-body modes is supported; the reference point is the
body origin of the WAMIT run (``XBODY``), recorded as ``(0, 0, 0)``.

Note: Capytaine 3.0.0's ``export_to_wamit`` writes ``.1`` rows with ``I`` the radiating
mode, the transpose of WAMIT's ``I``; its matrices read back transposed (by the solver's
own asymmetry only). Its ``.3`` and ``.hst`` follow WAMIT. It records neither ``g``
(Capytaine's default is 9.81) nor ULEN: pass them.
"""

from __future__ import annotations

import logging
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import numpy as np
import xarray as xr

from ..errors import CaseError, ResultFileError, Unsupported
from ..hydro.database import DOFS, empty_database
from ..hydro.scales import mode_scales, significant_modes

LOG = logging.getLogger(__name__)

PeriodColumn = Literal["period", "omega"]
NDOF = len(DOFS)
ZERO_FREQUENCY_MARK = -1.0  # PER < 0: infinite period, omega = 0
INFINITE_FREQUENCY_MARK = 0.0  # PER = 0: zero period, omega = inf
DEFAULT_RHO = 1025.0
DEFAULT_G = 9.80665
EXCITATION = {"3": "excitation_force", "3fk": "Froude_Krylov_force",
              "3sc": "diffraction_force"}
DATA_KINDS = ("1", *EXCITATION, "hst")
SECOND_KINDS = ("8", "9", "12d", "12s")  # read by moorsim.io.wamit_drift
INPUT_KINDS = ("gdf", "pot", "cfg", "out")
KINDS = DATA_KINDS + SECOND_KINDS + INPUT_KINDS
NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eEdD][-+]?\d+)?"
DAMPING_NOISE = 1e-5  # negative B_ii not reported, relative to the mode's largest |B_ii|
DAMPING_WARN = 1e-2  # negative B_ii beyond this share of the largest: a warning (else info)
_E = "{:17.9E}"  # 10 significant digits: round trips to 5e-10 relative


@dataclass(frozen=True)
class WamitFiles(Mapping):
    """The files :func:`write_wamit` wrote (kind -> path) and the settings to read them
    back with: ``ulen`` [m], ``rho`` [kg/m^3], ``g`` [m/s^2], ``water_depth`` [m],
    ``period_column``."""

    files: dict[str, Path]
    ulen: float
    rho: float
    g: float
    water_depth: float = np.inf
    period_column: PeriodColumn = "period"

    def __getitem__(self, kind: str) -> Path:
        return self.files[kind]

    def __iter__(self):
        return iter(self.files)

    def __len__(self) -> int:
        return len(self.files)


@dataclass
class _RunInfo:
    """Settings found in the run's files: value and the file it came from."""

    ulen: tuple[float, Path] | None = None
    depth: tuple[float, Path] | None = None
    g: tuple[float, Path] | None = None
    rho: tuple[float, Path] | None = None
    iperout: tuple[int, Path] | None = None


# ----------------------------------------------------------------------------- helpers


def _n_rot(*modes: int) -> int:
    """Number of rotational modes (4, 5, 6; 1-based) among ``modes``."""
    return sum(m > 3 for m in modes)


def _radiation_scale(rho: float, ulen: float) -> np.ndarray:
    """(6, 6) factors ``rho * L**(3 + n_rot)`` from Abar to A [kg, kg m, kg m^2]."""
    return np.array([[rho * ulen ** (3 + _n_rot(i, j)) for i in range(1, 7)]
                     for j in range(1, 7)])


def _excitation_scale(rho: float, g: float, ulen: float) -> np.ndarray:
    """(6,) factors ``rho * g * L**(2 + n_rot)`` from Xbar to X [N/m, N m/m]."""
    return np.array([rho * g * ulen ** (2 + _n_rot(i)) for i in range(1, 7)])


def _hydrostatic_scale(rho: float, g: float, ulen: float) -> np.ndarray:
    """(6, 6) factors ``rho * g * L**(2 + n_rot)`` from Cbar to C [N/m, N, N m]."""
    return np.array([[rho * g * ulen ** (2 + _n_rot(i, j)) for j in range(1, 7)]
                     for i in range(1, 7)])


def _omega_of(value: float, column: PeriodColumn) -> float:
    """Omega [rad/s] of a first-column value (period [s] or omega), marks included."""
    if value < 0.0:
        return 0.0
    if value == 0.0:
        return np.inf
    return 2.0 * np.pi / value if column == "period" else value


def _column_of(omega: float, column: PeriodColumn) -> float:
    """First-column value of ``omega`` [rad/s]: period [s] or omega, marks for 0 and inf."""
    if omega == 0.0:
        return ZERO_FREQUENCY_MARK
    if np.isinf(omega):
        return INFINITE_FREQUENCY_MARK
    return 2.0 * np.pi / omega if column == "period" else omega


def _frequency_label(value: float, column: PeriodColumn) -> str:
    """How a first-column value is named in messages."""
    name = "period" if column == "period" else "omega"
    if value < 0.0:
        return f"{name} {value:g} (zero frequency)"
    if value == 0.0:
        return f"{name} 0 (infinite frequency)"
    return f"{name} {value:.7g}"


def _check_column(column: str) -> PeriodColumn:
    if column not in ("period", "omega"):
        raise CaseError(f"period_column {column!r} is not allowed: use 'period' or 'omega'")
    return column  # type: ignore[return-value]


# ----------------------------------------------------------------------------- parsing


@dataclass(frozen=True)
class _Row:
    """A numeric row: its line number, values and the half unit of the last printed
    digit of its first column (the precision the file gives the period or frequency)."""

    line: int
    values: tuple[float, ...]
    precision: float = 0.0


_MANTISSA = re.compile(r"[-+]?\d*\.?(\d*)(?:[eEdD]([-+]?\d+))?$")


def _printed_precision(text: str) -> float:
    """Half a unit of the last digit of a printed number (``0.314159E+03``: 5e-4)."""
    match = _MANTISSA.match(text)
    if match is None:
        return 0.0
    decimals = len(match.group(1))
    exponent = int(match.group(2)) if match.group(2) else 0
    return 0.5 * 10.0 ** (exponent - decimals)


def _numeric_rows(path: Path, ncols: tuple[int, ...]) -> list[_Row]:
    """The numeric rows of a WAMIT file; text lines before the first row are headers."""
    if not path.is_file():
        raise ResultFileError(f"WAMIT file {str(path)!r} not found")
    rows: list[_Row] = []
    for n, text in enumerate(path.read_text(errors="replace").splitlines(), 1):
        fields = text.split()
        if not fields:
            continue
        try:
            values = tuple(float(f.replace("D", "E").replace("d", "e")) for f in fields)
        except ValueError:
            if not rows:
                continue
            raise ResultFileError(f"{path}:{n}: not a numeric row: {text.strip()[:60]!r}") \
                from None
        if len(values) not in ncols:
            want = " or ".join(map(str, ncols))
            raise ResultFileError(f"{path}:{n}: {len(values)} columns, expected {want}")
        if not np.all(np.isfinite(values)):
            raise ResultFileError(f"{path}:{n}: non-finite value in {text.strip()[:60]!r}")
        rows.append(_Row(n, values, _printed_precision(fields[0])))
    if not rows:
        raise ResultFileError(f"{path}: no data rows")
    return rows


def _mode(value: float, path: Path, line: int) -> int:
    """A 1-based mode index 1-6 from a file column."""
    if value != int(value) or value < 1:
        raise ResultFileError(f"{path}:{line}: mode index {value:g} is not a positive integer")
    if value > NDOF:
        raise Unsupported(f"{path}:{line}: mode index {int(value)} > 6: several bodies or "
                          "generalised modes are not supported")
    return int(value)


def _show(member) -> str:
    """A mode pair as ``(I,J)``, a mode or heading as a number."""
    if isinstance(member, tuple):
        return "(" + ",".join(map(str, member)) + ")"
    return f"{member:g}"


def _require_complete(path: Path, groups: Mapping, first_line: Mapping, label,
                      what: str) -> None:
    """Raise if a group lacks members that other groups have (one line, first case)."""
    union = set().union(*groups.values())
    for key, have in groups.items():
        missing = sorted(union - set(have))
        if missing:
            shown = ", ".join(map(_show, missing[:6])) + (" ..." if len(missing) > 6 else "")
            raise ResultFileError(
                f"{path}: {label(key)} (rows from line {first_line[key]}) lacks {what} "
                f"{shown} that other rows of the file have")


def _read_radiation(path: Path, column: PeriodColumn):
    """``.1``: first-column values, Abar and Bbar, each (n, 6 radiating J, 6 influenced I),
    the first-column precision (n,) and the line of each value (n, 6, 6; 0: no row)."""
    blocks: dict[float, dict[tuple[int, int], tuple[float, float]]] = {}
    first: dict[float, int] = {}
    precision: dict[float, float] = {}
    for row in _numeric_rows(path, (4, 5)):
        precision.setdefault(row.values[0], row.precision)
        x, i, j = row.values[0], _mode(row.values[1], path, row.line), \
            _mode(row.values[2], path, row.line)
        if len(row.values) == 4 and x > 0.0:
            raise ResultFileError(f"{path}:{row.line}: {_frequency_label(x, column)} has no "
                                  "damping column")
        block = blocks.setdefault(x, {})
        first.setdefault(x, row.line)
        if (i, j) in block:
            raise ResultFileError(f"{path}:{row.line}: (I,J) = ({i},{j}) repeated at "
                                  f"{_frequency_label(x, column)}")
        b = row.values[4] if len(row.values) == 5 and x > 0.0 else 0.0
        block[(i, j)] = (row.values[3], b, row.line)
    _require_complete(path, blocks, first, lambda x: _frequency_label(x, column), "(I,J)")
    _require_distinct_omegas(path, list(blocks), column)
    xs = np.array(list(blocks))
    abar = np.zeros((xs.size, NDOF, NDOF))
    bbar = np.zeros_like(abar)
    lines = np.zeros((xs.size, NDOF, NDOF), int)
    for k, block in enumerate(blocks.values()):
        for (i, j), (a, b, line) in block.items():
            abar[k, j - 1, i - 1], bbar[k, j - 1, i - 1] = a, b
            lines[k, j - 1, i - 1] = line
    return xs, abar, bbar, np.array([precision[x] for x in blocks]), lines


def _require_distinct_omegas(path: Path, xs: list[float], column: PeriodColumn) -> None:
    """Two first-column values must not give the same omega (e.g. two negative marks)."""
    omegas = [_omega_of(x, column) for x in xs]
    if len(set(omegas)) != len(omegas):
        raise ResultFileError(f"{path}: several first-column values give the same "
                              f"frequency: {sorted(xs)[:3]} ...")


def _read_excitation(path: Path, column: PeriodColumn):
    """``.3``-style file: first-column values, headings [deg], WAMIT's complex Xbar
    (n, m, 6) from the Re and Im columns, and the first-column precision (n,)."""
    table: dict[float, dict[float, dict[int, complex]]] = {}
    first: dict[float, int] = {}
    first_pair: dict[tuple[float, float], int] = {}
    precision: dict[float, float] = {}
    for row in _numeric_rows(path, (7,)):
        precision.setdefault(row.values[0], row.precision)
        x, beta = row.values[0], row.values[1]
        i = _mode(row.values[2], path, row.line)
        modes = table.setdefault(x, {}).setdefault(beta, {})
        first.setdefault(x, row.line)
        first_pair.setdefault((x, beta), row.line)
        if i in modes:
            raise ResultFileError(f"{path}:{row.line}: mode {i} repeated at "
                                  f"{_frequency_label(x, column)}, heading {beta:g} deg")
        modes[i] = complex(row.values[5], row.values[6])
    _require_complete(path, table, first, lambda x: _frequency_label(x, column),
                      "heading(s) [deg]")
    pairs = {(x, b): modes for x, by_beta in table.items() for b, modes in by_beta.items()}
    _require_complete(path, pairs, first_pair,
                      lambda k: f"{_frequency_label(k[0], column)}, heading {k[1]:g} deg",
                      "mode(s)")
    _require_distinct_omegas(path, list(table), column)
    xs = np.array(list(table))
    betas = np.array(sorted(next(iter(table.values()))))
    xbar = np.zeros((xs.size, betas.size, NDOF), complex)
    for k, by_beta in enumerate(table.values()):
        for m, beta in enumerate(betas):
            for i, value in by_beta[beta].items():
                xbar[k, m, i - 1] = value
    return xs, betas, xbar, np.array([precision[x] for x in table])


def _read_hydrostatics(path: Path) -> np.ndarray:
    """``.hst``: Cbar (6 influenced I, 6 radiating J); rows left out are 0."""
    cbar = np.zeros((NDOF, NDOF))
    seen: set[tuple[int, int]] = set()
    for row in _numeric_rows(path, (3,)):
        i, j = _mode(row.values[0], path, row.line), _mode(row.values[1], path, row.line)
        if (i, j) in seen:
            raise ResultFileError(f"{path}:{row.line}: (I,J) = ({i},{j}) repeated")
        seen.add((i, j))
        cbar[i - 1, j - 1] = row.values[2]
    return cbar


# ----------------------------------------------------------------------- run settings


def _first_number(text: str) -> float | None:
    match = re.match(rf"\s*({NUM})", text)
    return float(match.group(1).replace("D", "E").replace("d", "e")) if match else None


def _lines(path: Path) -> list[str]:
    return path.read_text(errors="replace").splitlines()


def _scan_gdf(path: Path, info: _RunInfo) -> None:
    """``.gdf`` line 2: ``ULEN GRAV``."""
    lines = _lines(path)
    fields = re.findall(NUM, lines[1]) if len(lines) > 1 else []
    if len(fields) >= 2:
        info.ulen = info.ulen or (float(fields[0]), path)
        info.g = info.g or (float(fields[1]), path)


def _scan_pot(path: Path, info: _RunInfo) -> None:
    """``.pot`` line 2 starts with ``HBOT`` [m]; negative (or 'inf...') is infinite depth."""
    lines = _lines(path)
    text = lines[1].strip().lower() if len(lines) > 1 else ""
    hbot = np.inf if text.startswith("inf") else _first_number(text)
    if hbot is None or hbot == 0.0:
        LOG.debug("%s: no water depth HBOT on line 2", path)
        return
    info.depth = info.depth or (np.inf if hbot < 0.0 else hbot, path)


def _scan_cfg(path: Path, info: _RunInfo) -> None:
    """``.cfg``: ``IPEROUT=`` and ``ULEN=`` if present."""
    text = path.read_text(errors="replace")
    iperout = re.search(rf"^\s*IPEROUT\s*=\s*({NUM})", text, re.I | re.M)
    if iperout:
        info.iperout = info.iperout or (int(float(iperout.group(1))), path)
    ulen = re.search(rf"^\s*ULEN\s*=\s*({NUM})", text, re.I | re.M)
    if ulen:
        info.ulen = info.ulen or (float(ulen.group(1)), path)


def _scan_out(path: Path, info: _RunInfo) -> None:
    """The ``.out`` header: gravity, length scale, water depth and density as run."""
    head = "\n".join(_lines(path)[:400])
    for key, name in (("Gravity", "g"), ("Length scale", "ulen"), ("Water density", "rho")):
        match = re.search(rf"{key}:\s*({NUM})", head)
        if match and getattr(info, name) is None:
            setattr(info, name, (float(match.group(1)), path))
    depth = re.search(rf"Water depth:\s*({NUM}|infinite)", head, re.I)
    if depth and info.depth is None:
        value = depth.group(1)
        info.depth = (np.inf if value.lower() == "infinite" or float(value) < 0
                      else float(value), path)


def _run_info(files: Mapping[str, Path]) -> _RunInfo:
    """Settings from the run's ``.gdf``, ``.pot``, ``.cfg`` and ``.out``, in that order."""
    info = _RunInfo()
    for kind, scan in (("gdf", _scan_gdf), ("pot", _scan_pot), ("cfg", _scan_cfg),
                       ("out", _scan_out)):
        if kind in files:
            scan(files[kind], info)
    return info


def _require_positive(name: str, value: float, unit: str, allow_inf: bool = False) -> None:
    """A setting must be a positive number (``inf`` only where allowed: deep water)."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise CaseError(f"{name} = {value!r}: must be a positive number [{unit}]") from None
    if not number > 0.0 or (np.isinf(number) and not allow_inf):
        allowed = "a positive number or inf (deep water)" if allow_inf else \
            "a positive finite number"
        raise CaseError(f"{name} = {number!r}: must be {allowed} [{unit}]")


def _pick(name: str, given: float | None, found: tuple[float, Path] | None,
          default: float, unit: str, warn_default: bool = False) -> float:
    """The argument, else the value found in the run's files, else the default."""
    if given is not None:
        _require_positive(name, given, unit, allow_inf=name == "water depth")
        if found is not None and not np.isclose(given, found[0], rtol=1e-6):
            LOG.warning("%s = %g %s given, but %s says %g", name, given, unit, found[1],
                        found[0])
        return float(given)
    if found is not None:
        return float(found[0])
    log = LOG.warning if warn_default else LOG.debug
    log("%s not given nor found in the run's files: using %g %s", name, default, unit)
    return default


def _pick_column(given: str | None, info: _RunInfo) -> PeriodColumn:
    """``period_column`` from the argument, the ``.cfg`` ``IPEROUT`` or 'period'."""
    if given is not None:
        return _check_column(given)
    if info.iperout is None:
        return "period"
    value, path = info.iperout
    if value in (1, 2):
        return "period" if value == 1 else "omega"
    raise Unsupported(f"{path}: IPEROUT={value} (wavenumber first column) is not supported")


# --------------------------------------------------------------------------- file sets


def _kind_of(path: Path) -> str | None:
    """The kind of a WAMIT file from its name (``.out.wamit`` counts as ``out``)."""
    name = path.name.lower()
    suffix = path.suffix.lower().lstrip(".")
    if suffix in KINDS:
        return suffix
    return "out" if ".out." in name else None


def _companion(prefix: Path, kind: str) -> Path | None:
    """The run's ``kind`` file: ``<prefix>.<kind>``, else the only one in the folder."""
    exact = Path(f"{prefix}.{kind}")
    if exact.is_file():
        return exact
    folder = prefix.parent if str(prefix.parent) else Path(".")
    if not folder.is_dir():
        return None
    found = sorted(p for p in folder.iterdir() if p.is_file() and _kind_of(p) == kind)
    if len(found) > 1:
        found = [p for p in found if p.name.startswith(prefix.name)]
    if len(found) == 1:
        LOG.debug("using %s as the run's .%s file", found[0], kind)
        return found[0]
    return None


def _files_of_prefix(prefix: Path) -> dict[str, Path]:
    """``<prefix>.1`` and ``.3`` (one of them required), ``.3fk``, ``.3sc``, ``.hst``, the
    second-order ``.8``, ``.9``, ``.12d``, ``.12s`` and the run's input files."""
    text = str(prefix)
    for kind in DATA_KINDS:
        if text.lower().endswith("." + kind) and prefix.is_file():
            prefix = Path(text[: -len(kind) - 1])
            break
    files: dict[str, Path] = {}
    for kind in DATA_KINDS + SECOND_KINDS:
        path = Path(f"{prefix}.{kind}")
        if path.is_file():
            files[kind] = path
    if "1" not in files and "3" not in files:
        raise ResultFileError(f"WAMIT file {str(prefix) + '.1'!r} not found, nor "
                              f"{prefix.name}.3 (one of them is needed)")
    for kind in INPUT_KINDS:
        path = _companion(prefix, kind)
        if path is not None:
            files[kind] = path
    return files


def _files_of(source) -> dict[str, Path]:
    """Kind -> path from a prefix, a mapping or an iterable of paths."""
    if isinstance(source, (str, Path)):
        return _files_of_prefix(Path(source))
    if isinstance(source, Mapping):
        files = {str(k).lstrip(".").lower(): Path(v) for k, v in source.items()}
    elif isinstance(source, Iterable):
        files = {}
        for item in source:
            kind = _kind_of(Path(item))
            if kind is None:
                raise CaseError(f"{str(item)!r} is not a WAMIT file kind "
                                f"({', '.join(KINDS)})")
            files[kind] = Path(item)
    else:
        raise CaseError(f"WAMIT files {source!r}: give a prefix, paths or a mapping")
    for kind, path in files.items():
        if kind not in KINDS:
            raise CaseError(f"WAMIT file kind {kind!r} is not one of {', '.join(KINDS)}")
        if not path.is_file():
            raise ResultFileError(f"WAMIT file {str(path)!r} not found")
    if "1" not in files and "3" not in files:
        raise CaseError(f"WAMIT files {sorted(files)}: need a .1 or a .3 file")
    return files


# ------------------------------------------------------------------------------ reading


def _positions(grid: np.ndarray, values: np.ndarray) -> np.ndarray:
    """Indices of ``values`` (all members of the sorted ``grid``) in ``grid``."""
    return np.searchsorted(grid, values)


def _fill_radiation(ds: xr.Dataset, table, column: PeriodColumn, rho: float,
                    ulen: float) -> None:
    """Added mass and damping from a parsed ``.1`` table into ``ds`` (dimensional)."""
    xs, abar, bbar = table[:3]
    omega = np.array([_omega_of(x, column) for x in xs])
    scale = _radiation_scale(rho, ulen)
    finite = np.where(np.isfinite(omega) & (omega > 0.0), omega, 0.0)
    k = _positions(ds.omega.values, omega)
    ds["added_mass"].values[k] = abar * scale
    ds["radiation_damping"].values[k] = bbar * scale * finite[:, None, None]


def _fill_excitation(ds: xr.Dataset, name: str, table, column: PeriodColumn, rho: float,
                     g: float, ulen: float) -> None:
    """An excitation variable from a parsed ``.3``-style table (conjugated, dimensional)."""
    xs, betas, xbar = table[:3]
    omega = np.array([_omega_of(x, column) for x in xs])
    grid = ds.wave_direction.values
    m = _positions(grid, np.deg2rad(betas))
    values = np.full((ds.omega.size, grid.size, NDOF), np.nan + 0j)
    values[np.ix_(_positions(ds.omega.values, omega), m)] = \
        np.conj(xbar) * _excitation_scale(rho, g, ulen)
    ds[name] = (("omega", "wave_direction", "influenced_dof"), values)


def _same_frequency(x: float, tol: float, grid: np.ndarray, grid_tol: np.ndarray
                    ) -> np.ndarray:
    """Indices of ``grid`` values that ``x`` equals within the printed precisions (the
    half units ``tol`` and ``grid_tol`` of the last digits): the marks (``x <= 0``) only
    equal the same mark."""
    if x <= 0.0:
        return np.flatnonzero(grid == x) if x == 0.0 else np.flatnonzero(grid < 0.0)
    slack = (tol + grid_tol) * (1.0 + 1e-9) + 4.0 * np.finfo(float).eps * abs(x)
    return np.flatnonzero((grid > 0.0) & (np.abs(grid - x) <= slack))


def _common_grid(tables: Mapping[str, tuple], files: Mapping[str, Path],
                 column: PeriodColumn) -> dict[str, np.ndarray]:
    """Each file's first-column values mapped onto one grid.

    Two files give the same frequency when their values agree within the precision both
    print them with (WAMIT 7.2 writes the period with 6 significant digits in ``.3fk`` and
    ``.3sc``, ``0.314159E+03``, and 7 in ``.1`` and ``.3``, ``3.141593E+02``); the most
    precise file gives the value. A value matching several of another file's is an error.
    """
    order = sorted(tables, key=lambda k: (float(np.median(tables[k][3] / np.maximum(
        np.abs(tables[k][0]), 1e-300))), DATA_KINDS.index(k)))
    grid, grid_tol = np.empty(0), np.empty(0)
    mapped: dict[str, np.ndarray] = {}
    for kind in order:
        xs, tols = tables[kind][0], tables[kind][3]
        out = np.empty_like(xs)
        new_x, new_tol = [], []
        for n, (x, tol) in enumerate(zip(xs, tols, strict=True)):
            hits = _same_frequency(x, tol, grid, grid_tol)
            if hits.size > 1:
                raise ResultFileError(
                    f"{files[kind]}: {_frequency_label(x, column)} equals "
                    f"{hits.size} frequencies of the other files within its printed "
                    f"precision ({', '.join(f'{v:.7g}' for v in grid[hits[:3]])})")
            out[n] = grid[hits[0]] if hits.size else x
            if not hits.size:
                new_x.append(x)
                new_tol.append(tol)
        if np.unique(out).size != out.size:
            raise ResultFileError(f"{files[kind]}: two of its frequencies equal the same "
                                  "frequency of another file within the printed precision")
        mapped[kind] = out
        grid = np.concatenate([grid, new_x])
        grid_tol = np.concatenate([grid_tol, new_tol])
    return {kind: mapped[kind] for kind in tables}


def _warn_negative_damping(ds: xr.Dataset, path: Path, table, column: PeriodColumn
                           ) -> None:
    """Log the significant modes whose diagonal damping is negative (a body radiating
    negative energy: a numerical failure of the run, often at its highest frequencies),
    naming the rows and what the retardation tail does with them; read as given. A
    warning beyond :data:`DAMPING_WARN` of the mode's largest damping, else info."""
    xs, lines = table[0], table[4]
    omega = np.array([_omega_of(x, column) for x in xs])
    dims = ("omega", "radiating_dof", "influenced_dof")
    b = ds["radiation_damping"].transpose(*dims).values
    a = ds["added_mass"].transpose(*dims).values
    w = ds.omega.values
    scales = mode_scales(a, w, float(ds.attrs["rho"]))
    sig = significant_modes(b, w, scales)
    k = _positions(w, omega)
    finite = np.isfinite(omega) & (omega > 0)
    for i in np.flatnonzero(sig):
        bi = b[k, i, i]
        peak = float(np.max(np.abs(bi[finite]), initial=0.0))
        rows = np.flatnonzero(finite & (bi < -DAMPING_NOISE * peak))
        if rows.size == 0:
            continue
        worst = rows[np.argmin(bi[rows])]
        at = [lines[r, i, i] for r in rows]
        shown = ", ".join(map(str, at[:4])) + (f" ... {at[-1]}" if len(at) > 4 else "")
        last = int(np.argmax(np.where(finite, omega, -1.0)))
        tail = ("the retardation tail above omega_max is left out for it (B taken 0 there, "
                "not continued negative)" if last in rows else
                "the retardation tail continues from its positive value at omega_max")
        unit = "kg m^2/s" if i >= 3 else "kg/s"
        log = LOG.warning if bi[worst] < -DAMPING_WARN * peak else LOG.info
        log("%s: negative %s damping B(%d,%d) at %d frequencies, omega %.4g to %.4g "
                    "rad/s (lines %s), down to %.4g %s (%.2g %% of its largest): read as "
                    "given; "
                    "K(t) integrates these rows, and %s", path.name, DOFS[i], i + 1, i + 1,
                    rows.size, omega[rows].min(), omega[rows].max(), shown, bi[worst], unit,
                    100 * bi[worst] / peak, tail)


def _warn_frequency_sets(files: Mapping[str, Path], sets: dict[str, set[float]]) -> None:
    """Log when the ``.1`` and ``.3`` files hold different finite frequencies."""
    finite = {k: {w for w in v if 0.0 < w < np.inf} for k, v in sets.items()}
    if len(finite) > 1 and len({frozenset(v) for v in finite.values()}) > 1:
        LOG.warning("WAMIT files %s hold different frequencies: missing values are NaN",
                    ", ".join(files[k].name for k in finite))


def read_wamit(prefix_or_paths, rho: float | None = None, g: float | None = None,
               ulen: float | None = None, water_depth: float | None = None,
               period_column: PeriodColumn | None = None) -> xr.Dataset:
    """Read WAMIT ``.1``, ``.3`` (``.3fk``, ``.3sc``) and ``.hst`` files into a database,
    with the second-order ``.8``/``.9`` mean drift and ``.12d``/``.12s`` QTF where given
    (:mod:`moorsim.io.wamit_drift`).

    ``prefix_or_paths``: the common prefix (``"dir/run"`` for ``dir/run.1``...; ``.1`` or
    ``.3`` must exist), a mapping kind -> path (kinds ``1 3 3fk 3sc hst 8 9 12d 12s gdf
    pot cfg out``),
    an iterable of paths (kinds from their suffixes) or what :func:`write_wamit` returned.
    ``rho`` [kg/m^3], ``g`` [m/s^2], ``ulen`` [m] and ``water_depth`` [m] (``inf``: deep)
    default to the run's files (see the module docstring); ``period_column`` to the
    ``.cfg`` ``IPEROUT``, else ``"period"``.

    Returns the dimensional database, omega ascending (0 and ``inf`` rows where the ``.1``
    has them, excitation NaN there), wave directions ascending [rad].
    Raises :class:`ResultFileError` for a missing file or bad content (naming the file,
    line or frequency), :class:`Unsupported` for several bodies or generalised modes.
    """
    files = _files_of(prefix_or_paths)
    info = _run_info(files)
    if isinstance(prefix_or_paths, WamitFiles):
        own = prefix_or_paths
        rho, g = own.rho if rho is None else rho, own.g if g is None else g
        ulen = own.ulen if ulen is None else ulen
        water_depth = own.water_depth if water_depth is None else water_depth
        period_column = period_column or own.period_column
    column = _pick_column(period_column, info)
    rho = _pick("rho", rho, info.rho, DEFAULT_RHO, "kg/m^3")
    g = _pick("g", g, info.g, DEFAULT_G, "m/s^2")
    ulen = _pick("ULEN", ulen, info.ulen, 1.0, "m", warn_default=True)
    depth = _pick("water depth", water_depth, info.depth, np.inf, "m")
    return _build(files, column, rho, g, ulen, depth)


def _build(files: Mapping[str, Path], column: PeriodColumn, rho: float, g: float,
           ulen: float, depth: float) -> xr.Dataset:
    """Parse the data files and assemble the database."""
    tables = {k: _read_excitation(files[k], column) for k in EXCITATION if k in files}
    if "1" in files:
        tables["1"] = _read_radiation(files["1"], column)
    common = _common_grid(tables, files, column)
    tables = {k: (common[k], *t[1:]) for k, t in tables.items()}
    omega_sets = {k: {_omega_of(x, column) for x in t[0]} for k, t in tables.items()}
    _warn_frequency_sets(files, omega_sets)
    omega = np.array(sorted(set().union(*omega_sets.values())))
    betas = sorted({b for k, t in tables.items() if k in EXCITATION for b in t[1]})
    names = ", ".join(p.name for k, p in files.items() if k in DATA_KINDS + SECOND_KINDS)
    ds = empty_database(omega, np.deg2rad(betas), rho=rho, g=g, water_depth=depth,
                        source=f"WAMIT: {names}")
    for kind, table in tables.items():
        if kind == "1":
            _fill_radiation(ds, table, column, rho, ulen)
            _warn_negative_damping(ds, files["1"], table, column)
        else:
            _fill_excitation(ds, EXCITATION[kind], table, column, rho, g, ulen)
    if "3" not in tables:
        LOG.warning("no WAMIT .3 file: a radiation-only database (excitation_force, "
                    "Froude_Krylov_force and diffraction_force missing; added mass, damping "
                    "and the time-domain radiation are complete)" if "1" in tables else
                    "no WAMIT .3 file: excitation_force left NaN")
    if "1" not in tables:
        LOG.warning("no WAMIT .1 file: added mass and radiation damping left NaN")
    if "hst" in files:
        ds["hydrostatic_stiffness"].values[:] = \
            _read_hydrostatics(files["hst"]) * _hydrostatic_scale(rho, g, ulen)
    else:
        LOG.warning("no WAMIT .hst file: hydrostatic_stiffness left 0")
    ds.attrs.update(wamit_ulen=float(ulen), wamit_period_column=column)
    if any(k in files for k in SECOND_KINDS):
        from .wamit_drift import add_second_order

        ds = add_second_order(ds, files, column, rho, g, ulen)
    return ds


# ------------------------------------------------------------------------------ writing


def _dof_values(ds: xr.Dataset, name: str, dims: tuple[str, ...]) -> np.ndarray:
    """``ds[name]`` as an array with ``dims`` in order and DOFs in WAMIT order."""
    try:
        da = ds[name].transpose(*dims)
        return da.sel({d: list(DOFS) for d in dims if d.endswith("_dof")}).values
    except (KeyError, ValueError) as err:
        raise CaseError(f"database variable {name!r} is not on dims {dims} with DOFs "
                        f"{', '.join(DOFS)}: {err}") from None


def _frequency_order(omega: np.ndarray) -> list[int]:
    """Write order: zero frequency, infinite frequency, then omega ascending."""
    zero = [k for k in range(omega.size) if omega[k] == 0.0]
    inf = [k for k in range(omega.size) if np.isinf(omega[k])]
    rest = sorted((k for k in range(omega.size) if 0.0 < omega[k] < np.inf),
                  key=lambda k: omega[k])
    return zero + inf + rest


def _usable(block: np.ndarray, name: str, omega: float) -> bool:
    """False for an all-NaN frequency (left out); a partly NaN one is an error."""
    nan = np.isnan(block)
    if nan.all():
        return False
    if nan.any():
        raise CaseError(f"database {name} has NaN at omega {omega:g} rad/s: WAMIT files "
                        "cannot hold it")
    return True


def _write_lines(path: Path, lines: list[str]) -> Path:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text("".join(lines))
    tmp.replace(path)
    return path


def _radiation_lines(ds: xr.Dataset, rho: float, ulen: float,
                     column: PeriodColumn) -> list[str]:
    """``.1`` rows: pairs identically zero at every frequency are left out, like WAMIT."""
    dims = ("omega", "radiating_dof", "influenced_dof")
    a, b = _dof_values(ds, "added_mass", dims), _dof_values(ds, "radiation_damping", dims)
    omega, scale = ds.omega.values, _radiation_scale(rho, ulen)
    keep = [k for k in _frequency_order(omega) if _usable(a[k], "added_mass", omega[k])]
    limits = [k for k in keep if not 0.0 < omega[k] < np.inf]
    dropped = [omega[k] for k in limits if np.any(np.nan_to_num(b[k]) != 0.0)]
    if dropped:
        LOG.warning("WAMIT .1 rows at omega %s hold no damping: nonzero values dropped",
                    dropped)
    for k in keep:
        if 0.0 < omega[k] < np.inf:
            _usable(b[k], "radiation_damping", omega[k])
    used = np.zeros((NDOF, NDOF), bool)
    for k in keep:
        used |= a[k] != 0.0
        if 0.0 < omega[k] < np.inf:
            used |= b[k] != 0.0
    lines = []
    for k in keep:
        x = _E.format(_column_of(omega[k], column))
        finite = 0.0 < omega[k] < np.inf
        for i in range(1, 7):
            for j in range(1, 7):
                if not used[j - 1, i - 1]:
                    continue
                text = f"{x} {i:5d} {j:5d} {_E.format(a[k, j - 1, i - 1] / scale[j - 1, i - 1])}"
                if finite:
                    bbar = b[k, j - 1, i - 1] / (scale[j - 1, i - 1] * omega[k])
                    text += f" {_E.format(bbar)}"
                lines.append(text + "\n")
    return lines


def _excitation_lines(ds: xr.Dataset, name: str, rho: float, g: float, ulen: float,
                      column: PeriodColumn) -> list[str]:
    """``.3``-style rows ``PER BETA I Mod Pha Re Im``, WAMIT phase (conjugated)."""
    x_all = _dof_values(ds, name, ("omega", "wave_direction", "influenced_dof"))
    omega, beta = ds.omega.values, np.rad2deg(ds.wave_direction.values)
    scale = _excitation_scale(rho, g, ulen)
    lines = []
    for k in _frequency_order(omega):
        if not _usable(x_all[k], name, omega[k]):
            continue
        x = _E.format(_column_of(omega[k], column))
        for m in np.argsort(beta, kind="stable"):
            wamit = np.conj(x_all[k, m]) / scale
            for i in range(NDOF):
                z = wamit[i]
                lines.append(f"{x} {_E.format(beta[m])} {i + 1:5d} {_E.format(abs(z))} "
                             f"{_E.format(np.degrees(np.angle(z)))} {_E.format(z.real)} "
                             f"{_E.format(z.imag)}\n")
    return lines


def _hydrostatic_lines(ds: xr.Dataset, rho: float, g: float, ulen: float) -> list[str]:
    """``.hst`` rows ``I J Cbar(I,J)`` for all 36 pairs."""
    c = _dof_values(ds, "hydrostatic_stiffness", ("influenced_dof", "radiating_dof"))
    if np.isnan(c).any():
        raise CaseError("database hydrostatic_stiffness has NaN: WAMIT files cannot hold it")
    cbar = c / _hydrostatic_scale(rho, g, ulen)
    return [f"{i:5d} {j:5d} {_E.format(cbar[i - 1, j - 1])}\n"
            for i in range(1, 7) for j in range(1, 7)]


def write_wamit(ds: xr.Dataset, prefix: str | Path, ulen: float = 1.0,
                period_column: PeriodColumn = "period") -> WamitFiles:
    """Write a database as WAMIT ``<prefix>.1``, ``.3`` (``.3fk``, ``.3sc``) and ``.hst``.

    The inverse of :func:`read_wamit`: nondimensional with ``ulen`` [m] and the database's
    ``rho`` and ``g``, WAMIT phase (conjugate), first column period [s] (or omega), marks
    -1 and 0 for omega = 0 and inf (added mass only there), 10 significant digits.
    Frequencies whose values are all NaN are left out of a file (the excitation at 0 and
    inf, typically); partly NaN data raise :class:`CaseError`.
    Returns the written files with the settings to read them back:
    ``read_wamit(write_wamit(ds, prefix))`` gives ``ds`` again to 1e-9 relative. The
    second-order variables (``drift_force``, ``qtf``) are not written.
    """
    column = _check_column(period_column)
    if not ulen > 0.0:
        raise CaseError(f"ulen = {ulen!r}: must be a positive length [m]")
    rho, g = float(ds.attrs["rho"]), float(ds.attrs["g"])
    prefix = Path(prefix)
    prefix.parent.mkdir(parents=True, exist_ok=True)
    files: dict[str, Path] = {}
    if "added_mass" in ds:
        files["1"] = _write_lines(Path(f"{prefix}.1"),
                                  _radiation_lines(ds, rho, ulen, column))
    for kind, name in EXCITATION.items():
        if name in ds:
            lines = _excitation_lines(ds, name, rho, g, ulen, column)
            if lines:
                files[kind] = _write_lines(Path(f"{prefix}.{kind}"), lines)
    if "hydrostatic_stiffness" in ds:
        files["hst"] = _write_lines(Path(f"{prefix}.hst"),
                                    _hydrostatic_lines(ds, rho, g, ulen))
    depth = float(ds.attrs.get("water_depth", np.inf))
    return WamitFiles(files, float(ulen), rho, g, depth, column)
