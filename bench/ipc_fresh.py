#!/usr/bin/env python3
"""Freshly generated blocks, gripper, miconic and logistics instances
(bench/ipc_gen.py) of the shared instances' sizes, solved with the default
PDDL search; every plan checked by `hpn validate` and tests/pddl/validate.py:

  python3 bench/ipc_fresh.py BUILD_DIR [--seeds K] [--timeout S]

Writes the section between the ipc_fresh markers of docs/results.md."""
import os
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ipc_search import PDDL, arg, solve, valid  # noqa: E402
from results_md import table_section  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# (generator, domain folder, sizes as in ../shared/pddl, what the size counts)
DOMAINS = [("blocks", "blocks", (4, 6, 8, 9, 10, 12, 14, 17), "blocks"),
           ("gripper", "gripper", (4, 6, 10, 14, 18, 22, 32, 42), "balls"),
           ("miconic", "miconic", (1, 5, 10, 15, 20, 25, 30), "passengers"),
           ("logistics", "logistics00", (2, 3, 4, 5), "cities")]


def main():
    hpn = os.path.join(sys.argv[1], "cli", "hpn")
    seeds = int(arg("--seeds", 3))
    timeout = arg("--timeout", 30)
    command = "python3 bench/ipc_fresh.py build" + (f" --seeds {seeds}" if seeds != 3 else "") + \
        (f" --timeout {timeout:g}" if timeout != 30 else "")
    tmp = tempfile.mkdtemp()
    rows, runs, solved_all, valid_all = [], 0, 0, 0
    for gen, folder, sizes, unit in DOMAINS:
        dom = os.path.join(PDDL, folder, "domain.pddl")
        for n in sizes:
            walls, lengths, solved, ok = [], [], 0, 0
            for seed in range(1, seeds + 1):
                prob = os.path.join(tmp, f"{gen}-{n}-{seed}.pddl")
                with open(prob, "w") as f:
                    subprocess.run([sys.executable, os.path.join(ROOT, "bench", "ipc_gen.py"), gen, str(n), str(seed)],
                                   stdout=f, check=True)
                plan = prob + ".plan"
                status, wall, steps = solve(hpn, dom, prob, [], timeout, plan)
                walls.append(wall)
                if status == "solved":
                    solved += 1
                    lengths.append(steps)
                    ok += valid(hpn, dom, prob, plan)
            runs, solved_all, valid_all = runs + seeds, solved_all + solved, valid_all + ok
            med = statistics.median(lengths) if lengths else "-"
            rows.append(f"| {gen} | {n} {unit} | {solved}/{seeds} | {ok}/{solved} | {max(walls):.2f} | {med} |")
            print(rows[-1], flush=True)
    table_section("ipc_fresh", "### Freshly generated instances",
                  f"Measured by `{command}` (`--seeds {seeds}`, `--timeout {timeout:g}`): "
                  "instances of `bench/ipc_gen.py DOMAIN SIZE SEED` (seeds 1 to "
                  f"{seeds}) with the shared domain files, at the shared instances' "
                  "sizes, solved with the default PDDL search. Seconds: the slowest run's whole-process wall "
                  "time; valid: the solved runs whose plan both `hpn validate` and `tests/pddl/validate.py` "
                  f"accepted. Solved {solved_all} of {runs} runs; {valid_all} of those {solved_all} plans valid.",
                  ["domain", "size", "solved", "valid", "slowest s", "median length"], rows, after="ipc_search")


if __name__ == "__main__":
    main()
