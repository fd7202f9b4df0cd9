"""How closely `hpn solve --timeout T` ends at T, phase by phase.

Generates inputs that spend the limit in one phase each, runs each under
several limits and measures the whole process's wall time:
  grounding  a PDDL action of six parameters over 40 objects (40^6 instances);
  reading    a 300x300 grid in PDDL (8.8 MB: reading, translating, lowering
             and building the start state each take a few tenths of a second);
  hpn        a blocks problem of 400,000 init literals in .hpn (11 MB) and
             200 goals;
  steps      a .hpn chain of 10,000 operators, one plan step each (action
             elimination is quadratic in the plan's length);
  path       a PDDL path of 30,000 places (the greedy search restarts with
             landmarks after about two seconds);
  actions    a PDDL domain of 60,000 actions (reading and translating it).
Each cell is the median of three runs. Writes the `timeout` section of
docs/results.md (with --write).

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
LIMITS = [0, 0.3, 0.5, 1, 2, 3, 5, 10]
RUNS = 3  # a cell is the median of this many runs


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


def steps_inputs(d):
    n = 10000
    dom = ["domain relay\n\ntype Token\n\n"] + [f"fluent Stage{i}(t: Token): bool\n" for i in range(n + 1)]
    for i in range(n):
        dom.append(f"\noperator Pass{i}(T: Token)\n  achieves Stage{i + 1}(T)\n{{\n  pre: Stage{i}(T)\n"
                   f"  effect Stage{i}(T) = false\n  prim pass{i}(T)\n}}\n")
    prob = f"problem run for relay\n\nobject t: Token\n\ninit Stage0(t)\ngoal Stage{n}(t)\n"
    return write(d, "relay", "".join(dom), prob, "hpn")


def path_inputs(d):
    n = 30000
    dom = """(define (domain path) (:requirements :strips)
 (:predicates (here ?p) (next ?p ?q))
 (:action go :parameters (?p ?q) :precondition (and (here ?p) (next ?p ?q))
   :effect (and (not (here ?p)) (here ?q))))
"""
    places = " ".join(f"p{i}" for i in range(n + 1))
    nexts = " ".join(f"(next p{i} p{i + 1})" for i in range(n))
    prob = f"(define (problem walk) (:domain path) (:objects {places})\n (:init (here p0) {nexts})\n (:goal (here p{n})))\n"
    return write(d, "path", dom, prob, "pddl")


def actions_inputs(d):
    n = 60000
    preds = " ".join(f"(s{i} ?x)" for i in range(n + 1))
    acts = "\n".join(f" (:action move{i} :parameters (?x ?y) :precondition (and (s{i} ?x) (s{i} ?y))"
                     f" :effect (and (s{i + 1} ?x) (not (s{i} ?y))))" for i in range(n))
    dom = f"(define (domain ladder) (:requirements :strips)\n (:predicates {preds})\n{acts})\n"
    prob = f"(define (problem up) (:domain ladder) (:objects a b c) (:init (s0 a) (s0 b)) (:goal (s{n} a)))\n"
    return write(d, "ladder", dom, prob, "pddl")


def write(d, name, dom, prob, ext):
    dp, pp = os.path.join(d, f"{name}-domain.{ext}"), os.path.join(d, f"{name}-p.{ext}")
    open(dp, "w").write(dom)
    open(pp, "w").write(prob)
    return dp, pp


def run(hpn, dp, pp, limit):
    t = time.monotonic()
    try:
        r = subprocess.run([hpn, "solve", dp, pp, "--timeout", str(limit)], capture_output=True, text=True,
                           timeout=limit * 3 + 30)
    except subprocess.TimeoutExpired:
        return time.monotonic() - t, "killed", ""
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
        inputs = (("grounding", grounding_inputs), ("reading", reading_inputs), ("hpn", hpn_inputs),
                  ("steps", steps_inputs), ("path", path_inputs), ("actions", actions_inputs))
        for what, make in inputs:
            dp, pp = make(d)
            cells = []
            for limit in LIMITS:
                wall, code, phase = sorted((run(a.hpn, dp, pp, limit) for _ in range(RUNS)), key=lambda r: r[0])[RUNS // 2]
                if limit == 0:  # what starting, reading the files and exiting take
                    cells.append(f"{wall:.3f} s, exit {code}")
                    print(what, limit, cells[-1], flush=True)
                    continue
                over = (wall - limit) / limit * 100
                if code == 5:
                    worst = max(worst, over)
                cells.append(f"{wall:.2f} s ({over:+.0f}%), exit {code}" + (f", {phase}" if phase else ""))
                print(what, limit, cells[-1], flush=True)
            rows.append(f"| {what} | " + " | ".join(cells) + " |")
    intro = (f"`python3 bench/timeout_bench.py --write`: the whole process's wall time under `--timeout T`, the "
             f"median of {RUNS} runs (exit 5 is `limit`; the phase is the one E0811 names, none where the search "
             "or grounding hit the limit). T = 0 is the floor: starting the process, reading the files and "
             f"exiting. Worst overshoot of a `limit`: {worst:+.0f}%.")
    if a.write:
        table_section("timeout", "## --timeout: where the limit falls", intro,
                      ["input"] + [f"T = {t} s" for t in LIMITS], rows, after="ipc_all")


if __name__ == "__main__":
    main()
