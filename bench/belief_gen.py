#!/usr/bin/env python3
"""Random uncertain problems (BELIEF.md) for bench/belief_bench.py:

  python3 bench/belief_gen.py K            # problem K on stdout
  python3 bench/belief_gen.py K --oracle X # the same with the true poses X (JSON {name: [x, y, theta]})

Problem K (a seed) has a workspace of 6-10 by 5-7 m, the robot at home near
the west wall, a table by home (the goal region), in half of them a wall
across the middle with one doorway, and 1-4 boxes east of home: each known
(30%), Gaussian with sigma 1-8 cm (35%), or at one of 2-4 places with random
weights (35%). The sensor's range, noise and miss, the grasp tolerance and
the confidence vary too. One or two bodies must end on the table; with the
wash domain (half of them) the first must also be clean. The oracle problem
is the same with every uncertain body at its true pose, known."""
import json
import random
import sys


def _fmt(v):
    return f"{v:.3f}".rstrip("0").rstrip(".")


def generate(k):
    """(domain name, problem text, the uncertain bodies' names)."""
    rnd = random.Random(1000 + k)
    w, h = rnd.choice([6, 7, 8, 9, 10]), rnd.choice([5, 6, 7])
    wash = rnd.random() < 0.5
    lines = [f"  workspace rect(0, 0, {w}, {h})", f"  robot box(0.45, 0.45) at (1, {_fmt(h / 2)})"]
    lines.append(f"  region table = rect(0.2, {_fmt(h / 2 - 1.6)}, 1.4, {_fmt(h / 2 - 0.5)})")
    if wash:
        lines.append(f"  region washer = rect(0.2, {_fmt(h / 2 + 0.6)}, 1.4, {_fmt(h / 2 + 1.6)})")
    blocked = []  # boxes (x0, y0, x1, y1) nothing may be placed in
    blocked.append((0, 0, 2.2, h))  # home, the table and the washer
    if rnd.random() < 0.5:
        x = round(rnd.uniform(w * 0.45, w * 0.6), 2)
        gy = round(rnd.uniform(1.0, h - 2.0), 2)
        lines.append(f"  obstacle rect({_fmt(x)}, 0, {_fmt(x + 0.15)}, {_fmt(gy)})")
        lines.append(f"  obstacle rect({_fmt(x)}, {_fmt(gy + 1.1)}, {_fmt(x + 0.15)}, {h})")
        blocked.append((x - 0.35, 0, x + 0.5, gy - 0.05))
        blocked.append((x - 0.35, gy + 1.15, x + 0.5, h))

    def free_spot(size, margin=0.25):
        for _ in range(500):
            x, y = rnd.uniform(2.4, w - 0.5), rnd.uniform(0.5, h - 0.5)
            r = size / 2 + margin
            if all(x + r < a or x - r > c or y + r < b or y - r > d for a, b, c, d in blocked):
                blocked.append((x - size / 2 - 0.05, y - size / 2 - 0.05, x + size / 2 + 0.05, y + size / 2 + 0.05))
                return round(x, 2), round(y, 2)
        return None

    names = [n for n in ("a", "b", "c", "d")[:rnd.randint(1, 4)]]
    uncertain = []
    bodies = []
    for n in names:
        size = round(rnd.uniform(0.15, 0.35), 2)
        kind = rnd.random()
        if kind < 0.3:
            p = free_spot(size)
            if p is None:
                continue
            bodies.append(f"  body {n} box({_fmt(size)}, {_fmt(size)}) at ({_fmt(p[0])}, {_fmt(p[1])})")
        elif kind < 0.65:
            sigma = round(rnd.uniform(0.01, 0.08), 3)
            p = free_spot(size, margin=0.25 + 3 * sigma)
            if p is None:
                continue
            bodies.append(f"  body {n} box({_fmt(size)}, {_fmt(size)}) at ({_fmt(p[0])}, {_fmt(p[1])}) sigma {_fmt(sigma)}")
            uncertain.append(n)
        else:
            places = [q for q in (free_spot(size) for _ in range(rnd.randint(2, 4))) if q is not None]
            if len(places) < 2:
                continue
            ws = [rnd.uniform(0.1, 1) for _ in places]
            total = sum(ws)
            probs = [round(x / total, 3) for x in ws]
            probs[-1] = round(1 - sum(probs[:-1]), 3)
            prior = ", ".join(f"({_fmt(x)}, {_fmt(y)}): {_fmt(p)}" for (x, y), p in zip(places, probs))
            bodies.append(f"  body {n} box({_fmt(size)}, {_fmt(size)}) at {{{prior}}}")
            uncertain.append(n)
    if not bodies:
        return generate(k + 100000)
    present = [b.split()[1] for b in bodies]
    lines += bodies
    lines.append(f"  sensor range {_fmt(rnd.uniform(1.5, 3))} noise {_fmt(rnd.uniform(0.005, 0.02))} "
                 f"miss {_fmt(rnd.choice([0, 0.05, 0.1, 0.2]))}")
    lines.append(f"  grasp tolerance {_fmt(rnd.choice([0.02, 0.03, 0.04]))}")
    lines.append(f"  confidence {rnd.choice([0.9, 0.95])}")
    goal_bodies = present[:rnd.randint(1, min(2, len(present)))]
    goal = [f"In({n}, table)" for n in goal_bodies]
    if wash:
        goal.append(f"Clean({goal_bodies[0]})")
    domain = "wash" if wash else "manipulation_only"
    text = (f"# bench/belief_gen.py {k}\nproblem belief_{k} for {domain}\n\nobject {', '.join(present)}: Object\n\n"
            "world {\n" + "\n".join(lines) + "\n}\n\ninit Holding() = nothing\ngoal " + " and ".join(goal) + "\n")
    return domain, text, [n for n in uncertain if n in present]


def oracle(text, truth):
    """The problem with each body of `truth` at its true pose, known."""
    out = []
    for line in text.split("\n"):
        words = line.split()
        if len(words) > 2 and words[0] == "body" and words[1] in truth:
            x, y, theta = truth[words[1]]
            head = line[:line.index(" at ") + 4]
            line = f"{head}({x:.6f}, {y:.6f}, {theta:.6f})"
        out.append(line)
    return "\n".join(out)


if __name__ == "__main__":
    k = int(sys.argv[1])
    _, text, _ = generate(k)
    if "--oracle" in sys.argv:
        text = oracle(text, json.loads(sys.argv[sys.argv.index("--oracle") + 1]))
    sys.stdout.write(text)
