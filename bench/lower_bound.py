#!/usr/bin/python3
"""A certified lower bound on the primitive steps of any plan that reaches a
geometric problem's goal, for the manipulation, wash and cleaning domains:

  /usr/bin/python3 bench/lower_bound.py PROBLEM.hpn

prints the bound and the reason for each step counted. Where the bound
equals the steps some run executed, that run's plan is a shortest one.

Steps counted:
* each In(o, r) goal not already true: a pick and a place of o;
* each Clean(o): a pick, a place into the washer and a wash (one wash alone
  where o starts in the washer);
* each Vacuumed(r) and Mopped(r): one step;
* each body no goal names that a goal body's pick or place cannot be
  reached without moving (below), or that leaves the goal body no place in
  its region (the disk inscribed in its footprint, inside the region and
  off the other body, has nowhere to go): a pick and a place of it, since the
  robot holds at most one body and is empty-handed at a pick and holding
  the goal body at a place;
* goal bodies that keep each other from their places in a cycle (two
  bodies to swap): one of each cycle moved aside first, a pick and a place
  more (a minimum feedback vertex set of the "keeps from its place" graph;
  see _moved_twice);
* each other body standing on the floor of a room to be cleaned (the world
  refuses vacuum and mop then): a pick and a place, since in the cleaning
  prelude only Stow and Vacate make a body leave a room, and both put it
  down. This one is a bound on the plans of the domain's operators (what
  `--flat` searches), not on every sequence the world accepts: there the
  last such body could stay held while its room is cleaned;
* where no body can stand clear of every room to clean, each body on the
  floor of the room cleaned first a second pick and place (it leaves for a
  room cleaned later, and must leave that one too): the room with the
  fewest such bodies is counted. The same domain-operator caveat applies.

"Cannot be reached without moving body Y" is decided on a relaxation of the
world that can only make the robot's task easier: the robot shrunk to the
disk inscribed in its footprint (contained in it at every heading), nothing
carried, every other movable body gone, and the robot's centre anywhere
within the largest grip distance (the robot's and the body's circumradius
plus the 1 cm grip gap) of the body's centre: of its start pose for a
pick; of any point of the target region at least the body's inradius from
its edge for a place. If no point of that zone lies in the connected piece
of free space holding home, no plan reaches it with Y where it started, so
Y is moved first. The polygon arithmetic (shapely) errs on the side of
more free space: obstacles are grown by chords inside the true offset (and
1 mm less), zones by chords outside it (and 1 mm more)."""
import math
import re
import sys

from shapely.geometry import Point, Polygon
from shapely.ops import unary_union

GRIP_GAP = 0.01
SEGS = 16  # segments per quarter circle in shapely's buffer
OUTER = 1.0 / math.cos(math.pi / (4 * SEGS))  # chords of a circle grown by this lie outside it
NUM = r"-?[0-9.]+(?:e-?[0-9]+)?"


def _numbers(text):
    return [float(x) for x in re.findall(NUM, text)]


def _area(text):
    """rect(x0, y0, x1, y1) or polygon((x, y), ...) as a shapely polygon."""
    v = _numbers(text)
    if text.startswith("rect"):
        return Polygon([(v[0], v[1]), (v[2], v[1]), (v[2], v[3]), (v[0], v[3])])
    return Polygon(list(zip(v[0::2], v[1::2])))


def _shape(text, pose):
    """box(w, h) or polygon(...) around its origin, placed at pose (x, y[, theta])."""
    v = _numbers(text)
    if text.startswith("box"):
        pts = [(-v[0] / 2, -v[1] / 2), (v[0] / 2, -v[1] / 2), (v[0] / 2, v[1] / 2), (-v[0] / 2, v[1] / 2)]
    else:
        pts = list(zip(v[0::2], v[1::2]))
    x, y = pose[0], pose[1]
    th = pose[2] if len(pose) > 2 else 0.0
    c, s = math.cos(th), math.sin(th)
    return Polygon([(x + c * px - s * py, y + s * px + c * py) for px, py in pts]), pts


def _inradius(pts):
    """Radius of the disk about the shape's origin inside the shape (convex or not: the
    nearest boundary point)."""
    return Polygon(pts).exterior.distance(Point(0, 0)) if Polygon(pts).contains(Point(0, 0)) else 0.0


def _circumradius(pts):
    return max(math.hypot(px, py) for px, py in pts)


SHAPE = r"(box\([^)]*\)|polygon\((?:\([^)]*\)\s*,?\s*)+\))"
AREA = r"(rect\([^)]*\)|polygon\((?:\([^)]*\)\s*,?\s*)+\))"


