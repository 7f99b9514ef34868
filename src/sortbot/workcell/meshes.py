"""Triangle meshes of fruit and other objects, generated in code (pure numpy, no files).

Every mesh is centred on its axis-aligned bounding box, so the body's origin is the point the
semantic map's ``x y z`` names (contracts §1), whatever the shape.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class Mesh:
    """``vertices`` (N, 3) metres; ``faces`` (M, 3) vertex indices, counter-clockwise outside."""

    vertices: FloatArray
    faces: npt.NDArray[np.int64]

    @property
    def extents(self) -> tuple[float, float, float]:
        span = self.vertices.max(axis=0) - self.vertices.min(axis=0)
        return (float(span[0]), float(span[1]), float(span[2]))

    def centred(self) -> Mesh:
        """The same mesh moved so its bounding box is centred on the origin."""
        mid = (self.vertices.max(axis=0) + self.vertices.min(axis=0)) / 2.0
        return Mesh(self.vertices - mid, self.faces)

    def scaled(self, sx: float, sy: float, sz: float) -> Mesh:
        return Mesh(self.vertices * np.array([sx, sy, sz]), self.faces)

    def to_obj(self) -> str:
        """Wavefront OBJ text (what PyBullet's renderers and collision loader read)."""
        lines = [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in self.vertices.tolist()]
        lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in self.faces.tolist()]
        return "\n".join(lines) + "\n"


def _grid_faces(rows: int, cols: int) -> list[tuple[int, int, int]]:
    # Quads between consecutive rings of ``cols`` vertices, wrapping around.
    faces = []
    for i in range(rows - 1):
        for j in range(cols):
            a, b = i * cols + j, i * cols + (j + 1) % cols
            c, d = a + cols, b + cols
            faces += [(a, b, d), (a, d, c)]
    return faces


def revolve(radius: FloatArray, height: FloatArray, segments: int = 48) -> Mesh:
    """Surface of revolution about z of the profile (radius[i], height[i]), bottom to top.

    The ends are closed with a fan (a pole when the end radius is 0, a flat cap otherwise).

    >>> m = revolve(np.array([0.0, 1.0, 1.0, 0.0]), np.array([0.0, 0.0, 2.0, 2.0]), 4)
    >>> [round(e, 6) for e in m.extents]
    [2.0, 2.0, 2.0]
    """
    r = np.asarray(radius, dtype=np.float64)
    z = np.asarray(height, dtype=np.float64)
    phi = np.linspace(0.0, 2.0 * math.pi, segments, endpoint=False)
    ring_x = r[:, None] * np.cos(phi)[None, :]
    ring_y = r[:, None] * np.sin(phi)[None, :]
    ring_z = np.broadcast_to(z[:, None], ring_x.shape)
    verts = np.stack((ring_x, ring_y, ring_z), axis=-1).reshape(-1, 3)
    faces = _grid_faces(len(r), segments)
    bottom, top = len(verts), len(verts) + 1
    verts = np.vstack((verts, [[0.0, 0.0, z[0]], [0.0, 0.0, z[-1]]]))
    last = (len(r) - 1) * segments
    for j in range(segments):
        k = (j + 1) % segments
        faces.append((bottom, k, j))
        faces.append((top, last + j, last + k))
    return Mesh(verts, np.asarray(faces, dtype=np.int64)).centred()


def _polar(n: int) -> FloatArray:
    return np.linspace(math.pi, 0.0, n)  # bottom pole to top pole


def sphere(diameter: float, rings: int = 32, segments: int = 48) -> Mesh:
    """A fine UV sphere, its vertices pushed out so the facets' mean radius is the true one."""
    # Facets sit inside their vertices; the fix keeps the rendered size within ~0.1 %.
    r = diameter / 2.0 / math.cos(math.pi / (2 * segments))
    t = _polar(rings + 1)
    return revolve(r * np.sin(t), r * np.cos(t), segments)


def apple(diameter: float) -> Mesh:
    """A sphere with a small flat base (it stands still) and a shallow dimple at the stem."""
    r = diameter / 2.0 / math.cos(math.pi / 96)
    t = _polar(41)
    rad, z = r * np.sin(t), r * np.cos(t)
    z = np.maximum(z, -0.97 * r)
    near_stem = t < 0.35
    z = np.where(near_stem, z - 0.08 * r * (1.0 - t / 0.35) ** 2, z)
    return revolve(rad, z, 48)


