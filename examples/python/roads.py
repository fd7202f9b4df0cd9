"""The road network of examples/plugin/roads_plugin.cc written in Python: a
test, a function, a suggester and a primitive registered with hpn.builtin and
used by examples/plugin/roads.hpn, which declares them. The same closed
bridge refuses the first drive over it, and HPN replans; the plan is the
C++ plugin's.

    PYTHONPATH=build/python python3 examples/python/roads.py
"""
import math
import os
import sys

import hpn

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from show import show  # noqa: E402

TOWNS = {"ashby": (0, 0), "bexley": (30, 5), "corfe": (60, 0), "dunmore": (30, -25), "eldon": (90, 10),
         "fairlie": (60, -30)}
ROADS = {frozenset(r) for r in [("ashby", "bexley"), ("bexley", "corfe"), ("corfe", "eldon"), ("ashby", "dunmore"),
                                ("dunmore", "fairlie"), ("fairlie", "eldon"), ("dunmore", "corfe"),
                                ("bexley", "dunmore")]}
BRIDGE = frozenset(("bexley", "corfe"))


class Roads:
    def __init__(self):
        self.bridge_known_closed = False

    def open(self, a, b):
        road = frozenset((a, b))
        return road in ROADS and not (road == BRIDGE and self.bridge_known_closed)

    def register(self):
        hpn.builtin("road", "(a: Town, b: Town) -> bool", kind="test", fn=self.open)
        hpn.builtin("road_km", "(a: Town, b: Town) -> real", kind="function",
                    fn=lambda a, b: round(math.dist(TOWNS[a], TOWNS[b]), 1))

        @hpn.builtin("neighbours", "(b: Town) -> seq<Town>", kind="suggester")
        def neighbours(b):
            near = [a for a in TOWNS if a != b and self.open(a, b)]
            return sorted(near, key=lambda a: math.dist(TOWNS[a], TOWNS[b]))

        @hpn.builtin("drive", "(from: Town, to: Town)", kind="primitive")
        def drive(a, b):
            if frozenset((a, b)) == BRIDGE:
                self.bridge_known_closed = True
                return "the bridge between bexley and corfe is closed"
            if not self.open(a, b):
                return "there is no road between these towns"
            return None


def main():
    Roads().register()
    plugin = os.path.join(HERE, "..", "plugin")
    doc = hpn.solve(os.path.join(plugin, "roads.hpn"), os.path.join(plugin, "trip.hpn"))
    sys.stdout.write(show(doc))
    return 0 if doc["status"] == "solved" else 1


if __name__ == "__main__":
    sys.exit(main())
