#!/usr/bin/env python3
"""Writes a variant of the paper's wash domain with other geometry, for
examples/wash/domain.hpn:

  python3 bench/variants_gen.py SEED > problem.hpn

A room 10 m wide; a wall with a doorway (0.9 to 1.3 m) cuts off its east
side, where the washer and the storage lie (their sizes and places drawn);
one to three dirty objects stand in the west side, one perhaps in the way of
another; with some seeds a crate stands in the doorway. Goal: every object
clean and in storage. Deterministic for a seed."""
import random
import sys


def problem(seed):
    rng = random.Random(seed)
    n = rng.randint(1, 3)
    wall_x = rng.uniform(6.0, 6.6)
    door_lo = rng.uniform(1.8, 3.0)
    door_hi = door_lo + rng.uniform(0.9, 1.3)
    washer_w = rng.uniform(1.0, 1.6)
    washer = (wall_x + 1.0, 0.3, min(wall_x + 1.0 + washer_w, 9.8), 0.3 + rng.uniform(1.0, 1.5))
    storage_h = rng.uniform(1.2, 1.8)
    storage = (wall_x + 1.2, 5.8 - storage_h, 9.8, 5.8)
    names = [f"o{i + 1}" for i in range(n)]
    spots = []
    while len(spots) < n:
        p = (round(rng.uniform(2.0, wall_x - 0.8), 2), round(rng.uniform(0.8, 5.2), 2))
        if all(abs(p[0] - q[0]) > 0.7 or abs(p[1] - q[1]) > 0.7 for q in spots) and abs(p[1] - 3) + abs(p[0] - 1) > 1.2:
            spots.append(p)
    crate = rng.random() < 0.5
    lines = [f"# A wash variant (bench/variants_gen.py {seed}): {n} object(s), "
             f"doorway {door_hi - door_lo:.2f} m{', a crate in it' if crate else ''}.",
             f"problem wash_variant_{seed} for wash", "",
             f"object {', '.join(names)}{', crate' if crate else ''}: Object", "", "world {",
             "  workspace rect(0, 0, 10, 6)",
             "  robot box(0.5, 0.5) at (1, 3)",
             "  region washer = rect({:.2f}, {:.2f}, {:.2f}, {:.2f})".format(*washer),
             "  region storage = rect({:.2f}, {:.2f}, {:.2f}, {:.2f})".format(*storage),
             f"  obstacle rect({wall_x:.2f}, 0, {wall_x + 0.2:.2f}, {door_lo:.2f})",
             f"  obstacle rect({wall_x:.2f}, {door_hi:.2f}, {wall_x + 0.2:.2f}, 6)"]
    for name, (x, y) in zip(names, spots):
        lines.append(f"  body {name} box(0.4, 0.4) at ({x:g}, {y:g})")
    if crate:
        lines.append(f"  body crate box(0.5, 0.5) at ({wall_x + 0.1:.2f}, {(door_lo + door_hi) / 2:.2f})")
    lines += ["}", "", "init Holding() = nothing",
              "goal " + " and ".join(f"Clean({o}) and In({o}, storage)" for o in names)]
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.stdout.write(problem(int(sys.argv[1])))
