"""Running hpn and the checker on one problem, for the ctest driver
(run_examples.py) and the bench scripts (which add this folder to
sys.path):

  ok, message = solve_and_check(hpn, domain, problem, options)
  ok, message = check_document(problem, doc, options)
  tally = Tally(); tally.check(label, problem, doc, options); tally.summary()

The checker runs in this interpreter when it has shapely, else as
/usr/bin/python3 geo_check.py (Debian's python3-shapely)."""
import json
import os
import re
import subprocess
import sys

import world

HERE = os.path.dirname(os.path.abspath(__file__))
try:
    import geo_check
except ImportError:  # no shapely here
    geo_check = None


def domain_of(problem, text):
    """The domain beside a problem: `problem P for D` names D.hpn, else domain.hpn."""
    m = re.search(r"^\s*problem\s+\w+\s+for\s+(\w+)", text, re.M)
    here = os.path.dirname(problem)
    for name in ([m.group(1) + ".hpn"] if m else []) + ["domain.hpn"]:
        d = os.path.join(here, name)
        if os.path.exists(d) and os.path.abspath(d) != os.path.abspath(problem):
            return d
    return None


def slip_of(options):
    return float(options[options.index("--slip") + 1]) if "--slip" in options else 0.0


def has_world(problem):
    with open(problem) as f:
        return world.has_world(f.read())


def check_document(problem, doc, options=()):
    """The checker on a run's JSON document: (ok, message)."""
    slip = slip_of(list(options))
    if geo_check is None:
        p = subprocess.run(["/usr/bin/python3", os.path.join(HERE, "geo_check.py"), problem, "-", "--slip", str(slip)],
                           input=json.dumps(doc), capture_output=True, text=True)
        return p.returncode == 0, (p.stdout + p.stderr).strip()
    with open(problem) as f:
        text = f.read()
    ok, msg, _ = geo_check.check(text, doc, slip)
    return ok, msg


class Tally:
    """The checker on every run of a bench: how many it checked, which it
    rejected (each printed to stderr as it is found)."""

    def __init__(self):
        self.checked, self.rejected = 0, []

    def check(self, label, problem, doc, options=()):
        """Checks a run's document (skipped: no plan was run, or no world); True unless rejected."""
        if not doc or "plan" not in doc or not has_world(problem):
            return True
        ok, msg = check_document(problem, doc, options)
        self.checked += 1
        if not ok:
            self.rejected.append((label, msg))
            print(f"geo_check rejected {label}: {msg}", file=sys.stderr, flush=True)
        return ok

    def summary(self):
        text = f"tests/geo_check/geo_check.py checked {self.checked} runs: {len(self.rejected)} rejected"
        return text + "".join(f"; {label}: {msg}" for label, msg in self.rejected)


def solve(hpn, domain, problem, options, timeout=300):
    """The JSON document of `hpn solve --json`, or None with the reason."""
    # In the problem's folder, as `hpn test` runs a case: relative paths in options are the folder's.
    p = subprocess.run([os.path.abspath(hpn), "solve", os.path.abspath(domain), os.path.abspath(problem), "--json",
                        "--quiet", *options], capture_output=True, text=True, timeout=timeout,
                       cwd=os.path.dirname(os.path.abspath(problem)))
    try:
        return json.loads(p.stdout), ""
    except json.JSONDecodeError:
        return None, f"hpn exited {p.returncode} without a JSON document: {p.stderr.strip()[:300]}"


def solve_and_check(hpn, domain, problem, options):
    doc, why = solve(hpn, domain, problem, options)
    if doc is None:
        return False, why
    ok, msg = check_document(problem, doc, options)
    return ok, f"{doc['status']}, {msg}"
