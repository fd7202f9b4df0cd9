#!/usr/bin/env python3
"""Writes a house or washing problem on a random floor plan (issue 34, item
3), for examples/clean_house/domain.hpn or examples/wash/domain.hpn:

  python3 bench/rooms_gen.py house|wash SEED > problem.hpn

The floor plan: a workspace 8 to 13 m by 6 to 9 m cut into 2 to 5 rooms by
repeated splits of a room along its longer side (a guillotine plan, so rooms
of many sizes and proportions, not a grid). Each split is a wall 0.2 m thick
with one doorway 1.0 to 1.4 m wide at a random place; a split never meets a
doorway of the walls around the room it cuts. The robot (0.5 m) starts in
the middle of a random room. 2 to 6 boxes (0.4 m) stand in random rooms, at
least 0.5 m from walls; with some seeds one stands in a doorway.

house: every room vacuumed and mopped (with some seeds all but one). wash:
a washer (1.3 m by 1.2 m) and a storage area (1.6 m deep, 0.7 m wide for
every two boxes) in corners of rooms drawn at random; every box clean and in storage. Deterministic for a
kind and a seed."""
import random
import sys

WALL, DOOR_MIN, DOOR_MAX = 0.2, 1.0, 1.4


def floor_plan(rng):
    """(width, height, rooms as rects, walls as rects, doorway centres)."""
    width, height = round(rng.uniform(8, 13), 1), round(rng.uniform(6, 9), 1)
    n = rng.randint(2, 5)
    cells = [(0.0, 0.0, width, height)]
    splits = []  # (axis, at, lo, hi, door_lo, door_hi): axis "x" is a vertical wall at x = at
    while len(cells) < n:
        cells.sort(key=lambda c: -(c[2] - c[0]) * (c[3] - c[1]))
        for k, (x0, y0, x1, y1) in enumerate(cells):
            axis = "x" if x1 - x0 >= y1 - y0 else "y"
            lo, hi = (x0, x1) if axis == "x" else (y0, y1)
            if hi - lo < 4.0:
                continue
            # Doorways in the walls this one would end on: stay 0.4 m clear of them.
            ends = (y0, y1) if axis == "x" else (x0, x1)
            blocked = [(s[4], s[5]) for s in splits
                       if s[0] != axis and s[1] in ends and s[2] <= lo + 1e-9 and s[3] >= hi - 1e-9]
            for _ in range(20):
                at = round(rng.uniform(lo + 2.0, hi - 2.0), 2)
                if all(at < a - 0.4 - WALL or at > b + 0.4 + WALL for a, b in blocked):
                    break
            else:
                continue
            a, b = (y0, y1) if axis == "x" else (x0, x1)
            dw = rng.uniform(DOOR_MIN, DOOR_MAX)
            d0 = round(rng.uniform(a + 0.4, b - 0.4 - dw), 2)
            splits.append((axis, at, a, b, d0, round(d0 + dw, 2)))
            del cells[k]
            if axis == "x":
                cells += [(x0, y0, at, y1), (at, y0, x1, y1)]
            else:
                cells += [(x0, y0, x1, at), (x0, at, x1, y1)]
            break
        else:
            break  # no room is large enough to split again
    walls, doors = [], []
    for axis, at, a, b, d0, d1 in splits:
        for s0, s1 in ((a, d0), (d1, b)):
            if s1 - s0 > 1e-6:
                walls.append((at - WALL / 2, s0, at + WALL / 2, s1) if axis == "x" else (s0, at - WALL / 2, s1, at + WALL / 2))
        doors.append((at, (d0 + d1) / 2) if axis == "x" else ((d0 + d1) / 2, at))
    # A room is its cell less the half walls on its inner sides.
    rooms = []
    for x0, y0, x1, y1 in sorted(cells, key=lambda c: (c[1], c[0])):
        rooms.append((x0 + (WALL / 2 if x0 > 0 else 0), y0 + (WALL / 2 if y0 > 0 else 0),
                      x1 - (WALL / 2 if x1 < width else 0), y1 - (WALL / 2 if y1 < height else 0)))
    return width, height, rooms, walls, doors


