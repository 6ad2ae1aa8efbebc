"""Hull meshes for the panel method (Capytaine 3): parametric box barges and ship forms,
mesh files, lids against irregular frequencies and the checks a mesh must pass.

Conventions: body axes x forward, y to port, z up, the calm free surface at z = 0. A
hull mesh is the *immersed part only* (no panels above z = 0, the hull open at the
waterline), its normals point out of the hull into the water, so the displaced volume
``mesh.volume`` is positive.

Panel size. The panel edge ``a`` is chosen from the shortest wavelength to resolve:
``a = lambda(omega_max, water_depth) / panels_per_wavelength`` (default 8 panels per
wavelength, finite-depth dispersion ``omega^2 = g k tanh(k h)``), and at most a third
of the smallest hull dimension (:data:`MIN_PANELS` panels over it). Give ``panel_size``
to impose it instead. :func:`check_mesh` warns below :data:`MIN_PANELS_PER_WAVELENGTH`
panels per wavelength (largest panel edge against the wavelength).

Ship form (:func:`ship_hull`). Half-breadth ``y(x, s) = X(xi) * y_M(s)``,
``z = z_M(s)``, with ``xi = 2 x / L`` in [-1, 1] and ``s`` the arc length along the
midship half-section ``(y_M, z_M)``: a vertical side from the waterline to the bilge,
a circular bilge of radius ``R`` and a flat bottom to the keel. Sections away from
midships are the midship section scaled in breadth by the waterline function

    X(xi) = 1                                     for |xi| <= m   (parallel midbody)
    X(xi) = 1 - ((|xi| - m) / (1 - m)) ** q       for |xi| >  m   (entrance and run)

so every section area is ``X(xi) * A_M`` and, exactly,

    C_M = 1 - (1 - pi/4) R^2 / (b T)       (b = B/2, midship coefficient)
    C_P = m + (1 - m) q / (q + 1)          (prismatic coefficient)
    C_B = C_M * C_P.

Given ``C_B`` and ``C_M`` (default :func:`default_midship_coefficient`), ``q = 2``
(parabolic waterline ends) and the parallel-midbody fraction ``m = (q + 1) C_P - q``;
when that is negative there is no midbody (``m = 0``) and ``q = C_P / (1 - C_P)``. The
form is fore-aft symmetric with knife-edge stem and stern (a Wigley-like hull with a
box-like midship section); the panelled volume matches ``L B T C_B`` within 0.5 %
at the default resolution (C_B 0.5-0.99; checked in ``tests/hydro/test_panel.py``).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import capytaine as cpt
import numpy as np
from capytaine.meshes.abstract_meshes import AbstractMesh

from ..errors import CaseError
from ..physics.waves import wavenumber as dispersion

LOG = logging.getLogger(__name__)
#: gravity [m/s^2] of the panel solves unless a case gives one: Capytaine's default and
#: the hydro schema's (``gravity_mps2``); the time domain takes the database's own
G_HYDRO = 9.81

DEFAULT_PANELS_PER_WAVELENGTH = 8
MIN_PANELS_PER_WAVELENGTH = 6.0
MIN_PANELS = 3  # at least this many panels over each hull dimension
WATERLINE_TOL = 1e-6  # [m] |z| below which a vertex lies on the free surface


# --------------------------------------------------------------------------- waves


def wavenumber(omega: float, water_depth: float = np.inf, g: float = G_HYDRO) -> float:
    """Wavenumber k [rad/m] of ``omega`` [rad/s]: ``omega^2 = g k tanh(k h)`` (the one
    dispersion relation, :func:`moorsim.physics.waves.wavenumber`, for one frequency)."""
    omega = float(omega)
    if omega < 0.0 or not np.isfinite(omega):
        raise CaseError(f"omega must be finite and >= 0, got {omega}")
    return float(dispersion(omega, float(water_depth), g))


def wavelength(omega: float, water_depth: float = np.inf, g: float = G_HYDRO) -> float:
    """Wavelength [m] of ``omega`` [rad/s] in ``water_depth`` [m] (``inf`` for omega 0)."""
    k = wavenumber(omega, water_depth, g)
    return np.inf if k == 0.0 else 2.0 * np.pi / k


def panel_size_for(omega_max: float, water_depth: float = np.inf, g: float = G_HYDRO,
                   panels_per_wavelength: float = DEFAULT_PANELS_PER_WAVELENGTH) -> float:
    """Panel edge [m] resolving the wavelength of ``omega_max`` with the given panels."""
    if panels_per_wavelength <= 0:
        raise CaseError(f"panels_per_wavelength must be > 0, got {panels_per_wavelength}")
    return wavelength(omega_max, water_depth, g) / panels_per_wavelength


def _panel_edge(dims, panel_size, omega_max, water_depth, g, panels_per_wavelength) -> float:
    if panel_size is not None:
        if not panel_size > 0:
            raise CaseError(f"panel_size must be > 0, got {panel_size}")
        return float(panel_size)
    edge = min(dims) / MIN_PANELS
    if omega_max is not None:
        edge = min(edge, panel_size_for(omega_max, water_depth, g, panels_per_wavelength))
    return edge


def _count(length: float, edge: float, even: bool = False) -> int:
    n = max(MIN_PANELS, int(np.ceil(length / edge - 1e-9)))
    if even and n % 2:
        n += 1
    return n


def _positive(**values) -> None:
    for name, value in values.items():
        if not (np.isfinite(value) and value > 0):
            raise CaseError(f"{name} must be finite and > 0, got {value}")


# --------------------------------------------------------------------------- hulls


def box_barge(length: float, beam: float, draft: float, *, panel_size: float | None = None,
              omega_max: float | None = None, water_depth: float = np.inf, g: float = G_HYDRO,
              panels_per_wavelength: float = DEFAULT_PANELS_PER_WAVELENGTH,
              symmetry: bool = False, name: str = "box_barge") -> AbstractMesh:
    """Immersed part of a rectangular barge ``length x beam x draft`` [m], centred on the
    origin at the waterline (keel at ``z = -draft``), open at ``z = 0``.

    ``symmetry=True`` returns Capytaine's two-plane :class:`ReflectionSymmetricMesh`
    (even panel counts; about 4x fewer influence coefficients), else a plain mesh.
    """
    _positive(length=length, beam=beam, draft=draft)
    a = _panel_edge((length, beam, draft), panel_size, omega_max, water_depth, g,
                    panels_per_wavelength)
    res = (_count(length, a, even=symmetry), _count(beam, a, even=symmetry), _count(draft, a))
    return cpt.mesh_parallelepiped(size=(length, beam, draft), center=(0.0, 0.0, -draft / 2),
                                   resolution=res, missing_sides={"top"},
                                   reflection_symmetry=symmetry, name=name)


def sphere(radius: float, center_z: float = 0.0, *, panel_size: float | None = None,
           omega_max: float | None = None, water_depth: float = np.inf, g: float = G_HYDRO,
           panels_per_wavelength: float = DEFAULT_PANELS_PER_WAVELENGTH,
           name: str = "sphere") -> AbstractMesh:
    """A sphere of ``radius`` [m] centred on the z axis at ``center_z`` [m] (0: floating
    half immersed; <= -radius: wholly submerged), its immersed part, panels of about the
    :func:`_panel_edge` size along a meridian and round the equator."""
    _positive(radius=radius)
    if not (np.isfinite(center_z) and center_z < radius):
        raise CaseError(f"sphere center_z_m must be finite and below the radius "
                        f"{radius:g} m (some of it immersed), got {center_z}")
    edge = _panel_edge((2.0 * radius,), panel_size, omega_max, water_depth, g,
                       panels_per_wavelength)
    n_theta = max(16, _count(np.pi * radius, edge, even=True))  # pole to pole
    n_phi = max(32, _count(2.0 * np.pi * radius, edge, even=True))
    mesh = cpt.mesh_sphere(radius=radius, center=(0.0, 0.0, center_z),
                           resolution=(n_theta, n_phi), name=name)
    return mesh if center_z <= -radius else mesh.immersed_part()


MAX_PRISMATIC = 0.995  # the ends must taper: a prism is a box_barge


def default_midship_coefficient(block_coefficient: float) -> float:
    """A typical midship coefficient for a block coefficient: 0.90 (C_B 0.5) to 0.99,
    raised (up to 1, no bilge radius) so that C_P = C_B / C_M stays <= 0.98."""
    cm = float(np.clip(0.75 + 0.3 * block_coefficient, 0.90, 0.99))
    return min(max(cm, block_coefficient / 0.98), 1.0)


@dataclass(frozen=True)
class ShipForm:
    """Parameters of the :func:`ship_hull` form (see the module docstring)."""

    length: float
    beam: float
    draft: float
    block_coefficient: float
    midship_coefficient: float
    prismatic_coefficient: float
    bilge_radius: float  # R [m]
    midbody_fraction: float  # m, fraction of L that is parallel midbody
    end_exponent: float  # q

    def waterline(self, xi: np.ndarray) -> np.ndarray:
        """Waterline function X(xi), xi = 2x/L."""
        u = np.clip((np.abs(xi) - self.midbody_fraction) / (1.0 - self.midbody_fraction),
                    0.0, 1.0) if self.midbody_fraction < 1.0 else np.zeros_like(xi)
        return 1.0 - u ** self.end_exponent


def ship_form(length: float, beam: float, draft: float, block_coefficient: float, *,
              midship_coefficient: float | None = None, end_exponent: float = 2.0) -> ShipForm:
    """Solve the :func:`ship_hull` form parameters for the main particulars."""
    _positive(length=length, beam=beam, draft=draft)
    cb = float(block_coefficient)
    if not 0.3 <= cb <= MAX_PRISMATIC:
        raise CaseError(f"block_coefficient must be in [0.3, {MAX_PRISMATIC}], got {cb}")
    cm = default_midship_coefficient(cb) if midship_coefficient is None else float(
        midship_coefficient)
    b = beam / 2.0
    r_max = min(b, draft)
    cm_min = 1.0 - (1.0 - np.pi / 4.0) * r_max * r_max / (b * draft)
    if not cm_min <= cm <= 1.0:
        raise CaseError(f"midship_coefficient {cm} outside [{cm_min:.4f}, 1] for beam "
                        f"{beam} m and draft {draft} m")
    if cb > MAX_PRISMATIC * cm:
        raise CaseError(f"block_coefficient {cb} / midship_coefficient {cm} = {cb / cm:.4g}: "
                        f"the prismatic coefficient must be <= {MAX_PRISMATIC} (use "
                        "box_barge for a prism)")
    radius = float(np.sqrt((1.0 - cm) * b * draft / (1.0 - np.pi / 4.0)))
    cp = cb / cm
    q = float(end_exponent)
    if not q > 0:
        raise CaseError(f"end_exponent must be > 0, got {q}")
    m = (q + 1.0) * cp - q
    if m < 0.0:
        m, q = 0.0, cp / (1.0 - cp)
    return ShipForm(length, beam, draft, cb, cm, cp, radius, m, q)


def _segments(length: float, edge: float, minimum: int) -> int:
    return 0 if length <= 1e-12 else max(minimum, int(np.ceil(length / edge - 1e-9)))


def _midship_section(form: ShipForm, edge: float) -> np.ndarray:
    """Points ``(y, z)`` along the midship half-section from the waterline (y = B/2,
    z = 0) down the side, round the bilge (at least 6 segments) and along the flat
    bottom to the keel (y = 0, z = -T); segment ends at the tangent points."""
    b, t, r = form.beam / 2.0, form.draft, form.bilge_radius
    n_side = _segments(t - r, edge, 1)
    n_arc = _segments(0.5 * np.pi * r, edge, 6)
    n_bottom = _segments(b - r, edge, 2)
    pts = [np.column_stack([np.full(n_side + 1, b), np.linspace(0.0, -(t - r), n_side + 1)])]
    if n_arc:
        theta = np.linspace(0.0, 0.5 * np.pi, n_arc + 1)
        pts.append(np.column_stack([(b - r) + r * np.cos(theta), -(t - r) - r * np.sin(theta)]))
    if n_bottom:
        pts.append(np.column_stack([np.linspace(b - r, 0.0, n_bottom + 1),
                                    np.full(n_bottom + 1, -t)]))
    section = np.concatenate(pts)
    keep = np.ones(len(section), bool)
    keep[1:] = np.linalg.norm(np.diff(section, axis=0), axis=1) > 1e-12
    section = section[keep]
    section[-1] = (0.0, -t)
    return section


def _stations(form: ShipForm, edge: float) -> np.ndarray:
    """Stations xi in [0, 1] (midships to the stem): the parallel midbody and at least
    8 segments over the entrance, a station at its start."""
    half, m = 0.5 * form.length, form.midbody_fraction
    n_mid = _segments(m * half, edge, 1)
    n_end = _segments((1.0 - m) * half, edge, 8)
    parts = [np.linspace(0.0, m, n_mid + 1)] if n_mid else [np.zeros(1)]
    if n_end:
        parts.append(np.linspace(m, 1.0, n_end + 1)[1:])
    return np.concatenate(parts)


def _grid_faces(ni: int, nj: int) -> np.ndarray:
    """Quads of an (ni+1) x (nj+1) structured grid, vertex (i, j) at i*(nj+1) + j,
    ordered (i,j) (i+1,j) (i+1,j+1) (i,j+1)."""
    i, j = np.meshgrid(np.arange(ni), np.arange(nj), indexing="ij")
    v = i * (nj + 1) + j
    return np.stack([v, v + nj + 1, v + nj + 2, v + 1], axis=-1).reshape(-1, 4)


def ship_hull(length: float, beam: float, draft: float, block_coefficient: float, *,
              midship_coefficient: float | None = None, end_exponent: float = 2.0,
              panel_size: float | None = None, omega_max: float | None = None,
              water_depth: float = np.inf, g: float = G_HYDRO,
              panels_per_wavelength: float = DEFAULT_PANELS_PER_WAVELENGTH,
              symmetry: bool = False, name: str = "ship") -> AbstractMesh:
    """Immersed part of a ship-shaped hull from its main particulars (the form of the
    module docstring: parallel midbody, parabolic ends, box-like sections with a bilge
    radius; ``L B T C_B`` matched exactly by the form, to <1 % by the panels).

    Midships at the origin, keel at ``z = -draft``. ``symmetry=True`` returns the
    two-plane :class:`ReflectionSymmetricMesh` (the form is fore-aft symmetric).
    """
    form = ship_form(length, beam, draft, block_coefficient,
                     midship_coefficient=midship_coefficient, end_exponent=end_exponent)
    a = _panel_edge((length, beam, draft), panel_size, omega_max, water_depth, g,
                    panels_per_wavelength)
    section = _midship_section(form, a)
    xi = _stations(form, a)
    if not symmetry:  # the whole port side, stem to stern
        xi = np.concatenate([-xi[:0:-1], xi])
    # port half (y >= 0), or with symmetry its forward quarter (x >= 0, y >= 0)
    width = form.waterline(xi)
    verts = np.empty((xi.size, len(section), 3))
    verts[..., 0] = 0.5 * length * xi[:, None]
    verts[..., 1] = width[:, None] * section[None, :, 0]
    verts[..., 2] = section[None, :, 1]
    faces = _grid_faces(xi.size - 1, len(section) - 1)  # x, s increasing: normals out
    port = cpt.Mesh(verts.reshape(-1, 3), faces, name=f"port_of_{name}", auto_check=False)
    if symmetry:
        half = cpt.ReflectionSymmetricMesh(port, plane="yOz", name=f"half_of_{name}")
        return cpt.ReflectionSymmetricMesh(half, plane="xOz", name=name)
    return port.join_meshes(port.mirrored("xOz"), name=name)


# --------------------------------------------------------------------------- lids, files


def _inside_projection(points: np.ndarray, mesh: cpt.Mesh) -> np.ndarray:
    """Parity of the number of panels of ``mesh`` whose horizontal projection strictly
    contains each point (n, 2): odd means inside the hull's waterplane section."""
    quads = mesh.vertices[mesh.faces][:, :, :2]  # (m, 4, 2), triangles padded
    edge = np.roll(quads, -1, axis=1) - quads
    rel = points[:, None, None, :] - quads[None]
    cross = rel[..., 0] * edge[None, ..., 1] - rel[..., 1] * edge[None, ..., 0]
    degenerate = (np.abs(edge).sum(axis=-1) < 1e-12)[None]
    pos = np.all((cross > 0) | degenerate, axis=-1)
    neg = np.all((cross < 0) | degenerate, axis=-1)
    area = 0.5 * np.abs(np.sum(quads[..., 0] * np.roll(quads[..., 1], -1, axis=1)
                               - np.roll(quads[..., 0], -1, axis=1) * quads[..., 1], axis=1))
    contains = (pos | neg) & (area > 1e-12)[None]
    return contains.sum(axis=1) % 2 == 1


