#!/usr/bin/python3
"""An independent checker of hpn's geometric plans (docs/testing.md):

  /usr/bin/python3 tests/geo_check/geo_check.py PROBLEM.hpn RUN.json [--slip D]

reads the static world from the problem file's `world { }` block (its own
parser, world.py) and the run from `hpn solve --json` (RUN.json, or - for
stdin; the "geometry" key, docs/cli.md), replays every executed (ok) step
with its own geometry (shapely, sweep.py; nothing of hpn's geometry/) and
checks:

* every motion: the robot, with the body it carries, swept continuously
  between consecutive poses, meets no obstacle, no body that is down (but
  the one a pick goes to or a place has just put down: the robot stands
  over it), and stays in the workspace; it starts where the robot is; the
  body it says it carries is the one in the hand;
* grips: a pick only with the hand empty, of a body that is down, inside
  the region the pick names, reached where the pick's first motion ends
  (the robot over it, or facing its centre with at most REACH between
  them along that line); the body then moves rigidly with the robot; a place
  only of the body held, released (where its first motion ends) inside the
  region the place names, coming to rest there (or within --slip D of it)
  clear of the obstacles and the other bodies, inside the workspace;
  vacuum and mop only of a room no body stands in; wash only of a body
  that is down;
* at the end of a solved run: every goal `In(o, r)` (o a body, r a named
  region) with o's footprint inside r; the JSON's `final.holds` for the
  rest; hpn's reported final body poses (`bodies`) as the replay has them.

Prints `ok: N steps checked` and exits 0, or prints the first violation
(`step K pick(c, region#34, path#35): ...`: the step, what, where) and
exits 1; 2 for unusable input."""
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import world as world_mod  # noqa: E402
from sweep import (Hit, Moving, Polygon, Scene, check_motion, compose, fmt_point, fmt_pose,  # noqa: E402
                   inside, outside, overlaps, place, relative, same_pose, wrap)

REACH = 0.011     # the robot grasps a body it overlaps, or faces 1 cm from it (docs/builtins.md), +1 mm
POSE_TOL = 1e-5   # claims about the same pose (a release, a rest, a motion's start), metres and radians


class Violation(Exception):
    pass


