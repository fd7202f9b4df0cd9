"""examples/python/search.hpn solved in the partially observed Python world
of search_world.py: hpn plans with the manipulation prelude (its Look
operator included), the Python world draws where the cup truly is (seeded
by --seed), answers from its belief, and reports what each look saw.

    PYTHONPATH=build/python python3 examples/python/search.py [--seed 3]
"""
import argparse
import os
import sys

import hpn

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from search_world import SearchWorld  # noqa: E402
from show import show  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    world = SearchWorld(seed=a.seed)
    doc = hpn.solve(os.path.join(HERE, "domain.hpn"), os.path.join(HERE, "search.hpn"), world=world)
    sys.stdout.write(show(doc))
    x, y, _ = world.drawn["cup"]
    sys.stdout.write(f"the cup was truly at ({x:.2f}, {y:.2f}); believed with {doc.get('believed', 1):.3f}\n")
    for s in doc["plan"]:
        for d in s.get("detections", []):
            sys.stdout.write(f"step {s['step']} saw {d['body']} at ({d['at'][0]:.2f}, {d['at'][1]:.2f})\n")
    return 0 if doc["status"] == "solved" else 1


if __name__ == "__main__":
    sys.exit(main())