def _plain_lid(hull: cpt.Mesh, z: float, edge: float, planes: frozenset) -> cpt.Mesh:
    below = hull.clipped(origin=(0.0, 0.0, z), normal=(0.0, 0.0, 1.0)) if z < 0 else hull
    lo, hi = below.vertices[:, :2].min(axis=0), below.vertices[:, :2].max(axis=0)
    # keep the lid a quarter panel off the hull (a hull collocation point on a lid panel
    # edge makes the influence coefficients singular: NaN in FinGreen3D), except along
    # the symmetry planes, where the lid must reach the plane
    margin = 0.25 * edge
    for axis, plane in ((0, "yOz"), (1, "xOz")):
        on_plane = plane in planes
        if not (on_plane and abs(lo[axis]) < 1e-9):
            lo[axis] += margin
        if not (on_plane and abs(hi[axis]) < 1e-9):
            hi[axis] -= margin
    if np.any(hi <= lo):
        return cpt.Mesh(None, None)
    nx, ny = (max(1, int(np.ceil((top - bot) / edge - 1e-9)))
              for bot, top in zip(lo, hi, strict=True))
    gx, gy = np.linspace(lo[0], hi[0], nx + 1), np.linspace(lo[1], hi[1], ny + 1)
    verts = np.array([(x, y, z) for x in gx for y in gy])
    faces = _grid_faces(nx, ny)[:, ::-1]  # (i,j) (i,j+1) (i+1,j+1) (i+1,j): normals down
    centre = verts[faces].mean(axis=1)[:, None, :2]
    # each corner pulled slightly into its face: no test point lies on a hull panel edge
    probes = (verts[faces][:, :, :2] + 1e-4 * (centre - verts[faces][:, :, :2])).reshape(-1, 2)
    inside = _inside_projection(probes, below).reshape(-1, 4).all(axis=1)
    if not inside.any():
        return cpt.Mesh(None, None)
    return cpt.Mesh(verts, faces[inside], auto_check=False)


