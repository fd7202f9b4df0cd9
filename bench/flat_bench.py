#!/usr/bin/python3
"""Flat plans (`hpn solve --flat`, its default search) on the paper's
examples and on generated variants of wash (bench/variants_gen.py) and
clean_house (bench/house_gen.py), beside the hierarchical run and
bench/lower_bound.py's certified bound (Debian's python3-shapely):

  /usr/bin/python3 bench/flat_bench.py BUILD_DIR [--variants N] [--quick]

Writes the section between the flat markers of docs/results.md (--quick:
one variant of each and no example, prints only)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tests", "geo_check"))
import lower_bound  # noqa: E402
from geo_problems import problems, solve  # noqa: E402
from results_md import write_section  # noqa: E402
from runs import Tally  # noqa: E402

def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    if not args:
        sys.exit(__doc__)
    hpn = os.path.join(args[0], "cli", "hpn")
    quick = "--quick" in sys.argv
    nvar = int(sys.argv[sys.argv.index("--variants") + 1]) if "--variants" in sys.argv else (1 if quick else 12)
    rows, solved, clean, at_bound, worst = [], 0, 0, 0, 0.0
    probs = problems(not quick, nvar)
    tally = Tally()  # every run replayed by the independent geometric checker
    for name, dom, prob in probs:
        hier = solve(hpn, dom, prob, [])
        flat = solve(hpn, dom, prob, ["--flat"])
        tally.check(name, prob, hier)
        tally.check(f"{name} --flat", prob, flat)
        with open(prob) as f:
            bound = lower_bound.bound(f.read())[0]
        st = flat.get("stats", {})
        secs = st.get("seconds", 0.0)
        worst = max(worst, secs)
        if flat["status"] != "solved":
            rows.append(f"| {name} | {hier.get('stats', {}).get('steps', '-')} | {flat['status']} | - | - | "
                        f"{st.get('expansions', '-')} | {secs:.2f} | {bound} |")
            continue
        solved += 1
        clean += st["replans"] == 0
        at_bound += st["replans"] == 0 and st["steps"] == bound
        rows.append(f"| {name} | {hier.get('stats', {}).get('steps', '-')} | solved | {st['steps']} | "
                    f"{st['replans']} | {st['expansions']} | {secs:.2f} | {bound} |")
    intro = (f"Measured by `/usr/bin/python3 bench/flat_bench.py build --variants {nvar}{' --quick' if quick else ''}`: `hpn solve --flat` "
             "with its default search (A* on goal count, then weighted A* on h_add, then on h_FF: "
             "docs/planner.md, \"Flat plans in a world\") and `--timeout 60`, on the examples and variants "
             f"1–{nvar} of `bench/variants_gen.py` and `bench/house_gen.py`, beside the hierarchical run's "
             "steps and `bench/lower_bound.py`'s certified bound. Seconds: planning and execution. "
             f"**{solved} of {len(probs)} solved** (the slowest in {worst:.1f} s); {clean} without a replan, "
             f"{at_bound} of them with a plan at the lower bound (so a shortest plan). "
             f"{tally.summary()}.")
    text = "\n".join(["<!-- flat: begin -->", "## Flat plans", "", intro, "",
                      "| problem | hierarchical steps | `--flat` | steps | replans | expansions | seconds | "
                      "lower bound |", "| --- | --- | --- | --- | --- | --- | --- | --- |"] + rows +
                     ["<!-- flat: end -->"]) + "\n"
    print(text)
    if not quick:
        write_section("flat", text, after="redundancy")


if __name__ == "__main__":
    main()
