#!/usr/bin/env python3
"""Cluttered-retrieval problems after PRBench's ClutteredRetrieval2D
(Srivastava et al., ICRA 2014), for examples/swap/domain.hpn (the
manipulation prelude alone):

  python3 bench/clutter_gen.py N SEED > problem.hpn

A 2.5 m square room, a 0.2 m square robot at a corner, a 0.14 m target block
near the middle, N obstruction blocks with sides of 0.05-0.2 m sampled around
the target (Gaussian, sigma 0.25 m), turned at random, none overlapping each
other or the target; the goal: the target inside a 0.3 m goal area in the
free corner opposite the robot."""
import math
import random
import sys


def corners(x, y, w, h, th):
    c, s = math.cos(th), math.sin(th)
    return [(x + c * dx - s * dy, y + s * dx + c * dy) for dx, dy in
            ((-w / 2, -h / 2), (w / 2, -h / 2), (w / 2, h / 2), (-w / 2, h / 2))]


def separated(a, b):
    """Separating-axis test of two convex polygons (with 1 cm of margin)."""
    for poly in (a, b):
        for i in range(len(poly)):
            x1, y1 = poly[i]
            x2, y2 = poly[(i + 1) % len(poly)]
            nx, ny = y2 - y1, x1 - x2
            n = math.hypot(nx, ny)
            nx, ny = nx / n, ny / n
            pa = [nx * px + ny * py for px, py in a]
            pb = [nx * px + ny * py for px, py in b]
            if max(pa) + 0.01 < min(pb) or max(pb) + 0.01 < min(pa):
                return True
    return False


def sample(rng, n, placed, centre, spread, width, height, tries):
    """n obstruction blocks (x, y, w, h, theta): centres Gaussian about
    `centre`, sides of 0.05-0.2 m, turned at random, inside the width x
    height room and 1 cm clear of every polygon of `placed` (which each new
    block joins); exits when fewer fit in `tries` draws."""
    bodies = []
    while len(bodies) < n and tries > 0:
        tries -= 1
        x, y = rng.gauss(centre[0], spread), rng.gauss(centre[1], spread)
        w, h = rng.uniform(0.05, 0.2), rng.uniform(0.05, 0.2)
        th = rng.uniform(0, math.pi)
        c = corners(x, y, w, h, th)
        if any(not (0.02 < px < width - 0.02 and 0.02 < py < height - 0.02) for px, py in c):
            continue
        if all(separated(c, p) for p in placed):
            placed.append(c)
            bodies.append((x, y, w, h, th))
    if len(bodies) < n:
        sys.exit(f"only {len(bodies)} obstructions fit")
    return bodies


def print_bodies(names, bodies):
    for m, (x, y, w, h, th) in zip(names, bodies):
        print(f"  body {m} box({w:.3f}, {h:.3f}) at ({x:.3f}, {y:.3f}, {th:.3f})")


def main():
    n, seed = int(sys.argv[1]), int(sys.argv[2])
    rng = random.Random(seed)
    size = 2.5
    tx, ty = 1.25, 1.25
    placed = [corners(tx, ty, 0.14, 0.14, 0.0)]
    # Keep the robot's start corner and the goal corner free.
    placed.append(corners(0.25, 0.25, 0.5, 0.5, 0.0))
    placed.append(corners(size - 0.3, size - 0.3, 0.6, 0.6, 0.0))
    bodies = sample(rng, n, placed, (tx, ty), 0.25, size, size, 100000)
    names = [f"o{i}" for i in range(n)]
    print(f"# Cluttered retrieval: N={n}, seed {seed} (bench/clutter_gen.py)")
    print(f"problem clutter_{n}_{seed} for swap\n")
    print("object target" + "".join(", " + m for m in names) + ": Object\n")
    print("world {")
    print(f"  workspace rect(0, 0, {size}, {size})")
    print("  robot box(0.2, 0.2) at (0.25, 0.25)")
    g = size - 0.1
    print(f"  region goal_area = rect({g - 0.3:.2f}, {g - 0.3:.2f}, {g:.2f}, {g:.2f})")
    print(f"  body target box(0.14, 0.14) at ({tx}, {ty})")
    print_bodies(names, bodies)
    print("}\n")
    print("init Holding() = nothing")
    print("goal In(target, goal_area)")


if __name__ == "__main__":
    main()
