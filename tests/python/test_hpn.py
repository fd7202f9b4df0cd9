#!/usr/bin/env python3
"""The Python module against the command line and its own contract
(docs/extending.md): hpn.solve gives `hpn solve --json`'s document on every
example, errors become exceptions with the diagnostics, Python built-ins and
Python worlds run (the examples' golden outputs in examples/python/golden/),
and exceptions in user code are failed calls or refused steps, never a crash.

    PYTHONPATH=BUILD/python python3 tests/python/test_hpn.py BUILD/cli/hpn SOURCE [--update]
"""
import glob
import json
import os
import re
import subprocess
import sys
import unittest

HPN = os.path.abspath(sys.argv[1]) if len(sys.argv) > 2 else None
SRC = os.path.abspath(sys.argv[2]) if len(sys.argv) > 2 else None
UPDATE = "--update" in sys.argv
if HPN:  # where `--plugin roads.so` finds the example plugin from any process
    os.environ["HPN_PLUGIN_PATH"] = os.path.join(os.path.dirname(HPN), "..", "lib", "hpn", "plugins")


def strip_timings(x):
    if isinstance(x, dict):
        return {k: strip_timings(v) for k, v in x.items() if k not in ("seconds", "peak_memory_mb")}
    if isinstance(x, list):
        return [strip_timings(v) for v in x]
    return x


def options_of(words):
    """`--fail-rate 0.25 --seed 3 --plugin roads.so` as hpn.solve's keywords."""
    kw, plugins, i = {}, [], 0
    while i < len(words):
        key = words[i][2:].replace("-", "_")
        if i + 1 < len(words) and not words[i + 1].startswith("--"):
            if key == "plugin":
                plugins.append(words[i + 1])
            else:
                kw[key] = words[i + 1]
            i += 2
        else:
            kw[key] = True
            i += 1
    return kw, plugins


def example_problems():
    for p in sorted(glob.glob(os.path.join(SRC, "examples", "*", "*.hpn"))):
        text = open(p).read()
        m = re.search(r"^problem \w+ for (\w+)", text, re.M)
        if not m:
            continue
        d = os.path.join(os.path.dirname(p), m.group(1) + ".hpn")
        if not os.path.exists(d):
            d = os.path.join(os.path.dirname(p), "domain.hpn")
        opts = re.search(r"#\s*hpn-test:(.*)", text)
        yield d, p, opts.group(1).split() if opts else []


def golden(name, actual):
    path = os.path.join(SRC, "examples", "python", "golden", name)
    if UPDATE:
        with open(path, "w") as f:
            f.write(actual)
    with open(path) as f:
        return f.read()


class SameDocumentAsCli(unittest.TestCase):
    def test_every_example(self):
        import hpn

        n = 0
        for d, p, words in example_problems():
            with self.subTest(problem=os.path.relpath(p, SRC)):
                cli = subprocess.run([HPN, "solve", "--json", d, p] + words, capture_output=True, text=True)
                kw, plugins = options_of(words)
                doc = hpn.solve(d, p, plugins=plugins, **kw)
                self.assertEqual(strip_timings(json.loads(cli.stdout)), strip_timings(doc))
                n += 1
        self.assertGreater(n, 30)

    def test_source_text_is_the_same_as_files(self):
        import hpn

        d, p = (os.path.join(SRC, "examples", "blocks", f) for f in ("blocks_hier.hpn", "sussman_flat.hpn"))
        by_path = hpn.solve(d, p)
        by_text = hpn.solve(open(d).read(), open(p).read())
        self.assertEqual(strip_timings(by_path), strip_timings(by_text))
        self.assertEqual(by_text["status"], "solved")


