#!/usr/bin/python3
"""The checker rejects hand-corrupted plans (ctest `geo_check_corrupt`):
real runs' JSON from `hpn solve --json`, each changed in one way, and the
whole message of the first violation asserted:

  /usr/bin/python3 tests/geo_check/test_corrupt.py HPN SOURCE_DIR

Skipped (exit 77) without shapely."""
import copy
import json
import math
import os
import re
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

try:
    import shapely
except ImportError:
    print("skipped: the geometric plan checker needs shapely (Debian's python3-shapely; scripts/setup.sh)")
    sys.exit(77)
del shapely

import geo_check  # noqa: E402
import sweep  # noqa: E402
import world  # noqa: E402

HPN, SRC = (sys.argv[1], sys.argv[2]) if len(sys.argv) == 3 else (None, None)
RUNS = {
    "wash": ("examples/wash/domain.hpn", "examples/wash/problem.hpn"),
    "doorway": ("examples/doorway/domain.hpn", "examples/doorway/problem.hpn"),
    "carry": ("examples/swap/domain.hpn", "tests/geo_check/inputs/carry.hpn"),
    "lengthwise": ("examples/fits/domain.hpn", "examples/fits/lengthwise.hpn"),
    "search": ("examples/belief/doorway.hpn", "examples/belief/doorway_search.hpn"),
}
POLE = ("examples/swap/domain.hpn", "tests/geo_check/inputs/pole.hpn")
_docs = {}


def run(name):
    """(problem text, the run's JSON document), solved once."""
    if name not in _docs:
        d, p = (os.path.join(SRC, f) for f in (POLE if name == "pole" else RUNS[name]))
        out = subprocess.run([HPN, "solve", d, p, "--json", "--quiet"], capture_output=True, text=True, check=True)
        with open(p) as f:
            _docs[name] = (f.read(), json.loads(out.stdout))
    text, doc = _docs[name]
    return text, copy.deepcopy(doc)


def geo(doc, step):
    return next(g for g in doc["geometry"]["steps"] if g["step"] == step)


def shift(pose, dx, dy):
    return [pose[0] + dx, pose[1] + dy, pose[2]]


def head(doc, step):
    """`step N call: ` as the checker names a step (handles vary by run)."""
    return re.escape(f"step {step} {geo_check.call_text(doc['plan'][step - 1])}: ")


def line_of(text, statement):
    """The line (from 1) of a world statement, as the checker names an obstacle."""
    return next(i for i, l in enumerate(text.split("\n"), start=1) if l.strip() == statement)


