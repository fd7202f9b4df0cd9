#!/usr/bin/env python3
"""Cluttered retrieval (bench/clutter_gen.py) solved with examples/swap's
domain, for each number of obstructions and seed (10 seeds with 10 and 25
obstructions, 3 with 5), with the default search (A* on goal count, then
weighted A* on h_add) and with weighted A* on h_add alone:

  python3 bench/clutter_bench.py BUILD_DIR [--timeout S]

Writes the section between the clutter markers of docs/results.md."""
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from results_md import table_section  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    hpn = os.path.join(sys.argv[1], "cli", "hpn")
    timeout = float(sys.argv[sys.argv.index("--timeout") + 1]) if "--timeout" in sys.argv else 20
    tmp = tempfile.mkdtemp()
    configs = [("default", []), ("wastar, hadd", ["--search", "wastar", "--heuristic", "hadd"])]
    rows = []
    for n in (5, 10, 25):
        for seed in range(1, 4 if n == 5 else 11):
            path = os.path.join(tmp, f"c{n}_{seed}.hpn")
            with open(path, "w") as f:
                subprocess.run([sys.executable, os.path.join(ROOT, "bench", "clutter_gen.py"), str(n), str(seed)],
                               stdout=f, check=True)
            for name, extra in configs:
                t0 = time.monotonic()
                p = subprocess.run([hpn, "solve", os.path.join(ROOT, "examples", "swap", "domain.hpn"), path,
                                    "--timeout", str(timeout), "--peak-memory"] + extra,
                                   capture_output=True, text=True)
                wall = time.monotonic() - t0
                last = p.stdout.strip().splitlines()[-1]
                f = dict(kv.split("=") for kv in last.split(": ", 1)[1].split())
                rows.append(f"| {n} | {seed} | {name} | {last.split(':')[0]} | {wall:.2f} | {f['expansions']} | "
                            f"{f['steps']} | {f['peak_memory_mb']} |")
    table_section("clutter", "## Cluttered retrieval",
                  f"Measured by `python3 bench/clutter_bench.py build` (`--timeout {timeout:g}`): problems of "
                  "`bench/clutter_gen.py N SEED` (after PRBench's ClutteredRetrieval2D) with "
                  "`examples/swap/domain.hpn`. Seconds are whole-process wall time; memory the peak resident "
                  "set. *default* is A* on goal count, then weighted A* on h_add for a PLAN call not solved in "
                  "200 expansions.",
                  ["obstructions", "seed", "search", "status", "seconds", "expansions", "steps", "peak MB"], rows,
                  after="ipc_search")


if __name__ == "__main__":
    main()
