#!/usr/bin/python3
"""Redundant steps on geometric problems: the paper's examples and generated
variants of wash (bench/variants_gen.py) and clean_house
(bench/house_gen.py), each run with serialization on (the default) and off:

  /usr/bin/python3 bench/redundancy.py BUILD_DIR [--variants N] [--quick]

The shortest plan is bracketed by bench/lower_bound.py's certified bound
(Debian's python3-shapely) and the fewest steps executed by a run that
reached the goal without a replan (serialization on, off, or flat A* on goal
count within 50,000 expansions), and is exact where the two meet. (Flat A*
alone is no optimum here: its plans are over placements suggested in the
start state, and the shortest of them may deviate when executed.) Writes the section between the redundancy markers of
docs/results.md (--quick: two variants of each and no example, prints only)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tests", "geo_check"))
import lower_bound  # noqa: E402
from geo_problems import problems, solve  # noqa: E402
from results_md import write_section  # noqa: E402
from runs import Tally  # noqa: E402

FLAT = ["--flat", "--search", "astar", "--heuristic", "goal-count", "--max-expansions", "50000"]


def main():
    hpn = os.path.join(sys.argv[1], "cli", "hpn")
    quick = "--quick" in sys.argv
    nvar = int(sys.argv[sys.argv.index("--variants") + 1]) if "--variants" in sys.argv else (2 if quick else 12)
    probs = problems(not quick, nvar)
    out = ["<!-- redundancy: begin -->", "## Redundant steps on geometric problems", "",
           f"Measured by `/usr/bin/python3 bench/redundancy.py build --variants {nvar}{' --quick' if quick else ''}`: the examples, and "
           f"variants {1}–{nvar} of `bench/variants_gen.py` (wash: other rooms, doorways, washers, one to three "
           "objects, crates in doorways) and of `bench/house_gen.py` (clean_house: 2x2 to 3x2 rooms, other "
           "doorways, two to five boxes, some in doorways), each with serialization on (the default) and "
           "`--serialize off`. *Shortest*: between `bench/lower_bound.py`'s certified bound and the fewest "
           "steps executed without a replan (either mode, or `--flat` A* on goal count within 50,000 expansions), "
           "exact (=) where they meet. Seconds: the runs' planning and execution time.", "",
           "| problem | steps | steps, serialize off | shortest | redundant | redundant, off | seconds | "
           "seconds, off |", "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    exact, zero, worse = 0, 0, 0
    tally = Tally()  # every run replayed by the independent geometric checker
    for name, dom, prob in probs:
        on = solve(hpn, dom, prob, [])
        off = solve(hpn, dom, prob, ["--serialize", "off"])
        tally.check(name, prob, on)
        tally.check(f"{name} --serialize off", prob, off)
        if on["status"] != "solved" or off["status"] != "solved":
            out.append(f"| {name} | {on['status']} | {off['status']} | - | - | - | - | - |")
            continue
        s_on, s_off = on["stats"]["steps"], off["stats"]["steps"]
        flat = solve(hpn, dom, prob, FLAT, timeout=20)
        tally.check(f"{name} --flat", prob, flat)
        with open(prob) as f:
            bound = lower_bound.bound(f.read())[0]
        # Every run that reached the goal without a replan executed a plan.
        plans = [s_on, s_off]
        if flat["status"] == "solved" and flat["stats"].get("replans") == 0:
            plans.append(flat["stats"]["steps"])
        lo, hi = bound, min(plans)
        shortest = f"= {lo}" if lo == hi else f"{lo}–{hi}"
        exact += lo == hi
        zero += lo == hi and s_on == lo
        worse += s_on > s_off

        def red(s):
            return str(s - lo) if lo == hi else f"{s - hi}–{s - lo}"
        out.append(f"| {name} | {s_on} | {s_off} | {shortest} | {red(s_on)} | {red(s_off)} | "
                   f"{on['stats']['seconds']:.2f} | {off['stats']['seconds']:.2f} |")
        print(out[-1], flush=True)
    out += ["", f"Exact shortest known for {exact} of {len(probs)}; executed with no redundant step: {zero}; "
            f"more steps with serialization than without: {worse}.", "", tally.summary() + "."]
    out.append("<!-- redundancy: end -->")
    text = "\n".join(out) + "\n"
    print(text)
    if not quick:
        write_section("redundancy", text, after="plan-quality")


if __name__ == "__main__":
    main()
