#!/usr/bin/python3
"""Plan quality on random floor plans (issue 34, item 4): house and washing
problems of bench/rooms_gen.py, each solved with its goal as written and in
K random orders of its conjuncts, against bench/lower_bound.py's certified
bound on the shortest plan:

  /usr/bin/python3 bench/rooms_bench.py BUILD_DIR [--seeds N] [--orders K] [--quick]

Per problem: executed steps per order (or the outcome), the bound, and the
redundancy of the worst order (steps minus bound; 0 means every order
executed a shortest plan). Every run is replayed by tests/geo_check.
Writes the rooms section of docs/results.md (--quick: 3 seeds, prints only).
Needs Debian's python3-shapely."""
import os
import random
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tests", "geo_check"))
import lower_bound  # noqa: E402
import rooms_gen  # noqa: E402
from geo_problems import ROOT, solve  # noqa: E402
from goal_order import arg, reordered  # noqa: E402
from results_md import table_section  # noqa: E402
from runs import Tally  # noqa: E402

DOMAIN = {"house": "clean_house", "wash": "wash"}


def main():
    hpn = os.path.join(sys.argv[1], "cli", "hpn")
    quick = "--quick" in sys.argv
    seeds = int(arg("--seeds", "3" if quick else "10"))
    orders = int(arg("--orders", "2"))
    tmp = tempfile.mkdtemp()
    rows, tally = [], Tally()
    met = solved = runs = 0
    for kind in ("house", "wash"):
        domain = os.path.join(ROOT, "examples", DOMAIN[kind], "domain.hpn")
        for seed in range(1, seeds + 1):
            text = rooms_gen.problem(kind, seed)
            bound = lower_bound.bound(text)[0]
            rng = random.Random(seed)
            texts = [text] + [reordered(text, rng) for _ in range(orders)]
            steps, secs = [], []
            for k, t in enumerate(texts):
                path = os.path.join(tmp, f"{kind}{seed}_{k}.hpn")
                with open(path, "w") as f:
                    f.write(t)
                doc = solve(hpn, domain, path, [])
                tally.check(f"{kind} {seed} order {k}", path, doc)
                runs += 1
                ok = doc["status"] == "solved"
                solved += ok
                steps.append(doc["stats"]["steps"] if ok else doc["status"])
                secs.append(doc["stats"].get("seconds", 0))
            numbers = [s for s in steps if isinstance(s, int)]
            worst = max(numbers) - bound if len(numbers) == len(steps) else None
            met += worst == 0
            header = text.splitlines()[0]
            shape = header[header.index("): ") + 3:].rstrip(".")
            rows.append(f"| {kind} {seed} | {shape} | " + " | ".join(str(s) for s in steps) +
                        f" | {bound} | {'-' if worst is None else worst} | {max(secs):.2f} |")
            print(rows[-1], file=sys.stderr, flush=True)
    total = len(rows)
    command = "/usr/bin/python3 bench/rooms_bench.py build" + (f" --seeds {seeds}" if seeds != 10 else "") + \
        (f" --orders {orders}" if orders != 2 else "")
    intro = (f"Measured by `{command}`: `bench/rooms_gen.py house|wash SEED` (random guillotine floor plans of "
             "2 to 5 rooms, 2 to 6 boxes, some in doorways), each with its goal as written and in "
             f"{orders} random orders of its conjuncts. *Bound*: `bench/lower_bound.py`'s certified lower bound on "
             "any plan's steps; *redundant*: the most steps over it in any order (0: every order executed a "
             "shortest plan). *Seconds*: the slowest order. "
             f"Solved {solved} of {runs} runs; {met} of {total} problems meet the bound in every order. "
             f"{tally.summary()}.")
    if quick:
        print(intro)
        for r in rows:
            print(r)
        return
    table_section("rooms", "## Random floor plans: shortest plans in any goal order", intro,
                  ["problem", "plan", "as written"] + [f"order {k + 1}" for k in range(orders)] +
                  ["bound", "redundant", "seconds"], rows, after="goal_order")


if __name__ == "__main__":
    main()