def _lid_like(hull: AbstractMesh, z: float, edge: float,
              planes: frozenset = frozenset()) -> AbstractMesh:
    if isinstance(hull, cpt.ReflectionSymmetricMesh):
        half = _lid_like(hull.half, z, edge, planes | {hull.plane})
        return half if half.nb_faces == 0 else cpt.ReflectionSymmetricMesh(half, plane=hull.plane)
    return _plain_lid(merged(hull), z, edge, planes)


def lowest_lid_height(hull: AbstractMesh, omega_max: float, g: float = G_HYDRO) -> float:
    """Lowest lid height [m] whose own irregular frequencies (the thin layer between
    lid and free surface, Capytaine's estimate over the waterplane span) stay above
    ``omega_max``, with Capytaine's 0.9 safety factor; 0 if none is needed."""
    m = merged(hull)
    span = np.ptp(m.vertices[:, :2], axis=0)
    p = float(np.hypot(1.0 / span[0], 1.0 / span[1]))
    ratio = np.pi * g * p / (omega_max * omega_max)
    if ratio >= 1.0:  # every lid depth is safe
        return -np.inf
    return 0.9 * -float(np.arctanh(ratio)) / (np.pi * p)


def lid_mesh(hull: AbstractMesh, *, omega_max: float | None = None, z: float | None = None,
             panel_size: float | None = None, g: float = G_HYDRO) -> AbstractMesh:
    """Lid over the interior waterplane of ``hull`` (normals down), for Capytaine's
    irregular-frequency removal (``FloatingBody(lid_mesh=...)``); it keeps the hull's
    reflection symmetries.

    Height ``z`` by default: 5 % of the draft below the free surface, raised to
    :func:`lowest_lid_height` (``omega_max``) when that is higher (a deeper lid has its
    own irregular frequencies below ``omega_max``: the lid at that height, 6.6 m under a
    47 m x 310 m waterplane for 1.2 rad/s, spoilt heave and pitch at 1.15-1.2 rad/s), and
    never exactly 0 (FinGreen3D is singular on the free surface). Panels:
    ``panel_size`` or the hull's median panel edge; lid panels lie wholly inside the
    waterplane section, a quarter panel off the hull.
    """
    m = merged(hull)
    draft = -float(m.vertices[:, 2].min())
    if z is None:
        z = -0.05 * draft
        if omega_max is not None and 0.0 < omega_max < np.inf:
            z = max(z, lowest_lid_height(hull, omega_max, g))
    if not -draft < z <= 0.0:
        raise CaseError(f"lid height z = {z} m must be in (-draft, 0] = ({-draft:.4g}, 0]")
    if panel_size is None:
        edges = [np.linalg.norm(m.vertices[f] - m.vertices[np.roll(f, -1)], axis=1).max()
                 for f in m._faces]
        panel_size = float(np.median(edges))
    lid = _lid_like(hull, float(z), float(panel_size))
    if lid.nb_faces == 0:
        raise CaseError(f"no lid could be generated at z = {z:.4g} m with panels of "
                        f"{panel_size:.4g} m: no lid panel fits inside the waterplane")
    return lid