def parse(text):
    """The world and goal of a problem file, enough for the bound."""
    text = re.sub(r"#[^\n]*", "", text)
    w = {"regions": {}, "obstacles": [], "bodies": {}}
    m = re.search(r"workspace\s+" + AREA, text)
    w["workspace"] = _area(m.group(1))
    m = re.search(r"robot\s+" + SHAPE + r"\s+at\s*\(([^)]*)\)", text)
    _, w["robot_pts"] = _shape(m.group(1), _numbers(m.group(2)))
    w["home"] = Point(_numbers(m.group(2))[:2])
    m = re.search(r"\bhome\s*\(([^)]*)\)", text)
    if m:
        w["home"] = Point(_numbers(m.group(1))[:2])
    for m in re.finditer(r"region\s+(\w+)\s*=\s*" + AREA, text):
        w["regions"][m.group(1)] = _area(m.group(2))
    for m in re.finditer(r"obstacle\s+" + AREA, text):
        w["obstacles"].append(_area(m.group(1)))
    for m in re.finditer(r"body\s+(\w+)\s+" + SHAPE + r"\s+at\s*\(([^)]*)\)", text):
        poly, pts = _shape(m.group(2), _numbers(m.group(3)))
        w["bodies"][m.group(1)] = (poly, pts)
    goal = text[re.search(r"^goal\b", text, re.M).end():]
    w["goal"] = [(f, [a.strip() for a in args.split(",")]) for f, args in re.findall(r"(\w+)\(([^()]*)\)", goal)]
    return w


class Relaxation:
    """Free space of the inscribed disk robot among the fixed obstacles."""

    def __init__(self, world):
        self.w = world
        self.r = _inradius(world["robot_pts"])
        self.robot_circ = _circumradius(world["robot_pts"])
        grown = [o.buffer(self.r - 1e-3, SEGS) for o in world["obstacles"]]
        self.fixed_free = world["workspace"].buffer(-self.r + 1e-3, SEGS, join_style=2)
        if grown:
            self.fixed_free = self.fixed_free.difference(unary_union(grown))

    def zone_pick(self, body):
        poly, pts = self.w["bodies"][body]
        return poly.centroid.buffer((self.robot_circ + _circumradius(pts) + GRIP_GAP) * OUTER + 1e-3, SEGS)

    def zone_place(self, body, region):
        _, pts = self.w["bodies"][body]
        inner = self.w["regions"][region].buffer(-_inradius(pts), SEGS)
        if inner.is_empty:
            return None
        return inner.buffer((self.robot_circ + _circumradius(pts) + GRIP_GAP) * OUTER + 1e-3, SEGS)

    def fills(self, body, placed, region):
        """True when `placed` has no place in region clear of body where it starts: its footprint holds
        the disk of its inradius, which must lie in the region and off the other body."""
        d = _inradius(self.w["bodies"][placed][1]) - 1e-3
        centres = self.w["regions"][region].buffer(-d, SEGS, join_style=2)
        return centres.difference(self.w["bodies"][body][0].buffer(d, SEGS)).is_empty

    def blocks(self, body, zone):
        """True when the robot cannot reach zone with body where it starts (and no other body)."""
        free = self.fixed_free.difference(self.w["bodies"][body][0].buffer(self.r - 1e-3, SEGS))
        pieces = getattr(free, "geoms", [free])
        home = [p for p in pieces if p.intersects(self.w["home"])]
        return bool(home) and not any(p.intersects(zone) for p in home)


def _moved_twice(w, relax):
    """The fewest goal bodies that must be moved twice: among bodies whose
    goal is only In(x, r), not true yet, let x -> y when y, where it starts,
    keeps x from every place in r. Then y leaves its start before x's last
    place. Along a cycle, take the body whose last place comes first: the
    next one has left its start but not had its last place, and was not
    held then (the robot held the first), so it was put down elsewhere
    first: a pick and a place more. Every cycle has such a body, so they
    hit every cycle: at least a minimum feedback vertex set, found here by
    trying every set of bodies, the smallest first."""
    import itertools
    clean = {args[0] for f, args in w["goal"] if f == "Clean"}
    single = {}
    for fluent, args in w["goal"]:
        if fluent == "In" and args[0] in w["bodies"] and args[1] in w["regions"] and args[0] not in clean:
            if not w["regions"][args[1]].buffer(1e-6).contains(w["bodies"][args[0]][0]):
                single[args[0]] = args[1]
    if len(single) < 2 or len(single) > 12:
        return []
    def keeps(y, x):
        z = relax.zone_place(x, single[x])
        return relax.fills(y, x, single[x]) or (z is not None and relax.blocks(y, z))
    edges = {x: [y for y in single if y != x and keeps(y, x)] for x in single}

    def acyclic(removed):
        state = {}

        def visit(x):
            state[x] = 1
            for y in edges[x]:
                if y in removed or state.get(y) == 2:
                    continue
                if state.get(y) == 1 or not visit(y):
                    return False
            state[x] = 2
            return True
        return all(x in removed or state.get(x) == 2 or visit(x) for x in sorted(single))

    for k in range(len(single)):
        for removed in itertools.combinations(sorted(single), k):
            if acyclic(set(removed)):
                return list(removed)
    return sorted(single)


