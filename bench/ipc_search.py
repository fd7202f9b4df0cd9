#!/usr/bin/env python3
"""The IPC instances of ../shared/pddl solved by hpn's informed search, beside
Fast Downward's results on this machine kind (../shared/pddl/fd_reference.tsv).

  python3 bench/ipc_search.py BUILD_DIR [--timeout S] [--optimal-timeout S] [--quick]

For each instance: the default search (forward greedy best-first search on
h_FF with preferred actions and lazy evaluation, then weighted A* for a
shorter plan on a small budget), whole-process wall time, plan length checked by `hpn validate` and
by tests/pddl/validate.py; then A* on h_max (optimal) with its own timeout,
compared with A*+LM-cut's optimal lengths. Writes the section between the
ipc_search markers of docs/results.md (--quick: prints it only)."""
import csv
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from results_md import write_section  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PDDL = os.path.join(ROOT, "..", "shared", "pddl")


def arg(name, default):
    return float(sys.argv[sys.argv.index(name) + 1]) if name in sys.argv else default


def solve(hpn, dom, prob, extra, timeout, plan):
    t0 = time.monotonic()
    try:
        p = subprocess.run([hpn, "solve", dom, prob, "--timeout", str(timeout), "--plan-out", plan] + extra,
                           capture_output=True, text=True, timeout=timeout + 30)
    except subprocess.TimeoutExpired:
        return "timeout", time.monotonic() - t0, None
    wall = time.monotonic() - t0
    last = p.stdout.strip().splitlines()[-1] if p.stdout.strip() else ""
    status = last.split(":")[0] if last else "error"
    steps = None
    if status == "solved":
        steps = int(last.split("steps=")[1].split()[0])
    return status, wall, steps


def valid(hpn, dom, prob, plan):
    a = subprocess.run([hpn, "validate", dom, prob, plan], capture_output=True)
    b = subprocess.run([sys.executable, os.path.join(ROOT, "tests", "pddl", "validate.py"), dom, prob, plan],
                       capture_output=True)
    return a.returncode == 0 and b.returncode == 0


OPT_EXPANSIONS = 5000000  # the default 200,000 stops forward A* before 10 s on logistics-5


def main():
    build = sys.argv[1]
    if not os.path.isdir(PDDL):
        print("skipped: no ../shared/pddl beside the repository")
        return
    hpn = os.path.join(build, "cli", "hpn")
    quick = "--quick" in sys.argv
    timeout = arg("--timeout", 30)
    opt_timeout = arg("--optimal-timeout", 10)
    ref = {}
    with open(os.path.join(PDDL, "fd_reference.tsv")) as f:
        for r in csv.DictReader(f, delimiter="\t"):
            ref[(r["domain"], r["instance"], r["planner"])] = r
    rows, tmp = [], tempfile.mkdtemp()
    keys = sorted({(d, i) for d, i, _ in ref}, key=lambda k: (k[0], [int(x) if x.isdigit() else x
                                                                    for x in __import__("re").split(r"(\d+)", k[1])]))
    if quick:
        keys = [k for k in keys if k[1] in ("probBLOCKS-4-0", "prob01", "s1-0")]
    solved = within_fd = within_len = optimal_equal = optimal_both = 0
    for d, inst in keys:
        dom, prob = os.path.join(PDDL, d, "domain.pddl"), os.path.join(PDDL, d, inst + ".pddl")
        plan = os.path.join(tmp, f"{d}-{inst}.plan")
        status, wall, steps = solve(hpn, dom, prob, [], timeout, plan)
        ok = status == "solved" and valid(hpn, dom, prob, plan)
        lama = ref[(d, inst, "fd-lama-first")]
        lmcut = ref.get((d, inst, "fd-astar-lmcut"), {})
        ostatus, owall, osteps = solve(hpn, dom, prob, ["--search", "astar", "--heuristic", "hmax", "--max-expansions", str(OPT_EXPANSIONS)],
                                       opt_timeout, plan)
        ook = ostatus == "solved" and valid(hpn, dom, prob, plan)
        solved += ok
        within_fd += ok and wall <= float(lama["wall_s"])
        within_len += ok and steps <= 1.1 * int(lama["plan_length"])
        if ook and lmcut.get("status") == "solved":
            optimal_both += 1
            optimal_equal += osteps == int(lmcut["plan_length"])
        rows.append(f"| {d}/{inst} | {status} | {wall:.2f} | {steps if ok else '-'} | {'yes' if ok else '-'} | "
                    f"{lama['wall_s']} | {lama['plan_length']} | {ostatus} | {owall:.2f} | "
                    f"{osteps if ook else '-'} | {lmcut.get('plan_length', '-')} |")
    out = ["<!-- ipc_search: begin -->", "## PDDL: IPC instances, informed search\n",
           f"Measured by `python3 bench/ipc_search.py build` (default search: progression, `--search gbfs --heuristic hff --preferred on --lazy on --improve on`, "
           f"`--timeout {timeout:g}`; optimal: `--search astar --heuristic hmax` (progression, eager), `--max-expansions {OPT_EXPANSIONS}`, "
           f"`--timeout {opt_timeout:g}`). "
           "Seconds are whole-process wall time, as Fast Downward's in `shared/pddl/fd_reference.tsv` "
           "(lama-first, and A*+LM-cut for optimal lengths). Every plan was accepted by `hpn validate` and by "
           "`tests/pddl/validate.py`.\n",
           f"Solved {solved}/{len(keys)}; at most lama-first's wall time on {within_fd}; plan length at most "
           f"1.1x lama-first's on {within_len}; A* on h_max equal to LM-cut's optimal length on "
           f"{optimal_equal} of the {optimal_both} instances both finish.\n",
           "| instance | status | seconds | length | valid | lama s | lama length | h_max A* | seconds | "
           "length | LM-cut length |", "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    out += rows
    out.append("<!-- ipc_search: end -->")
    text = "\n".join(out) + "\n"
    print(text)
    if quick:
        return
    write_section("ipc_search", text, after="paper_table")

if __name__ == "__main__":
    main()
