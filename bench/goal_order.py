#!/usr/bin/python3
"""Does the plan depend on the order a goal lists its conjuncts (issue 34)?
Each problem is solved with its goal as written and with K random orders of
the same conjuncts (seeded), and the executed steps compared:

  /usr/bin/python3 bench/goal_order.py BUILD_DIR [--orders K] [--variants N] [--wash-all N]

The problems: the paper's examples, variants 1..N of bench/variants_gen.py
(wash) and bench/house_gen.py (clean_house), and wash_all with --wash-all N
objects (bench/wash_all_gen.py, 32 by default; 0: none). A goal is a
problem's `goal A and B and ...` line (one line). Every run is replayed by
tests/geo_check. Writes the goal_order section of docs/results.md."""
import os
import random
import re
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tests", "geo_check"))
import wash_all_gen  # noqa: E402
from geo_problems import ROOT, problems, solve  # noqa: E402
from results_md import table_section  # noqa: E402
from runs import Tally  # noqa: E402


def arg(name, default):
    return sys.argv[sys.argv.index(name) + 1] if name in sys.argv else default


def reordered(text, rng):
    """The problem's text with its goal's conjuncts in a random order (None: no such goal)."""
    m = re.search(r"^goal (.*)$", text, re.M)
    if not m or " and " not in m.group(1):
        return None
    parts = m.group(1).split(" and ")
    rng.shuffle(parts)
    return text[:m.start(1)] + " and ".join(parts) + text[m.end(1):]


def main():
    hpn = os.path.join(sys.argv[1], "cli", "hpn")
    orders = int(arg("--orders", "3"))
    nvar = int(arg("--variants", "6"))
    nwash = int(arg("--wash-all", "32"))
    tmp = tempfile.mkdtemp()
    probs = problems(True, nvar)
    if nwash:
        path = os.path.join(tmp, f"wash_all_{nwash}.hpn")
        with open(path, "w") as f:
            f.write(wash_all_gen.problem(nwash))
        probs.append((f"wash_all {nwash}", os.path.join(ROOT, "examples", "wash_all", "domain.hpn"), path))
    rows, tally, same, differ = [], Tally(), 0, 0
    for name, domain, problem in probs:
        text = open(problem).read()
        rng = random.Random(1)
        variants = [("as written", problem)]
        for k in range(orders):
            t = reordered(text, rng)
            if t is None:
                break
            path = os.path.join(tmp, f"{len(rows)}_{k}.hpn")
            with open(path, "w") as f:
                f.write(t)
            variants.append((f"order {k + 1}", path))
        if len(variants) == 1:
            continue
        steps = []
        for label, path in variants:
            doc = solve(hpn, domain, path, [])
            tally.check(f"{name} {label}", path, doc)
            steps.append(doc["stats"].get("steps") if doc["status"] == "solved" else doc["status"])
        numbers = [s for s in steps if isinstance(s, int)]
        agree = len(numbers) == len(steps) and len(set(numbers)) == 1
        same += agree
        differ += not agree
        rows.append(f"| {name} | " + " | ".join(str(s) for s in steps) +
                    f" | {'same' if agree else 'differs'} |")
        print(rows[-1], file=sys.stderr, flush=True)
    command = "/usr/bin/python3 bench/goal_order.py build" + (f" --orders {orders}" if orders != 3 else "") + \
        (f" --variants {nvar}" if nvar != 6 else "") + (f" --wash-all {nwash}" if nwash != 32 else "")
    table_section("goal_order", "## The order of a goal's conjuncts",
                  f"Measured by `{command}`: each problem with its goal as written and in {orders} random orders "
                  "of the same conjuncts (seed 1), executed steps (or the outcome) per order. "
                  f"{same} of {same + differ} problems execute the same steps in every order. {tally.summary()}.",
                  ["problem", "as written"] + [f"order {k + 1}" for k in range(orders)] + ["verdict"], rows,
                  after="redundancy")


if __name__ == "__main__":
    main()