def bound(text):
    """(steps, reasons): the lower bound and one line per counted group of steps."""
    w = parse(text)
    relax = Relaxation(w)
    steps, reasons = 0, []
    goal_bodies, sites, rooms = set(), [], []
    washer = w["regions"].get("washer")
    for fluent, args in w["goal"]:
        if fluent == "In" and args[0] in w["bodies"] and args[1] in w["regions"]:
            goal_bodies.add(args[0])
            if not w["regions"][args[1]].buffer(1e-6).contains(w["bodies"][args[0]][0]):
                steps += 2
                reasons.append(f"2: pick and place {args[0]} into {args[1]}")
                sites += [(f"picking {args[0]}", relax.zone_pick(args[0]), None),
                          (f"placing {args[0]} in {args[1]}", relax.zone_place(args[0], args[1]),
                           (args[0], args[1]))]
        elif fluent == "Clean" and args[0] in w["bodies"]:
            goal_bodies.add(args[0])
            if washer is not None and washer.buffer(1e-6).contains(w["bodies"][args[0]][0]):
                steps += 1
                reasons.append(f"1: wash {args[0]}")
            else:
                steps += 3
                reasons.append(f"3: pick {args[0]}, place it in the washer, wash it")
                sites.append((f"picking {args[0]}", relax.zone_pick(args[0]), None))
                if washer is not None:
                    sites.append((f"placing {args[0]} in the washer", relax.zone_place(args[0], "washer"),
                                  (args[0], "washer")))
        elif fluent in ("Vacuumed", "Mopped") and args[0] in w["regions"]:
            steps += 1
            rooms.append(args[0])
    if rooms:
        reasons.append(f"{len(rooms)}: vacuum and mop steps")
    twice = _moved_twice(w, relax)
    if twice:
        steps += 2 * len(twice)
        reasons.append(f"{2 * len(twice)}: {', '.join(twice)} moved aside before their own place (goal bodies "
                       "that keep each other from their places, in a cycle)")
    moved = set()
    for body in sorted(set(w["bodies"]) - goal_bodies):
        for what, zone, place in sites:
            if (zone is not None and relax.blocks(body, zone)) or (place and relax.fills(body, *place)):
                steps += 2
                moved.add(body)
                reasons.append(f"2: {body} is in the way of {what}")
                break
    on_floor = [b for b in sorted(set(w["bodies"]) - goal_bodies - moved)
                if any(w["bodies"][b][0].intersection(w["regions"][r]).area > 0 for r in set(rooms))]
    if on_floor:
        steps += 2 * len(on_floor)
        reasons.append(f"{2 * len(on_floor)}: {', '.join(on_floor)} on the floor of a room to clean, each "
                       "picked and put down elsewhere (Stow and Vacate, the only operators that make a body "
                       "leave a room, put it down; the world itself would let the last one stay held, one "
                       "step fewer)")
    first = _first_room_moves(w, sorted(set(w["bodies"]) - goal_bodies), set(rooms), text)
    if first:
        steps += 2 * len(first[1])
        reasons.append(f"{2 * len(first[1])}: {', '.join(first[1])} moved twice: every body in the room cleaned "
                       f"first (at best {first[0]}) leaves it for a room cleaned later, and leaves that one "
                       "too, since no place for it lies outside every room to clean")
    return steps, reasons


def _first_room_moves(w, bodies, rooms, text):
    """(room, bodies) for the room cleaned first: when no body can stand
    clear of every room to clean (the disk inscribed in its footprint fits
    nowhere in the workspace off the obstacles and those rooms), each body
    on that room's floor leaves it for a room cleaned later and must leave
    that one too: a second pick and place. The room with fewest such
    bodies is the best case. None where a room to clean is clean already."""
    if not rooms or re.search(r"^init\b[^\n]*\b(Vacuumed|Mopped)\(", text, re.M):
        return None
    spare = w["workspace"].difference(unary_union([w["regions"][r] for r in rooms] + w["obstacles"]))
    stuck = [b for b in bodies if spare.buffer(-(_inradius(w["bodies"][b][1]) - 1e-3), SEGS).is_empty]
    best = None
    for r in sorted(rooms):
        inside = [b for b in stuck if w["bodies"][b][0].intersection(w["regions"][r]).area > 0]
        if best is None or len(inside) < len(best[1]):
            best = (r, inside)
    return best if best and best[1] else None


if __name__ == "__main__":
    with open(sys.argv[1]) as problem_file:
        n, why = bound(problem_file.read())
    print(n)
    for line in why:
        print("  " + line)
