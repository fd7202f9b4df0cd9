#!/usr/bin/env python3
"""hpn beside Fast Downward's lama-first on the public IPC collection
(aibasel/downward-benchmarks), both kept outside this repository. Never run
in CI.

The sweep is a list of independent jobs, one instance each; a job runs hpn
and lama-first one after the other (which goes first alternates by job) and
writes one TSV file. Run the jobs with GNU parallel (Debian's `parallel`) or
as a Slurm job array, then merge:

  bench/ipc_all.py plan --benchmarks DIR [--per-domain 3] [--domains a,b] -o JOBS
  bench/ipc_all.py run JOBS --hpn build/cli/hpn [--fd DOWNWARD_DIR] [--jobs 2] [--timeout 30]
  bench/ipc_all.py slurm JOBS --hpn ... --fd ... > sweep.sbatch; sbatch sweep.sbatch
  bench/ipc_all.py job JOBS INDEX --hpn ... --fd ...    (what each job runs)
  bench/ipc_all.py merge JOBS [--write] [--timeout S] [--parallel N]  (totals; --write: docs/results.md)

`plan` samples, from every folder, the smallest instances by file size (and
the domain file each needs, by Fast Downward's naming rules). A job records,
per planner: the status (solved, no-plan, limit, refused for an input hpn
does not read, error), the whole process's wall time, the plan's length and
cost, and whether the plan is valid (both planners' plans checked by
tests/pddl/validate.py, which shares no code with hpn, and hpn's also by
`hpn validate`). A "no-plan" from hpn where lama-first found a plan is a
false no-plan: `merge` lists every one. Without `--fd` the jobs run hpn
alone, and `merge --write` fills the section `ipc_read` (what hpn reads and
solves) instead of `ipc_all`.
"""
import argparse
import csv
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench"))
FIELDS = ["job", "domain", "problem", "planner", "status", "wall_s", "length", "cost", "valid", "note"]


def domain_file(folder, problem):
    """Fast Downward's rules (driver/util.py, find_domain_path)."""
    stem = problem[:-5] if problem.endswith(".pddl") else problem
    for name in ["domain.pddl", stem + "-domain.pddl", problem[:3] + "-domain.pddl", "domain_" + problem,
                 "domain-" + problem]:
        if os.path.exists(os.path.join(folder, name)):
            return name
    return None


def cmd_plan(a):
    jobs = []
    only = set(a.domains.split(",")) if a.domains else None
    for name in sorted(os.listdir(a.benchmarks)):
        folder = os.path.join(a.benchmarks, name)
        if not os.path.isdir(folder) or name.startswith(".") or (only and name not in only):
            continue
        probs = [f for f in os.listdir(folder) if f.endswith(".pddl") and "domain" not in f]
        probs.sort(key=lambda f: (os.path.getsize(os.path.join(folder, f)), f))
        for p in probs[: a.per_domain]:
            d = domain_file(folder, p)
            if d:
                jobs.append({"domain": name, "dir": folder, "domain_file": d, "problem": p})
    with open(a.output, "w") as f:
        for j in jobs:
            f.write(json.dumps(j) + "\n")
    print(f"{len(jobs)} jobs from {len({j['domain'] for j in jobs})} folders in {a.output}")


def plan_length_and_cost(plan_file):
    length, cost = 0, None
    with open(plan_file) as f:
        for line in f:
            s = line.strip()
            if s.startswith("("):
                length += 1
            elif s.startswith(";") and "cost" in s:
                try:
                    cost = float(s.split("=")[1].split()[0])
                except (IndexError, ValueError):
                    pass
    return length, cost if cost is not None else float(length)


def validate(dom, prob, plan):
    r = subprocess.run([sys.executable, os.path.join(ROOT, "tests", "pddl", "validate.py"), dom, prob, plan],
                       capture_output=True, text=True)
    return r.returncode == 0


