"""How closely `hpn solve --timeout T` ends at T, phase by phase.

Generates inputs that spend the limit in one phase each, runs each under
several limits and measures the whole process's wall time:
  grounding  a PDDL action of six parameters over 40 objects (40^6 instances);
  reading    a 300x300 grid in PDDL (8.8 MB: reading, translating, lowering
             and building the start state each take a few tenths of a second);
  hpn        a blocks problem of 400,000 init literals in .hpn (11 MB) and
             200 goals.
Writes the `timeout` section of docs/results.md (with --write).

  python3 bench/timeout_bench.py --hpn build/cli/hpn [--write]
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from results_md import table_section  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LIMITS = [0.5, 1, 2, 5, 10]


def grounding_inputs(d):
    objs = " ".join(f"o{i}" for i in range(40))
    dom = """(define (domain huge)
 (:requirements :strips :typing :negative-preconditions)
 (:types obj)
 (:predicates (r ?a ?b - obj) (s ?a - obj) (goal-reached))
 (:action big :parameters (?a ?b ?c ?d ?e ?f - obj)
   :precondition (and (s ?a) (not (s ?b)) (not (s ?c)) (not (s ?d)) (not (s ?e)) (not (s ?f)))
   :effect (and (s ?b) (r ?c ?d) (r ?e ?f)))
 (:action win :parameters () :precondition (and (r o1 o2) (r o3 o4) (s o5) (r o7 o7) (s o39))
   :effect (goal-reached)))
"""
    prob = f"(define (problem h1) (:domain huge) (:objects {objs} - obj) (:init (s o0)) (:goal (goal-reached)))\n"
    return write(d, "huge", dom, prob, "pddl")


def reading_inputs(d):
    n = 300
    cells = [f"x{x}y{y}" for x in range(n) for y in range(n)]
    adj = []
    for x in range(n):
        for y in range(n):
            for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                if 0 <= x + dx < n and 0 <= y + dy < n:
                    adj.append(f"(adj x{x}y{y} x{x + dx}y{y + dy})")
    dom = """(define (domain grid) (:requirements :strips :typing)
 (:types cell) (:predicates (adj ?a ?b - cell) (at ?c - cell) (visited ?c - cell))
 (:action step :parameters (?a ?b - cell) :precondition (and (at ?a) (adj ?a ?b))
   :effect (and (not (at ?a)) (at ?b) (visited ?b))))
"""
    prob = (f"(define (problem g) (:domain grid) (:objects {' '.join(cells)} - cell)\n (:init (at x0y0) "
            + " ".join(adj) + f")\n (:goal (and (visited x{n - 1}y{n - 1}) (visited x{n - 1}y0))))\n")
    return write(d, "grid", dom, prob, "pddl")


def hpn_inputs(d):
    n = 200000
    objs = ", ".join(f"b{i}" for i in range(n))
    init = "\n".join(f"init OnTable(b{i}), Clear(b{i})" for i in range(n))
    tower = " and ".join(f"On(b{i}, b{i + 1})" for i in range(0, 400, 2))
    prob = f"problem big for blocks\n\nobject {objs}: Block\n\ninit Holding() = nothing\n{init}\ngoal {tower}\n"
    dom = open(os.path.join(ROOT, "examples", "blocks", "domain.hpn")).read()
    return write(d, "blocks", dom, prob, "hpn")


def write(d, name, dom, prob, ext):
    dp, pp = os.path.join(d, f"{name}-domain.{ext}"), os.path.join(d, f"{name}-p.{ext}")
    open(dp, "w").write(dom)
    open(pp, "w").write(prob)
    return dp, pp


def run(hpn, dp, pp, limit):
    t = time.monotonic()
    r = subprocess.run([hpn, "solve", dp, pp, "--timeout", str(limit)], capture_output=True, text=True)
    wall = time.monotonic() - t
    phase = ""
    for line in r.stderr.splitlines():
        if "reached while" in line:
            phase = line.split("reached while ", 1)[1].replace(os.path.dirname(pp) + "/", "")
    return wall, r.returncode, phase


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--hpn", default=os.path.join(ROOT, "build", "cli", "hpn"))
    ap.add_argument("--write", action="store_true", help="write the timeout section of docs/results.md")
    a = ap.parse_args()
    rows, worst = [], 0.0
    with tempfile.TemporaryDirectory() as d:
        for what, make in (("grounding", grounding_inputs), ("reading", reading_inputs), ("hpn", hpn_inputs)):
            dp, pp = make(d)
            cells = []
            for limit in LIMITS:
                wall, code, phase = run(a.hpn, dp, pp, limit)
                over = (wall - limit) / limit * 100
                if code == 5:
                    worst = max(worst, over)
                cells.append(f"{wall:.2f} s ({over:+.0f}%), exit {code}" + (f", {phase}" if phase else ""))
                print(what, limit, cells[-1], flush=True)
            rows.append(f"| {what} | " + " | ".join(cells) + " |")
    intro = ("`python3 bench/timeout_bench.py --write`: the whole process's wall time under `--timeout T` "
             "(exit 5 is `limit`; the phase is the one E0811 names, none where the search or grounding "
             f"hit the limit). Worst overshoot of a `limit`: {worst:+.0f}%.")
    if a.write:
        table_section("timeout", "## --timeout: where the limit falls", intro,
                      ["input"] + [f"T = {t} s" for t in LIMITS], rows, after="ipc_all")


if __name__ == "__main__":
    main()
