#!/usr/bin/python3
"""The ctest entry `geo_check`: every example problem with a `world { }`
block (found by parsing every .hpn file under examples/, not from a list),
in each case `hpn test` runs of it (its `# hpn-test` lines), and the fault
runs `--fail-rate 0.25 --seed 1..5` of examples/doorway and examples/wash,
each solved with `hpn solve --json` and checked by geo_check.py:

  /usr/bin/python3 tests/geo_check/run_examples.py HPN SOURCE_DIR

Exits 0 when every run passes, 1 otherwise, 77 (skipped) without shapely."""
import glob
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

try:
    import shapely
except ImportError:
    print("skipped: the geometric plan checker needs shapely (Debian's python3-shapely; scripts/setup.sh)")
    sys.exit(77)
del shapely

import runs  # noqa: E402
import world  # noqa: E402


def cases(src):
    """(label, domain, problem, options) for every run to check."""
    out = []
    for p in sorted(glob.glob(os.path.join(src, "examples", "**", "*.hpn"), recursive=True)):
        with open(p) as f:
            text = f.read()
        if not world.has_world(text):
            continue
        d = runs.domain_of(p, text)
        if d is None:
            continue
        rel = os.path.relpath(p, src)
        tests = world.test_cases(text)
        for name, opts in tests:
            out.append((f"{rel}{' ' + name if name else ''} {' '.join(opts)}".strip(), d, p, opts))
    for ex in ("doorway", "wash"):
        d, p = (os.path.join(src, "examples", ex, f) for f in ("domain.hpn", "problem.hpn"))
        for seed in range(1, 6):
            opts = ["--fail-rate", "0.25", "--seed", str(seed)]
            out.append((f"examples/{ex}/problem.hpn {' '.join(opts)}", d, p, opts))
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    hpn, src = sys.argv[1:]
    failed = 0
    todo = cases(src)
    for label, d, p, opts in todo:
        ok, msg = runs.solve_and_check(hpn, d, p, opts)
        print(f"{'ok  ' if ok else 'FAIL'} {label}: {msg}", flush=True)
        failed += not ok
    print(f"{len(todo) - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
