#!/usr/bin/env python3
"""Cluttered retrieval in harder layouts (bench/clutter_layouts_gen.py: open,
wall, corner, shelf, doorways) with examples/swap's domain and the default
search, for 10, 25 and 40 obstructions:

  python3 bench/clutter_layouts_bench.py BUILD_DIR [--seeds K] [--sizes 10,25,40] [--layouts a,b]

Each run gets --timeout 10 (10 and 25 obstructions) or 30 (40), issue 34's
targets, and is replayed by the independent geometric checker
(tests/geo_check). Writes the clutter_layouts section of docs/results.md
(success, the slowest solved run and the peak memory per layout and size,
then every run) and its plot, docs/clutter_layouts.svg: the share solved and
the median seconds of the solved runs against the number of obstructions,
one line per layout."""
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tests", "geo_check"))
from results_md import table_section  # noqa: E402
from runs import Tally  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LAYOUTS = ("open", "wall", "corner", "shelf", "doorways")
COLOURS = ("#264653", "#2a9d8f", "#e9c46a", "#f4a261", "#e76f51")


def arg(name, default):
    return sys.argv[sys.argv.index(name) + 1] if name in sys.argv else default


def plot(outcome, sizes, layouts, path):
    """Two panels: share solved (0-100%) and median seconds of solved runs."""
    w, h, pad = 360, 240, 40
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{2 * w + 40}" height="{h + 70}" '
           f'viewBox="0 0 {2 * w + 40} {h + 70}" font-family="sans-serif" font-size="11">',
           '<rect width="100%" height="100%" fill="white"/>']
    top = max([1.0] + [statistics.median(o["times"]) for o in outcome.values() if o["times"]])

    def x(i, left):
        return left + pad + i * (w - 2 * pad) / max(1, len(sizes) - 1)

    for panel, (title, value, ymax, unit) in enumerate(
            [("solved", lambda o: 100.0 * o["solved"] / o["runs"], 100.0, "%"),
             ("median seconds, solved runs", lambda o: statistics.median(o["times"]) if o["times"] else None,
              top, "s")]):
        left = panel * (w + 20)
        out.append(f'<text x="{left + w / 2}" y="16" text-anchor="middle">{title}</text>')
        out.append(f'<rect x="{left + pad}" y="{pad}" width="{w - 2 * pad}" height="{h - pad}" fill="none" '
                   'stroke="#999"/>')
        for k in range(5):
            v = ymax * k / 4
            y = h - (h - pad) * k / 4
            out.append(f'<text x="{left + pad - 4}" y="{y + 4:.1f}" text-anchor="end">{v:.3g}{unit}</text>')
        for i, n in enumerate(sizes):
            out.append(f'<text x="{x(i, left):.1f}" y="{h + 14}" text-anchor="middle">{n}</text>')
        for li, layout in enumerate(layouts):
            pts = []
            for i, n in enumerate(sizes):
                o = outcome.get((layout, n))
                v = value(o) if o else None
                if v is not None:
                    pts.append(f"{x(i, left):.1f},{h - (h - pad) * v / ymax:.1f}")
            if pts:
                out.append(f'<polyline points="{" ".join(pts)}" fill="none" stroke="{COLOURS[li]}" '
                           'stroke-width="2"/>')
        out.append(f'<text x="{left + w / 2}" y="{h + 30}" text-anchor="middle">obstructions</text>')
    for li, layout in enumerate(layouts):
        out.append(f'<text x="{40 + li * 90}" y="{h + 56}" fill="{COLOURS[li]}">&#9632; {layout}</text>')
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def main():
    hpn = os.path.join(sys.argv[1], "cli", "hpn")
    seeds = int(arg("--seeds", "5"))
    sizes = [int(s) for s in arg("--sizes", "10,25,40").split(",")]
    layouts = [s for s in arg("--layouts", ",".join(LAYOUTS)).split(",")]
    domain = os.path.join(ROOT, "examples", "swap", "domain.hpn")
    tmp = tempfile.mkdtemp()
    rows, tally, outcome = [], Tally(), {}
    for layout in layouts:
        for n in sizes:
            limit = 30 if n >= 40 else 10
            for seed in range(1, seeds + 1):
                path = os.path.join(tmp, f"{layout}_{n}_{seed}.hpn")
                with open(path, "w") as f:
                    subprocess.run([sys.executable, os.path.join(ROOT, "bench", "clutter_layouts_gen.py"), layout,
                                    str(n), str(seed)], stdout=f, check=True)
                t0 = time.monotonic()
                p = subprocess.run([hpn, "solve", domain, path, "--timeout", str(limit), "--peak-memory", "--json",
                                    "--quiet"], capture_output=True, text=True)
                wall = time.monotonic() - t0
                doc = json.loads(p.stdout)
                tally.check(f"{layout} {n} {seed}", path, doc)
                s = doc["stats"]
                o = outcome.setdefault((layout, n), {"runs": 0, "solved": 0, "times": [], "mb": 0})
                o["runs"] += 1
                o["mb"] = max(o["mb"], s["peak_memory_mb"])
                if doc["status"] == "solved":
                    o["solved"] += 1
                    o["times"].append(wall)
                rows.append(f"| {layout} | {n} | {seed} | {doc['status']} | {wall:.2f} | {s['expansions']} | "
                            f"{s['steps']} | {round(s['peak_memory_mb'])} |")
                print(rows[-1], file=sys.stderr, flush=True)
    summary = "; ".join(f"*{layout}* {n}: {o['solved']}/{o['runs']}" +
                        (f" (slowest {max(o['times']):.1f} s)" if o["times"] else "") + f", {round(o['mb'])} MB"
                        for (layout, n), o in outcome.items())
    plot(outcome, sizes, layouts, os.path.join(ROOT, "docs", "clutter_layouts.svg"))
    command = "python3 bench/clutter_layouts_bench.py build" + (f" --seeds {seeds}" if seeds != 5 else "") + \
        (" --sizes " + arg("--sizes", "") if "--sizes" in sys.argv else "") + \
        (" --layouts " + arg("--layouts", "") if "--layouts" in sys.argv else "")
    table_section("clutter_layouts", "## Cluttered retrieval near walls, in corners, shelves and doorways",
                  f"Measured by `{command}`: problems of `bench/clutter_layouts_gen.py LAYOUT N SEED` with "
                  "`examples/swap/domain.hpn` and the default search, `--timeout 10` for 10 and 25 "
                  "obstructions and 30 for 40 (issue 34's targets: all solved in 10 s, 95% in 30 s, under "
                  "1 GiB). Seconds are whole-process wall time; MB the peak resident set. Per layout and size: "
                  f"{summary}. {tally.summary()}. Plot: [clutter_layouts.svg](clutter_layouts.svg).",
                  ["layout", "obstructions", "seed", "status", "seconds", "expansions", "steps", "peak MB"], rows,
                  after="clutter")


if __name__ == "__main__":
    main()
