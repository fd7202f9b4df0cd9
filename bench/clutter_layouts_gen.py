#!/usr/bin/env python3
"""Cluttered retrieval in harder layouts, for examples/swap/domain.hpn:

  python3 bench/clutter_layouts_gen.py LAYOUT N SEED > problem.hpn

LAYOUT is one of
  open      a 3 m room, the target near the middle (bench/clutter_gen.py's task, larger);
  wall      the target against the east wall, reachable from three sides at most;
  corner    the target in the south-east corner, reachable from two;
  shelf     the target at the back of a shelf (a 0.4 m wide, 0.6 m deep
            pocket walled on three sides, open to the west), obstructions
            in front of it and around the opening;
  doorways  a 4 by 3 m room cut by a wall with two or three doorways of
            0.45-0.6 m, the target in the far half, obstructions around it
            and in the doorways' approaches.
N obstruction blocks (sides 0.05-0.2 m, turned at random) are sampled about
the target (Gaussian, sigma 0.3 m), each clear of the walls, the other
blocks, the robot's start corner and the goal area by 1 cm. The goal: the
target inside a 0.35 m goal area in the north-west corner; the robot starts
in the south-west one."""
import random
import sys

sys.path.insert(0, __import__("os").path.dirname(__import__("os").path.abspath(__file__)))
from clutter_gen import corners, print_bodies, sample  # noqa: E402

LAYOUTS = ("open", "wall", "corner", "shelf", "doorways")


def rect(x0, y0, x1, y1):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def layout(name, rng):
    """(width, height, walls as (x0, y0, x1, y1), the target's centre, where
    obstructions centre, their spread)."""
    if name == "open":
        return 3.0, 3.0, [], (1.5, 1.5), (1.5, 1.5), 0.3
    if name == "wall":
        return 3.0, 3.0, [], (3.0 - 0.085, 1.5), (2.75, 1.5), 0.3
    if name == "corner":
        return 3.0, 3.0, [], (3.0 - 0.085, 0.085), (2.75, 0.3), 0.3
    if name == "shelf":
        # A pocket [2.4, 2.8] x [1.3, 1.7] walled north, south and east.
        walls = [(2.3, 1.7, 2.9, 1.75), (2.3, 1.25, 2.9, 1.3), (2.8, 1.25, 2.9, 1.75)]
        return 3.0, 3.0, walls, (2.7, 1.5), (2.4, 1.5), 0.3
    if name == "doorways":
        doors = rng.choice([2, 3])
        cuts = sorted(rng.uniform(0.4, 2.6) for _ in range(doors))
        widths = [rng.uniform(0.45, 0.6) for _ in range(doors)]
        walls, y = [], 0.0
        for c, w in zip(cuts, widths):
            lo = max(y, c - w / 2)
            if lo > y + 0.02:
                walls.append((1.95, y, 2.05, lo))
            y = max(y, c + w / 2)
        if y < 2.98:
            walls.append((1.95, y, 2.05, 3.0))
        return 4.0, 3.0, walls, (3.2, rng.uniform(0.6, 2.4)), (2.8, 1.5), 0.45
    raise SystemExit(f"unknown layout '{name}': one of {', '.join(LAYOUTS)}")


def main():
    if len(sys.argv) != 4 or sys.argv[1] not in LAYOUTS:
        raise SystemExit(__doc__)
    name, n, seed = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    rng = random.Random(seed)
    width, height, walls, (tx, ty), (cx, cy), spread = layout(name, rng)
    placed = [rect(*w) for w in walls]
    placed.append(corners(tx, ty, 0.14, 0.14, 0.0))
    placed.append(corners(0.3, 0.3, 0.6, 0.6, 0.0))                 # the robot's start corner
    placed.append(corners(0.3, height - 0.3, 0.6, 0.6, 0.0))        # the goal corner
    bodies = sample(rng, n, placed, (cx, cy), spread, width, height, 200000)
    names = [f"o{i}" for i in range(n)]
    print(f"# Cluttered retrieval, layout {name}: N={n}, seed {seed} (bench/clutter_layouts_gen.py)")
    print(f"problem clutter_{name}_{n}_{seed} for swap\n")
    print("object target" + "".join(", " + m for m in names) + ": Object\n")
    print("world {")
    print(f"  workspace rect(0, 0, {width}, {height})")
    print("  robot box(0.2, 0.2) at (0.25, 0.25)")
    for w in walls:
        print(f"  obstacle rect({w[0]:.3f}, {w[1]:.3f}, {w[2]:.3f}, {w[3]:.3f})")
    print(f"  region goal_area = rect(0.1, {height - 0.45:.2f}, 0.45, {height - 0.1:.2f})")
    print(f"  body target box(0.14, 0.14) at ({tx:.3f}, {ty:.3f})")
    print_bodies(names, bodies)
    print("}\n")
    print("init Holding() = nothing")
    print("goal In(target, goal_area)")


if __name__ == "__main__":
    main()
