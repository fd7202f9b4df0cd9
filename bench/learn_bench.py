#!/usr/bin/env python3
"""How many recorded transitions `hpn learn` needs (docs/learning.md).

  python3 bench/learn_bench.py BUILD [--tests N] [--budgets 10,20,...] [--no-write]

For each domain of bench/learn_gen.py and each budget B of transitions:
record random walks of B transitions in all, as evenly as B divides, over five training problems
(seeds 1-5, `hpn record --seed` the problem's), learn a domain from them
(`hpn learn --name DOMAIN`), and solve N fresh problems (seeds 101 on) with
it, each plan checked by `hpn validate` against the original domain. The
table says, per budget, how many were solved, how many of those plans the
original accepted, and the median expansions (the original domain's beside
it); the summary line names the least budget at which every fresh problem
solved with a valid plan. Writes the `learning` section of docs/results.md.
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import learn_gen  # noqa: E402
from results_md import table_section  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TRAIN = 5


def run(cmd, timeout=60):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None


def expansions(out):
    m = re.search(r"expansions=(\d+)", out)
    return int(m.group(1)) if m else None


SOLVE_ARGS = []
LEARN_ARGS = []


def solve(hpn, domain, problem, plan, timeout, args=()):
    r = run([hpn, "solve", domain, problem, "--plan-out", plan, "--timeout", str(timeout), *args, *SOLVE_ARGS],
            timeout + 30)
    if r is None or r.returncode != 0:
        return None
    return expansions(r.stdout)


def learn(hpn, domain, budget, work):
    """Records `budget` transitions over the training problems; learns."""
    files = []
    for seed in range(1, TRAIN + 1):
        steps = budget // TRAIN + (seed <= budget % TRAIN)  # as even as it divides
        if steps == 0:
            break
        prob = os.path.join(work, f"train{seed}.hpn")
        with open(prob, "w") as f:
            f.write(learn_gen.problem(domain, seed))
        rec = os.path.join(work, f"train{seed}.jsonl")
        r = run([hpn, "record", os.path.join(ROOT, learn_gen.DOMAINS[domain]), prob, "--steps", str(steps),
                 "--seed", str(seed), "-o", rec])
        if r is None or r.returncode != 0:
            sys.exit(f"hpn record failed: {r.stderr if r else 'timeout'}")
        files.append(rec)
    out = os.path.join(work, "learned.hpn")
    r = run([hpn, "learn", *files, "-o", out, "--name", domain, *LEARN_ARGS])
    if r is None or r.returncode != 0:
        sys.exit(f"hpn learn failed: {r.stderr if r else 'timeout'}")
    return out


MODES = {"regression": [], "progression": ["--direction", "progression"]}


def measure(hpn, domain, budgets, tests, timeout):
    rows, least = [], None
    with tempfile.TemporaryDirectory() as work:
        original = os.path.join(ROOT, learn_gen.DOMAINS[domain])
        fresh = []
        for i in range(tests):
            p = os.path.join(work, f"fresh{i}.hpn")
            with open(p, "w") as f:
                f.write(learn_gen.problem(domain, 101 + i, learn_gen.fresh_size(domain, 101 + i)))
            fresh.append(p)
        base = {}
        for mode, args in MODES.items():
            base[mode] = [solve(hpn, original, p, os.path.join(work, "base.plan"), timeout, args) for p in fresh]
        for b in budgets:
            learned = learn(hpn, domain, b, work)
            cells, every = [], True
            for mode, args in MODES.items():
                solved, valid, exp = 0, 0, []
                for p in fresh:
                    plan = os.path.join(work, "fresh.plan")
                    e = solve(hpn, learned, p, plan, timeout, args)
                    if e is None:
                        continue
                    solved += 1
                    exp.append(e)
                    v = run([hpn, "validate", original, p, plan])
                    valid += v is not None and v.returncode == 0
                ok = [e for e in base[mode] if e is not None]
                med = f"{statistics.median(exp):g}" if exp else "-"
                orig = f"{statistics.median(ok):g}" if ok else "-"
                cells.append(f"{solved}/{tests} ({len(ok)}) | {valid}/{solved} | {med} ({orig})")
                every = every and solved == tests and valid == tests
            text = open(learned).read()
            ops = len(re.findall(r"^operator ", text, re.M))
            conflicts = len(re.findall(r"^conflict ", text, re.M))
            rows.append(f"| {domain} | {b} | {ops} | {conflicts} | " + " | ".join(cells) + " |")
            print(rows[-1], flush=True)
            if least is None and every:
                least = b
    return rows, least


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--tests", type=int, default=20)
    ap.add_argument("--budgets", default="5,10,20,50,100,200,500")
    ap.add_argument("--timeout", type=float, default=10)
    ap.add_argument("--no-write", action="store_true")
    ap.add_argument("--solve-args", default="", help="more options of hpn solve, for both domains")
    ap.add_argument("--learn-args", default="", help="more options of hpn learn (--levels)")
    a = ap.parse_args()
    SOLVE_ARGS.extend(a.solve_args.split())
    LEARN_ARGS.extend(a.learn_args.split())
    hpn = os.path.join(a.build, "cli", "hpn")
    budgets = [int(b) for b in a.budgets.split(",")]
    rows, summary = [], []
    for d in learn_gen.DOMAINS:
        r, least = measure(hpn, d, budgets, a.tests, a.timeout)
        rows += r
        summary.append(f"{d}: {least if least is not None else f'more than {budgets[-1]}'}")
    if a.no_write:
        return
    intro = ("Operators learned from random walks (`hpn record`, `hpn learn`; docs/learning.md). For each "
             f"budget, random walks of that many transitions in all over {TRAIN} training problems of "
             "`bench/learn_gen.py` (seeds 1-5, sizes in its small range); the learned domain then solves "
             f"{a.tests} fresh problems larger than any walked (seeds 101 on, `bench/learn_gen.py`'s "
             f"`fresh_size`, `--timeout {a.timeout:g}`), by regression (hpn's default for .hpn) and by "
             "progression (`--direction progression`), and `hpn validate` checks every plan against the "
             "original domain. *operators*: the learned domain's .hpn operators (one per effect of each learned "
             "cluster); *conflicts*: its learned invariants; *solved*: with, in brackets, how many the original "
             "domain solves the same way; *valid*: plans the original accepts, of those solved; *expansions*: "
             "the median, the original domain's in brackets.\n\n"
             "Transitions until every fresh problem solved, both ways, with a valid plan: " + "; ".join(summary) +
             ".\n\n"
             f"`python3 bench/learn_bench.py build --tests {a.tests} --budgets {a.budgets}`")
    table_section("learning", "## Learning operators from transitions", intro,
                  ["domain", "transitions", "operators", "conflicts", "solved, regression", "valid",
                   "expansions", "solved, progression", "valid", "expansions"], rows)


if __name__ == "__main__":
    main()