def spots_for(rng, rooms, doors, n, taken, in_door):
    spots = [rng.choice(doors)] if in_door and doors else []
    for _ in range(10000):
        if len(spots) >= n:
            break
        x0, y0, x1, y1 = rng.choice(rooms)
        p = (round(rng.uniform(x0 + 0.5, x1 - 0.5), 2), round(rng.uniform(y0 + 0.5, y1 - 0.5), 2))
        if all(abs(p[0] - q[0]) > 0.8 or abs(p[1] - q[1]) > 0.8 for q in spots + taken):
            spots.append(p)
    return spots


def area_against_wall(rng, room, w, h):
    """A w x h area in a corner of the room, 0.1 m from its walls."""
    x0, y0, x1, y1 = room
    w, h = min(w, x1 - x0 - 0.2), min(h, y1 - y0 - 0.2)
    ax = x0 + 0.1 if rng.random() < 0.5 else x1 - 0.1 - w
    ay = y0 + 0.1 if rng.random() < 0.5 else y1 - 0.1 - h
    return (round(ax, 2), round(ay, 2), round(ax + w, 2), round(ay + h, 2))


def inside(p, r, margin):
    return r[0] - margin <= p[0] <= r[2] + margin and r[1] - margin <= p[1] <= r[3] + margin


def problem(kind, seed):
    rng = random.Random(f"{kind}-{seed}")
    width, height, rooms, walls, doors = floor_plan(rng)
    home_room = rng.choice(rooms)
    robot = (round((home_room[0] + home_room[2]) / 2, 2), round((home_room[1] + home_room[3]) / 2, 2))
    n = rng.randint(2, 6)
    in_door = rng.random() < 0.3
    names = [f"box{k + 1}" for k in range(n)]
    lines = [f"# A {kind} problem on a random floor plan (bench/rooms_gen.py {kind} {seed}): "
             f"{len(rooms)} rooms, {n} boxes{', one in a doorway' if in_door else ''}."]
    regions = []
    if kind == "wash":
        # Storage for every box: two rows of them, 0.7 m apart.
        sw = 0.7 * ((n + 1) // 2) + 0.2
        washer = area_against_wall(rng, rng.choice(rooms), 1.3, 1.2)
        storage = area_against_wall(rng, rng.choice(rooms), sw, 1.6)
        if washer[0] < storage[2] and storage[0] < washer[2] and washer[1] < storage[3] and storage[1] < washer[3]:
            storage = area_against_wall(rng, rng.choice([r for r in rooms if not inside(washer[:2], r, 0)] or rooms),
                                        sw, 1.6)
        regions = [("washer", washer), ("storage", storage)]
        keep_off = [washer, storage]
    else:
        regions = [(f"room{k + 1}", r) for k, r in enumerate(rooms)]
        keep_off = []
    spots = []
    for p in spots_for(rng, rooms, doors, n * 4, [robot], in_door):
        # Boxes stand off the washer and storage (and off the robot's path
        # out of its start: 0.8 m from it, above), so the goal is not met.
        if not any(inside(p, a, 0.35) for a in keep_off):
            spots.append(p)
        if len(spots) == n:
            break
    names = names[:len(spots)]
    lines += [f"problem {kind}_rooms_{seed} for {'clean_house' if kind == 'house' else 'wash'}", "",
              f"object {', '.join(names)}: Object", "", "world {",
              f"  workspace rect(0, 0, {width:g}, {height:g})",
              f"  robot box(0.5, 0.5) at ({robot[0]:g}, {robot[1]:g})"]
    for name, r in regions:
        lines.append("  region {} = rect({:g}, {:g}, {:g}, {:g})".format(name, *r))
    for w in walls:
        lines.append("  obstacle rect({:.2f}, {:.2f}, {:.2f}, {:.2f})".format(*w))
    for name, (x, y) in zip(names, spots):
        lines.append(f"  body {name} box(0.4, 0.4) at ({x:g}, {y:g})")
    lines += ["}", "", "init Holding() = nothing"]
    if kind == "house":
        goal_rooms = [name for name, _ in regions]
        if rng.random() < 0.3:
            goal_rooms.remove(rng.choice(goal_rooms))
        lines.append("goal " + " and ".join(f"Mopped({r}) and Vacuumed({r})" for r in goal_rooms))
    else:
        lines.append("goal " + " and ".join(f"Clean({o}) and In({o}, storage)" for o in names))
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] not in ("house", "wash"):
        sys.exit(__doc__)
    sys.stdout.write(problem(sys.argv[1], int(sys.argv[2])))
