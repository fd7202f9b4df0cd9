#!/usr/bin/env python3
"""Mutation testing: plants, one at a time, the kinds of bug a user would
suffer, and checks that the README's test command (the whole suite through
ctest) fails on each. Never run in CI: each mutant rebuilds and runs the
suite (about 3 minutes on 2 cores).

  python3 bench/mutation.py BUILD_DIR [--only NAME,NAME] [--write]

BUILD_DIR is a configured build of this source tree (scripts/setup.sh
--test makes one). Each mutant is a text replacement that must match its
file exactly once; the file is restored afterwards, whatever happens, and
the tree rebuilt. A mutant is *killed* when ctest fails, and the script
names the tests that failed; one that survives is a gap in the suite.
--write puts the table into docs/testing.md (between its mutation markers).
Refuses to run when a file it would plant into has uncommitted changes.
"""
import os
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# name, file, what the bug is, the text, its replacement.
MUTANTS = [
    ("collision", "stdlib/geo_exec.cc", "a motion through a fixed obstacle is no longer refused",
     "if (!geometry::path_clear(fixed_, fp, path, {}, 0.005, 0.01, &owner)) {",
     "if (false) {"),
    ("ground-actions", "planner/grounding.cc", "progression's ground task drops every fourth action",
     "        t.actions.push_back(std::move(a));",
     "        static int n = 0;\n        if (++n % 4) t.actions.push_back(std::move(a));"),
    ("world-preconditions", "planner/symbolic_world.cc",
     "the symbolic world executes a primitive whose preconditions do not hold",
     "    if (!task.holds(p, world)) {",
     "    if (false && !task.holds(p, world)) {"),
    ("validator-preconditions", "frontend/pddl_plan.cc",
     "hpn validate accepts a PDDL step whose atom precondition does not hold",
     "      if (state.count(t) == static_cast<size_t>(l.negated))",
     "      if (false && state.count(t) == static_cast<size_t>(l.negated))"),
    ("eager-dead-ends", "planner/eager_search.cc",
     "the dead-end test counts a literal a side effect may set as unreachable, and never asks for confirmation",
     "    judged_ = judged_ || cache_.side_effect_may_set(lit);",
     "    if (cache_.side_effect_may_set(lit) && depth > 0) return false;"),
    ("unconfirmed-judgement", "planner/search.cc",
     "a judged no-plan is reported without the search that confirms it",
     "  if (r.status != PlanStatus::kNoPlan || !r.judged) {",
     "  if (true) {"),
    ("silent-verifier", "ir/verify.cc", "the IR verifier accepts every module",
     "std::vector<std::string> verify_module(const Module& m) {\n",
     "std::vector<std::string> verify_module(const Module& m) {\n  if (m.operators.size() < SIZE_MAX) return {};\n"),
]


def run(cmd, **kw):
    return subprocess.run(cmd, cwd=ROOT, text=True, capture_output=True, **kw)


def build(build_dir):
    r = run(["cmake", "--build", build_dir, "-j2"])
    return r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]


def suite(build_dir):
    """The README's test command on an up-to-date build: ctest over everything."""
    r = run(["ctest", "--test-dir", build_dir, "-j2"])
    failed = re.findall(r"^\s*\d+ - (\S+) \((?:Failed|Timeout|SEGFAULT|Subprocess aborted|Exception)\)",
                        r.stdout, re.M)
    return r.returncode, failed


def plant(name, path, old, new, build_dir):
    full = os.path.join(ROOT, path)
    with open(full) as f:
        text = f.read()
    if text.count(old) != 1:
        return {"name": name, "verdict": "not planted", "note": f"the text matches {text.count(old)} times"}
    t0 = time.monotonic()
    try:
        with open(full, "w") as f:
            f.write(text.replace(old, new))
        ok, log = build(build_dir)
        if not ok:
            return {"name": name, "verdict": "killed", "note": "does not compile", "seconds": time.monotonic() - t0}
        code, failed = suite(build_dir)
        verdict = "killed" if code != 0 else "SURVIVED"
        note = ", ".join(failed[:6]) + (f" and {len(failed) - 6} more" if len(failed) > 6 else "")
        return {"name": name, "verdict": verdict, "note": note or ("" if code == 0 else f"ctest exit {code}"),
                "seconds": time.monotonic() - t0}
    finally:
        with open(full, "w") as f:
            f.write(text)


def write_section(rows, killed, total, command):
    path = os.path.join(ROOT, "docs", "testing.md")
    with open(path) as f:
        doc = f.read()
    body = (f"<!-- mutation: begin -->\nMeasured by `{command}`: {killed} of {total} planted bugs make the "
            "suite fail.\n\n| mutant | the bug | verdict | failing tests |\n| --- | --- | --- | --- |\n" +
            "\n".join(rows) + "\n<!-- mutation: end -->")
    if "<!-- mutation: begin -->" in doc:
        doc = re.sub(r"<!-- mutation: begin -->.*<!-- mutation: end -->", lambda _: body, doc, flags=re.S)
    else:
        doc = doc.rstrip("\n") + "\n\n## Mutation testing\n\n" + body + "\n"
    with open(path, "w") as f:
        f.write(doc)


def main():
    if len(sys.argv) < 2 or sys.argv[1].startswith("-"):
        sys.exit(__doc__)
    build_dir = os.path.abspath(sys.argv[1])
    only = set(sys.argv[sys.argv.index("--only") + 1].split(",")) if "--only" in sys.argv else None
    mutants = [m for m in MUTANTS if only is None or m[0] in only]
    dirty = run(["git", "status", "--porcelain", "--"] + sorted({m[1] for m in mutants})).stdout.strip()
    if dirty:
        sys.exit(f"uncommitted changes in files a mutant plants into:\n{dirty}")
    ok, log = build(build_dir)
    if not ok:
        sys.exit("the unmutated tree does not build:\n" + log)
    code, failed = suite(build_dir)
    if code != 0:
        sys.exit(f"the unmutated suite fails ({', '.join(failed)}): nothing to measure")
    results = []
    try:
        for name, path, what, old, new in mutants:
            r = plant(name, path, old, new, build_dir)
            r["what"] = what
            results.append(r)
            print(f"{r['verdict']:8} {name}: {what} ({r.get('note', '')}; {r.get('seconds', 0):.0f} s)", flush=True)
    finally:
        build(build_dir)  # the unmutated binaries again
    killed = sum(r["verdict"] == "killed" for r in results)
    print(f"{killed} of {len(results)} killed")
    if "--write" in sys.argv:
        rows = [f"| {r['name']} | {r['what']} | {r['verdict']} | {r.get('note', '')} |" for r in results]
        write_section(rows, killed, len(results), "python3 bench/mutation.py build --write")
    sys.exit(0 if killed == len(results) else 1)


if __name__ == "__main__":
    main()
