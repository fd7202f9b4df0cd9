#!/usr/bin/env python3
"""Placements that fit: examples/fits solved (status, steps against the
least possible, seconds), and, given a second build (say, of the commit
before a change to the suggesters), every geometric example timed with both
and their outputs compared:

  python3 bench/fits_bench.py BUILD_DIR [BASELINE_BUILD_DIR] [--flags "OPTIONS"]

Seconds are the best of 5 whole-process runs. --flags are given to this
build only in the comparison (`--peephole off` against a build that
predates the peephole, so that the suggesters alone are compared). The
section names the commit each build was configured from (CMakeCache.txt's
source directory, `git describe`), and counts the examples whose output is
the same. Without BASELINE_BUILD_DIR the comparison is skipped, and the
section says so. Writes the section between the fits markers of
docs/results.md."""
import glob
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from results_md import write_section  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The least number of steps each problem can be solved in (no-plan: none).
LEAST = {"exact_bin": 2, "slot": 4, "diamond": 2, "lengthwise": 2, "blocked": 4, "walled_bin": 2, "no_fit": None,
         "home_bin": None}


RUNS = 5


def source_commit(build):
    """The commit of the source tree `build` was configured from, as `git describe --always --dirty`
    says it now (the tree may have moved on since the build), or None when it cannot tell."""
    try:
        with open(os.path.join(build, "CMakeCache.txt")) as f:
            src = next(line.split("=", 1)[1].strip() for line in f if line.startswith("CMAKE_HOME_DIRECTORY:"))
        p = subprocess.run(["git", "-C", src, "describe", "--always", "--dirty"], capture_output=True, text=True)
        return p.stdout.strip() or None
    except (OSError, StopIteration):
        return None


def best_of(hpn, dom, prob, n=RUNS, flags=()):
    times, out = [], None
    for _ in range(n):
        t = time.perf_counter()
        out = subprocess.run([hpn, "solve", dom, prob, *flags], capture_output=True, text=True)
        times.append(time.perf_counter() - t)
    return min(times), out


def main():
    flags = sys.argv[sys.argv.index("--flags") + 1].split() if "--flags" in sys.argv else []
    args = [a for i, a in enumerate(sys.argv) if a != "--flags" and (i == 0 or sys.argv[i - 1] != "--flags")]
    hpn = os.path.join(args[1], "cli", "hpn")
    base = os.path.join(args[2], "cli", "hpn") if len(args) > 2 else None
    out = ["<!-- fits: begin -->", "## Placements that fit", "",
           f"Measured by `python3 bench/fits_bench.py build{' OLD_BUILD' if base else ''}"
           f"{' --flags ' + repr(' '.join(flags)) if flags else ''}`: the problems of "
           "`examples/fits` (exact fits, a turned slot, a plank turned onto a shallow shelf, PDDLStream's "
           f"continuous_tamp *blocked* in 2-D, a walled bin, a bin nothing fits). Seconds: best of {RUNS} runs. *Least steps*: the fewest a plan can take, "
           "set by hand in the script (`LEAST`), not measured.", "",
           "| problem | status | steps | least steps | seconds |", "| --- | --- | --- | --- | --- |"]
    dom = os.path.join(ROOT, "examples", "fits", "domain.hpn")
    for prob in sorted(glob.glob(os.path.join(ROOT, "examples", "fits", "*.hpn"))):
        name = os.path.basename(prob)[:-4]
        if name == "domain":
            continue
        secs, p = best_of(hpn, dom, prob)
        last = p.stdout.strip().splitlines()[-1]
        status = last.split(":")[0]
        steps = last.split("steps=")[1].split()[0]
        least = LEAST.get(name)
        out.append(f"| `{name}` | {status} | {steps} | {least if least is not None else '-'} | {secs:.3f} |")
    if not base:
        out += ["", "No baseline build was given, so the geometric examples were not compared with one "
                "(`python3 bench/fits_bench.py build OLD_BUILD` does)."]
    else:
        name = lambda b: f"`{source_commit(b)}`" if source_commit(b) else "an unknown commit"
        out += ["", "The geometric examples (`examples/{swap,wash,wash_all,clean_house,clean_and_tidy,doorway}`, "
                "`bench/inputs/doorway_five.hpn`) with this build" + (f" (`{' '.join(flags)}`)" if flags else "") +
                f" ({name(args[1])}) and the baseline ({name(args[2])}), in one session, the baseline first on each problem; *same* means "
                "the output is identical apart from `seconds`.", "",
                "| problem | baseline s | this build s | ratio | output |", "| --- | --- | --- | --- | --- |"]
        probs = []
        for d in ("swap", "wash", "wash_all", "clean_house", "clean_and_tidy", "doorway"):
            for prob in sorted(glob.glob(os.path.join(ROOT, "examples", d, "*.hpn"))):
                if not prob.endswith("domain.hpn"):
                    probs.append((os.path.join(ROOT, "examples", d, "domain.hpn"), prob))
        probs.append((os.path.join(ROOT, "examples", "doorway", "domain.hpn"),
                      os.path.join(ROOT, "bench", "inputs", "doorway_five.hpn")))
        n_same, worst = 0, 0.0
        for d, prob in probs:
            t0, a = best_of(base, d, prob)
            t1, b = best_of(hpn, d, prob, flags=flags)
            same = a.stdout.split("seconds=")[0] == b.stdout.split("seconds=")[0]
            n_same += same
            worst = max(worst, t1 / t0)
            out.append(f"| `{os.path.relpath(prob, ROOT)}` | {t0:.3f} | {t1:.3f} | {t1 / t0:.2f} | "
                       f"{'same' if same else 'different'} |")
        out += ["", f"Same output on {n_same} of {len(probs)}; the highest ratio {worst:.2f}."]
    out.append("<!-- fits: end -->")
    write_section("fits", "\n".join(out) + "\n", after="clutter")
    print("\n".join(out))


if __name__ == "__main__":
    main()