class Corrupted(unittest.TestCase):
    def rejects(self, text, doc, pattern):
        ok, msg, _ = geo_check.check(text, doc)
        self.assertFalse(ok, "accepted: " + msg)
        self.assertRegex(msg, "^" + pattern + "$")

    def test_real_runs_pass(self):
        for name in RUNS:
            text, doc = run(name)
            ok, msg, n = geo_check.check(text, doc)
            self.assertTrue(ok, f"{name}: {msg}")
            self.assertEqual(msg, f"ok: {n} steps checked")

    def test_path_through_an_obstacle_between_free_waypoints(self):
        # wash: the way to c detours through the storage corner's west wall;
        # every waypoint is free, the straight move from the 3rd to the 4th
        # crosses the wall 0.2 m thick: only a swept test sees it.
        text, doc = run("wash")
        m = geo(doc, 1)["motions"][0]
        m["poses"] = [[1, 3, 0], [1, 5.2, 0], [7.5, 5.2, 0], [8.5, 5.2, 0], [7.5, 5.2, 0], [1, 5.2, 0], [1, 3, 0],
                      [3.8, 3, 0]]
        w = world.parse(text)
        robot = sweep.Moving([("the robot", w.robot)])
        walls = sweep.Scene([(lbl, sweep.Polygon(p)) for lbl, p in w.obstacles])
        for q in m["poses"]:
            sweep.check_pose(robot, [walls], tuple(q), "")  # raises if a waypoint collided
        wall = "obstacle rect(7.9, 4.4, 8.1, 6)"
        self.rejects(text, doc, head(doc, 1) + re.escape(
            f"motion 1: the robot hits obstacle at line {line_of(text, wall)} ({wall}) between poses 3 and 4, "
            "at (") + r"[0-9.]+, [0-9.]+\)")

    def test_path_leaving_the_workspace(self):
        text, doc = run("doorway")
        m = geo(doc, 1)["motions"][0]
        m["poses"] = [[1.5, 2.5, 0], [1.5, 4.9, 0], [1.5, 2.5, 0]] + m["poses"][1:]
        self.rejects(text, doc, head(doc, 1) + re.escape("motion 1: the robot leaves the workspace between poses 1 "
            "and 2, at (") + r".*\)")

    def test_carried_body_hits_an_obstacle_the_robot_alone_misses(self):
        # carry: the plank sticks out 0.65 m above the robot, which passes
        # 0.25 m below the wall's end; the plank goes into the wall.
        text, doc = run("carry")
        m = geo(doc, 2)["motions"][0]
        m["poses"] = [[1, 4, 0], [1, 1.6, 0], [3.75, 1.6, 0], m["poses"][-1]]
        w = world.parse(text)
        walls = sweep.Scene([(lbl, sweep.Polygon(p)) for lbl, p in w.obstacles])
        sweep.check_motion(sweep.Moving([("the robot", w.robot)]), [walls], [tuple(q) for q in m["poses"]])
        wall = "obstacle rect(3.5, 2, 4, 5)"
        self.rejects(text, doc, head(doc, 2) + re.escape(
            f"motion 1: the carried body 'plank' hits obstacle at line {line_of(text, wall)} ({wall}) between "
            "poses 2 and 3, at (") + r".*\)")

    def test_turn_sweeping_the_carried_body_out_of_the_workspace(self):
        # lengthwise: a quarter turn on the spot 0.81 m from the workspace's
        # west edge: the plank (0.4 x 1.6 m) fits at both ends of the turn
        # (0.8 m half-length), but its corners reach 0.82 m in between.
        text, doc = run("lengthwise")
        m = geo(doc, 2)["motions"][0]
        m["poses"] = [[4, 4, 0], [0.81, 2.5, 0], [0.81, 2.5, math.pi / 2]] + m["poses"][-1:]
        self.rejects(text, doc, head(doc, 2) + re.escape("motion 1: the carried body 'plank' leaves the workspace "
            "between poses 2 and 3, at (") + r".*\)")

    def test_place_of_a_body_not_held(self):
        text, doc = run("wash")
        doc["plan"][1]["args"][0] = "b"
        self.rejects(text, doc, head(doc, 2) + re.escape("places 'b', but the hand holds 'c'"))

    def test_pick_of_a_body_from_where_it_is_not(self):
        text, doc = run("wash")
        r = geo(doc, 1)["regions"][0]
        r["pose"] = shift(r["pose"], 1.0, 0)
        at = doc["plan"][0]["args"][1]
        self.rejects(text, doc, head(doc, 1) + re.escape(f"'c' is not in {at}: it stands at (3.8000, 3.0000, 0.0000)"))

    def test_pick_whose_path_ends_out_of_reach(self):
        text, doc = run("wash")
        ms = geo(doc, 1)["motions"]
        ms[0]["poses"][-1] = shift(ms[0]["poses"][-1], -0.5, 0)
        ms[1]["poses"][0] = shift(ms[1]["poses"][0], -0.5, 0)
        self.rejects(text, doc, head(doc, 1) + re.escape(
            "the robot at (3.3000, 3.0000, 0.0000), where motion 1 ends, is 0.0500 m from 'c': it does not reach it"))

    def test_pick_with_the_hand_full(self):
        # The place of c marked failed (and its geometry gone): b is picked
        # while c is still held.
        text, doc = run("wash")
        doc["plan"][1]["ok"] = False
        doc["geometry"]["steps"] = [g for g in doc["geometry"]["steps"] if g["step"] != 2]
        self.rejects(text, doc, head(doc, 3) + re.escape("picks 'b' while the hand holds 'c'"))

    def test_motion_claiming_another_load(self):
        text, doc = run("wash")
        geo(doc, 1)["motions"][1]["carried"] = None
        self.rejects(text, doc, head(doc, 1) + re.escape("motion 2 says it carries nothing, but the hand holds 'c'"))

    def test_motion_starting_elsewhere(self):
        text, doc = run("wash")
        m = geo(doc, 3)["motions"][0]
        m["poses"][0] = shift(m["poses"][0], 0, 0.5)
        self.rejects(text, doc, head(doc, 3) + re.escape(
            "motion 1 starts at (1.0000, 3.5000, 0.0000), but the robot is at (1.0000, 3.0000, 0.0000)"))

    def test_body_coming_to_rest_away_from_its_release(self):
        text, doc = run("wash")
        g = geo(doc, 2)
        g["put_down"]["pose"] = shift(g["put_down"]["pose"], 0, 0.2)
        self.rejects(text, doc, head(doc, 2) + re.escape("'c' comes to rest at (3.8000, "
                                          "4.3000, 0.0000), 0.2000 m from where it was released at (3.8000, 4.1000, "
                                          "0.0000) (slip allowed: 0 m)"))

    def test_final_pose_outside_the_goal_region(self):
        # doorway: the last place (a into target) moved 1 m east, the path,
        # the placement and the rest pose together: every step is
        # consistent, but a ends half outside target.
        text, doc = run("doorway")
        g = geo(doc, 4)
        g["motions"][0]["poses"][-1] = shift(g["motions"][0]["poses"][-1], 1.0, 0)
        g["motions"][1]["poses"][0] = shift(g["motions"][1]["poses"][0], 1.0, 0)
        g["regions"][0]["pose"] = shift(g["regions"][0]["pose"], 1.0, 0)
        g["put_down"]["pose"] = shift(g["put_down"]["pose"], 1.0, 0)
        self.rejects(text, doc, re.escape("goal In(a, target) = true: 'a' ends at (1.6000, 0.6000, 0.0000)"))

    def test_final_bodies_differing_from_the_replay(self):
        text, doc = run("doorway")
        doc["bodies"][0]["x"] += 0.01
        self.rejects(text, doc,
                     r"hpn reports 'a' at \(.*\) at the end, the replay has it \(0\.6000, 0\.6000, 0\.0000\)")

    def test_real_run_sweeping_a_plank_through_a_pole(self):
        # Not corrupted: hpn's own run of inputs/pole.hpn, whose place turns
        # an 8 m plank through a 5 mm pole between the poses hpn checks
        # (every 5 mm and 0.01 rad when it executes, docs/builtins.md).
        text, doc = run("pole")
        ok, msg, _ = geo_check.check(text, doc)
        place = geo(doc, 2)["motions"][0]["poses"]
        if len(place) != 2:  # hpn now plans that move some other way: then it must be clear
            self.assertTrue(ok, msg)
            return
        w = world.parse(text)
        plank = sweep.place(w.bodies["plank"][0], (0, 0, 0))  # held over its centre
        moving = sweep.Moving([("the robot", w.robot), ("the carried body 'plank'", plank)])
        walls = sweep.Scene([(lbl, sweep.Polygon(p)) for lbl, p in w.obstacles])
        a, b = tuple(place[0]), tuple(place[1])
        n = math.ceil(max(math.hypot(b[0] - a[0], b[1] - a[1]) / 0.005, abs(sweep.wrap(b[2] - a[2])) / 0.01))
        for k in range(n + 1):  # hpn's samples all clear
            sweep.check_pose(moving, [walls], sweep.interpolate(a, b, k / n), "")
        pole = "obstacle rect(11.601145, 13.733961, 11.606145, 13.738961)"
        self.assertFalse(ok, msg)
        self.assertRegex(msg, "^" + head(doc, 2) + re.escape(
            f"motion 1: the carried body 'plank' hits obstacle at line {line_of(text, pole)} ({pole}) between "
            "poses 1 and 2, at (") + r".*\)$")

    def test_belief_truth_none_of_the_prior(self):
        text, doc = run("search")
        doc["belief"]["truth"]["key"] = [6.0, 4.0, 0.0]
        self.rejects(text, doc, r"the true pose of 'key' \(6.0000, 4.0000, 0.0000\) is none of its prior's poses")

    def test_belief_pick_where_the_body_truly_is_not(self):
        # The key truly elsewhere than where the run picked it: the grasp is metres off.
        text, doc = run("search")
        picked = next(s for s in doc["plan"] if s["prim"] == "pick" and s["args"][0] == "key" and s["ok"])
        aim = next(r["pose"] for r in geo(doc, picked["step"])["regions"] if r["arg"] == 1)
        prior = [(6.5, 4.2), (7.2, 1.0), (5.5, 0.8)]
        other = next(p for p in prior if math.hypot(p[0] - aim[0], p[1] - aim[1]) > 1)
        doc["belief"]["truth"]["key"] = [other[0], other[1], 0.0]
        self.rejects(text, doc, r"step \d+ pick\(key, .*\): the grasp at region#\d+ is \d+\.\d+ m from where "
                                r"'key' truly is .*, beyond twice the grasp tolerance")

    def test_belief_missing_truth(self):
        text, doc = run("search")
        del doc["belief"]
        self.rejects(text, doc, r"the problem leaves poses uncertain, but the JSON has no belief.truth")

    def test_missing_geometry(self):
        text, doc = run("doorway")
        del doc["geometry"]
        self.rejects(text, doc, re.escape('the JSON has no "geometry" (a run in hpn\'s geometric world has one)'))


if __name__ == "__main__":
    if HPN is None:
        sys.exit(__doc__)
    unittest.main(argv=[sys.argv[0], "-v"])
