#!/usr/bin/env python3
"""What a Python built-in costs hpn per call beyond the Python call itself
(issue 15 asks for at most 20 us): n calls through hpn's dispatch (the
argument conversion, the call, the answer's conversion; past the memo), minus
n direct calls of the same Python function from Python. Median of 7 rounds.

    PYTHONPATH=build/python python3 bench/python_bench.py [--calls 200000]

writes the `python` section of docs/results.md.
"""
import argparse
import os
import statistics
import sys
import time

import hpn

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from results_md import table_section  # noqa: E402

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
    rows = []
    for name, args, fn, kind in (("weight", ["c1", "c2"], weight, "function, (Cell, Cell) -> real"),
                                 ("near", ["c1"], near, "suggester, (Cell) -> seq<Cell> of 2")):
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
        direct_us = statistics.median(d / n * 1e6 for _, d in rounds)
        rows.append(f"| `{name}({', '.join(args)})` | {kind} | {direct_us:.2f} | {through_us:.2f} | {over:.2f} |")
    table_section(
        "python", "## Python built-ins: the cost of a call",
        f"`PYTHONPATH=build/python python3 bench/python_bench.py --calls {n}`: {n:,} calls of a registered "
        "Python built-in through hpn's dispatch (hpn's values to Python, the call, the answer back to an hpn "
        "value; the memo bypassed), against the same number of direct calls of the function from Python; "
        "median of 7 rounds, microseconds a call. Issue 15 asks for at most 20 us over the call.",
        ["built-in", "kind", "direct call, us", "through hpn, us", "hpn's overhead, us"], rows, after="lsp")


if __name__ == "__main__":
    main()