def load_mesh(path: str | Path, file_format: str | None = None, *, clip: bool = True,
              water_depth: float = np.inf) -> AbstractMesh:
    """Read a mesh file in any format Capytaine reads (GDF, HST, MAR/Nemoh, PNL and,
    through meshio/trimesh when installed, STL, OBJ, MSH, ...). ``clip`` keeps the
    immersed part (below ``z = 0`` and above the sea bottom)."""
    path = Path(path)
    if not path.is_file():
        raise CaseError(f"mesh file {str(path)!r} not found")
    try:
        mesh = cpt.load_mesh(path, file_format)
    except (ValueError, TypeError, KeyError) as err:
        raise CaseError(f"cannot read mesh file {str(path)!r}: {err}") from err
    if clip:
        mesh = mesh.immersed_part(water_depth=water_depth)
    if mesh.nb_faces == 0:
        raise CaseError(f"mesh file {str(path)!r} has no panels below the free surface")
    return mesh


def flipped(mesh: AbstractMesh) -> cpt.Mesh:
    """The mesh with every face reversed (normals flipped)."""
    m = merged(mesh)
    return cpt.Mesh(m.vertices, [f[::-1] for f in m._faces], name=m.name, auto_clean=False,
                    auto_check=False)


def merged(mesh: AbstractMesh) -> cpt.Mesh:
    """A plain :class:`capytaine.Mesh` (symmetries expanded)."""
    return mesh.merged() if not isinstance(mesh, cpt.Mesh) else mesh


