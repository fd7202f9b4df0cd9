#!/usr/bin/env python3
"""Planning in belief space on generated uncertain problems (BELIEF.md):

  python3 bench/belief_bench.py BUILD_DIR [--problems N] [--seeds S] [--jobs J] [--fault OPTS]

Problem k is `bench/belief_gen.py k` (k = 1..N), each run with seeds
0..S-1. Every run has an oracle: the same problem with the true poses that
run drew, known, solved with the same seed. Reports the success rate, the
runs reported solved whose goal the independent geometric checker
(tests/geo_check) finds false in the true world (false "solved"), the mean
executed steps and looks beside the oracle's, and planning seconds (median
of the per-run ratio to the oracle, the largest). Writes the section
between the belief markers of docs/results.md (with --fault, the
belief-faults section). Each run also runs the checker on the oracle."""
import json
import os
import statistics
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, "tests", "geo_check"))
from belief_gen import generate, oracle  # noqa: E402
from results_md import write_section  # noqa: E402
from runs import Tally  # noqa: E402

DOMAINS = {"wash": os.path.join(ROOT, "examples", "belief", "wash.hpn"),
           "manipulation_only": os.path.join(ROOT, "examples", "belief", "manipulation_only.hpn")}


def solve(hpn, domain, problem, options):
    p = subprocess.run([hpn, "solve", domain, problem, "--json", "--quiet", "--timeout", "60", *options],
                       capture_output=True, text=True)
    try:
        return json.loads(p.stdout)
    except json.JSONDecodeError:
        return {"status": f"error (exit {p.returncode})", "plan": None, "stats": {"steps": 0, "seconds": 0}}


def looks(doc):
    return sum(1 for s in doc.get("plan") or [] if s["prim"] == "look")


def one(hpn, tmp, k, seed, fault):
    domain, text, _ = generate(k)
    path = os.path.join(tmp, f"belief_{k}.hpn")
    opts = ["--seed", str(seed), *fault]
    doc = solve(hpn, DOMAINS[domain], path, opts)
    truth = (doc.get("belief") or {}).get("truth") or {}
    opath = os.path.join(tmp, f"oracle_{k}_{seed}.hpn")
    with open(opath, "w") as f:
        f.write(oracle(text, truth))
    odoc = solve(hpn, DOMAINS[domain], opath, opts)
    return k, seed, path, opath, doc, odoc


EXAMPLES = [("wash_uncertain", "wash.hpn"), ("doorway_search", "doorway.hpn"), ("two_rooms", "manipulation_only.hpn")]


def examples_table(hpn, tmp, seeds, fault):
    """Each example of examples/belief with `seeds` seeds and its oracles."""
    rows, tally = [], Tally()
    for name, dom in EXAMPLES:
        d = os.path.join(ROOT, "examples", "belief", dom)
        p = os.path.join(ROOT, "examples", "belief", name + ".hpn")
        text = open(p).read()
        solved, steps, osteps, secs = 0, [], [], []
        for seed in range(seeds):
            opts = ["--seed", str(seed), *fault]
            doc = solve(hpn, d, p, opts)
            tally.check(f"{name} --seed {seed}", p, doc, opts)
            truth = (doc.get("belief") or {}).get("truth") or {}
            op = os.path.join(tmp, f"{name}_oracle_{seed}.hpn")
            with open(op, "w") as f:
                f.write(oracle(text, truth))
            odoc = solve(hpn, d, op, opts)
            secs.append(doc["stats"]["seconds"])
            if doc["status"] == "solved":
                solved += 1
                steps.append(doc["stats"]["steps"])
                osteps.append(odoc["stats"]["steps"])
        mean = lambda xs: sum(xs) / len(xs) if xs else 0  # noqa: E731
        rows.append(f"| `examples/belief/{name}.hpn` | {solved}/{seeds} | {mean(steps):.1f} | {mean(osteps):.1f} | "
                    f"{looks_total(steps, osteps)} | {max(secs):.2f} |")
    return rows, tally


def looks_total(steps, osteps):
    return f"{sum(steps) / max(sum(osteps), 1):.2f}"