class Errors(unittest.TestCase):
    def wash(self):
        return [os.path.join(SRC, "examples", "wash", f) for f in ("domain.hpn", "problem.hpn")]

    def test_options_are_validated_as_on_the_command_line(self):
        import hpn

        for bad in ({"fail_rate": 2}, {"search": "dfs"}, {"no_such_option": 1}, {"json": True}):
            with self.subTest(options=bad), self.assertRaises(hpn.UsageError):
                hpn.solve(*self.wash(), **bad)

    def test_compile_errors_carry_diagnostics(self):
        import hpn

        with self.assertRaises(hpn.CompileError) as e:
            hpn.solve("domain x\nfluent F(: bool\n", "problem p for x\ngoal F()\n")
        d = e.exception.diagnostics[0]
        self.assertEqual((d["file"], d["line"], d["column"], d["code"]), ("domain.hpn", 2, 10, "E0101"))
        self.assertIn("domain.hpn:2:10: error:", str(e.exception))

    def test_a_plugin_that_cannot_be_loaded(self):
        import hpn

        with self.assertRaises(hpn.CompileError) as e:
            hpn.solve(*self.wash(), plugins=["./no_such_plugin.so"])
        self.assertEqual([d["code"] for d in e.exception.diagnostics], ["E0810"])
        self.assertIn("hpn: error: cannot load plugin './no_such_plugin.so'", str(e.exception))

    def test_limits_are_documents_not_exceptions(self):
        import hpn

        doc = hpn.solve(*self.wash(), max_expansions=1)
        self.assertEqual(doc["status"], "limit")

    def test_lint(self):
        import hpn

        ds = hpn.lint(os.path.join(SRC, "tests", "golden", "lint", "fail_builtin_call.hpn"))
        self.assertEqual([d["code"] for d in ds], ["E0404", "E0401", "E0402"])
        self.assertEqual([d for d in hpn.lint(*self.wash()) if d["severity"] == "error"], [])
        ds = hpn.lint("domain x\ntype T\nfluent F(t: T): bool\nfluent F(t: T): bool\n")
        self.assertEqual(ds[0]["code"], "E0307")


class PythonBuiltins(unittest.TestCase):
    @property
    def ROADS(self):
        return [os.path.join(SRC, "examples", "plugin", f) for f in ("roads.hpn", "trip.hpn")]

    def tearDown(self):
        import hpn

        for name in hpn.registered():
            hpn.unregister(name)

    def roads(self):
        sys.path.insert(0, os.path.join(SRC, "examples", "python"))
        import roads

        r = roads.Roads()
        r.register()
        return r

    def test_the_roads_in_python_plan_as_the_plugin_does(self):
        import hpn
        from show import show

        self.roads()
        doc = hpn.solve(*self.ROADS)
        text = show(doc)
        self.assertEqual(text, golden("roads.txt", text))
        cli = subprocess.run([HPN, "solve", *self.ROADS, "--plugin", "roads.so"], capture_output=True, text=True)
        self.assertEqual(re.sub(r" seconds=\S+", "", cli.stdout), text)

    def test_registered_signatures_are_linted(self):
        import hpn

        hpn.builtin("heft", "(t: Thing) -> real", fn=lambda t: 1.0)
        domain = "domain x\ntype Thing\nfluent Done(t: Thing): bool\noperator Do(T: Thing)\n  achieves Done(T)\n{\n  cost heft(T, T)\n}\n"
        ds = hpn.lint(domain)
        self.assertEqual([(d["code"], d["line"], d["column"]) for d in ds], [("E0401", 7, 8)])
        hpn.unregister("heft")
        self.assertEqual(hpn.lint(domain)[0]["code"], "E0303")

    def test_a_declared_builtin_without_implementation_is_an_error(self):
        import hpn

        with self.assertRaises(hpn.CompileError) as e:
            hpn.solve(*self.ROADS)
        self.assertEqual({d["code"] for d in e.exception.diagnostics}, {"E0416"})

    def test_the_kind_must_agree_with_the_declaration(self):
        import hpn

        self.roads()
        hpn.builtin("road", "(a: Town, b: Town) -> bool", kind="function", fn=lambda a, b: True)
        with self.assertRaises(hpn.CompileError) as e:
            hpn.solve(*self.ROADS)
        self.assertEqual([d["code"] for d in e.exception.diagnostics], ["E0415"])

    def test_exceptions_are_failed_calls(self):
        import hpn

        self.roads()

        def broken(a, b):
            raise ValueError("no map for " + a)

        hpn.builtin("road_km", "(a: Town, b: Town) -> real", fn=broken)
        doc = hpn.solve(*self.ROADS)
        self.assertEqual(doc["status"], "no-plan")
        self.assertIn("outside hpn: road_km: ValueError: no map for", doc["explanation"])
        hpn.builtin("road_km", "(a: Town, b: Town) -> real", fn=lambda a, b: "far")
        doc = hpn.solve(*self.ROADS)
        self.assertIn("expected a number, got 'far'", doc["explanation"])

    def test_a_primitive_that_raises_is_a_refused_step(self):
        import hpn

        self.roads()
        calls = []

        def drive(a, b):
            calls.append((a, b))
            if len(calls) == 1:
                raise RuntimeError("engine stalled")

        hpn.builtin("drive", "(from: Town, to: Town)", kind="primitive", fn=drive)
        doc = hpn.solve(*self.ROADS)
        self.assertEqual(doc["status"], "solved")
        self.assertEqual(doc["plan"][0]["ok"], False)
        self.assertEqual(doc["stats"]["replans"], 1)


