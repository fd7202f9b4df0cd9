#!/usr/bin/env python3
"""Writes random problems of the domains `hpn learn` is measured on
(docs/learning.md): blocks (examples/blocks/domain.hpn), gripper and
delivery (examples/learn/).

  python3 bench/learn_gen.py DOMAIN SEED [SIZE] > problem.hpn

SIZE scales the problem (blocks: blocks; gripper: balls; delivery:
places); without it the seed picks one in the domain's small range. The same
arguments always write the same problem.
"""
import random
import sys

DOMAINS = {
    "blocks": "examples/blocks/domain.hpn",
    "gripper": "examples/learn/gripper.hpn",
    "delivery": "examples/learn/delivery.hpn",
}


def towers(rng, names):
    """A random arrangement of `names` into towers: lists, bottom first."""
    order = names[:]
    rng.shuffle(order)
    out = []
    for n in order:
        if out and rng.random() < 0.6:
            rng.choice(out).append(n)
        else:
            out.append([n])
    return out


def tower_literals(ts):
    lits = []
    for t in ts:
        lits.append(f"OnTable({t[0]})")
        for below, above in zip(t, t[1:]):
            lits.append(f"On({above}, {below})")
        lits.append(f"Clear({t[-1]})")
    return lits


def blocks(rng, size):
    names = [f"b{i + 1}" for i in range(size)]
    start, goal = towers(rng, names), towers(rng, names)
    while sorted(map(tuple, goal)) == sorted(map(tuple, start)):
        goal = towers(rng, names)
    goal_lits = [g for g in tower_literals(goal) if not g.startswith("Clear")]
    return (f"problem blocks_{size} for blocks\n\nobject {', '.join(names)}: Block\n\n"
            "init Holding() = nothing\n"
            f"init {', '.join(tower_literals(start))}\n"
            f"goal {' and '.join(goal_lits)}\n")


def gripper(rng, size):
    rooms = [f"r{i + 1}" for i in range(rng.randint(2, 3))]
    balls = [f"ball{i + 1}" for i in range(size)]
    at = {b: rng.choice(rooms) for b in balls}
    to = {b: rng.choice([r for r in rooms if r != at[b]]) for b in balls}
    init = [f"AtRobby({rng.choice(rooms)})", "Free(left)", "Free(right)"]
    init += [f"At({b}, {at[b]})" for b in balls]
    return (f"problem gripper_{size} for gripper\n\nobject {', '.join(rooms)}: Room\n"
            f"object {', '.join(balls)}: Ball\nobject left, right: Gripper\n\n"
            f"init {', '.join(init)}\n"
            f"goal {' and '.join(f'At({b}, {to[b]})' for b in balls)}\n")


def delivery(rng, size):
    places = [f"p{i + 1}" for i in range(size)]
    roads = set()
    for i in range(1, size):  # a random tree, then a few more roads
        j = rng.randrange(i)
        roads |= {(places[i], places[j]), (places[j], places[i])}
    for _ in range(size // 2):
        a, b = rng.sample(places, 2)
        roads |= {(a, b), (b, a)}
    trucks = [f"t{i + 1}" for i in range(rng.randint(1, 2))]
    packages = [f"k{i + 1}" for i in range(rng.randint(1, 3))]
    at = {k: rng.choice(places) for k in packages}
    to = {k: rng.choice([p for p in places if p != at[k]]) for k in packages}
    init = [f"Road({a}, {b})" for a, b in sorted(roads)]
    init += [f"TruckAt({t}) = {rng.choice(places)}" for t in trucks]
    init += [f"At({k}, {at[k]})" for k in packages]
    return (f"problem delivery_{size} for delivery\n\nobject {', '.join(places)}: Place\n"
            f"object {', '.join(trucks)}: Truck\nobject {', '.join(packages)}: Package\n\n"
            f"init {', '.join(init)}\n"
            f"goal {' and '.join(f'At({k}, {to[k]})' for k in packages)}\n")


SIZES = {"blocks": (3, 5), "gripper": (2, 4), "delivery": (3, 6)}
MAKERS = {"blocks": blocks, "gripper": gripper, "delivery": delivery}


def fresh_size(domain, seed):
    """A size above the training range (SIZES): for problems larger than any walked."""
    lo, hi = SIZES[domain]
    return random.Random(f"fresh-{domain}-{seed}").randint(hi, hi + 2)


def problem(domain, seed, size=None):
    rng = random.Random(f"{domain}-{seed}")
    if size is None:
        size = rng.randint(*SIZES[domain])
    return f"# bench/learn_gen.py {domain} {seed} {size}\n" + MAKERS[domain](rng, size)


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4) or sys.argv[1] not in MAKERS:
        sys.exit(__doc__)
    sys.stdout.write(problem(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]) if len(sys.argv) == 4 else None))