def main():
    hpn = os.path.abspath(os.path.join(sys.argv[1], "cli", "hpn"))
    arg = lambda name, d: sys.argv[sys.argv.index(name) + 1] if name in sys.argv else d  # noqa: E731
    n, seeds, jobs = int(arg("--problems", 100)), int(arg("--seeds", 10)), int(arg("--jobs", 2))
    fault = arg("--fault", "").split()
    tmp = tempfile.mkdtemp()
    for k in range(1, n + 1):
        with open(os.path.join(tmp, f"belief_{k}.hpn"), "w") as f:
            f.write(generate(k)[1])
    with ThreadPoolExecutor(jobs) as pool:
        results = list(pool.map(lambda ks: one(hpn, tmp, *ks, fault), [(k, s) for k in range(1, n + 1)
                                                                        for s in range(seeds)]))
    tally, otally = Tally(), Tally()
    solved = oracle_solved = false_solved = 0
    steps, osteps, nlooks, ratios, secs, osecs, failures = [], [], [], [], [], [], []
    for k, seed, path, opath, doc, odoc in results:
        label = f"belief_gen {k} --seed {seed}"
        ok = tally.check(label, path, doc, ["--seed", str(seed), *fault]) if doc.get("plan") is not None else True
        otally.check(label + " (oracle)", opath, odoc, ["--seed", str(seed), *fault])
        if doc["status"] == "solved":
            solved += 1
            if not ok:
                false_solved += 1
        else:
            failures.append(f"{label}: {doc['status']}")
        if odoc["status"] == "solved":
            oracle_solved += 1
        if doc["status"] == "solved" and odoc["status"] == "solved":
            steps.append(doc["stats"]["steps"])
            osteps.append(odoc["stats"]["steps"])
            nlooks.append(looks(doc))
            secs.append(doc["stats"]["seconds"])
            osecs.append(odoc["stats"]["seconds"])
            ratios.append(doc["stats"]["seconds"] / max(odoc["stats"]["seconds"], 1e-3))
    runs = len(results)
    mean = lambda xs: sum(xs) / len(xs) if xs else 0  # noqa: E731
    name = "belief-faults" if fault else "belief"
    cmd = f"python3 bench/belief_bench.py build --problems {n} --seeds {seeds}" + (
        f" --fault '{' '.join(fault)}'" if fault else "")
    out = [f"<!-- {name}: begin -->",
           "## Belief space" + (f": with `{' '.join(fault)}`" if fault else "") + "\n",
           f"Measured by `{cmd}` ({runs} runs of {n} problems of `bench/belief_gen.py`: 1-4 boxes, known, "
           "Gaussian or at one of 2-4 places; half behind a wall with a doorway; sensor, tolerance and "
           "confidence varied). The oracle of a run is the same problem with the poses that run drew, "
           "known. *False solved*: runs reported solved whose goal the independent geometric checker finds "
           "false in the true world, or which it rejects.\n",
           "| measure | belief | oracle |", "| --- | --- | --- |",
           f"| solved | {solved}/{runs} ({100 * solved / runs:.1f}%) | {oracle_solved}/{runs} |",
           f"| false solved | {false_solved} | - |",
           f"| mean executed steps (both solved, {len(steps)} runs) | {mean(steps):.2f} | {mean(osteps):.2f} |",
           f"| of which looks | {mean(nlooks):.2f} | 0 |",
           f"| steps, ratio of the means | {mean(steps) / max(mean(osteps), 1e-9):.2f} | 1 |",
           f"| planning seconds per run, median | {statistics.median(secs) if secs else 0:.3f} | "
           f"{statistics.median(osecs) if osecs else 0:.3f} |",
           f"| planning seconds, median of the per-run ratio | {statistics.median(ratios) if ratios else 0:.2f} | 1 |",
           f"| planning seconds, largest | {max(secs) if secs else 0:.2f} | {max(osecs) if osecs else 0:.2f} |",
           "", tally.summary() + " (belief runs); " + otally.summary() + " (oracles).", ""]
    rows, etally = examples_table(hpn, tmp, seeds, fault)
    out += [f"The examples, each with seeds 0..{seeds - 1}:\n",
            "| example | solved | mean steps | oracle's | ratio | largest seconds |", "| --- | --- | --- | --- | --- | --- |",
            *rows, "", etally.summary() + ".", ""]
    if failures:
        out.append("Runs not solved: " + "; ".join(failures[:20]) + ("; ..." if len(failures) > 20 else "") + ".")
    out.append(f"<!-- {name}: end -->")
    text = "\n".join(out) + "\n"
    print(text)
    write_section(name, text, after="faults-variants" if not fault else "belief")


if __name__ == "__main__":
    main()