class Replay:
    """The world as the checker sees it: where each body is (None while
    held), what the hand holds and how, where the robot is."""

    def __init__(self, w, slip):
        self.w, self.slip = w, slip
        self.bodies = {n: pose for n, (_, pose) in w.bodies.items()}
        self.held, self.grip = None, None  # the body held, its pose in the robot's frame
        self.robot = w.robot_pose  # where it starts (WORLD.md); it returns home after each primitive
        self.fixed = Scene([(lbl, Polygon(p)) for lbl, p in w.obstacles])
        self.out = Scene([("the workspace boundary", outside(w.workspace))])
        self.workspace = Polygon(w.workspace)
        self.unsure = set(w.uncertain)  # bodies whose pose the robot does not know exactly

    def footprint(self, name, pose=None):
        shape, _ = self.w.bodies[name]
        return Polygon(place(shape, pose if pose is not None else self.bodies[name]))

    def moving(self):
        parts = [("the robot", self.w.robot)]
        if self.held:
            parts.append((f"the carried body '{self.held}'", place(self.w.bodies[self.held][0], self.grip)))
        return Moving(parts)

    def others(self, excused):
        return Scene([(f"body '{n}'", self.footprint(n)) for n, p in sorted(self.bodies.items())
                      if p is not None and n not in excused])

    def motion(self, k, m, excused):
        """Checks motion k (from 1) of a step and moves the robot along it."""
        poses = [tuple(p) for p in m["poses"]]
        if not poses:
            raise Violation(f"motion {k} has no poses")
        if m.get("carried") != self.held:
            said = f"'{m['carried']}'" if m.get("carried") else "nothing"
            has = f"'{self.held}'" if self.held else "nothing"
            raise Violation(f"motion {k} says it carries {said}, but the hand holds {has}")
        if not same_pose(poses[0], self.robot, POSE_TOL):
            raise Violation(f"motion {k} starts at {fmt_pose(poses[0])}, but the robot is at {fmt_pose(self.robot)}")
        try:
            check_motion(self.moving(), [self.fixed, self.out, self.others(excused)], poses)
        except Hit as h:
            verb = "leaves the workspace" if h.what == "the workspace boundary" else f"hits {h.what}"
            raise Violation(f"motion {k}: {h.who} {verb} {h.detail}, at {fmt_point(h.point)}")
        self.robot = poses[-1]

    def region(self, step, geo, i):
        """The region argument i of a step as a shapely geometry, with its printed name."""
        args = step["args"]
        if i >= len(args):
            raise Violation(f"has no argument {i + 1}")
        name = args[i]
        if name in self.w.regions:
            return Polygon(self.w.regions[name]), name
        for r in geo.get("regions", []):
            if r["arg"] != i:
                continue
            if "footprint" in r:
                if r["footprint"] not in self.w.bodies:
                    raise Violation(f"{name} is a footprint of '{r['footprint']}', which has no body")
                return self.footprint(r["footprint"], tuple(r["pose"])), name
            return _polygons(r["polygons"]), name
        raise Violation(f"argument {i + 1} ('{name}') is no region of the problem or the run")

    def body_arg(self, step, i=0):
        args = step["args"]
        if i >= len(args) or args[i] not in self.w.bodies:
            raise Violation(f"'{args[i] if i < len(args) else ''}' has no body in the world")
        return args[i]

    def resting_clear(self, name, pose):
        fp = self.footprint(name, pose)
        if not inside(fp, self.workspace):
            raise Violation(f"'{name}' comes to rest at {fmt_pose(pose)}, outside the workspace")
        for scene in (self.fixed, self.others({name})):
            h = scene.first_hit(fp)
            if h:
                raise Violation(f"'{name}' comes to rest at {fmt_pose(pose)} on {h[0]}, at {fmt_point(h[1])}")

    def reach_gap(self, o):
        """How far the robot, where it is, stands from body o: 0 when they
        overlap or touch, else the gap between them along the line from the
        robot's reference point to the body's (the robot faces the body it
        grasps from beside, docs/builtins.md)."""
        robot = place(self.w.robot, self.robot)
        body = place(self.w.bodies[o][0], self.bodies[o])
        if Polygon(robot).intersects(Polygon(body)):
            return 0.0
        ux, uy = self.bodies[o][0] - self.robot[0], self.bodies[o][1] - self.robot[1]
        n = math.hypot(ux, uy)
        if n < 1e-12:
            return 0.0
        ux, uy = ux / n, uy / n
        return min(x * ux + y * uy for x, y in body) - max(x * ux + y * uy for x, y in robot)

    def pick(self, step, geo):
        o = self.body_arg(step)
        if self.held:
            raise Violation(f"picks '{o}' while the hand holds '{self.held}'")
        at, at_name = self.region(step, geo, 1)
        if o in self.unsure:
            # A body whose pose the robot does not know exactly (BELIEF.md): the
            # grasp closes within the tolerance of the footprint the step names,
            # on the body's believed position, and succeeds only when the body
            # truly lies within the tolerance of that: so within twice the
            # tolerance of the footprint. It is then held as if grasped there.
            aim = next((tuple(r["pose"]) for r in geo.get("regions", []) if r["arg"] == 1 and "pose" in r), None)
            if aim is None:
                raise Violation(f"picks '{o}', whose pose is uncertain, at {at_name}, which is no footprint of it")
            off = math.hypot(aim[0] - self.bodies[o][0], aim[1] - self.bodies[o][1])
            if off > 2 * self.w.grasp_tolerance + POSE_TOL:
                raise Violation(f"the grasp at {at_name} is {off:.4f} m from where '{o}' truly is "
                                f"({fmt_pose(self.bodies[o])}), beyond twice the grasp tolerance")
            self.bodies[o] = aim
        elif not inside(self.footprint(o), at):
            raise Violation(f"'{o}' is not in {at_name}: it stands at {fmt_pose(self.bodies[o])}")
        ms = geo["motions"]
        if not ms:
            raise Violation("a pick without a motion")
        self.motion(1, ms[0], {o})
        gap = self.reach_gap(o)
        if gap > REACH:
            raise Violation(f"the robot at {fmt_pose(self.robot)}, where motion 1 ends, is {gap:.4f} m "
                            f"from '{o}': it does not reach it")
        self.held, self.grip = o, relative(self.robot, self.bodies[o])
        self.bodies[o] = None
        for k, m in enumerate(ms[1:], start=2):
            self.motion(k, m, set())

    def place(self, step, geo):
        o = self.body_arg(step)
        if self.held != o:
            has = f"'{self.held}'" if self.held else "nothing"
            raise Violation(f"places '{o}', but the hand holds {has}")
        at, at_name = self.region(step, geo, 1)
        ms = geo["motions"]
        if not ms:
            raise Violation("a place without a motion")
        self.motion(1, ms[0], set())
        released = compose(self.robot, self.grip)
        if not inside(self.footprint(o, released), at):
            raise Violation(f"'{o}' is released at {fmt_pose(released)}, not inside {at_name}")
        rest = tuple(geo["put_down"]["pose"]) if "put_down" in geo else released
        if "put_down" in geo and geo["put_down"]["body"] != o:
            raise Violation(f"puts down '{geo['put_down']['body']}', not '{o}'")
        moved = math.hypot(rest[0] - released[0], rest[1] - released[1])
        if moved > self.slip + POSE_TOL or abs(wrap(rest[2] - released[2])) > POSE_TOL:
            raise Violation(f"'{o}' comes to rest at {fmt_pose(rest)}, {moved:.4f} m from where it was released "
                            f"at {fmt_pose(released)} (slip allowed: {self.slip:g} m)")
        self.resting_clear(o, rest)
        if self.slip == 0:
            self.unsure.discard(o)  # put down where the robot knows it is
        elif self.w.uncertain:
            self.unsure.add(o)  # in a partially observed world a slip leaves it believed at the placement
        self.bodies[o], self.held, self.grip = rest, None, None
        for k, m in enumerate(ms[1:], start=2):
            self.motion(k, m, {o})

    def other(self, step, geo):
        prim = step["prim"]
        if prim in ("vacuum", "mop"):
            room, name = self.region(step, geo, 0)
            for n, p in sorted(self.bodies.items()):
                if p is not None and overlaps(room, self.footprint(n)):
                    raise Violation(f"cannot {prim} {name}: '{n}' stands in it at {fmt_pose(p)}")
        if prim == "wash":
            o = self.body_arg(step)
            if self.bodies[o] is None:
                raise Violation(f"washes '{o}' while it is held")
        excused = set()
        if prim == "look":
            # The robot stands where it would grasp the body it looks for.
            seen, _ = self.region(step, geo, 0)
            excused = {n for n, p in self.bodies.items() if p is not None and overlaps(seen, self.footprint(n))}
        for k, m in enumerate(geo["motions"], start=1):
            self.motion(k, m, excused)


