#!/usr/bin/env python3
"""The differential harness: random tasks (model.py), every configuration
of hpn that must agree on solvability, judged by an oracle that shares no
code with hpn (oracle.py).

    run.py --cases 2000 [--seed S] [--kind hpn|pddl|both] [--hpn PATH]

For each case it asserts that
  * every plan hpn reports solved replays in the oracle's model (for runs
    with faults, the steps that failed are skipped: they change nothing);
  * a flat configuration is solved exactly when the oracle's search finds a
    plan (for .hpn, the regression PLAN defines; for PDDL, forward), and
    says no-plan otherwise;
  * A* on h_max finds a plan of the oracle's optimal cost;
  * a hierarchical run says no-plan only where the oracle, from the state
    its executed steps reached, finds no plan either.
A case the oracle cannot decide within its node limit is not judged (and
counted). hpn runs in-process through the Python module when it can be
imported (PYTHONPATH=build/python), else as a subprocess (--hpn).
Exit 0 when nothing disagreed, 1 otherwise (each disagreement printed with
the case's seed, which `--replay SEED --kind K --dump DIR` writes out).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import model  # noqa: E402
import oracle  # noqa: E402

INF = float("inf")

# (name, options, how it is judged): "flat" must agree with the oracle,
# "optimal" moreover finds the oracle's optimal cost, "hier" may fail to
# execute but says no-plan only from a state the oracle finds unsolvable.
HPN_CONFIGS = [
    ("default", [], "hier"),
    ("peephole-off", ["--peephole", "off"], "hier"),
    ("serialize-on", ["--serialize", "on"], "hier"),
    ("faults", ["--fail-rate", "0.3", "--seed", "SEED"], "hier"),
    ("flat", ["--flat"], "flat"),
    ("flat-dead-ends-off", ["--flat", "--dead-ends", "off"], "flat"),
    ("flat-partial-off", ["--flat", "--partial", "off"], "flat"),
    ("flat-progression", ["--flat", "--direction", "progression"], "flat"),
    ("flat-gbfs-hff", ["--flat", "--search", "gbfs", "--heuristic", "hff"], "flat"),
    ("flat-gbfs-landmarks", ["--flat", "--direction", "progression", "--search", "gbfs", "--heuristic", "hff",
                             "--landmarks", "on", "--preferred", "on"], "flat"),
    ("flat-wastar-hadd", ["--flat", "--search", "wastar", "--heuristic", "hadd"], "flat"),
    ("flat-eliminate-off", ["--flat", "--eliminate", "off"], "flat"),
    ("flat-astar-hmax", ["--flat", "--search", "astar", "--heuristic", "hmax"], "optimal"),
    ("flat-astar-hmax-partial-off", ["--flat", "--search", "astar", "--heuristic", "hmax", "--partial", "off"],
     "optimal"),
]
PDDL_CONFIGS = [
    ("default", [], "flat"),
    ("regression", ["--direction", "regression"], "flat"),
    ("regression-partial", ["--direction", "regression", "--partial", "on"], "flat"),
    ("regression-no-mutexes", ["--direction", "regression", "--mutexes", "off", "--eliminate", "off"], "flat"),
    ("regression-gbfs-preferred", ["--direction", "regression", "--search", "gbfs", "--preferred", "on"], "flat"),
    ("progression-eager", ["--direction", "progression", "--lazy", "off", "--preferred", "off"], "flat"),
    ("progression-no-landmarks", ["--direction", "progression", "--landmarks", "off"], "flat"),
    ("progression-astar-hmax", ["--direction", "progression", "--search", "astar", "--heuristic", "hmax"],
     "optimal"),
    ("regression-astar-hmax", ["--direction", "regression", "--search", "astar", "--heuristic", "hmax"],
     "optimal"),
]


def _typed(word):
    """An option's value as hpn.solve takes it: a number where it is one."""
    for kind in (int, float):
        try:
            return kind(word)
        except ValueError:
            pass
    return word


class Runner:
    """hpn solve --json, in-process or as a subprocess."""

    def __init__(self, hpn_path):
        self.module = None
        if not hpn_path:
            try:
                import hpn  # noqa: F401

                self.module = hpn
            except ImportError:
                pass
        self.path = hpn_path
        self.tmp = tempfile.mkdtemp(prefix="hpn-diff-")

    def available(self):
        return self.module is not None or (self.path and os.access(self.path, os.X_OK))

    def solve(self, domain, problem, ext, opts):
        if self.module is not None:
            kw = {}
            i = 0
            while i < len(opts):
                key = opts[i][2:].replace("-", "_")
                if i + 1 < len(opts) and not opts[i + 1].startswith("--"):
                    kw[key] = _typed(opts[i + 1])
                    i += 2
                else:
                    kw[key] = True
                    i += 1
            try:
                return self.module.solve(domain, problem, quiet=True, **kw)
            except self.module.Error as e:
                return {"status": "error", "error": str(e)}
        d = os.path.join(self.tmp, "domain" + ext)
        p = os.path.join(self.tmp, "problem" + ext)
        with open(d, "w") as f:
            f.write(domain)
        with open(p, "w") as f:
            f.write(problem)
        r = subprocess.run([self.path, "solve", d, p, "--json", "--quiet"] + opts, capture_output=True, text=True)
        if r.returncode in (1, 2) or not r.stdout.strip():
            return {"status": "error", "error": r.stderr}
        return json.loads(r.stdout)


