#!/usr/bin/env python3
"""The IPC instances of ../shared/pddl solved by hpn's informed search, beside
Fast Downward's results on this machine kind (../shared/pddl/fd_reference.tsv).

  python3 bench/ipc_search.py BUILD_DIR [--timeout S] [--optimal-timeout S] [--quick]

For each instance: the default search (forward greedy best-first search on
h_FF with preferred actions and lazy evaluation, then weighted A* for a
shorter plan on a small budget), whole-process wall time, plan length checked by `hpn validate` and
by tests/pddl/validate.py; the same with `--direction regression` (weighted A*
on h_FF backward from the goal, the other direction's default) under the same
timeout; then A* on h_max (optimal) with its own timeout,
compared with A*+LM-cut's optimal lengths. The section counts the plans each
run produced and how many of them both validators accepted. Writes the section between the
ipc_search markers of docs/results.md (--quick: three instances, prints it only)."""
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
    """True when both `hpn validate` and tests/pddl/validate.py accept the plan."""
    a = subprocess.run([hpn, "validate", dom, prob, plan], capture_output=True)
    b = subprocess.run([sys.executable, os.path.join(ROOT, "tests", "pddl", "validate.py"), dom, prob, plan],
                       capture_output=True)
    return a.returncode == 0 and b.returncode == 0


REGRESSION = ["--direction", "regression"]  # its default search: weighted A* (w = 1.5) on h_FF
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
    reg_solved = reg_within_fd = 0
    plans = accepted = 0  # plans written by a solved run, and those both validators accepted
    for d, inst in keys:
        dom, prob = os.path.join(PDDL, d, "domain.pddl"), os.path.join(PDDL, d, inst + ".pddl")
        plan = os.path.join(tmp, f"{d}-{inst}.plan")

        def run(extra, limit):
            nonlocal plans, accepted
            status, wall, steps = solve(hpn, dom, prob, extra, limit, plan)
            ok = status == "solved" and valid(hpn, dom, prob, plan)
            plans += status == "solved"
            accepted += ok
            return status, wall, steps, ok
        status, wall, steps, ok = run([], timeout)
        lama = ref[(d, inst, "fd-lama-first")]
        lmcut = ref.get((d, inst, "fd-astar-lmcut"), {})
        rstatus, rwall, rsteps, rok = run(REGRESSION, timeout)
        ostatus, owall, osteps, ook = run(["--search", "astar", "--heuristic", "hmax", "--max-expansions",
                                           str(OPT_EXPANSIONS)], opt_timeout)
        solved += ok
        within_fd += ok and wall <= float(lama["wall_s"])
        within_len += ok and steps <= 1.1 * int(lama["plan_length"])
        reg_solved += rok
        reg_within_fd += rok and rwall <= float(lama["wall_s"])
        if ook and lmcut.get("status") == "solved":
            optimal_both += 1
            optimal_equal += osteps == int(lmcut["plan_length"])
        rows.append(f"| {d}/{inst} | {status} | {wall:.2f} | {steps if ok else '-'} | {'yes' if ok else '-'} | "
                    f"{lama['wall_s']} | {lama['plan_length']} | {rstatus} | {rwall:.2f} | {rsteps if rok else '-'} | "
                    f"{ostatus} | {owall:.2f} | {osteps if ook else '-'} | {lmcut.get('plan_length', '-')} |")
        print(rows[-1], flush=True)
    command = "python3 bench/ipc_search.py build" + (f" --timeout {timeout:g}" if timeout != 30 else "") + \
        (f" --optimal-timeout {opt_timeout:g}" if opt_timeout != 10 else "") + (" --quick" if quick else "")
    out = ["<!-- ipc_search: begin -->", "## PDDL: IPC instances, informed search\n",
           f"Measured by `{command}` (default search: progression, `--search gbfs --heuristic hff --preferred on --lazy on --improve on`, "
           f"`--timeout {timeout:g}`; regression: `{' '.join(REGRESSION)}` (weighted A*, w = 1.5, on h_FF), "
           f"`--timeout {timeout:g}`; optimal: `--search astar --heuristic hmax` (progression, eager), "
           f"`--max-expansions {OPT_EXPANSIONS}`, `--timeout {opt_timeout:g}`). "
           "Seconds are whole-process wall time, as Fast Downward's in `shared/pddl/fd_reference.tsv` "
           "(lama-first, and A*+LM-cut for optimal lengths). A length is given for a plan accepted by both "
           f"`hpn validate` and `tests/pddl/validate.py`: {accepted} of the {plans} plans the three searches "
           "produced were.\n",
           f"Default search: solved with a valid plan {solved}/{len(keys)}; at most lama-first's wall time on "
           f"{within_fd}; plan length at most 1.1x lama-first's on {within_len}. Regression: solved with a valid "
           f"plan {reg_solved}/{len(keys)}; at most lama-first's wall time on {reg_within_fd}. A* on h_max equal "
           f"to LM-cut's optimal length on {optimal_equal} of the {optimal_both} instances both finish.\n",
           "| instance | status | seconds | length | valid | lama s | lama length | regression | seconds | length | "
           "h_max A* | seconds | length | LM-cut length |",
           "|" + " --- |" * 14]
    out += rows
    out.append("<!-- ipc_search: end -->")
    text = "\n".join(out) + "\n"
    print(text)
    if quick:
        return
    write_section("ipc_search", text, after="paper_table")

if __name__ == "__main__":
    main()
