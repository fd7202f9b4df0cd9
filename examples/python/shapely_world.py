"""A 2-D world written in Python on Shapely, for hpn's manipulation prelude
(stdlib/prelude/manipulation.hpn): bodies, regions and obstacles are Shapely
polygons, collision is intersection, paths come from an A* search over a grid
of robot positions clear of the obstacles. hpn plans; this world answers the
prelude's tests, functions and suggesters and executes pick, place and wash,
refusing what it cannot do. Faults are injected here, from Python: a pick
fails with probability `fault_rate` ("the gripper slipped"), seeded.

    world = ShapelyWorld(fault_rate=0.2, seed=1)
    doc = hpn.solve("examples/python/domain.hpn", "examples/python/tidy.hpn", world=world)

The world interface is docs/extending.md's: setup(spec), test(name, args),
call(name, args), execute(name, args), home(), version(), fingerprint().
"""
import heapq
import math
import random

from shapely.affinity import rotate, translate
from shapely.geometry import LineString, Point, Polygon
from shapely.ops import unary_union

EPS = 1e-6


class Area:
    """A region: a polygon, and the pose a body stands at when it fills it.
    Equal areas (coordinates rounded to 0.1 mm) are one value to hpn."""

    def __init__(self, polygon, pose=None):
        self.polygon = polygon
        self.pose = pose
        coords = tuple((round(x, 4), round(y, 4)) for x, y in polygon.exterior.coords) if not polygon.is_empty else ()
        self.key = (coords, pose and (round(pose[0], 4), round(pose[1], 4)))

    def __eq__(self, other):
        return isinstance(other, Area) and self.key == other.key

    def __hash__(self):
        return hash(self.key)

    def __repr__(self):
        x, y = self.polygon.centroid.coords[0]
        return f"Area({x:.2f}, {y:.2f})"


class Path:
    """A robot path: waypoints from a start pose, and the body it carries (or None)."""

    def __init__(self, points, carrying):
        self.points = tuple((round(x, 4), round(y, 4)) for x, y in points)
        self.carrying = carrying

    def __eq__(self, other):
        return isinstance(other, Path) and (self.points, self.carrying) == (other.points, other.carrying)

    def __hash__(self):
        return hash((self.points, self.carrying))

    def length(self):
        return sum(math.dist(a, b) for a, b in zip(self.points, self.points[1:]))


