#!/usr/bin/env python3
"""What a Python built-in costs hpn per call beyond the Python call itself
(issue 15 asks for at most 20 us): n calls through hpn's dispatch (the
argument conversion, the call, the answer's conversion; past the memo), minus
n direct calls of the same Python function from Python. Median of 7 rounds.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py [--calls 200000]

(the interpreter the module was built for: build/python/hpn/_build.py names
it) writes the `python` section of docs/results.md, with the command as run:
the PYTHONPATH is where `hpn` was imported from.
"""
import argparse
import os
import statistics
import sys
import time

import hpn

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from results_md import table_section  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ROUNDS = 7
LIMIT_US = 20  # issue 15: hpn's overhead per call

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
    rows, within = [], 0
    for name, args, fn, kind in (("weight", ["c1", "c2"], weight, "function, (Cell, Cell) -> real"),
                                 ("near", ["c1"], near, "suggester, (Cell) -> seq<Cell> of 2")):
        rounds = []
        for _ in range(ROUNDS):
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
        within += over <= LIMIT_US
    where = os.path.dirname(os.path.dirname(os.path.abspath(hpn.__file__)))
    rel = os.path.relpath(where, ROOT)
    python = "/usr/bin/python3" if os.path.realpath(sys.executable) == os.path.realpath("/usr/bin/python3") \
        else sys.executable
    table_section(
        "python", "## Python built-ins: the cost of a call",
        f"Measured by `PYTHONPATH={where if rel.startswith('..') else rel} {python} bench/python_bench.py "
        f"--calls {n}`: {n:,} calls of a registered "
        "Python built-in through hpn's dispatch (hpn's values to Python, the call, the answer back to an hpn "
        f"value; the memo bypassed), against the same number of direct calls of the function from Python; "
        f"median of {ROUNDS} rounds, microseconds a call. Issue 15 asks for at most {LIMIT_US:g} us over the "
        f"call: the overhead is within it for {within} of {len(rows)} built-ins.",
        ["built-in", "kind", "direct call, us", "through hpn, us", "hpn's overhead, us"], rows, after="lsp")


if __name__ == "__main__":
    main()