class PythonWorlds(unittest.TestCase):
    def run_example(self, *args):
        env = dict(os.environ)
        r = subprocess.run([sys.executable, os.path.join(SRC, "examples", "python", "tidy.py"), *args],
                           capture_output=True, text=True, env=env)
        self.assertEqual(r.stderr, "")
        return r.stdout

    def test_tidy_in_the_shapely_world(self):
        out = self.run_example()
        self.assertEqual(out, golden("tidy.txt", out))
        self.assertIn("solved:", out)

    def test_faults_injected_from_python_are_replanned(self):
        out = self.run_example("--fault-rate", "0.3", "--seed", "1")
        self.assertEqual(out, golden("tidy_faults.txt", out))
        self.assertIn("[failed]", out)
        self.assertIn("solved:", out)

    def test_a_world_that_raises(self):
        import hpn

        sys.path.insert(0, os.path.join(SRC, "examples", "python"))
        from shapely_world import ShapelyWorld

        class Flaky(ShapelyWorld):
            def execute(self, name, args):
                if name == "place":
                    raise RuntimeError("the arm's controller crashed")
                return super().execute(name, args)

        here = os.path.join(SRC, "examples", "python")
        doc = hpn.solve(os.path.join(here, "domain.hpn"), os.path.join(here, "tidy.hpn"), world=Flaky(), max_replans=3)
        self.assertEqual(doc["status"], "failed")
        self.assertIn("RuntimeError: the arm's controller crashed", doc["explanation"])

    def test_the_readme_example(self):
        import hpn

        sys.path.insert(0, os.path.join(SRC, "examples", "python"))
        from shapely_world import ShapelyWorld

        here = os.path.join(SRC, "examples", "python")
        doc = hpn.solve(os.path.join(here, "domain.hpn"), os.path.join(here, "tidy.hpn"),
                        world=ShapelyWorld(fault_rate=0.2, seed=1))
        self.assertEqual((doc["status"], len(doc["plan"])), ("solved", 7))
        self.assertIn("len(doc[\"plan\"])  # ('solved', 7)", open(os.path.join(SRC, "README.md")).read())

    def test_a_world_needs_a_world_block(self):
        import hpn

        with self.assertRaises(hpn.CompileError):
            blocks = os.path.join(SRC, "examples", "blocks")
            hpn.solve(os.path.join(blocks, "domain.hpn"), os.path.join(blocks, "problem.hpn"), world=object())


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
