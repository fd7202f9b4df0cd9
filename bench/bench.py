#!/usr/bin/env python3
"""Benchmarks behind docs/results.md.

  python3 bench/bench.py BUILD_DIR [--quick]

Measures, with the Release build in BUILD_DIR: lint time of generated
domains (1k/10k/100k operators), PLAN on random blocks problems (flat and
hierarchical, 8 to 15 blocks: time, expansions, expansions per second, plan
length), the geometric examples end to end, and the cost of each built-in
(bench/builtins_bench). Writes docs/results.md; --quick runs small sizes
only and prints instead of writing (CI uses it so the script cannot rot).
"""
import json, os, random, re, statistics, subprocess, sys, tempfile, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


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


def main():
    build = sys.argv[1]
    quick = "--quick" in sys.argv
    hpn = os.path.join(build, "cli", "hpn")
    out = []
    tmp = tempfile.mkdtemp()

    # 1. Lint scaling.
    out.append("## Front end: lint of generated domains\n")
    out.append("Each operator has two preconditions at two levels and a primitive.\n")
    out.append("| operators | file size | seconds (median of 3) | operators per second |\n| --- | --- | --- | --- |")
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

    # 2. PLAN on random blocks problems.
    out.append("\n## Planner: random blocks problems\n")
    out.append("`examples/blocks/domain.hpn` (flat) and `blocks_hier.hpn` (levels); 5 random problems per size "
               "(random start and goal towers); `--timeout 60`. Seconds, expansions, steps and PLAN calls are "
               "medians over the solved runs; seconds is wall time, process start (about 12 ms) included. "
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
                   "state), *kept* is a later call. Google Benchmark, median of repetitions.\n")
        out.append("| built-in | microseconds |\n| --- | --- |")
        p, _ = run([bb, "--benchmark_format=json", "--benchmark_repetitions=3",
                    "--benchmark_report_aggregates_only=true"] + (["--benchmark_min_time=0.01"] if quick else []))
        for b in json.loads(p.stdout)["benchmarks"]:
            if b.get("aggregate_name") == "median":
                out.append(f"| `{b['run_name'].replace('BM_', '')}` | {b['real_time'] / 1000 if b['time_unit'] == 'ns' else b['real_time']:.2f} |")

    text = "\n".join(out) + "\n"
    if quick:
        print(text)
        return
    header = ("# Results\n\nMeasured on this project's 2-core machine with the Release build, by\n\n"
              "```\npython3 bench/bench.py build\n```\n\n(the numbers move by up to 2x with machine load).\n\n")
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
