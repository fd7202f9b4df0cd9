"""The geometric problems the redundancy and flat benches run: the examples
with a world, then variants 1..N of wash (bench/variants_gen.py) and of
clean_house (bench/house_gen.py), written to a temporary directory; and
one `hpn solve --json` run of one of them."""
import json
import os
import subprocess
import tempfile

import house_gen
import variants_gen

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLES = ("swap", "wash", "wash_all", "clean_house", "clean_and_tidy", "doorway")


def problems(with_examples, nvar):
    """(name, domain path, problem path) for each problem."""
    tmp = tempfile.mkdtemp()
    out = []
    for d in EXAMPLES if with_examples else ():
        out.append((f"examples/{d}", os.path.join(ROOT, "examples", d, "domain.hpn"),
                    os.path.join(ROOT, "examples", d, "problem.hpn")))
    for kind, gen, dom in (("wash", variants_gen, "wash"), ("house", house_gen, "clean_house")):
        for v in range(1, nvar + 1):
            path = os.path.join(tmp, f"{kind}{v}.hpn")
            with open(path, "w") as f:
                f.write(gen.problem(v))
            out.append((f"{kind} variant {v}", os.path.join(ROOT, "examples", dom, "domain.hpn"), path))
    return out


def solve(hpn, domain, problem, extra, timeout=60):
    """The run's JSON document; status "error" when it did not answer one."""
    try:
        p = subprocess.run([hpn, "solve", domain, problem, "--json", "--timeout", str(timeout), *extra],
                           capture_output=True, text=True, timeout=timeout + 30)
        return json.loads(p.stdout)
    except (subprocess.TimeoutExpired, json.JSONDecodeError):
        return {"status": "error", "stats": {}}