def start_from_truth(w, r, doc):
    """A partially observed run starts from the true poses hpn drew (its
    JSON's belief.truth): each must be one of its prior's poses, or within
    six deviations of its Gaussian's mean, inside the workspace and clear of
    the obstacles and of the other bodies. "" when they are."""
    truth = doc.get("belief", {}).get("truth")
    if truth is None:
        return "the problem leaves poses uncertain, but the JSON has no belief.truth"
    for n, (kind, what) in sorted(w.uncertain.items()):
        if n not in truth:
            return f"belief.truth has no pose for '{n}'"
        t = tuple(truth[n])
        mean = w.bodies[n][1]
        if kind == "prior":
            if not any(math.hypot(t[0] - p[0], t[1] - p[1]) < 1e-5 for p, _ in what):
                return f"the true pose of '{n}' {fmt_pose(t)} is none of its prior's poses"
        elif math.hypot(t[0] - mean[0], t[1] - mean[1]) > 6 * what * math.sqrt(2):
            return f"the true pose of '{n}' {fmt_pose(t)} is beyond six deviations of its mean"
        r.bodies[n] = (t[0], t[1], mean[2])
    for n in sorted(w.uncertain):
        fp = r.footprint(n)
        if not inside(fp, r.workspace):
            return f"the true pose of '{n}' is not inside the workspace"
        if r.fixed.first_hit(fp) or any(overlaps(r.footprint(m), fp) for m in r.bodies if m != n):
            return f"the true pose of '{n}' meets an obstacle or another body"
    return ""


