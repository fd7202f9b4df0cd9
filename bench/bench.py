#!/usr/bin/env python3
"""Benchmarks behind docs/results.md.

  python3 bench/bench.py BUILD_DIR [--quick]
  python3 bench/bench.py BUILD_DIR --all [--old-build OLD_BUILD_DIR] [--dry-run]

Measures, with the Release build in BUILD_DIR: lint time of generated
domains (1k/10k/100k operators), PLAN on random blocks problems (flat and
hierarchical, 8 to 15 blocks: time, expansions, expansions per second, plan
length), the geometric examples end to end, and the cost of each built-in
(bench/builtins_bench). Writes docs/results.md: its header, these sections
and "Reading the numbers" (bench/results_notes.md), keeping the marked
sections the other scripts write; --quick runs small sizes only and prints
instead of writing (CI uses it so the script cannot rot).

--all regenerates every section: this script's own measurements first, then
each section script with the command its "Measured by" line names, in this
order (each step prints the section it regenerates): bench/paper_table,
ipc_search.py, ipc_fresh.py, clutter_bench.py, fits_bench.py (with
--old-build, against that baseline build; without it the comparison is
skipped and the section says so), plan_quality.py, redundancy.py,
flat_bench.py, faults_bench.py, lsp_bench.py, python_bench.py,
differential_sweep.py. The geometric scripts and the Python module's need
/usr/bin/python3 (Debian's python3-shapely; the interpreter the module was
built for). A failing step is reported and the rest still run; the exit
status is 1 if any failed. This takes hours (the fault runs and the
differential sweep are the longest); --dry-run prints the steps only.
"""
import argparse, json, os, random, re, statistics, subprocess, sys, tempfile, time, traceback

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


MINE = "python3 bench/bench.py build"  # the command the sections of this script name
LINT_TARGET = 0.5  # seconds for 10,000 operators (the front end's issue)
BB_FLAGS = ["--benchmark_repetitions=3", "--benchmark_report_aggregates_only=true"]
SHAPELY_PY = "/usr/bin/python3"  # Debian's python3-shapely; the interpreter the Python module is built for


def run(cmd, timeout=600):
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    return p, time.perf_counter() - t0


