#!/usr/bin/env python3
"""The differential harness's long sweep (tests/differential/run.py, of
which ctest runs 3,000 cases): many more generated .hpn and PDDL tasks,
every configuration that must agree on solvability, judged by the oracle.
Writes the `differential` section of docs/results.md.

  PYTHONPATH=build/python /usr/bin/python3 bench/differential_sweep.py [--cases N] [--seed S]

N seeds (default 5,000) give 2N cases, one .hpn and one PDDL task each.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
from results_md import write_section  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cases", type=int, default=5000)
    ap.add_argument("--seed", type=int, default=100001)
    ap.add_argument("--hpn", help="run hpn as a subprocess instead of the Python module")
    a = ap.parse_args()
    out = tempfile.mktemp(suffix=".json")
    cmd = [sys.executable, os.path.join(ROOT, "tests", "differential", "run.py"), "--cases", str(a.cases),
           "--seed", str(a.seed), "--json", out] + (["--hpn", a.hpn] if a.hpn else [])
    r = subprocess.run(cmd, text=True, capture_output=True)
    print(r.stdout, end="")
    if not os.path.exists(out):
        sys.exit(r.stderr or "the harness did not run")
    s = json.load(open(out))
    statuses = ", ".join(f"{k.split(':')[1]} {v}" for k, v in sorted(s.items()) if k.startswith("status:"))
    how = f" --hpn {a.hpn}" if a.hpn else ""
    mode = f"hpn as a subprocess, {a.hpn}" if a.hpn else "hpn in-process through the Python module"
    text = f"""<!-- differential: begin -->
## Differential harness: configurations against an oracle

Measured by `PYTHONPATH=build/python /usr/bin/python3 bench/differential_sweep.py --cases {a.cases} --seed {a.seed}{how}`
(tests/differential/, docs/testing.md): {s['cases']} generated tasks, half .hpn
(levels, side-effect-only literals, `define`, goal-reading operators,
invariant conflicts) and half STRIPS PDDL (up to six parameters, equalities,
constants, type hierarchies, adds and deletes of one atom, costs), each under
every configuration that must agree on solvability ({s['runs']} runs:
{statuses}).

* The oracle (blind uniform-cost search, regression as the language defines
  PLAN for .hpn, forward for PDDL) found {s['solvable']} solvable and
  {s['unsolvable']} unsolvable; {s['undecided']} were too large for it and not judged.
* **Disagreements: {s['disagreements']}** (a plan that does not replay, a
  no-plan where the oracle finds a plan, A* on h_max off the optimum, a
  hierarchical no-plan from a state the oracle can still solve).
* {s['seconds']} s on this machine ({mode}).
<!-- differential: end -->
"""
    write_section("differential", text)
    print(text)
    sys.exit(1 if s["disagreements"] else 0)


if __name__ == "__main__":
    main()
