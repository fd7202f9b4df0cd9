#!/usr/bin/env python3
"""Writes a variant of the paper's clean_house domain with other geometry,
for examples/clean_house/domain.hpn:

  python3 bench/house_gen.py SEED > problem.hpn

A grid of 2x2 to 2x3 rooms, 4 m square, walls 0.2 m thick; every pair of
neighbouring rooms is joined by a doorway 1.1 to 1.4 m wide at a random place
along their wall. Two to five boxes (0.4 m) stand in random rooms; with some
seeds one stands in a doorway. Goal: every room vacuumed and mopped, or, with
some seeds, all but one. Deterministic for a seed."""
import random
import sys

ROOM, WALL = 4.0, 0.2


def problem(seed):
    rng = random.Random(seed)
    cols, rows = rng.choice([(2, 2), (3, 2), (2, 3)])
    width, height = cols * ROOM, rows * ROOM
    rooms = {}
    for i in range(cols):
        for j in range(rows):
            x0, y0 = i * ROOM + (WALL / 2 if i else 0), j * ROOM + (WALL / 2 if j else 0)
            x1 = (i + 1) * ROOM - (WALL / 2 if i < cols - 1 else 0)
            y1 = (j + 1) * ROOM - (WALL / 2 if j < rows - 1 else 0)
            rooms[f"r{i}{j}"] = (x0, y0, x1, y1)
    walls, doors = [], []
    # Vertical walls between columns i-1 and i, one piece per row with a doorway in it.
    for i in range(1, cols):
        x = i * ROOM
        for j in range(rows):
            lo = j * ROOM + rng.uniform(0.6, ROOM - 2.0)
            hi = lo + rng.uniform(1.1, 1.4)
            walls += [(x - WALL / 2, j * ROOM, x + WALL / 2, lo), (x - WALL / 2, hi, x + WALL / 2, (j + 1) * ROOM)]
            doors.append((x, (lo + hi) / 2))
    for j in range(1, rows):
        y = j * ROOM
        for i in range(cols):
            lo = i * ROOM + rng.uniform(0.6, ROOM - 2.0)
            hi = lo + rng.uniform(1.1, 1.4)
            walls += [(i * ROOM, y - WALL / 2, lo, y + WALL / 2), (hi, y - WALL / 2, (i + 1) * ROOM, y + WALL / 2)]
            doors.append(((lo + hi) / 2, y))
    robot = (ROOM / 2, ROOM / 2)
    spots = []
    n = rng.randint(2, 5)
    in_door = rng.random() < 0.4
    if in_door:
        spots.append(rng.choice(doors))
    while len(spots) < n:
        name = rng.choice(sorted(rooms))
        x0, y0, x1, y1 = rooms[name]
        p = (round(rng.uniform(x0 + 0.6, x1 - 0.6), 2), round(rng.uniform(y0 + 0.6, y1 - 0.6), 2))
        if all(abs(p[0] - q[0]) > 0.8 or abs(p[1] - q[1]) > 0.8 for q in spots + [robot]):
            spots.append(p)
    names = [f"box{k + 1}" for k in range(n)]
    goal_rooms = sorted(rooms)
    if rng.random() < 0.3:
        goal_rooms.remove(rng.choice(goal_rooms))
    lines = [f"# A clean_house variant (bench/house_gen.py {seed}): {cols}x{rows} rooms, {n} boxes"
             f"{', one in a doorway' if in_door else ''}.",
             f"problem house_variant_{seed} for clean_house", "",
             f"object {', '.join(names)}: Object", "", "world {",
             f"  workspace rect(0, 0, {width:g}, {height:g})",
             f"  robot box(0.5, 0.5) at ({robot[0]:g}, {robot[1]:g})"]
    for name in sorted(rooms):
        lines.append("  region {} = rect({:g}, {:g}, {:g}, {:g})".format(name, *rooms[name]))
    for w in walls:
        lines.append("  obstacle rect({:.2f}, {:.2f}, {:.2f}, {:.2f})".format(*w))
    for name, (x, y) in zip(names, spots):
        lines.append(f"  body {name} box(0.4, 0.4) at ({x:.2f}, {y:.2f})")
    lines += ["}", "", "init Holding() = nothing",
              "goal " + " and ".join(f"Mopped({r}) and Vacuumed({r})" for r in goal_rooms)]
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.stdout.write(problem(int(sys.argv[1])))