def _polygons(polys):
    from shapely.ops import unary_union
    return unary_union([Polygon(p["outer"], p.get("holes", [])) for p in polys])


def call_text(step):
    return f"{step['prim']}({', '.join(step['args'])})"


def check(problem_text, doc, slip=0.0):
    """(ok, message, steps checked)."""
    w = world_mod.parse(problem_text)
    r = Replay(w, slip)
    if w.uncertain:
        why = start_from_truth(w, r, doc)
        if why:
            return False, why, 0
    plan = doc.get("plan", [])
    done = [s for s in plan if s.get("ok")]
    if "geometry" not in doc:
        if done:
            return False, "the JSON has no \"geometry\" (a run in hpn's geometric world has one)", 0
        geo_steps = []
    else:
        geo_steps = doc["geometry"]["steps"]
    if [g["step"] for g in geo_steps] != [s["step"] for s in done]:
        return False, (f"the geometry covers steps {[g['step'] for g in geo_steps]}, the executed steps are "
                       f"{[s['step'] for s in done]}"), 0
    for n, (step, geo) in enumerate(zip(done, geo_steps)):
        try:
            if step["prim"] == "pick":
                r.pick(step, geo)
            elif step["prim"] == "place":
                r.place(step, geo)
            else:
                r.other(step, geo)
        except Violation as v:
            return False, f"step {step['step']} {call_text(step)}: {v}", n
    n = len(done)
    if doc.get("status") == "solved":
        if not doc.get("final", {}).get("holds"):
            return False, "the run says solved, but final.holds is false", n
        for f, args, value in w.goal:
            if f != "In" or len(args) != 2 or args[0] not in w.bodies or args[1] not in w.regions:
                continue
            o, reg = args
            pose = r.bodies[o]
            ok = pose is not None and inside(r.footprint(o), Polygon(w.regions[reg]))
            if ok != (value == "true"):
                where = "held" if pose is None else f"at {fmt_pose(pose)}"
                return False, f"goal In({o}, {reg}) = {value}: '{o}' ends {where}", n
    for b in doc.get("bodies", []):
        name = b["name"]
        pose = r.bodies.get(name)
        if b["held"] != (pose is None) or (pose is not None and (
                abs(b["x"] - pose[0]) > 6e-4 or abs(b["y"] - pose[1]) > 6e-4
                or abs(wrap(b["theta"] - pose[2])) > 6e-5)):
            where = "held" if pose is None else fmt_pose(pose)
            said = "held" if b["held"] else f"at ({b['x']}, {b['y']}, {b['theta']})"
            return False, f"hpn reports '{name}' {said} at the end, the replay has it {where}", n
    return True, f"ok: {n} steps checked", n


def main(argv):
    args = [a for a in argv if not a.startswith("--")]
    slip = float(argv[argv.index("--slip") + 1]) if "--slip" in argv else 0.0
    if "--slip" in argv:
        args.remove(argv[argv.index("--slip") + 1])
    if len(args) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        with open(args[0]) as f:
            text = f.read()
        doc = json.load(sys.stdin if args[1] == "-" else open(args[1]))
        ok, msg, _ = check(text, doc, slip)
    except (OSError, ValueError, KeyError, world_mod.ParseError) as e:
        print(f"geo_check: cannot check: {e}", file=sys.stderr)
        return 2
    print(msg)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
