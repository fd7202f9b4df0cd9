#!/usr/bin/env python3
"""What a Python built-in costs hpn per call beyond the Python call itself
(issue 15 asks for at most 20 us): n calls through hpn's dispatch (the
argument conversion, the call, the answer's conversion; past the memo), minus
n direct calls of the same Python function from Python. Median of 7 rounds.

    PYTHONPATH=build/python python3 bench/python_bench.py [--calls 200000]
"""
import argparse
import statistics
import time

import hpn

DOMAIN = """domain bench
type Cell
builtin function weight(a: Cell, b: Cell): real
builtin suggester near(a: Cell): seq<Cell>
fluent Done(c: Cell): bool
"""
PROBLEM = """problem p for bench
object c1, c2, c3: Cell
goal Done(c1)
"""


def weight(a, b):
    return 1.5


def near(a):
    return ["c2", "c3"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--calls", type=int, default=200000)
    n = ap.parse_args().calls
    hpn.builtin("weight", "(a: Cell, b: Cell) -> real", fn=weight)
    hpn.builtin("near", "(a: Cell) -> seq<Cell>", kind="suggester", fn=near)
    for name, args, fn in (("weight", ["c1", "c2"], weight), ("near", ["c1"], near)):
        rounds = []
        for _ in range(7):
            through = hpn._hpn._time_calls(DOMAIN, PROBLEM, name, args, n)
            t0 = time.perf_counter()
            for _ in range(n):
                fn(*args)
            direct = time.perf_counter() - t0
            rounds.append((through, direct))
        over = statistics.median((t - d) / n * 1e6 for t, d in rounds)
        through_us = statistics.median(t / n * 1e6 for t, _ in rounds)
        print(f"{name}({', '.join(args)}): {through_us:.2f} us a call through hpn, {over:.2f} us over the Python call")


if __name__ == "__main__":
    main()
