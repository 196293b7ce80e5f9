"""An oracle for laid buildings, independent of the compiler: task specs checked against the
walls' real solids as IfcOpenShell builds them (world coordinates, metres, openings cut and
clippings applied).

* inside: every unit's corners (clipped to its cut planes) and interior sample points lie in
  its own wall's solid, within 1 mm;
* collisions: no two units of different walls intersect (convex polytopes, separating-axis
  test, each shrunk by 0.5 mm), candidates from a sweep over their bounding boxes;
* fill: the units' volume over the part of the wall's solid no other wall's solid holds.

Points are tested against triangle meshes: a ray's crossings (odd = inside), or within the
tolerance of a triangle (a unit's face lies on the wall's face, where the parity is a toss-up).
"""
import itertools
import json
import pathlib

import ifcopenshell
import ifcopenshell.geom
import ifcopenshell.util.shape
import numpy as np

INSIDE_TOLERANCE = 0.001  # m
SHRINK = 0.0005  # m, each unit's faces moved in before the collision test
# A direction no face of a masonry model is parallel to, so that rays rarely graze an edge.
RAY = np.array([1.0, 0.01234, 0.00567]) / np.linalg.norm([1.0, 0.01234, 0.00567])
CHUNK = 500_000  # point × triangle pairs per numpy batch


class Solid:
    def __init__(self, triangles):
        self.triangles = triangles  # (T, 3, 3) world metres
        v0, v1, v2 = triangles[:, 0], triangles[:, 1], triangles[:, 2]
        self.volume = abs(float(np.einsum("ij,ij->i", v0, np.cross(v1, v2)).sum() / 6.0))
        points = triangles.reshape(-1, 3)
        self.lo, self.hi = points.min(0), points.max(0)

    def contains(self, points):
        """Inside by the parity of a ray's crossings (no tolerance)."""
        return np.concatenate([self._crossings(c) % 2 == 1 for c in _chunks(points, len(self.triangles))])

    def _crossings(self, p):
        v0 = self.triangles[:, 0]
        e1, e2 = self.triangles[:, 1] - v0, self.triangles[:, 2] - v0
        pvec = np.cross(RAY, e2)
        det = np.einsum("ij,ij->i", e1, pvec)
        ok = np.abs(det) > 1e-15
        e1, e2, v0, pvec, det = e1[ok], e2[ok], v0[ok], pvec[ok], det[ok]
        t = p[:, None, :] - v0[None]
        u = np.einsum("ntk,tk->nt", t, pvec) / det
        q = np.cross(t, e1[None])
        v = (q @ RAY) / det
        s = np.einsum("ntk,tk->nt", q, e2) / det
        return ((u >= 0) & (v >= 0) & (u + v <= 1) & (s > 0)).sum(1)

    def distance(self, points):
        """The distance of each point to the mesh's surface."""
        return np.concatenate([_distance_to_triangles(c, self.triangles) for c in _chunks(points, len(self.triangles))])

    def holds(self, points, tolerance=INSIDE_TOLERANCE):
        inside = self.contains(points)
        if not inside.all():
            outside = ~inside
            inside[outside] = self.distance(points[outside]) <= tolerance
        return inside