class ShapelyWorld:
    def __init__(self, fault_rate=0.0, seed=0, grid=0.25, candidates=4):
        self.fault_rate = fault_rate
        self.rng = random.Random(seed)
        self.grid = grid
        self.candidates = candidates
        self._version = 0
        self.executed = []  # (primitive, outcome) in order, for whoever runs the world

    # ---- setup: the problem's world { } block ----
    def setup(self, spec):
        self.workspace = Polygon(spec["workspace"])
        self.obstacles = unary_union([Polygon(o) for o in spec["obstacles"]]) if spec["obstacles"] else Polygon()
        self.regions = {name: Polygon(pts) for name, pts in spec["regions"].items()}
        robot = spec["robot"]
        self.robot_radius = max(math.hypot(x, y) for x, y in robot["shape"])
        self._home = tuple(spec["home"])
        self.shapes = {name: Polygon(b["shape"]) for name, b in spec["bodies"].items()}
        self.poses = {name: tuple(b["pose"]) for name, b in spec["bodies"].items()}
        self.held = None
        self._free = {}

    # ---- geometry ----
    def footprint(self, body, pose=None):
        x, y, theta = pose if pose is not None else self.poses[body]
        shape = rotate(self.shapes[body], theta, origin=(0, 0), use_radians=True)
        return translate(shape, x, y)

    def geom(self, region):
        if isinstance(region, str):
            return self.regions[region]
        return region.polygon

    def others(self, body):
        return [b for b in self.poses if b != body and b != self.held]

    def body_radius(self, body):
        return max(math.hypot(x, y) for x, y in self.shapes[body].exterior.coords)

    def clearance(self, carrying):
        """The robot's own clearance from obstacles: it carries its load above them."""
        return self.robot_radius

    def sweep_radius(self, carrying):
        """How far from its path the robot and its load reach other bodies."""
        return self.robot_radius + (self.body_radius(carrying) if carrying else 0)

    def free(self, point, carrying):
        """Is the robot (with what it carries) at `point` clear of the obstacles, inside the workspace?"""
        key = (point, carrying)
        if key not in self._free:
            disc = Point(point).buffer(self.clearance(carrying), 16)
            self._free[key] = self.workspace.contains(disc) and not disc.intersects(self.obstacles)
        return self._free[key]

    def segment_free(self, a, b, carrying):
        swept = LineString([a, b]).buffer(self.clearance(carrying), 16)
        return self.workspace.contains(swept) and not swept.intersects(self.obstacles)

    def plan_path(self, start, goal, carrying):
        """A* over a grid of robot positions from start to goal; None when there is none."""
        if self.segment_free(start, goal, carrying):
            return [start, goal]
        g = self.grid
        snap = lambda p: (round(p[0] / g) * g, round(p[1] / g) * g)
        s, t = snap(start), snap(goal)
        if not (self.free(s, carrying) and self.free(t, carrying)):
            return None
        open_list = [(math.dist(s, t), 0.0, s)]
        came = {s: None}
        cost = {s: 0.0}
        while open_list:
            _, c, p = heapq.heappop(open_list)
            if p == t:
                path = [goal]
                while p is not None:
                    path.append(p)
                    p = came[p]
                path.append(start)
                return self.shortcut(path[::-1], carrying)
            if c > cost[p]:
                continue
            for dx in (-g, 0, g):
                for dy in (-g, 0, g):
                    q = (round(p[0] + dx, 6), round(p[1] + dy, 6))
                    if q == p or not self.free(q, carrying):
                        continue
                    nc = c + math.dist(p, q)
                    if nc < cost.get(q, math.inf):
                        cost[q] = nc
                        came[q] = p
                        heapq.heappush(open_list, (nc + math.dist(q, t), nc, q))
        return None

    def shortcut(self, points, carrying):
        out = [points[0]]
        i = 0
        while i < len(points) - 1:
            j = len(points) - 1
            while j > i + 1 and not self.segment_free(points[i], points[j], carrying):
                j -= 1
            out.append(points[j])
            i = j
        return out

    def swept(self, path):
        line = LineString(path.points) if len(path.points) > 1 else Point(path.points[0])
        return line.buffer(self.sweep_radius(path.carrying), 16)

    def placements(self, body, within, avoid, near, keep, step):
        """Up to `self.candidates` poses for `body`, nearest to `near` first, whose footprint lies in
        `within`, clear of obstacles, overlapping none of `avoid`, and passing `keep`."""
        minx, miny, maxx, maxy = within.bounds
        poses = []
        x = math.floor(minx / step) * step
        while x <= maxx + EPS:
            y = math.floor(miny / step) * step
            while y <= maxy + EPS:
                poses.append((round(x, 6), round(y, 6), 0.0))
                y += step
            x += step
        poses.sort(key=lambda p: (math.dist(p[:2], near), p))
        inside = within.buffer(EPS)
        out = []
        for pose in poses:
            fp = self.footprint(body, pose)
            if (inside.contains(fp) and not fp.intersects(self.obstacles)
                    and not any(fp.intersection(a).area > EPS for a in avoid)):
                area = Area(fp, pose)
                if keep(area):
                    out.append(area)
                    if len(out) == self.candidates:
                        break
        return out

    def reachable(self, area, carrying):
        return self.plan_path(self._home[:2], area.pose[:2], carrying) is not None

    def clear_of_bodies(self, body, fp):
        return all(fp.intersection(self.footprint(o)).area <= EPS for o in self.others(body))


    # ---- the world interface ----
    def version(self):
        return self._version

    def fingerprint(self):
        return (tuple(sorted((b, tuple(round(v, 4) for v in p)) for b, p in self.poses.items())), self.held)

    def home(self):
        return self._home

    def test(self, name, args):
        if name == "in_region":
            body, region = args
            return body != self.held and self.geom(region).buffer(EPS).contains(self.footprint(body))
        if name == "overlaps":
            body, region = args
            return body != self.held and self.footprint(body).intersection(self.geom(region)).area > EPS
        if name == "clear_except":
            region, keep = args
            r = self.geom(region)
            return all(self.footprint(b).intersection(r).area <= EPS for b in self.others(None) if b not in keep)
        raise KeyError(f"this world has no test '{name}'")

    def call(self, name, args):
        if name == "location":
            body, _state = args
            return None if body == self.held else Area(self.footprint(body), self.poses[body])
        if name == "swept_vol":
            (path,) = args
            return Area(self.swept(path))
        if name == "disjoint":
            a, b = args
            return self.geom(a).intersection(self.geom(b)).area <= EPS
        if name == "suggest_parking":
            body, avoid, _state = args
            avoid = [self.geom(a) for a in avoid]
            here = self.poses[body][:2]
            return self.placements(body, self.workspace, avoid, here, step=self.grid * 2,
                                   keep=lambda a: self.clear_of_bodies(body, a.polygon) and self.reachable(a, body))
        if name in ("suggest_placements", "suggest_placements_avoiding"):
            body, region = args[0], args[1]
            avoid = [self.geom(a) for a in args[2]] if name == "suggest_placements_avoiding" else []
            if name == "suggest_placements_avoiding" and not avoid:
                return []
            r = self.geom(region)
            centre = r.centroid.coords[0]
            clear = self.placements(body, r, avoid, centre, step=self.grid / 2,
                                    keep=lambda a: self.clear_of_bodies(body, a.polygon) and self.reachable(a, body))
            return clear or self.placements(body, r, avoid, centre, step=self.grid / 2,
                                            keep=lambda a: self.reachable(a, body))
        if name == "suggest_paths":
            body, to, start, _state = args
            target = to.pose[:2] if isinstance(to, Area) and to.pose else self.geom(to).centroid.coords[0]
            # Out with the body or back with it: the path clears the robot and its load.
            points = self.plan_path(tuple(start[:2]), tuple(target), body)
            return [] if points is None else [Path(points, body)]
        raise KeyError(f"this world has no function or suggester '{name}'")

    def execute(self, name, args):
        outcome = self._execute(name, args)
        self.executed.append((name, outcome))
        self._version += 1
        return outcome

    def _execute(self, name, args):
        if name == "pick":
            body, at, path = args
            if self.held is not None:
                return f"the hand already holds {self.held}"
            if not self.geom(at).buffer(EPS).contains(self.footprint(body)):
                return f"{body} is not where the pick expects it"
            sw = self.swept(path)
            blocked = [o for o in self.others(body) if self.footprint(o).intersection(sw).area > EPS]
            if blocked:
                return f"the way to {body} is blocked by {', '.join(blocked)}"
            if self.rng.random() < self.fault_rate:
                return f"the gripper slipped off {body}"
            self.held = body
            return None
        if name == "place":
            body, at, path = args
            if self.held != body:
                return f"the hand does not hold {body}"
            sw = self.swept(path)
            blocked = [o for o in self.others(body)
                       if self.footprint(o).intersection(sw.union(at.polygon)).area > EPS]
            if blocked:
                return f"placing {body} there is blocked by {', '.join(blocked)}"
            self.poses[body] = at.pose
            self.held = None
            return None
        if name == "wash":
            (body,) = args
            if "washer" not in self.regions or not self.regions["washer"].buffer(EPS).contains(self.footprint(body)):
                return f"{body} is not in the washer"
            return None
        return f"this world cannot {name}"
