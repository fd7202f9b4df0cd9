#!/usr/bin/env python3
"""Plan quality: executed steps against the shortest plan.

  python3 bench/plan_quality.py BUILD_DIR [--problems N] [--quick]

Random blocks problems of 6 to 10 blocks (bench/bench.py's generator: random
start and goal towers) are solved with the levels of
examples/blocks/blocks_hier.hpn, with the peephole on and off, and flat by
A* on h_max, which is admissible, so its plan is the shortest (unit costs).
The ratio is executed steps over that optimum, per problem; the table gives
its median and maximum per size and mode, with the planning seconds, over
the problems whose optimum was found within the time limit (60 s; 20 s with
--quick). Writes the section between the plan-quality markers of
docs/results.md (--quick: 10 problems, prints only)."""
import json
import os
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench import blocks_problem  # noqa: E402
from results_md import write_section  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HIER = os.path.join(ROOT, "examples", "blocks", "blocks_hier.hpn")


def solve(hpn, domain, problem, extra, timeout=60):
    try:
        p = subprocess.run([hpn, "solve", domain, problem, "--json", "--timeout", str(timeout), *extra],
                           capture_output=True, text=True, timeout=timeout + 30)
        j = json.loads(p.stdout)
    except (subprocess.TimeoutExpired, json.JSONDecodeError):
        return None
    return j if j["status"] == "solved" else None


def main():
    hpn = os.path.join(sys.argv[1], "cli", "hpn")
    quick = "--quick" in sys.argv
    count = int(sys.argv[sys.argv.index("--problems") + 1]) if "--problems" in sys.argv else (10 if quick else 50)
    opt_timeout = 20 if quick else 60
    tmp = tempfile.mkdtemp()
    modes = [("hierarchical, peephole on", ["--peephole", "on"]), ("hierarchical, peephole off", ["--peephole", "off"])]
    ratios = {m: {} for m, _ in modes}
    secs = {m: {} for m, _ in modes}
    optimal_found = {}
    for i in range(count):
        n = 6 + i % 5
        path = os.path.join(tmp, f"b{n}_{i}.hpn")
        with open(path, "w") as f:
            f.write(blocks_problem(n, 1000 + i, "blocks_hier"))
        best = solve(hpn, HIER, path, ["--flat", "--heuristic", "hmax"], timeout=opt_timeout)
        optimal_found.setdefault(n, [0, 0])
        optimal_found[n][1] += 1
        if best is None:
            continue
        optimal_found[n][0] += 1
        opt = best["stats"]["steps"]
        for m, extra in modes:
            j = solve(hpn, HIER, path, extra)
            if j is None or opt == 0:
                continue
            ratios[m].setdefault(n, []).append(j["stats"]["steps"] / opt)
            secs[m].setdefault(n, []).append(j["stats"]["seconds"])
    out = ["<!-- plan-quality: begin -->", "## Plan quality: executed steps against the shortest plan", "",
           f"Measured by `python3 bench/plan_quality.py build --problems {count}{' --quick' if quick else ''}`: "
           f"random blocks problems ({min(optimal_found, default=6)} to {max(optimal_found, default=10)} blocks, "
           f"random start and goal towers: `bench/bench.py`'s generator, seeds 1000 to {999 + count}) with the levels of "
           "`examples/blocks/blocks_hier.hpn`; the shortest plan is flat A* on h_max (admissible: an optimum). "
           "Ratio = executed steps / optimum, over the problems whose optimum was found within "
           f"{opt_timeout} s.", "",
           "| blocks | optimum found | mode | median ratio | max ratio | median seconds |",
           "| --- | --- | --- | --- | --- | --- |"]
    for n in sorted(optimal_found):
        for m, _ in modes:
            r = ratios[m].get(n, [])
            if not r:
                continue
            out.append(f"| {n} | {optimal_found[n][0]}/{optimal_found[n][1]} | {m} | {statistics.median(r):.2f} | "
                       f"{max(r):.2f} | {statistics.median(secs[m][n]):.3f} |")
    for m, _ in modes:
        every = [x for r in ratios[m].values() for x in r]
        if every:
            out.append(f"| all | {len(every)} | {m} | {statistics.median(every):.2f} | {max(every):.2f} | |")
    out.append("<!-- plan-quality: end -->")
    text = "\n".join(out) + "\n"
    print(text)
    if not quick:
        write_section("plan-quality", text, after="fits")


if __name__ == "__main__":
    main()