def run_hpn(hpn, dom, prob, timeout, tmp):
    plan = os.path.join(tmp, "hpn.plan")
    t0 = time.monotonic()
    try:
        p = subprocess.run([hpn, "solve", dom, prob, "--quiet", "--timeout", str(timeout), "--plan-out", plan],
                           capture_output=True, text=True, timeout=timeout * 2 + 30)
    except subprocess.TimeoutExpired:
        return dict(status="limit", wall_s=time.monotonic() - t0, note="killed at twice the timeout")
    wall = time.monotonic() - t0
    codes = {0: "solved", 3: "no-plan", 4: "failed", 5: "limit", 1: "refused", 2: "error"}
    row = dict(status=codes.get(p.returncode, "error"), wall_s=wall)
    if p.returncode == 1:
        row["note"] = (p.stderr.strip().splitlines() or [""])[0][:200]
    if p.returncode == 3:
        row["note"] = " / ".join(p.stderr.strip().splitlines()[:3])[:300]
    if p.returncode == 0 and os.path.exists(plan):
        ok = validate(dom, prob, plan) and subprocess.run([hpn, "validate", dom, prob, plan],
                                                           capture_output=True).returncode == 0
        length, cost = plan_length_and_cost(plan)
        row.update(length=length, cost=cost, valid=ok)
    return row


def run_fd(fd, dom, prob, timeout, tmp):
    plan = os.path.join(tmp, "fd.plan")
    t0 = time.monotonic()
    try:
        p = subprocess.run([sys.executable, os.path.join(fd, "fast-downward.py"), "--plan-file", plan,
                            "--overall-time-limit", f"{int(timeout)}s", "--alias", "lama-first", dom, prob],
                           capture_output=True, text=True, timeout=timeout * 2 + 30, cwd=tmp)
    except subprocess.TimeoutExpired:
        return dict(status="limit", wall_s=time.monotonic() - t0, note="killed at twice the timeout")
    wall = time.monotonic() - t0
    # Fast Downward's exit codes (driver/returncodes.py): 0-3 a plan found, 10 and 11 unsolvable,
    # 12 unsolved by an incomplete search, 20-24 out of memory or time, 30-37 input or unsupported.
    codes = {10: "no-plan", 11: "no-plan", 12: "limit"}
    status = ("solved" if p.returncode <= 3 and os.path.exists(plan) else codes.get(p.returncode) or
              ("limit" if 20 <= p.returncode < 30 else "refused" if 30 <= p.returncode < 40 else "error"))
    row = dict(status=status, wall_s=wall)
    if status != "solved":
        row["note"] = f"exit {p.returncode}"
    if status == "solved" and os.path.exists(plan):
        length, cost = plan_length_and_cost(plan)
        row.update(length=length, cost=cost, valid=validate(dom, prob, plan))
    return row


def cmd_job(a):
    with open(a.jobs) as f:
        jobs = [json.loads(line) for line in f if line.strip()]
    j = jobs[a.index]
    dom = os.path.join(j["dir"], j["domain_file"])
    prob = os.path.join(j["dir"], j["problem"])
    out_dir = a.jobs + ".out"
    os.makedirs(out_dir, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="ipc-all-")
    order = [("hpn", run_hpn, a.hpn)] + ([("lama-first", run_fd, a.fd)] if a.fd else [])
    if a.index % 2:
        order.reverse()  # alternate which planner meets a warm cache first
    rows = []
    for name, fn, exe in order:
        row = fn(exe, dom, prob, a.timeout, tmp)
        row.update(job=a.index, domain=j["domain"], problem=j["problem"], planner=name)
        rows.append(row)
    with open(os.path.join(out_dir, f"{a.index:05d}.tsv"), "w", newline="") as f:
        w = csv.DictWriter(f, FIELDS, delimiter="\t", extrasaction="ignore")
        for r in rows:
            r["wall_s"] = round(r["wall_s"], 3)
            w.writerow(r)
    shutil.rmtree(tmp, ignore_errors=True)


def job_args(a):
    fd = f" --fd {os.path.abspath(a.fd)}" if a.fd else ""
    return f"--hpn {os.path.abspath(a.hpn)}{fd} --timeout {a.timeout}"