def orange(diameter: float) -> Mesh:
    """A slightly flattened sphere with a fine dimpled (peel-like) surface."""
    rings, segments = 40, 64
    r = diameter / 2.0
    t = _polar(rings + 1)
    phi = np.linspace(0.0, 2.0 * math.pi, segments, endpoint=False)
    bumps = 1.0 + 0.012 * np.sin(9 * t)[:, None] * np.cos(13 * phi)[None, :]
    bumps[0, :] = bumps[-1, :] = 1.0
    x = r * np.sin(t)[:, None] * np.cos(phi)[None, :] * bumps
    y = r * np.sin(t)[:, None] * np.sin(phi)[None, :] * bumps
    z = 0.94 * r * np.cos(t)[:, None] * bumps
    z = np.maximum(z, -0.92 * r)
    verts = np.stack((x, y, z), axis=-1).reshape(-1, 3)
    faces = np.asarray(_grid_faces(rings + 1, segments), dtype=np.int64)
    mesh = Mesh(verts, faces).centred()
    span = mesh.extents
    return mesh.scaled(*(diameter / max(span[0], span[1]),) * 3)


def lemon(length: float) -> Mesh:
    """An ellipsoid with pointed tips, lying along x; a slightly oval section keeps it still."""
    u = np.linspace(-1.0, 1.0, 41)
    radius = 0.36 * length * (1.0 - u**2) ** 0.62
    return _lying(revolve(radius, 0.5 * length * u, 40), 0.9)


def carrot(length: float) -> Mesh:
    """A tapered cone with a flat top, lying along x."""
    u = np.linspace(0.0, 1.0, 30)
    return _lying(revolve(0.09 * length * (1.0 - u) ** 0.9, length * u, 32), 0.95)


def _lying(mesh: Mesh, flatten: float) -> Mesh:
    # Turn the long axis from z to x; a slightly oval section keeps it from rolling.
    v = mesh.vertices
    lying = np.stack((v[:, 2], v[:, 1], flatten * v[:, 0]), axis=-1)
    return Mesh(lying, mesh.faces[:, ::-1].copy()).centred()


def pear(height: float) -> Mesh:
    """Two merged spheres (a body and a smaller top) on a flat base, standing up."""
    rb = 0.5 * 0.62 * height  # body radius: a pear is ~0.62 times as wide as tall
    rt = 0.62 * rb
    zb, zt = rb, height - rt
    z = np.linspace(0.02 * rb, height, 60)
    body = np.sqrt(np.clip(rb**2 - (z - zb) ** 2, 0.0, None))
    top = np.sqrt(np.clip(rt**2 - (z - zt) ** 2, 0.0, None))
    k = 0.012 * height  # smooth maximum: a waist instead of a crease
    radius = k * np.log(np.exp(body / k) + np.exp(top / k) - 1.0)
    radius[-1] = 0.0
    z[0] = 0.0
    radius[0] = math.sqrt(rb**2 - (zb - 0.02 * rb) ** 2) * 0.6
    return revolve(np.maximum(radius, 0.0), z, 48)


def banana(length: float) -> Mesh:
    """A tapered, curved tube lying on the table, bent in the horizontal plane."""
    n_along, n_around = 40, 20
    radius = 0.1 * length  # maximum tube radius
    bend = 1.1  # radians of arc
    arc_r = length / (2.0 * math.sin(bend / 2.0))  # chord = length
    s = np.linspace(-bend / 2.0, bend / 2.0, n_along)
    cx, cy = arc_r * np.sin(s), arc_r * np.cos(s) - arc_r
    u = np.linspace(-1.0, 1.0, n_along)
    tube = radius * np.clip(1.0 - np.abs(u) ** 3, 0.08, None) ** 0.5
    a = np.linspace(0.0, 2.0 * math.pi, n_around, endpoint=False)
    # Section in the plane spanned by the arc's outward normal (in xy) and z.
    nx, ny = np.sin(s), np.cos(s)
    x = cx[:, None] + tube[:, None] * np.cos(a)[None, :] * nx[:, None]
    y = cy[:, None] + tube[:, None] * np.cos(a)[None, :] * ny[:, None]
    z = tube[:, None] * np.sin(a)[None, :] * 0.85
    verts = np.stack((x, y, z), axis=-1).reshape(-1, 3)
    faces = _grid_faces(n_along, n_around)
    first, last = len(verts), len(verts) + 1
    verts = np.vstack((verts, [[cx[0], cy[0], 0.0], [cx[-1], cy[-1], 0.0]]))
    end = (n_along - 1) * n_around
    for j in range(n_around):
        k = (j + 1) % n_around
        faces += [(first, k, j), (last, end + j, end + k)]
    mesh = Mesh(verts, np.asarray(faces, dtype=np.int64))
    return _outward(mesh).centred()


def cylinder(diameter: float, height: float, segments: int = 48) -> Mesh:
    """An upright cylinder (a can)."""
    r = diameter / 2.0 / math.cos(math.pi / segments)
    return revolve(np.array([r, r]), np.array([0.0, height]), segments)


def _outward(mesh: Mesh) -> Mesh:
    # Flip the winding if the signed volume says the faces point inwards.
    v, f = mesh.vertices, mesh.faces
    volume = float(np.einsum("ij,ij->i", v[f[:, 0]], np.cross(v[f[:, 1]], v[f[:, 2]])).sum())
    return mesh if volume >= 0 else Mesh(v, f[:, ::-1].copy())
