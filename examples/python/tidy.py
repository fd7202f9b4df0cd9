"""examples/python/tidy.hpn solved in the Shapely world of shapely_world.py:
hpn plans with the manipulation prelude, the Python world answers its
built-ins and executes the steps. With --fault-rate the world's gripper
slips (seeded by --seed) and HPN replans.

    PYTHONPATH=build/python python3 examples/python/tidy.py [--fault-rate 0.3 --seed 2]
"""
import argparse
import os
import sys

import hpn

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from shapely_world import ShapelyWorld  # noqa: E402
from show import show  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fault-rate", type=float, default=0.0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--problem", default=os.path.join(HERE, "tidy.hpn"))
    a = ap.parse_args()
    world = ShapelyWorld(fault_rate=a.fault_rate, seed=a.seed)
    doc = hpn.solve(os.path.join(HERE, "domain.hpn"), a.problem, world=world)
    sys.stdout.write(show(doc))
    for body, pose in sorted(world.poses.items()):
        sys.stdout.write(f"{body} at ({pose[0]:.2f}, {pose[1]:.2f})\n")
    return 0 if doc["status"] == "solved" else 1


if __name__ == "__main__":
    sys.exit(main())