# --------------------------------------------------------------------------- checks


@dataclass(frozen=True)
class MeshReport:
    """What :func:`check_mesh` measured."""

    nb_faces: int
    volume: float  # [m^3] displaced volume (divergence theorem; < 0: inside out)
    draft: float  # [m]
    max_panel: float  # [m] longest panel edge (hull and lid)
    wavelength: float | None  # [m] at omega_max
    panels_per_wavelength: float | None
    warnings: tuple[str, ...] = ()


def _edges(mesh: cpt.Mesh) -> tuple[np.ndarray, np.ndarray]:
    """Directed edges (n, 2) of all faces on vertices merged to a tolerance, and the
    merged vertex coordinates."""
    scale = max(float(np.ptp(mesh.vertices, axis=0).max()), 1.0)
    key = np.round(mesh.vertices / (1e-7 * scale)).astype(np.int64)
    _, inverse = np.unique(key, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    edges = []
    for face in mesh._faces:
        ids = [int(inverse[v]) for v in face]
        ids = [v for k, v in enumerate(ids) if v != ids[k - 1]]  # drop repeated vertices
        edges.extend((ids[k], ids[(k + 1) % len(ids)]) for k in range(len(ids)))
    coords = np.zeros((inverse.max() + 1, 3))
    coords[inverse] = mesh.vertices
    return np.asarray(edges, dtype=np.int64).reshape(-1, 2), coords


def _max_edge(mesh: cpt.Mesh) -> float:
    best = 0.0
    for face in mesh._faces:
        p = mesh.vertices[face]
        best = max(best, float(np.linalg.norm(p - np.roll(p, -1, axis=0), axis=1).max()))
    return best


def check_mesh(mesh: AbstractMesh, omega_max: float | None = None,
               water_depth: float = np.inf, *, g: float = G_HYDRO,
               lid: AbstractMesh | None = None,
               min_panels_per_wavelength: float = MIN_PANELS_PER_WAVELENGTH) -> MeshReport:
    """Check a hull mesh before a panel-method run.

    Errors (:class:`~moorsim.errors.CaseError`, one line with the numbers): empty mesh,
    panels above the free surface, not watertight (panel edges used once below the
    waterline: the hull must be closed up to z = 0), inconsistent panel orientation,
    inside out (negative displaced volume: normals point into the hull), hull reaching
    the sea bottom (draft >= water depth). Soft issues are logged as warnings and
    listed in the report: panels too coarse for ``omega_max`` (fewer than
    ``min_panels_per_wavelength`` longest panel edges per wavelength).
    """
    m = merged(mesh)
    if m.nb_faces == 0:
        raise CaseError("mesh has no panels")
    zmax, zmin = float(m.vertices[:, 2].max()), float(m.vertices[:, 2].min())
    if zmax > WATERLINE_TOL:
        n_above = int(np.count_nonzero(m.faces_centers[:, 2] > WATERLINE_TOL))
        raise CaseError(f"mesh reaches z = {zmax:.4g} m above the free surface "
                        f"({n_above} panels centred above z = 0): keep the immersed part "
                        "(mesh.immersed_part())")
    draft = -zmin
    if np.isfinite(water_depth) and draft >= water_depth - WATERLINE_TOL:
        raise CaseError(f"hull draft {draft:.4g} m reaches the sea bottom: water depth "
                        f"{water_depth:.4g} m (needs draft < depth)")

    edges, coords = _edges(m)
    pairs = {}
    for a, b in edges:
        pairs.setdefault((min(a, b), max(a, b)), []).append(a < b)
    on_waterline = np.abs(coords[:, 2]) <= WATERLINE_TOL
    free = [e for e, d in pairs.items() if len(d) == 1
            and not (on_waterline[e[0]] and on_waterline[e[1]])]
    if free:
        zs = coords[np.array(free).ravel(), 2]
        raise CaseError(f"mesh is not watertight: {len(free)} panel edges below the waterline "
                        f"belong to one panel only (z from {zs.min():.4g} to {zs.max():.4g} m)"
                        "; the hull must be closed up to z = 0")
    flipped_edges = sum(1 for d in pairs.values() if len(d) == 2 and d[0] == d[1])
    if flipped_edges:
        raise CaseError(f"mesh panels are inconsistently oriented: {flipped_edges} edges are "
                        "run the same way by both their panels (some normals flipped)")
    volume = float(m.volume)
    if volume <= 0.0:
        raise CaseError(f"mesh is inside out: displaced volume {volume:.6g} m^3 <= 0 "
                        "(normals point into the hull); reverse the panels")

    max_panel = _max_edge(m)
    if lid is not None:
        max_panel = max(max_panel, _max_edge(merged(lid)))
    warnings: list[str] = []
    lam = ppw = None
    if omega_max is not None and 0.0 < omega_max < np.inf:
        lam = wavelength(omega_max, water_depth, g)
        ppw = lam / max_panel
        if ppw < min_panels_per_wavelength:
            msg = (f"panels too coarse for omega_max = {omega_max:.4g} rad/s: wavelength "
                   f"{lam:.4g} m (depth {water_depth:.4g} m) over the longest panel edge "
                   f"{max_panel:.4g} m gives {ppw:.2f} panels per wavelength "
                   f"(< {min_panels_per_wavelength:g}); use panel edges <= "
                   f"{lam / DEFAULT_PANELS_PER_WAVELENGTH:.4g} m")
            LOG.warning(msg)
            warnings.append(msg)
    return MeshReport(nb_faces=m.nb_faces, volume=volume, draft=draft, max_panel=max_panel,
                      wavelength=lam, panels_per_wavelength=ppw,
                      warnings=tuple(warnings))
