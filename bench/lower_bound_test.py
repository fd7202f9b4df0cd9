#!/usr/bin/python3
"""Tests of bench/lower_bound.py: the bodies it counts as in the way, and the
ones it must not (a bound that counted them would call a plan shortest when
it is not)."""
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lower_bound  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

CORRIDOR = """problem p for wash
object a, b: Object
world {
  workspace rect(0, 0, 10, 6)
  robot box(0.5, 0.5) at (1, 3)
  region washer = rect(8, 0.5, 9.5, 2)
  region storage = rect(8, 4, 9.5, 5.5)
  obstacle rect(3, 2.2, 7.2, 2.6)
  obstacle rect(3, 3.4, 7.2, 3.8)
  obstacle rect(7, 2.6, 7.2, 3.4)
  body a box(0.4, 0.4) at (6.4, 3)
  body b box(0.4, 0.4) at B_POSE
}
init Holding() = nothing
goal Clean(a) and In(a, storage)
"""


def bound_with(b_pose):
    return lower_bound.bound(CORRIDOR.replace("B_POSE", b_pose))


TWO_ROOMS = """problem p for clean_house
object a, b: Object
world {
  workspace rect(0, 0, 8, 4)
  robot box(0.5, 0.5) at (2, 2)
  region west = rect(0, 0, 3.9, 4)
  region east = rect(4.1, 0, 8, 4)
  obstacle rect(3.9, 0, 4.1, 1.4)
  obstacle rect(3.9, 2.6, 4.1, 4)
  body a box(0.4, 0.4) at (1, 1)
  body b box(0.4, 0.4) at (6, 1)
}
init Holding() = nothing
goal GOAL
"""


class LowerBoundTest(unittest.TestCase):
    def test_paper_examples(self):
        def of(name):
            with open(os.path.join(ROOT, "examples", name, "problem.hpn")) as f:
                return lower_bound.bound(f.read())[0]
        self.assertEqual(of("wash"), 11)  # 5 for a; b and c in the closet; d in the storage doorway
        self.assertEqual(of("wash_all"), 19)  # 15 for a, b, c; d and e in the two doorways
        self.assertEqual(of("clean_house"), 20)  # 12 cleaning steps; 4 boxes on floors, each stowed

    def test_body_across_the_corridor_counts(self):
        steps, why = bound_with("(5, 3)")
        self.assertEqual(steps, 7)
        self.assertIn("2: b is in the way of picking a", why)

    def test_body_beside_the_corridor_does_not_count(self):
        self.assertEqual(bound_with("(5, 1)")[0], 5)

    def test_body_behind_the_target_does_not_count(self):
        # b between a and the corridor's closed end is not on the way in.
        self.assertEqual(bound_with("(6.85, 3, 0.3)")[0], 5)

    def test_rotated_body_in_a_wide_gap_does_not_count(self):
        text = CORRIDOR.replace("rect(3, 2.2, 7.2, 2.6)", "rect(3, 1.2, 7.2, 1.6)").replace(
            "rect(7, 2.6, 7.2, 3.4)", "rect(7, 1.6, 7.2, 3.4)")
        # corridor 1.8 m wide: the 0.4 m body turned (0.56 m across) in its middle leaves 0.62 m
        # on each side, room for the 0.5 m robot; in a 1.4 m corridor (0.42 m each side) it does not
        self.assertEqual(lower_bound.bound(text.replace("B_POSE", "(5, 2.5, 0.7)"))[0], 5)
        narrow = text.replace("rect(3, 1.2, 7.2, 1.6)", "rect(3, 1.6, 7.2, 2.0)")
        self.assertEqual(lower_bound.bound(narrow.replace("B_POSE", "(5, 2.7, 0.7)"))[0], 7)


    def test_bodies_to_swap_move_one_aside(self):
        with open(os.path.join(ROOT, "examples", "swap", "problem.hpn")) as f:
            text = f.read()
        steps, why = lower_bound.bound(text)
        self.assertEqual(steps, 6)  # a and b fill each other's regions: one is put down elsewhere first
        self.assertTrue(any("in a cycle" in line for line in why))
        # Regions with room for both: no cycle, each moved once.
        roomy = text.replace("rect(1, 0.5, 2, 1.5)", "rect(0.5, 0.5, 3, 1.5)").replace(
            "rect(6, 0.5, 7, 1.5)", "rect(5, 0.5, 7.5, 1.5)")
        self.assertEqual(lower_bound.bound(roomy)[0], 4)
        # One way only (b's region is elsewhere): b goes first, nothing moved twice.
        one_way = text.replace("rect(1, 0.5, 2, 1.5)", "rect(1, 3, 2, 4)")
        self.assertEqual(lower_bound.bound(one_way)[0], 4)

    def test_body_filling_the_target_counts(self):
        # b stands in the middle of a storage only a little larger than a: a has no place there.
        text = CORRIDOR.replace("rect(8, 4, 9.5, 5.5)", "rect(8.5, 4.5, 9.1, 5.1)").replace(
            "B_POSE", "(8.8, 4.8)")
        steps, why = lower_bound.bound(text)
        self.assertEqual(steps, 7)
        self.assertIn("2: b is in the way of placing a in storage", why)


    def test_first_room_cleaned_moves_its_bodies_twice(self):
        # Both rooms to clean and nowhere else to stand: the body of the room
        # cleaned first goes to the other room and must leave it again.
        steps, why = lower_bound.bound(TWO_ROOMS.replace("GOAL", "Vacuumed(west) and Vacuumed(east)"))
        self.assertEqual(steps, 2 + 4 + 2, why)
        self.assertTrue(any("moved twice" in line for line in why), why)

    def test_a_room_left_dirty_is_a_place_to_stand(self):
        self.assertEqual(lower_bound.bound(TWO_ROOMS.replace("GOAL", "Vacuumed(west)"))[0], 1 + 2)

    def test_a_room_with_no_body_is_cleaned_first(self):
        text = TWO_ROOMS.replace("GOAL", "Vacuumed(west) and Vacuumed(east)").replace(
            "body b box(0.4, 0.4) at (6, 1)", "body b box(0.4, 0.4) at (1, 3)")
        self.assertEqual(lower_bound.bound(text)[0], 2 + 4)

if __name__ == "__main__":
    unittest.main()