def _chunks(points, triangles):
    step = max(1, CHUNK // max(1, triangles))
    return [points[i : i + step] for i in range(0, len(points), step)] or [points[:0]]


def _segment_distance(p, a, b):
    ab = b - a
    t = np.clip(np.einsum("ntk,tk->nt", p[:, None, :] - a[None], ab) / np.maximum(np.einsum("tk,tk->t", ab, ab), 1e-30), 0, 1)
    closest = a[None] + t[..., None] * ab[None]
    return np.linalg.norm(p[:, None, :] - closest, axis=2)


def _distance_to_triangles(p, tri):
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    n = np.cross(b - a, c - a)
    n = n / np.maximum(np.linalg.norm(n, axis=1), 1e-30)[:, None]
    d = p[:, None, :] - a[None]
    height = np.einsum("ntk,tk->nt", d, n)
    foot = p[:, None, :] - height[..., None] * n[None]
    # The foot of the perpendicular is inside the triangle when it is on the inner side of all
    # three edges.
    inner = np.ones(height.shape, bool)
    for x, y in ((a, b), (b, c), (c, a)):
        inner &= np.einsum("ntk,tk->nt", np.cross(y - x, foot - x[None]), n) >= -1e-12
    edges = np.minimum.reduce([_segment_distance(p, a, b), _segment_distance(p, b, c), _segment_distance(p, c, a)])
    return np.where(inner, np.abs(height), edges).min(1)


def wall_solids(model_path):
    """Each IfcWall's solid by GlobalId."""
    model = ifcopenshell.open(str(model_path))
    settings = ifcopenshell.geom.settings()
    settings.set("use-world-coords", True)
    solids = {}
    for wall in model.by_type("IfcWall"):
        geometry = ifcopenshell.geom.create_shape(settings, wall).geometry
        verts = np.array(ifcopenshell.util.shape.get_vertices(geometry))
        faces = np.array(ifcopenshell.util.shape.get_faces(geometry))
        solids[wall.GlobalId] = Solid(verts[faces])
    return solids


def _rotation(q):
    x, y, z, w = np.asarray(q, float) / np.linalg.norm(q)  # the spec's digits are rounded
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


class Unit:
    """A unit as a convex polytope {p : normals · p <= offsets}: its box and its cut planes."""

    def __init__(self, wall, record):
        self.wall, self.id = wall, record["id"]
        centre = np.array(record["position"], float)
        axes = _rotation(record["orientation"]).T  # rows: the unit's x, y, z in the world
        half = np.array(record["size"], float) / 2
        self.centre, self.axes, self.half = centre, axes, half
        planes = record.get("cut_planes", [])
        normals = [n for a in axes for n in (a, -a)]
        offsets = [s * a @ centre + h for a, h in zip(axes, half) for s in (1, -1)]
        for plane in planes:
            n = np.array(plane["normal"], float)
            n = n / np.linalg.norm(n)
            normals.append(n)
            offsets.append(n @ np.array(plane["point"], float))
        self.normals, self.offsets = np.array(normals), np.array(offsets)
        self.clipped = bool(planes)
        self.vertices = self._vertices(0.0)
        self.lo, self.hi = self.vertices.min(0), self.vertices.max(0)

    def _vertices(self, shrink):
        if not self.clipped:
            signs = np.array(list(itertools.product((-1, 1), repeat=3)))
            return self.centre + (signs * (self.half - shrink)) @ self.axes
        offsets = self.offsets - shrink
        points = []
        for i, j, k in itertools.combinations(range(len(self.normals)), 3):
            m = self.normals[[i, j, k]]
            if abs(np.linalg.det(m)) < 1e-9:
                continue
            p = np.linalg.solve(m, offsets[[i, j, k]])
            if (self.normals @ p <= offsets + 1e-9).all():
                points.append(p)
        points = np.array(points).reshape(-1, 3)
        # A vertex where more than three planes meet is found once per triple.
        _, first = np.unique(np.round(points, 9), axis=0, return_index=True)
        return points[np.sort(first)]

    def samples(self):
        """The corners (clipped) and a lattice of points through the box that the cut keeps."""
        grid = np.array(list(itertools.product((-0.5, 0.0, 0.5), repeat=3)))
        lattice = self.centre + (grid * 2 * self.half) @ self.axes
        kept = lattice[(lattice @ self.normals.T <= self.offsets + 1e-9).all(1)]
        return np.vstack([self.vertices, kept, self.vertices.mean(0)])

    @property
    def volume(self):
        if not self.clipped:
            return float(np.prod(2 * self.half))
        return _polytope_volume(self.vertices, self.normals, self.offsets)

    def shrunk(self):
        return self._vertices(SHRINK)

    def edge_directions(self):
        if not self.clipped:
            return list(self.axes)
        return [np.cross(a, b) for a, b in itertools.combinations(self.normals, 2) if np.linalg.norm(np.cross(a, b)) > 1e-9]


def _polytope_volume(vertices, normals, offsets):
    """Cones from the vertices' centroid over each face (its vertices ordered round it)."""
    centre = vertices.mean(0)
    volume = 0.0
    for n, b in zip(normals, offsets):
        face = vertices[np.abs(vertices @ n - b) < 1e-7]
        if len(face) < 3:
            continue
        c = face.mean(0)
        u = face[0] - c
        u /= np.linalg.norm(u)
        v = np.cross(n, u)
        order = np.argsort(np.arctan2((face - c) @ v, (face - c) @ u))
        ring = face[order]
        area = np.linalg.norm(sum(np.cross(ring[i] - c, ring[(i + 1) % len(ring)] - c) for i in range(len(ring)))) / 2
        volume += area * (b - n @ centre) / 3
    return volume


def intersect(a, b):
    """Do the two units, each shrunk by SHRINK, share any volume (separating-axis test)?"""
    va, vb = a.shrunk(), b.shrunk()
    axes = list(a.normals) + list(b.normals)
    axes += [np.cross(x, y) for x in a.edge_directions() for y in b.edge_directions()]
    for axis in axes:
        if np.linalg.norm(axis) < 1e-9:
            continue
        pa, pb = va @ axis, vb @ axis
        if pa.max() < pb.min() or pb.max() < pa.min():
            return False
    return True


def read_specs(out_dir):
    """The units of every spec in `out_dir` (`*.json`), and each spec by wall id."""
    units, specs = [], {}
    for path in sorted(pathlib.Path(out_dir).glob("*.json")):
        spec = json.loads(path.read_text())
        wall = spec["wall"]["id"]
        specs[wall] = spec
        units += [Unit(wall, u) for u in spec["units"]]
    return units, specs


def outside_units(units, solids, joined=None):
    """(unit id, wall id, the farthest of its sample points from the solids, m) for each unit not
    inside its own wall's solid or, where `joined` (wall id -> the ids of the walls it is bonded
    or butted to) says so, the solid of a wall it meets: at a bonded corner the wall running
    through lays its units in the other wall's solid in alternate courses, as a mason does."""
    joined = joined or {}
    found = []
    for wall, group in itertools.groupby(sorted(units, key=lambda u: u.wall), key=lambda u: u.wall):
        group = list(group)
        samples = [u.samples() for u in group]
        held = solids[wall].holds(np.vstack(samples))
        start = 0
        for unit, points in zip(group, samples):
            ok = held[start : start + len(points)].copy()
            start += len(points)
            for other in sorted(joined.get(wall, ())):
                if ok.all():
                    break
                ok[~ok] = solids[other].holds(points[~ok])
            if not ok.all():
                found.append((unit.id, wall, float(solids[wall].distance(points[~ok]).max())))
    return found


def collisions(units):
    """Pairs of units of different walls that intersect: a sweep along x over their boxes."""
    order = sorted(units, key=lambda u: u.lo[0])
    active, found = [], []
    for unit in order:
        active = [a for a in active if a.hi[0] - SHRINK > unit.lo[0] + SHRINK]
        for other in active:
            if other.wall == unit.wall:
                continue
            if (other.lo[1:] + SHRINK < unit.hi[1:] - SHRINK).all() and (unit.lo[1:] + SHRINK < other.hi[1:] - SHRINK).all():
                if intersect(other, unit):
                    found.append((other, unit))
        active.append(unit)
    return found


def exclusive_volume(wall, solids, spacing=(0.025, 0.025, 0.1)):
    """The volume of the wall's solid that no other wall's solid holds: the shared part sampled
    on a grid of cell centres over where their bounding boxes meet (`spacing` m apart: finer
    across the plan, where walls meet, than up; a crossing of two 115 mm walls is 3 % of them,
    sampled within a tenth of that)."""
    own = solids[wall]
    shared = 0.0
    for other_id, other in solids.items():
        lo, hi = np.maximum(own.lo, other.lo), np.minimum(own.hi, other.hi)
        if other_id == wall or (hi - lo <= 0).any():
            continue
        steps = [max(1, int(np.ceil((h - l) / s))) for l, h, s in zip(lo, hi, spacing)]
        axes = [l + (np.arange(n) + 0.5) * (h - l) / n for l, h, n in zip(lo, hi, steps)]
        points = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
        points = points[own.contains(points)]
        shared += other.contains(points).sum() / np.prod(steps) * np.prod(hi - lo)
    return own.volume - shared


def fill(wall, units, solids):
    laid = sum(u.volume for u in units if u.wall == wall)
    return laid / exclusive_volume(wall, solids)
