"""The checker's own geometry (shapely only, nothing of hpn's geometry/):
SE(2) poses, the rigid set the robot moves (its footprint and the body it
carries), and a conservative test of the area that set sweeps between two
poses against a scene of obstacles.

Touching is not colliding: a point of the moving set collides only when it
lies more than TOL inside an obstacle (or more than TOL outside the
workspace). TOL = 1e-6 m is hpn's own tolerance (in_region's boundary,
docs/builtins.md): problems are written in decimal, so bodies put exactly
against a wall or each other meet in floating point with a rounding error
of about 1e-15 m either way, and a micrometre is far above that and far
below anything physical. Obstacles are therefore eroded by TOL and the
moving set must not meet the eroded obstacles.

Between consecutive poses the motion is hpn's interpolation (docs/cli.md):
the reference point moves on the straight segment, the heading turns at a
constant rate the short way round. A point v of the robot's frame then
follows p(t) = c(t) + R(theta(t)) v, which differs from the chord
(1 - t) p(0) + t p(1) by at most |v| d^2 / 8 for a turn of d radians (the
difference vanishes at both ends and its second derivative has norm
|v| d^2). Every point of the swept area lies in the set at the first pose
or on the boundary of the set at some time (a point first covered is first
covered by the boundary), so the swept area lies inside the set at the
first pose together with, for every edge, the convex hull of that edge at
both poses grown by its own |v| d^2 / 8 (a square of that half-side, which
holds the disc). For a pure translation this is exactly the swept area.
When it meets an obstacle while neither pose does, the segment is halved
until it is clear, a pose in between collides (a violation), or the
segment moves no point by more than TOL: then it is accepted, so a motion
accepted has no point more than 2 TOL inside an obstacle."""
import math

from shapely.geometry import LineString, MultiPoint, Polygon, box
from shapely.ops import unary_union
from shapely.prepared import prep

TOL = 1e-6
MAX_TURN = 0.2  # radians per piece before any halving: a bound of r / 200 (5 mm at 1 m)


def wrap(a):
    while a > math.pi:
        a -= 2 * math.pi
    while a <= -math.pi:
        a += 2 * math.pi
    return a


def compose(frame, local):
    """The pose `local` (in `frame`'s coordinates) in world coordinates."""
    x, y, th = frame
    c, s = math.cos(th), math.sin(th)
    return (x + c * local[0] - s * local[1], y + s * local[0] + c * local[1], wrap(th + local[2]))


def relative(frame, world):
    """The pose `world` in `frame`'s coordinates."""
    x, y, th = frame
    c, s = math.cos(th), math.sin(th)
    dx, dy = world[0] - x, world[1] - y
    return (c * dx + s * dy, -s * dx + c * dy, wrap(world[2] - th))


def place(pts, pose):
    """Points of a frame at `pose` in world coordinates."""
    x, y, th = pose
    c, s = math.cos(th), math.sin(th)
    return [(x + c * px - s * py, y + s * px + c * py) for px, py in pts]


def interpolate(a, b, t):
    return (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), wrap(a[2] + t * wrap(b[2] - a[2])))


def same_pose(a, b, tol=1e-6):
    return math.hypot(a[0] - b[0], a[1] - b[1]) <= tol and abs(wrap(a[2] - b[2])) <= tol


def fmt_pose(p):
    return f"({p[0]:.4f}, {p[1]:.4f}, {p[2]:.4f})"


def fmt_point(p):
    return f"({p[0]:.4f}, {p[1]:.4f})"


class Moving:
    """The robot's footprint with what it carries, each a polygon in the
    robot's frame: (label, points)."""

    def __init__(self, parts):
        self.parts = parts
        self.edges = []  # (label, u, w, |v| max over the edge)
        for label, pts in parts:
            for i in range(len(pts)):
                u, w = pts[i], pts[(i + 1) % len(pts)]
                self.edges.append((label, u, w, max(math.hypot(*u), math.hypot(*w))))
        self.radius = max((e[3] for e in self.edges), default=0.0)

    def at(self, pose):
        """[(label, shapely polygon)] at `pose`."""
        return [(label, Polygon(place(pts, pose))) for label, pts in self.parts]

    def part_hulls(self, a, b):
        """[(label, geometry)]: each part's convex hull over both poses,
        grown by its own bound; together they cover the sweep (coarser
        than hulls() for a part that is not convex)."""
        d = abs(wrap(b[2] - a[2]))
        out = []
        for label, pts in self.parts:
            r = max(math.hypot(*v) for v in pts)
            out.append((label, _hull(place(pts, a) + place(pts, b), r * d * d / 8)))
        return out

    def hulls(self, a, b):
        """[(label, geometry)] covering the boundary's sweep from a to b."""
        d = abs(wrap(b[2] - a[2]))
        out = []
        for label, u, w, r in self.edges:
            out.append((label, _hull(place([u, w], a) + place([u, w], b), r * d * d / 8)))
        return out

    def displacement(self, a, b):
        """A bound on how far any point moves from a to b."""
        return math.hypot(b[0] - a[0], b[1] - a[1]) + self.radius * abs(wrap(b[2] - a[2]))