def lint_domain(n):
    k = max(10, n // 100)
    lines = ["domain big", "type Object"]
    lines += [f"fluent F{i}(o: Object): bool" for i in range(k)]
    for i in range(n):
        lines += [f"operator Op{i}(O: Object)", f"  achieves F{i % k}(O)", "{",
                  f"  pre 0: F{(i + 1) % k}(O) = false", f"  pre 1: F{(i + 7) % k}(O)",
                  f"  prim p{i}(O)", "}"]
    return "\n".join(lines) + "\n"


def random_config(n, rng):
    order = list(range(n))
    rng.shuffle(order)
    on = [-1] * n
    for i in range(1, n):
        if rng.random() < 0.5:
            on[order[i]] = order[i - 1]
    return on


def blocks_problem(n, seed, domain_name):
    rng = random.Random(seed)
    start, goal = random_config(n, rng), random_config(n, rng)
    name = lambda b: f"b{b}"
    def lits(on, clear):
        out = [f"OnTable({name(b)})" if on[b] < 0 else f"On({name(b)}, {name(on[b])})" for b in range(n)]
        if clear:
            out += [f"Clear({name(b)})" for b in range(n) if b not in on]
        return ", ".join(out)
    return (f"problem random{n}_{seed} for {domain_name}\nobject {', '.join(name(b) for b in range(n))}: Block\n"
            f"init Holding() = nothing, {lits(start, True)}\ngoal {lits(goal, False)}\n")


def solve_json(hpn, domain, problem, extra=()):
    p, wall = run([hpn, "solve", domain, problem, "--json", *extra], timeout=900)
    try:
        j = json.loads(p.stdout)
    except json.JSONDecodeError:
        j = {"status": f"error {p.returncode}", "stats": {}}
    return j, wall


def section_steps(build, old_build):
    """--all's steps after this script's own: (marker, title, command, environment additions), each
    command the one its section's "Measured by" line names."""
    py = sys.executable
    geo = SHAPELY_PY if os.path.exists(SHAPELY_PY) else sys.executable
    b = lambda name: os.path.join(ROOT, "bench", name)
    module = {"PYTHONPATH": os.path.join(build, "python")}
    return [
        ("paper_table", "The paper's domains, side by side", [geo, b("paper_table"), build], {}),
        ("ipc_search", "PDDL: IPC instances, informed search", [py, b("ipc_search.py"), build], {}),
        ("ipc_fresh", "Freshly generated instances", [py, b("ipc_fresh.py"), build], {}),
        ("clutter", "Cluttered retrieval", [py, b("clutter_bench.py"), build], {}),
        ("fits", "Placements that fit", [py, b("fits_bench.py"), build] + ([old_build] if old_build else []), {}),
        ("plan-quality", "Plan quality", [py, b("plan_quality.py"), build, "--problems", "50"], {}),
        ("redundancy", "Redundant steps on geometric problems",
         [geo, b("redundancy.py"), build, "--variants", "12"], {}),
        ("flat", "Flat plans", [geo, b("flat_bench.py"), build, "--variants", "12"], {}),
        ("faults-variants", "Faults on the examples and on generated variants",
         [py, b("faults_bench.py"), build, "--variants", "12", "--seeds", "20"], {}),
        ("lsp", "The language server", [py, b("lsp_bench.py"), build], {}),
        ("python", "Python built-ins", [geo, b("python_bench.py"), "--calls", "200000"], module),
        ("differential", "Differential harness",
         [geo, b("differential_sweep.py"), "--cases", "5000", "--seed", "100001"], module),
    ]


def shown(cmd, env):
    """A command as the sections name it: paths relative to the repository, `python3` for this interpreter."""
    rel = lambda a: os.path.relpath(a, ROOT) if os.path.isabs(a) and a.startswith(ROOT + os.sep) else a
    words = [a if a == SHAPELY_PY else "python3" if a == sys.executable else rel(a) for a in cmd]
    return " ".join([f"{k}={rel(v)}" for k, v in env.items()] + words)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("build")
    ap.add_argument("--quick", action="store_true", help="small sizes, print only")
    ap.add_argument("--all", action="store_true", help="regenerate every section of docs/results.md")
    ap.add_argument("--old-build", help="with --all: the baseline build for fits_bench.py's comparison")
    ap.add_argument("--dry-run", action="store_true", help="with --all: print the steps, run nothing")
    a = ap.parse_args()
    if (a.old_build or a.dry_run) and not a.all:
        ap.error("--old-build and --dry-run go with --all")
    if a.all and a.quick:
        ap.error("--all writes docs/results.md; --quick only prints")
    build = os.path.abspath(a.build)
    old_build = os.path.abspath(a.old_build) if a.old_build else None
    if not a.all:
        measure(build, a.quick)
        return
    steps = [("bench.py", "its own sections (lint, random blocks, geometric solves, built-in costs), the header "
              "and \"Reading the numbers\"",
              [sys.executable, os.path.abspath(__file__), build], {})] + section_steps(build, old_build)
    failed = []
    for k, (marker, title, cmd, env) in enumerate(steps, 1):
        print(f"== [{k}/{len(steps)}] regenerates {marker}: \"{title}\"\n   {shown(cmd, env)}", flush=True)
        if marker == "fits" and not old_build:
            print("   (no --old-build: the comparison against a baseline build is skipped)", flush=True)
        if a.dry_run:
            continue
        t0 = time.perf_counter()
        if k == 1:
            try:
                measure(build, False)
                rc = 0
            except Exception:  # reported, and the section scripts still run
                traceback.print_exc()
                rc = 1
        else:
            rc = subprocess.run(cmd, cwd=ROOT, env={**os.environ, **env}).returncode
        print(f"== [{k}/{len(steps)}] {marker}: {'done' if rc == 0 else f'FAILED (exit {rc})'} in "
              f"{time.perf_counter() - t0:.0f} s", flush=True)
        if rc:
            failed.append(marker)
    if failed:
        sys.exit(f"bench.py --all: failed: {', '.join(failed)}")


def measure(build, quick):
    hpn = os.path.join(build, "cli", "hpn")
    out = []
    tmp = tempfile.mkdtemp()

    lint_target = None
    # 1. Lint scaling.
    out.append("## Front end: lint of generated domains\n")
    out.append(f"Measured by `{MINE}`: `hpn lint` on generated domains; each operator has two preconditions "
               "at two levels and a primitive.\n")
    out.append(f"| operators | file size | seconds (median of {1 if quick else 3}) | operators per second |\n"
               "| --- | --- | --- | --- |")
    for n in ([1000] if quick else [1000, 10000, 100000]):
        path = os.path.join(tmp, f"big{n}.hpn")
        with open(path, "w") as f:
            f.write(lint_domain(n))
        times = []
        for _ in range(1 if quick else 3):
            p, t = run([hpn, "lint", path])
            assert p.returncode == 0, p.stderr[:500]
            times.append(t)
        t = statistics.median(times)
        out.append(f"| {n} | {os.path.getsize(path) // 1024} KiB | {t:.3f} | {n / t:,.0f} |")
        if n == 10000:
            lint_target = t
    if lint_target is not None:
        out.append(f"\nThe target for 10,000 operators, {LINT_TARGET:g} s: "
                   f"{'met' if lint_target <= LINT_TARGET else 'missed'} ({lint_target:.3f} s).")

    # 2. PLAN on random blocks problems.
    out.append("\n## Planner: random blocks problems\n")
    start = statistics.median(run([hpn, "help"])[1] for _ in range(5))
    out.append(f"Measured by `{MINE}`: `examples/blocks/domain.hpn` (flat) and `blocks_hier.hpn` (levels); "
               f"{2 if quick else 5} random problems per size "
               "(random start and goal towers); `--timeout 60`. Seconds, expansions, steps and PLAN calls are "
               f"medians over the solved runs; seconds is wall time, process start included ({start * 1000:.0f} ms: "
               "the median of 5 runs of `hpn help`). "
               "Expansions per second is the search's own rate: the expansions of all its runs (solved or "
               "stopped by the 200,000-expansion limit) over the sum of their `seconds` stat (planning and "
               "execution, without process start and parsing).\n")
    out.append("| blocks | domain | solved | seconds | expansions | expansions/s | steps | PLAN calls |\n"
               "| --- | --- | --- | --- | --- | --- | --- | --- |")
    sizes = [6, 8] if quick else [8, 10, 12, 15]
    for n in sizes:
        for dom, dname in (("domain.hpn", "blocks"), ("blocks_hier.hpn", "blocks_hier")):
            rows = []
            for seed in range(2 if quick else 5):
                path = os.path.join(tmp, f"b{n}_{seed}_{dname}.hpn")
                with open(path, "w") as f:
                    f.write(blocks_problem(n, seed, dname))
                extra = ["--timeout", "60"]
                j, wall = solve_json(hpn, os.path.join(ROOT, "examples", "blocks", dom), path, extra)
                rows.append((j["status"], wall, j["stats"]))
            ok = [r for r in rows if r[0] == "solved"]
            med = lambda f: statistics.median([f(r) for r in ok]) if ok else float("nan")
            rate = sum(r[2].get("expansions", 0) for r in rows) / max(sum(r[2].get("seconds", 0) for r in rows), 1e-9)
            out.append(f"| {n} | {dname} | {len(ok)}/{len(rows)} | {med(lambda r: r[1]):.3f} | "
                       f"{med(lambda r: r[2]['expansions']):,.0f} | {rate:,.0f} | "
                       f"{med(lambda r: r[2]['steps']):.0f} | {med(lambda r: r[2]['problems']):.0f} |")

    # 3. Geometric problems end to end.
    out.append("\n## Geometric world: whole solves\n")
    out.append(f"Measured by `{MINE}`: `hpn solve` with the options shown, one run each; seconds: whole-process "
               "wall time.\n")
    out.append("| problem | status | seconds | expansions | steps | replans |\n| --- | --- | --- | --- | --- | --- |")
    geo = [("examples/doorway/domain.hpn", "examples/doorway/problem.hpn", []),
           ("examples/doorway/domain.hpn", "examples/doorway/faults.hpn", ["--fail-rate", "0.2", "--seed", "4"]),
           ("examples/doorway/domain.hpn", "examples/doorway/slips.hpn", ["--slip", "0.05", "--seed", "2"]),
           ("examples/wash/domain.hpn", "examples/wash/problem.hpn", [])]
    if not quick:
        geo.append(("examples/doorway/domain.hpn", "bench/inputs/doorway_five.hpn", ["--max-expansions", "50000"]))
    for d, p, extra in geo:
        j, wall = solve_json(hpn, os.path.join(ROOT, d), os.path.join(ROOT, p), extra)
        s = j.get("stats", {})
        out.append(f"| `{p}` {' '.join(extra)} | {j['status']} | {wall:.2f} | {s.get('expansions', '-')} | "
                   f"{s.get('steps', '-')} | {s.get('replans', '-')} |")

    # 4. IPC instances: bench/ipc_search.py writes their section.

    # 5. Built-in costs.
    bb = os.path.join(build, "bench", "builtins_bench")
    if os.path.exists(bb):
        out.append("\n## Geometric world: cost of one built-in call\n")
        out.append("On `examples/wash/problem.hpn`'s world, the planner's memo tables bypassed (the world "
                   "is called directly). The suggesters keep Minkowski sums, and `suggest_paths` one path per "
                   "body and target, across calls: *cold* forgets them before each call (the first call in a "
                   f"state), *kept* is a later call. Measured by `{MINE}`, which runs `build/bench/builtins_bench "
                   f"{' '.join(BB_FLAGS)}`: Google Benchmark, the median of the repetitions.\n")
        out.append("| built-in | microseconds |\n| --- | --- |")
        p, _ = run([bb, "--benchmark_format=json"] + BB_FLAGS + (["--benchmark_min_time=0.01"] if quick else []))
        for b in json.loads(p.stdout)["benchmarks"]:
            if b.get("aggregate_name") == "median":
                out.append(f"| `{b['run_name'].replace('BM_', '')}` | {b['real_time'] / 1000 if b['time_unit'] == 'ns' else b['real_time']:.2f} |")

    text = "\n".join(out) + "\n"
    if quick:
        print(text)
        return
    header = (f"# Results\n\nMeasured on this project's {os.cpu_count()}-core machine with the Release build in "
              "`build`. Each section names the command that wrote it; all of them are "
              "regenerated, one after the other, by\n\n"
              "```\npython3 bench/bench.py build --all [--old-build OLD_BUILD]\n```\n\n"
              "(`--old-build`: the baseline build for the comparison in \"Placements that fit\"; `--dry-run` "
              "lists the steps and their commands without running them). `python3 bench/bench.py build` alone "
              "rewrites the sections measured by it (lint, random blocks, geometric solves, built-in costs) and "
              "\"Reading the numbers\". Seconds move with the machine's load; expansions, steps and plan lengths "
              "do not.\n\n")
    notes_path = os.path.join(ROOT, "bench", "results_notes.md")
    notes = open(notes_path).read() if os.path.exists(notes_path) else ""
    # The sections other scripts write (between <!-- NAME: begin --> and
    # <!-- NAME: end -->: bench/paper_table, ipc_search.py, clutter_bench.py,
    # plan_quality.py, ...) are kept as they are: those before this script's
    # part stay before it, those after its notes stay after them.
    results = os.path.join(ROOT, "docs", "results.md")
    old = open(results).read() if os.path.exists(results) else ""
    mine = old.find("## Front end: lint of generated domains")
    before, after = "", ""
    for m in re.finditer(r"<!-- ([\w-]+): begin -->.*?<!-- \1: end -->", old, re.S):
        if mine < 0 or m.start() < mine:
            before += m.group(0) + "\n\n"
        else:
            after += "\n" + m.group(0) + "\n"
    with open(results, "w") as f:
        f.write(header + before + text + "\n" + notes + after)
    print(text)


if __name__ == "__main__":
    main()
