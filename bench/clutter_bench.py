#!/usr/bin/env python3
"""Cluttered retrieval (bench/clutter_gen.py) solved with examples/swap's
domain, for each number of obstructions and seed (10 seeds with 10 and 25
obstructions, 3 with 5), with the default search (A* on goal count, then
weighted A* on h_add) and with weighted A* on h_add alone:

  python3 bench/clutter_bench.py BUILD_DIR [--timeout S] [--sizes 5,10,25] [--seeds K]

(--sizes and --seeds, for a short trial: those sizes, seeds 1..K.) Every
run is replayed by the independent geometric checker (tests/geo_check),
its rejections counted. The section says, per number of obstructions and
search, how many runs solved and the slowest solved run's seconds. Writes
the section between the clutter markers of docs/results.md."""
import json
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tests", "geo_check"))
from results_md import table_section  # noqa: E402
from runs import Tally  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    hpn = os.path.join(sys.argv[1], "cli", "hpn")
    timeout = float(sys.argv[sys.argv.index("--timeout") + 1]) if "--timeout" in sys.argv else 20
    tmp = tempfile.mkdtemp()
    configs = [("default", []), ("wastar, hadd", ["--search", "wastar", "--heuristic", "hadd"])]
    sizes = [int(x) for x in sys.argv[sys.argv.index("--sizes") + 1].split(",")] if "--sizes" in sys.argv \
        else (5, 10, 25)
    nseeds = int(sys.argv[sys.argv.index("--seeds") + 1]) if "--seeds" in sys.argv else None
    rows, tally = [], Tally()
    outcome = {}  # (obstructions, search) -> [runs, solved, slowest solved run's seconds]
    for n in sizes:
        for seed in range(1, (nseeds or (3 if n == 5 else 10)) + 1):
            path = os.path.join(tmp, f"c{n}_{seed}.hpn")
            with open(path, "w") as f:
                subprocess.run([sys.executable, os.path.join(ROOT, "bench", "clutter_gen.py"), str(n), str(seed)],
                               stdout=f, check=True)
            for name, extra in configs:
                t0 = time.monotonic()
                p = subprocess.run([hpn, "solve", os.path.join(ROOT, "examples", "swap", "domain.hpn"), path,
                                    "--timeout", str(timeout), "--peak-memory", "--json", "--quiet"] + extra,
                                   capture_output=True, text=True)
                wall = time.monotonic() - t0
                doc = json.loads(p.stdout)
                tally.check(f"clutter {n} {seed} {name}", path, doc, extra)
                f = doc["stats"]
                o = outcome.setdefault((n, name), [0, 0, 0.0])
                o[0] += 1
                if doc["status"] == "solved":
                    o[1] += 1
                    o[2] = max(o[2], wall)
                rows.append(f"| {n} | {seed} | {name} | {doc['status']} | {wall:.2f} | {f['expansions']} | "
                            f"{f['steps']} | {round(f['peak_memory_mb'])} |")
    command = "python3 bench/clutter_bench.py build" + (f" --timeout {timeout:g}" if timeout != 20 else "") + \
        (" --sizes " + ",".join(map(str, sizes)) if "--sizes" in sys.argv else "") + \
        (f" --seeds {nseeds}" if nseeds else "")
    summary = "; ".join(f"{n} obstructions, *{name}*: {o[1]}/{o[0]} solved" +
                        (f" (slowest {o[2]:.2f} s)" if o[1] else "") for (n, name), o in outcome.items())
    table_section("clutter", "## Cluttered retrieval",
                  f"Measured by `{command}` (`--timeout {timeout:g}`): problems of "
                  "`bench/clutter_gen.py N SEED` (after PRBench's ClutteredRetrieval2D) with "
                  "`examples/swap/domain.hpn`. Seconds are whole-process wall time; memory the peak resident "
                  "set. *default* is A* on goal count, then weighted A* on h_add for a PLAN call not solved in "
                  f"200 expansions. {summary}. {tally.summary()}.",
                  ["obstructions", "seed", "search", "status", "seconds", "expansions", "steps", "peak MB"], rows,
                  after="ipc_search")


if __name__ == "__main__":
    main()