def _hull(pts, e):
    """The convex hull of pts, each grown to a square of half-side e."""
    if e > 0:
        pts = [(x + sx * e, y + sy * e) for x, y in pts for sx in (-1, 1) for sy in (-1, 1)]
    pts = sorted(set(pts))
    if len(pts) < 3:
        return MultiPoint(pts).convex_hull

    def cross(o, p, q):
        return (p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    ring = lower[:-1] + upper[:-1]
    if len(ring) < 3:
        return LineString([pts[0], pts[-1]])
    return Polygon(ring)


class Scene:
    """What the moving set must not meet: [(label, polygon)], each eroded
    by TOL, tested through one prepared union."""

    def __init__(self, things):
        self.things = [(label, g.buffer(-TOL, join_style=2)) for label, g in things]
        self.things = [(label, g) for label, g in self.things if not g.is_empty]
        self.union = prep(unary_union([g for _, g in self.things])) if self.things else None

    def first_hit(self, geom):
        """(label, point) of an obstacle geom meets, or None."""
        if self.union is None or not self.union.intersects(geom):
            return None
        for label, g in self.things:
            if g.intersects(geom):
                return label, g.intersection(geom).representative_point().coords[0]
        return None


def outside(workspace, margin=1e3):
    """The outside of the workspace polygon, as an obstacle (a frame far
    larger than anything moving in it, minus the workspace)."""
    ws = Polygon(workspace)
    x0, y0, x1, y1 = ws.bounds
    return box(x0 - margin, y0 - margin, x1 + margin, y1 + margin).difference(ws)


class Hit(Exception):
    def __init__(self, who, what, point, detail):
        super().__init__(what)
        self.who, self.what, self.point, self.detail = who, what, point, detail


def check_pose(moving, scenes, pose, detail):
    for label, poly in moving.at(pose):
        for scene in scenes:
            h = scene.first_hit(poly)
            if h:
                raise Hit(label, h[0], h[1], detail)


def check_segment(moving, scenes, a, b, detail, depth=0):
    """Raises Hit when the motion from a to b (a already checked) collides."""
    check_pose(moving, scenes, b, detail)
    if not any(scene.first_hit(g) for _, g in moving.part_hulls(a, b) for scene in scenes):
        return
    hit = None
    for label, g in moving.hulls(a, b):
        for scene in scenes:
            h = scene.first_hit(g)
            if h:
                hit = (label, h)
                break
        if hit:
            break
    if not hit:
        return
    if abs(wrap(b[2] - a[2])) == 0.0:
        # A translation: the hulls are the swept area itself.
        raise Hit(hit[0], hit[1][0], hit[1][1], detail)
    if moving.displacement(a, b) <= TOL or depth > 60:
        return
    mid = interpolate(a, b, 0.5)
    check_segment(moving, scenes, a, mid, detail, depth + 1)
    check_segment(moving, scenes, mid, b, detail, depth + 1)


def check_motion(moving, scenes, poses):
    """Raises Hit for the first collision along the waypoints `poses`."""
    check_pose(moving, scenes, poses[0], "at pose 1")
    for i in range(1, len(poses)):
        a, b = poses[i - 1], poses[i]
        n = max(1, math.ceil(abs(wrap(b[2] - a[2])) / MAX_TURN))
        detail = f"between poses {i} and {i + 1}"
        prev = a
        for k in range(1, n + 1):
            q = b if k == n else interpolate(a, b, k / n)
            check_segment(moving, scenes, prev, q, detail)
            prev = q


def inside(poly, region, tol=TOL):
    """Is polygon `poly` inside `region` (a shapely geometry), boundary
    included, within tol?"""
    return region.buffer(tol, join_style=2).covers(poly)


def overlaps(a, b, tol=TOL):
    """Do the interiors of a and b meet by more than tol?"""
    return a.intersects(b.buffer(-tol, join_style=2))

