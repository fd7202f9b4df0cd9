#!/usr/bin/env python3
"""Faults and thrashing: every geometric example and generated variants of
the wash and clean_house domains (bench/variants_gen.py, bench/house_gen.py),
each under --fail-rate 0.3 and under --slip 0.05 with 20 seeds:

  python3 bench/faults_bench.py BUILD_DIR [--variants N] [--seeds S]

For each problem and fault: runs that reached the goal, mean executed steps,
and the most times one body was moved between the same two places in one
run (a move is a pick from one region and the place that follows it;
regions are the printed values of the run). Every run is replayed by the
independent geometric checker (tests/geo_check), and its rejections are
counted. Writes the section between the faults-variants markers of
docs/results.md."""
import json
import os
import subprocess
import sys
import tempfile
from collections import Counter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tests", "geo_check"))
from results_md import write_section  # noqa: E402
from house_gen import problem as house  # noqa: E402
from variants_gen import problem as variant  # noqa: E402
from runs import Tally  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def most_repeated_move(plan):
    held_from, moves = {}, Counter()
    for step in plan:
        if step["prim"] not in ("pick", "place") or not step["ok"] or len(step["args"]) < 2:
            continue
        prim, body, region = step["prim"], step["args"][0], step["args"][1]
        if prim == "pick":
            held_from[body] = region
        elif body in held_from:
            a, b = held_from.pop(body), region
            if a != b:
                moves[(body, min(a, b), max(a, b))] += 1
    return max(moves.values(), default=0)


def main():
    hpn = os.path.join(sys.argv[1], "cli", "hpn")
    nvar = int(sys.argv[sys.argv.index("--variants") + 1]) if "--variants" in sys.argv else 8
    seeds = int(sys.argv[sys.argv.index("--seeds") + 1]) if "--seeds" in sys.argv else 20
    tmp = tempfile.mkdtemp()
    probs = []
    for d in ("swap", "wash", "wash_all", "clean_house", "clean_and_tidy", "doorway"):
        probs.append((f"examples/{d}", os.path.join(ROOT, "examples", d, "domain.hpn"),
                      os.path.join(ROOT, "examples", d, "problem.hpn")))
    for v in range(1, nvar + 1):
        path = os.path.join(tmp, f"variant{v}.hpn")
        with open(path, "w") as f:
            f.write(variant(v))
        probs.append((f"variant {v}", os.path.join(ROOT, "examples", "wash", "domain.hpn"), path))
    for v in range(1, nvar + 1):
        path = os.path.join(tmp, f"house{v}.hpn")
        with open(path, "w") as f:
            f.write(house(v))
        probs.append((f"house variant {v}", os.path.join(ROOT, "examples", "clean_house", "domain.hpn"), path))
    out = ["<!-- faults-variants: begin -->", "## Faults on the examples and on generated variants", "",
           f"Measured by `python3 bench/faults_bench.py build --variants {nvar} --seeds {seeds}`: each problem "
           f"with {seeds} seeds; *variant k* is `bench/variants_gen.py k` with `examples/wash/domain.hpn`, "
           "*house variant k* `bench/house_gen.py k` with `examples/clean_house/domain.hpn`. "
           "*Most repeats*: the most times one run moved one body between the same two places.", "",
           "| problem | fault | solved | mean steps | most repeats | outcomes other than solved |",
           "| --- | --- | --- | --- | --- | --- |"]
    tally = Tally()
    for name, dom, prob in probs:
        for fault in (["--fail-rate", "0.3"], ["--slip", "0.05"]):
            solved, steps, worst, others = 0, [], 0, Counter()
            for seed in range(1, seeds + 1):
                opts = [*fault, "--seed", str(seed)]
                p = subprocess.run([hpn, "solve", dom, prob, *opts, "--timeout", "60", "--json", "--quiet"],
                                   capture_output=True, text=True)
                try:
                    doc = json.loads(p.stdout)
                except json.JSONDecodeError:
                    doc = {"status": "error", "plan": None}
                status = doc["status"]
                if status == "solved":
                    solved += 1
                    steps.append(doc["stats"]["steps"])
                else:
                    others[status] += 1
                if doc["plan"] is not None:
                    worst = max(worst, most_repeated_move(doc["plan"]))
                    tally.check(f"{name} {' '.join(opts)}", prob, doc, opts)
            mean = f"{sum(steps) / len(steps):.1f}" if steps else "-"
            other = ", ".join(f"{k} {v}" for k, v in sorted(others.items())) or "-"
            out.append(f"| {name} | `{' '.join(fault)}` | {solved}/{seeds} | {mean} | {worst} | {other} |")
            print(out[-1], flush=True)
    out += ["", tally.summary() + "."]
    print(out[-1], flush=True)
    out.append("<!-- faults-variants: end -->")
    write_section("faults-variants", "\n".join(out) + "\n", after="plan-quality")


if __name__ == "__main__":
    main()
