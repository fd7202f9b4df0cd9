#!/usr/bin/env python3
"""Suggesters that learn which candidates work (docs/learning.md), measured
side by side on one clutter distribution in one run:

  python3 bench/suggester_bench.py BUILD [--train K] [--test M] [--timeout S] [--no-write]

The distribution: bench/clutter_layouts_gen.py's layouts (open, wall,
corner, shelf, doorways) with 10 and 25 obstructions. Training: seeds 1..K
of each (layout, size), solved with `--experience`; `hpn train` fits the
model. Evaluation: seeds 101.. (M of each), every problem solved with the
hand-written order and with `--suggester-model`, each run checked by
tests/geo_check.py. Reports success, expansions, suggester calls (the
experience file's lines of that run), seconds and executed steps; writes the
`suggester_model` section of docs/results.md and docs/suggester_model.svg
(success against the number of obstructions).
"""
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tests", "geo_check"))
from clutter_layouts_bench import plot  # noqa: E402
from clutter_layouts_gen import LAYOUTS  # noqa: E402
from results_md import table_section  # noqa: E402
from runs import Tally  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOMAIN = os.path.join(ROOT, "examples", "swap", "domain.hpn")
SIZES = (10, 25)


def arg(name, default):
    return type(default)(sys.argv[sys.argv.index(name) + 1]) if name in sys.argv else default


def problem(work, layout, n, seed):
    path = os.path.join(work, f"{layout}_{n}_{seed}.hpn")
    with open(path, "w") as f:
        subprocess.run([sys.executable, os.path.join(ROOT, "bench", "clutter_layouts_gen.py"), layout, str(n),
                        str(seed)], stdout=f, check=True)
    return path


TALLY = Tally()


def solve(hpn, prob, timeout, extra, work):
    exp = os.path.join(work, "run.jsonl")
    if os.path.exists(exp):
        os.remove(exp)
    r = subprocess.run([hpn, "solve", DOMAIN, prob, "--json", "--timeout", str(timeout), "--experience", exp,
                        *extra], capture_output=True, text=True, timeout=timeout + 60)
    doc = json.loads(r.stdout) if r.stdout.strip().startswith("{") else {}
    st = doc.get("stats", {})
    calls = sum(1 for _ in open(exp)) if os.path.exists(exp) else 0
    checked = TALLY.check(os.path.basename(prob) + " " + " ".join(extra[:1]), prob, doc) if doc else None
    return {"status": doc.get("status", "error"), "expansions": st.get("expansions", 0),
            "seconds": st.get("seconds", 0.0), "steps": st.get("steps", 0), "calls": calls,
            "checked": checked, "experience": exp}


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    hpn = os.path.join(sys.argv[1], "cli", "hpn")
    k, m, timeout = arg("--train", 8), arg("--test", 4), arg("--timeout", 10.0)
    with tempfile.TemporaryDirectory() as work:
        experience = os.path.join(work, "experience.jsonl")
        trained = 0
        for layout in LAYOUTS:
            for n in SIZES:
                for seed in range(1, k + 1):
                    r = solve(hpn, problem(work, layout, n, seed), timeout, [], work)
                    trained += 1
                    with open(experience, "a") as out, open(r["experience"]) as f:
                        out.write(f.read())
        model = os.path.join(work, "model.json")
        t = subprocess.run([hpn, "train", experience, "-o", model], capture_output=True, text=True)
        if t.returncode != 0:
            sys.exit(t.stderr)
        print(t.stderr.strip(), flush=True)
        runs = {"hand-written order": [], "model": []}
        for layout in LAYOUTS:
            for n in SIZES:
                for seed in range(101, 101 + m):
                    prob = problem(work, layout, n, seed)
                    for name, extra in (("hand-written order", []), ("model", ["--suggester-model", model])):
                        r = solve(hpn, prob, timeout, extra, work)
                        r.update(layout=layout, n=n, seed=seed)
                        runs[name].append(r)
                        print(name, layout, n, seed, r["status"], r["expansions"], r["calls"], r["seconds"],
                              flush=True)
    rows, outcome = [], {}
    for name, rs in runs.items():
        for n in SIZES:
            sub = [r for r in rs if r["n"] == n]
            ok = [r for r in sub if r["status"] == "solved"]
            rejected = sum(1 for r in ok if r["checked"] is False)
            med = lambda key, rr=sub: statistics.median(r[key] for r in rr) if rr else 0  # noqa: E731
            rows.append(f"| {n} | {name} | {len(ok)}/{len(sub)} | {rejected} | {med('expansions'):g} | "
                        f"{med('calls'):g} | {med('seconds'):.2f} | "
                        f"{statistics.median(r['steps'] for r in ok) if ok else 0:g} |")
            outcome[(name, n)] = {"solved": len(ok), "runs": len(sub), "times": [r["seconds"] for r in ok]}
    both = [(a, b) for a, b in zip(runs["hand-written order"], runs["model"])]
    fewer = [a["expansions"] / max(1, b["expansions"]) for a, b in both]
    summary = (f"Trained on {trained} problems ({t.stderr.strip()}); {TALLY.summary()}. Median ratio of expansions, hand-written "
               f"order to model, problem by problem: {statistics.median(fewer):.2f}")
    print(summary)
    if "--no-write" in sys.argv:
        return
    plot(outcome, list(SIZES), list(runs), os.path.join(ROOT, "docs", "suggester_model.svg"))
    intro = ("Suggesters that learn which candidates work (docs/learning.md): a ranking model of XGBoost "
             "(`hpn train`) fitted on the suggester calls of training runs of `bench/clutter_layouts_gen.py` "
             f"(every layout, {', '.join(map(str, SIZES))} obstructions, seeds 1-{k}), then every held-out "
             f"problem (seeds 101-{100 + m}) solved with the hand-written order and with the model, "
             f"`--timeout {timeout:g}`. *rejected*: solved runs tests/geo_check.py rejects; *calls*: "
             "suggester calls of the run; medians over every run, steps over solved ones.\n\n"
             f"{summary}. Plot: [suggester_model.svg](suggester_model.svg).\n\n"
             f"`python3 bench/suggester_bench.py build --train {k} --test {m} --timeout {timeout:g}`")
    table_section("suggester_model", "## Suggesters ranked by a learned model", intro,
                  ["obstructions", "order", "solved", "rejected", "expansions", "calls", "seconds", "steps"], rows,
                  after="learning")


if __name__ == "__main__":
    main()