def steps_of(task, doc, with_failed=False):
    """The executed steps as (operator, binding); failed ones dropped."""
    by_name = {op.name: op for op in task.operators}
    out = []
    for st in doc.get("plan", []):
        if not st.get("ok", True) and not with_failed:
            continue
        name = st["operator"].split("/")[0]
        op = by_name.get(name)
        if op is None:
            out.append((name, {}))
            continue
        names = [v.name for v in (op.params if task.kind == "pddl" else op.vars)]
        out.append((name, dict(zip(names, st["args"]))))
    return out


def judge(task, name, how, doc, truth, problems):
    """Appends to `problems` what is wrong with one configuration's answer."""
    status = doc.get("status")
    if status == "error":
        problems.append(f"{name}: hpn refused the input: {doc.get('error', '').strip()[:300]}")
        return
    steps = steps_of(task, doc)
    if status == "solved":
        ok, _s, why = oracle.replay(task, steps)
        if not ok:
            problems.append(f"{name}: solved, but the plan does not replay: {why}")
        if how == "optimal" and truth is not None and truth != INF:
            # PLAN's optimum is the regression's; eliminating redundant steps
            # may then shorten it, never below the forward optimum (for PDDL
            # the two are one).
            cost = oracle.plan_cost(task, steps)
            low = truth if task.kind == "pddl" else oracle.forward_optimum(task)
            if cost > truth + 1e-9 or (low is not None and cost < low - 1e-9):
                problems.append(f"{name}: A* on h_max cost {cost}, the optimum is {truth} (forward: {low})")
    if truth is None:
        return
    if how in ("flat", "optimal"):
        if status == "no-plan" and truth != INF:
            problems.append(f"{name}: no-plan, but a plan of cost {truth} exists")
        if status == "solved" and truth == INF and task.kind == "pddl":
            problems.append(f"{name}: solved, but the oracle finds no plan")
    elif status == "no-plan":
        ok, state, _why = oracle.replay(task, steps)
        del ok
        again = regression_truth(task, state)
        if again is not None and again != INF:
            problems.append(f"{name}: no-plan after {len(steps)} steps, but a plan of cost {again} exists from there")


def regression_truth(task, state=None):
    if task.kind == "pddl":
        return oracle.forward_optimum(task, state)
    return oracle.regression_optimum(task, state)


def run_case(runner, kind, seed, stats):
    task = model.generate_hpn(seed) if kind == "hpn" else model.generate_pddl(seed)
    domain, problem = model.write_hpn(task) if kind == "hpn" else model.write_pddl(task)
    ext = ".hpn" if kind == "hpn" else ".pddl"
    truth = regression_truth(task)
    if truth is None:
        stats["undecided"] += 1
    else:
        stats["solvable" if truth != INF else "unsolvable"] += 1
    problems = []
    configs = HPN_CONFIGS if kind == "hpn" else PDDL_CONFIGS
    for name, opts, how in configs:
        opts = [str(seed) if o == "SEED" else o for o in opts]
        doc = runner.solve(domain, problem, ext, opts + ["--max-expansions", "20000", "--timeout", "10"])
        stats["runs"] += 1
        stats["status:" + doc.get("status", "?")] = stats.get("status:" + doc.get("status", "?"), 0) + 1
        if doc.get("status") == "limit":  # not a disagreement, but worth a look
            print(f"limit {kind} seed {seed} {name}: {doc.get('explanation', '')[:200]}", flush=True)
        judge(task, name, how, doc, truth, problems)
    return problems, domain, problem


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cases", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--kind", choices=["hpn", "pddl", "both"], default="both")
    ap.add_argument("--hpn", help="the hpn executable (default: the Python module)")
    ap.add_argument("--replay", type=int, help="run only the case of this seed")
    ap.add_argument("--dump", help="with --replay: write the case's files here")
    ap.add_argument("--json", help="write the counts here")
    args = ap.parse_args()
    runner = Runner(args.hpn)
    if not runner.available():
        print("differential: neither the hpn Python module nor --hpn is available; skipped")
        return 77
    kinds = ["hpn", "pddl"] if args.kind == "both" else [args.kind]
    stats = {"cases": 0, "runs": 0, "solvable": 0, "unsolvable": 0, "undecided": 0, "disagreements": 0}
    seeds = [args.replay] if args.replay is not None else range(args.seed, args.seed + args.cases)
    t0 = time.time()
    for seed in seeds:
        for kind in kinds:
            stats["cases"] += 1
            problems, domain, problem = run_case(runner, kind, seed, stats)
            if args.dump:
                os.makedirs(args.dump, exist_ok=True)
                ext = ".hpn" if kind == "hpn" else ".pddl"
                for n, text in (("domain", domain), ("problem", problem)):
                    with open(os.path.join(args.dump, n + ext), "w") as f:
                        f.write(text)
            if problems:
                stats["disagreements"] += 1
                print(f"DISAGREE {kind} seed {seed}:")
                for p in problems:
                    print("  " + p)
                sys.stdout.flush()
    stats["seconds"] = round(time.time() - t0, 1)
    print(" ".join(f"{k}={v}" for k, v in stats.items()))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(stats, f, indent=1, sort_keys=True)
    return 1 if stats["disagreements"] else 0


if __name__ == "__main__":
    sys.exit(main())