def cmd_run(a):
    if not shutil.which("parallel"):
        sys.exit("GNU parallel is not installed (apt-get install -y parallel)")
    with open(a.jobs) as f:
        n = sum(1 for line in f if line.strip())
    me = os.path.abspath(__file__)
    subprocess.run(["parallel", "--jobs", str(a.jobs_n), "--bar", f"{sys.executable} {me} job "
                    f"{os.path.abspath(a.jobs)} {{}} {job_args(a)}", ":::"] + [str(i) for i in range(n)],
                   check=True)


def cmd_slurm(a):
    with open(a.jobs) as f:
        n = sum(1 for line in f if line.strip())
    me = os.path.abspath(__file__)
    print("#!/bin/bash")
    print(f"#SBATCH --array=0-{n - 1}")
    print("#SBATCH --cpus-per-task=1")
    print(f"#SBATCH --time={int(a.timeout * 3 // 60) + 2}")
    print("#SBATCH --mem=8G")
    print(f"{sys.executable} {me} job {os.path.abspath(a.jobs)} $SLURM_ARRAY_TASK_ID {job_args(a)}")


def cmd_merge(a):
    rows = []
    out_dir = a.jobs + ".out"
    for name in sorted(os.listdir(out_dir)):
        with open(os.path.join(out_dir, name), newline="") as f:
            rows += list(csv.DictReader(f, FIELDS, delimiter="\t"))
    by = {}
    for r in rows:
        by.setdefault((r["domain"], r["problem"]), {})[r["planner"]] = r
    domains = sorted({d for d, _p in by})
    lines = []
    tot = dict(n=0, read=0, hpn=0, fd=0, false_np=0, invalid=0)
    ratios_t, ratios_l, walls_h, walls_f = [], [], [], []
    false = []
    for d in domains:
        inst = [v for (dd, _p), v in by.items() if dd == d]
        n = len(inst)
        read = sum(1 for v in inst if v.get("hpn", {}).get("status") != "refused")
        hs = sum(1 for v in inst if v.get("hpn", {}).get("status") == "solved")
        fs = sum(1 for v in inst if v.get("lama-first", {}).get("status") == "solved")
        tr, lr = [], []
        for v in inst:
            h, f = v.get("hpn", {}), v.get("lama-first", {})
            if h.get("status") == "solved" and h.get("valid") != "True":
                tot["invalid"] += 1
            if h.get("status") == "no-plan" and f.get("status") == "solved":
                false.append((d, h.get("problem"), h.get("note", "")))
            if h.get("status") == "solved" and f.get("status") == "solved":
                tr.append(float(h["wall_s"]) / max(float(f["wall_s"]), 1e-3))
                lr.append(float(h["cost"]) / max(float(f["cost"]), 1e-9) if float(f["cost"]) else 1.0)
                walls_h.append(float(h["wall_s"]))
                walls_f.append(float(f["wall_s"]))
        ratios_t += tr
        ratios_l += lr
        for k, x in (("n", n), ("read", read), ("hpn", hs), ("fd", fs)):
            tot[k] += x
        med = lambda xs: f"{statistics.median(xs):.2f}" if xs else "-"  # noqa: E731
        lines.append(f"| {d} | {n} | {read} | {hs} | {fs} | {med(tr)} | {med(lr)} |")
    tot["false_np"] = len(false)
    med = lambda xs: f"{statistics.median(xs):.2f}" if xs else "-"  # noqa: E731
    summary = (f"{tot['n']} instances from {len(domains)} folders: hpn read {tot['read']}, solved {tot['hpn']} "
               f"({tot['invalid']} plans invalid); lama-first solved {tot['fd']}; false no-plans "
               f"{tot['false_np']}. Where both solve ({len(ratios_t)}): median time ratio hpn/FD "
               f"{med(ratios_t)}, median cost ratio {med(ratios_l)}; median wall hpn {med(walls_h)} s, FD "
               f"{med(walls_f)} s.")
    # Why hpn did not read the others, and what stopped the runs it read.
    refused, stopped = {}, {}
    for v in by.values():
        h = v.get("hpn", {})
        if h.get("status") == "refused":
            why = h.get("note", "").split("error: ", 1)[-1]
            why = why.split(";")[0] if why.startswith("requirement") else why.split(",")[0]
            refused[why] = refused.get(why, 0) + 1
        elif h.get("status") not in ("solved", None):
            stopped[h["status"]] = stopped.get(h["status"], 0) + 1
    why = (" Not read: " + "; ".join(f"{n} {why}" for why, n in sorted(refused.items(), key=lambda x: -x[1]))
           + "." if refused else "")
    why += (" Of those read and not solved: " + ", ".join(f"{n} {s}" for s, n in sorted(stopped.items()))
            + "." if stopped else "")
    alone = not any("lama-first" in v for v in by.values())
    if alone:
        summary = (f"{tot['n']} instances from {len(domains)} folders: hpn read {tot['read']}, solved "
                   f"{tot['hpn']} ({tot['invalid']} plans invalid); median wall of a solved run "
                   f"{med([float(v['hpn']['wall_s']) for v in by.values() if v['hpn']['status'] == 'solved'])} s.")
    summary += why
    print(summary)
    for d, p, note in false:
        print(f"false no-plan: {d}/{p}: {note}")
    if a.write and alone:
        from results_md import write_section

        text = ["<!-- ipc_read: begin -->", "## The public IPC collection: what hpn reads and solves\n",
                f"`bench/ipc_all.py` (plan --per-domain {a.per_domain}, run --timeout {a.timeout:g} --jobs "
                f"{a.parallel} without --fd, merge --write) over aibasel/downward-benchmarks, hpn alone (for "
                "lama-first beside it: the section `ipc_all`, from a run with --fd).\n",
                summary + "\n", "| folder | instances | read | hpn solved |", "| --- | --- | --- | --- |"]
        text += ["| " + " | ".join(line.strip("| ").split(" | ")[:4]) + " |" for line in lines]
        text += ["<!-- ipc_read: end -->"]
        write_section("ipc_read", "\n".join(text) + "\n")
    elif a.write:
        from results_md import write_section

        text = ["<!-- ipc_all: begin -->", "## The public IPC collection beside lama-first\n",
                f"`bench/ipc_all.py` (plan --per-domain {a.per_domain}, run --timeout {a.timeout:g} --jobs {a.parallel}, merge "
                "--write) over aibasel/downward-benchmarks, with aibasel/downward built beside it; both "
                "outside the repository.\n", summary + "\n",
                "| folder | instances | read | hpn solved | lama-first solved | time ratio (median) | cost "
                "ratio (median) |", "| --- | --- | --- | --- | --- | --- | --- |"] + lines
        text += [""] + [f"* false no-plan: {d}/{p}" for d, p, _n in false] + ["<!-- ipc_all: end -->"]
        write_section("ipc_all", "\n".join(text) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("plan")
    p.add_argument("--benchmarks", required=True)
    p.add_argument("--per-domain", type=int, default=3)
    p.add_argument("--domains")
    p.add_argument("-o", "--output", required=True)
    for name in ("run", "slurm", "job"):
        q = sub.add_parser(name)
        q.add_argument("jobs")
        if name == "job":
            q.add_argument("index", type=int)
        q.add_argument("--hpn", required=True)
        q.add_argument("--fd", help="Fast Downward's checkout (built); without it, hpn alone")
        q.add_argument("--timeout", type=float, default=30)
        if name == "run":
            q.add_argument("--jobs", dest="jobs_n", type=int, default=2)
    m = sub.add_parser("merge")
    m.add_argument("jobs")
    m.add_argument("--write", action="store_true")
    m.add_argument("--per-domain", type=int, default=3)
    m.add_argument("--timeout", type=float, default=30, help="what the runs were given (for the text)")
    m.add_argument("--parallel", type=int, default=2, help="how many ran at once (for the text)")
    a = ap.parse_args()
    {"plan": cmd_plan, "run": cmd_run, "slurm": cmd_slurm, "job": cmd_job, "merge": cmd_merge}[a.cmd](a)


if __name__ == "__main__":
    main()
