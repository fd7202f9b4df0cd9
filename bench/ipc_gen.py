#!/usr/bin/env python3
"""Fresh instances of four IPC domains, in the shapes of ../shared/pddl's
(the same domain files, objects named alike, sizes chosen freely):

  python3 bench/ipc_gen.py blocks N SEED      # N blocks, random towers to random towers
  python3 bench/ipc_gen.py gripper N SEED     # N balls from rooma to roomb
  python3 bench/ipc_gen.py miconic N SEED     # N passengers, 2N floors
  python3 bench/ipc_gen.py logistics N SEED   # N cities (one truck each), N*3 packages, N//4+1 planes

Problems are written to stdout."""
import random
import sys


def towers(rng, names, stack=0.6):
    """A random partition of the names into towers: (above, below) pairs, bottoms, tops."""
    order = names[:]
    rng.shuffle(order)
    on, table = [], []
    stacks = []
    for b in order:
        if stacks and rng.random() < stack:
            s = rng.choice(stacks)
            on.append((b, s[-1]))
            s.append(b)
        else:
            stacks.append([b])
            table.append(b)
    clear = [s[-1] for s in stacks]
    return on, table, clear


def blocks(n, rng):
    names = [chr(ord("A") + i) if n <= 26 else f"B{i}" for i in range(n)]
    on, table, clear = towers(rng, names)
    init = [f"(CLEAR {b})" for b in clear] + [f"(ONTABLE {b})" for b in table] + \
        [f"(ON {a} {b})" for a, b in on] + ["(HANDEMPTY)"]
    goal_on, _, _ = towers(rng, names, 0.85)  # few tall towers, as the IPC's goals
    if not goal_on:
        goal_on = [(names[0], names[1])]
    return (f"(define (problem BLOCKS-{n}-fresh)\n(:domain BLOCKS)\n(:objects {' '.join(names)} )\n"
            f"(:INIT {' '.join(init)})\n(:goal (AND {' '.join(f'(ON {a} {b})' for a, b in goal_on)}))\n)\n")


def gripper(n, rng):
    balls = [f"ball{i}" for i in range(n, 0, -1)]
    start = "rooma"
    init = ["(room rooma)", "(room roomb)"] + [f"(ball {b})" for b in balls] + [
        f"(at-robby {rng.choice(['rooma', 'roomb'])})", "(free left)", "(free right)"] + \
        [f"(at {b} {start})" for b in balls] + ["(gripper left)", "(gripper right)"]
    goal = " ".join(f"(at {b} roomb)" for b in balls)
    return (f"(define (problem strips-gripper-fresh-{n})\n(:domain gripper-strips)\n"
            f"(:objects rooma roomb {' '.join(balls)} left right)\n(:init {' '.join(init)})\n"
            f"(:goal (and {goal})))\n")


def miconic(n, rng):
    floors = [f"f{i}" for i in range(2 * n)]
    people = [f"p{i}" for i in range(n)]
    init = [f"(passenger {p})" for p in people] + [f"(floor {f})" for f in floors]
    init += [f"(above {floors[i]} {floors[j]})" for i in range(len(floors)) for j in range(i + 1, len(floors))]
    for p in people:
        a, b = rng.sample(floors, 2)
        init += [f"(origin {p} {a})", f"(destin {p} {b})"]
    init.append(f"(lift-at {rng.choice(floors)})")
    goal = " ".join(f"(served {p})" for p in people)
    return (f"(define (problem miconic-fresh-{n})\n(:domain miconic)\n(:objects {' '.join(people + floors)} )\n"
            f"(:init {' '.join(init)})\n(:goal (and {goal}))\n)\n")


def logistics(n, rng):
    cities = [f"cit{i}" for i in range(1, n + 1)]
    objs, init = [], []
    locs = []
    for i, c in enumerate(cities, 1):
        pos, apt, tru = f"pos{i}", f"apt{i}", f"tru{i}"
        objs += [pos, apt, tru, c]
        locs += [pos, apt]
        init += [f"(city {c})", f"(location {pos})", f"(location {apt})", f"(airport {apt})",
                 f"(in-city {pos} {c})", f"(in-city {apt} {c})", f"(truck {tru})", f"(at {tru} {pos})"]
    planes = [f"apn{k}" for k in range(1, n // 4 + 2)]
    for a in planes:
        objs.append(a)
        init += [f"(airplane {a})", f"(at {a} apt{rng.randint(1, n)})"]
    packages = [f"obj{k}" for k in range(1, 3 * n + 1)]
    goal = []
    for p in packages:
        objs.append(p)
        init += [f"(package {p})", f"(at {p} {rng.choice(locs)})"]
        if rng.random() < 0.75:
            goal.append(f"(at {p} {rng.choice(locs)})")
    return (f"(define (problem logistics-fresh-{n})\n(:domain logistics)\n(:objects {' '.join(objs)} )\n"
            f"(:init {' '.join(init)})\n(:goal (and {' '.join(goal)}))\n)\n")


def main():
    kind, n, seed = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    rng = random.Random(seed * 1000 + n)
    sys.stdout.write({"blocks": blocks, "gripper": gripper, "miconic": miconic, "logistics": logistics}[kind](n, rng))


if __name__ == "__main__":
    main()
