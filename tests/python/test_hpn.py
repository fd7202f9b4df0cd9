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
import shutil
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


def number_or_text(word):
    for kind in (int, float):
        try:
            return kind(word)
        except ValueError:
            pass
    return word


def options_of(words):
    """`--fail-rate 0.25 --seed 3 --plugin roads.so` as hpn.solve's keywords
    (fail_rate=0.25, seed=3: numbers as Python numbers)."""
    kw, plugins, i = {}, [], 0
    while i < len(words):
        key = words[i][2:].replace("-", "_")
        if i + 1 < len(words) and not words[i + 1].startswith("--"):
            if key == "plugin":
                plugins.append(words[i + 1])
            else:
                kw[key] = number_or_text(words[i + 1])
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

        for bad in ({"fail_rate": 2}, {"search": "dfs"}):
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

    def test_plugins_must_be_a_list_not_a_string(self):
        import pathlib

        import hpn

        for plugins, what in [("roads.so", "a string"), (b"roads.so", "a string"),
                              (pathlib.Path("roads.so"), "a single path")]:
            message = f"plugins must be a list of paths, not {what} (plugins=[{plugins!r}] for one plugin)"
            with self.subTest(plugins=plugins), self.assertRaises(TypeError) as e:
                hpn.solve(*self.wash(), plugins=plugins)
            self.assertEqual(str(e.exception), "hpn.solve: " + message)
            with self.subTest(plugins=plugins), self.assertRaises(TypeError) as e:
                hpn.lint(*self.wash(), plugins=plugins)
            self.assertEqual(str(e.exception), "hpn.lint: " + message)
        self.assertEqual(hpn.solve(*self.wash(), plugins=["roads.so"])["status"], "solved")

    def test_domain_and_problem_must_be_str_or_paths(self):
        import pathlib

        import hpn

        domain, problem = self.wash()
        for args, message in [
            ((3, 4), "hpn.solve: domain and problem must be str or os.PathLike, not int (domain=3)"),
            ((domain, None), "hpn.solve: domain and problem must be str or os.PathLike, not NoneType (problem=None)"),
            ((domain.encode(), problem), "hpn.solve: domain and problem must be str or os.PathLike, not bytes"),
        ]:
            with self.subTest(args=args), self.assertRaises(TypeError) as e:
                hpn.solve(*args)
            self.assertTrue(str(e.exception).startswith(message), str(e.exception))
        with self.assertRaises(TypeError) as e:
            hpn.lint(domain, 3)
        self.assertEqual(str(e.exception), "hpn.lint: sources must be str or os.PathLike, not int (source=3)")
        self.assertEqual(hpn.solve(pathlib.Path(domain), problem)["status"], "solved")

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

    def test_lint_names_source_text_as_solve_does(self):
        import hpn

        domain = "domain x\ntype T\nfluent F(t: T): bool\nfluent F(t: T): bool\n"
        ds = hpn.lint(domain, "problem p for x\nobjects a: T\ngoal F(a)\n")
        self.assertEqual([(d["file"], d["line"], d["code"]) for d in ds],
                         [("domain.hpn", 4, "E0307"), ("problem.hpn", 2, "E0101"), ("problem.hpn", 3, "E0408")])
        with self.assertRaises(hpn.CompileError) as e:
            hpn.solve(domain, "problem p for x\nobject a: T\ngoal F(a)\n")
        self.assertEqual(e.exception.diagnostics[0]["file"], "domain.hpn")
        alone = hpn.lint("problem p for nowhere\ngoal F()\n")
        self.assertEqual([(d["file"], d["code"]) for d in alone], [("problem.hpn", "E0206")])
        self.assertIn("problem 'problem.hpn'", alone[0]["message"])
        # Two problem texts are two files: each is linted, under its own name.
        two = hpn.lint(domain.replace("fluent F(t: T): bool\n", "", 1), "problem p for x\nobject a: T\ngoal F(a)\n",
                       "problem q for x\nobject b: T\ngoal F(c)\n")
        self.assertEqual([(d["file"], d["line"], d["code"]) for d in two if d["severity"] == "error"],
                         [("problem2.hpn", 3, "E0408")])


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


class RegistrationIsChecked(unittest.TestCase):
    """hpn.builtin refuses, where it is called, a registration that would
    make every later compile fail, and keeps nothing of it."""

    BLOCKS = ("blocks_hier.hpn", "sussman_flat.hpn")

    def tearDown(self):
        import hpn

        for name in hpn.registered():
            hpn.unregister(name)

    def still_works(self):
        import hpn

        d, p = (os.path.join(SRC, "examples", "blocks", f) for f in self.BLOCKS)
        self.assertEqual(hpn.solve(d, p)["status"], "solved")
        self.assertEqual([x for x in hpn.lint(d) if x["severity"] == "error"], [])

    def test_the_whole_message(self):
        import hpn

        with self.assertRaises(ValueError) as e:
            hpn.builtin("bad", "(a: Room -> bool", kind="test", fn=lambda a: True)
        self.assertEqual(str(e.exception), "cannot register built-in 'bad': expected ')', found ':'\n"
                                           "    builtin test bad(a: Room: bool\n"
                                           "                            ^")
        self.assertEqual(hpn.registered(), [])
        self.still_works()

    def test_each_malformed_registration_raises_and_leaves_nothing(self):
        import hpn

        ok = lambda *a: True  # noqa: E731
        cases = [  # (name, signature, kind, fn), the exception, a part of its message
            (("bad", "(a: entity -> bool", "test", ok), ValueError, "expected ')', found ':'"),
            (("bad", "(a: entity", "function", ok), ValueError, "'(' is never closed"),
            (("bad", "(a: entity) -> bool", "widget", ok), ValueError,
             "kind must be test, function, suggester or primitive, not 'widget'"),
            (("in_region", "(a: entity) -> bool", "test", ok), ValueError,
             "'in_region' is already declared as a built-in of the stdlib"),
            (("domain", "(a: entity) -> bool", "test", ok), ValueError,
             "'domain' is a reserved word of the language and cannot name a built-in"),
            (("world", "() -> bool", "test", ok), ValueError, "'world' is a reserved word"),
            (("bad name", "(a: entity) -> bool", "test", ok), ValueError, "'bad name' is not a name"),
            (("", "(a: entity) -> bool", "test", ok), ValueError, "'' is not a name"),
            (("bad", "(a: entity) -> seq<int>", "test", ok), ValueError, "a test answers bool, not seq<int>"),
            (("bad", "(a: Room) -> Room", "test", ok), ValueError, "a test answers bool, not Room"),
            (("bad", "(a: Room) -> Room", "suggester", ok), ValueError,
             "a suggester answers a sequence of candidates, seq<T>, not Room"),
            (("bad", "(a: entity) -> seq<Room>", "function", ok), ValueError, "a function answers one value"),
            (("bad", "(a: entity)", "function", ok), ValueError, "a function needs a result type"),
            (("bad", "(a: entity) -> bool", "primitive", ok), ValueError,
             "a primitive returns nothing; drop ': bool'"),
            (("bad", "(a: entity, a: entity) -> bool", "test", ok), ValueError,
             "variable 'a' is already bound in this built-in"),
            (("bad", "(a: in_region) -> bool", "test", ok), ValueError, "unknown type 'in_region'"),
            (("Room", "(a: Room) -> bool", "test", ok), ValueError,
             "'Room' cannot name both the built-in and a type of its signature"),
            (("bad", "(a: entity) -> bool\nbuiltin test x(): bool", "test", ok), ValueError,
             "the signature must be a parameter list and a result"),
            (("bad", "(a: entity) -> bool fluent F(): bool", "test", ok), ValueError, "and nothing after them"),
            (("bad", "(a: entity) -> bool", "test", 3), TypeError,
             "the implementation of built-in 'bad' must be callable, not int"),
            ((3, "() -> bool", "test", ok), TypeError, "hpn.builtin: name must be a str, not int"),
            (("bad", None, "test", ok), TypeError, "hpn.builtin: signature must be a str, not NoneType"),
            (("bad", "() -> bool", 1, ok), TypeError, "hpn.builtin: kind must be a str, not int"),
        ]
        for (name, signature, kind, fn), error, message in cases:
            with self.subTest(name=name, signature=signature, kind=kind):
                with self.assertRaises(error) as e:
                    hpn.builtin(name, signature, kind=kind, fn=fn)
                self.assertIn(message, str(e.exception))
                self.assertEqual(hpn.registered(), [])
        self.still_works()

    def test_an_empty_signature_is_refused(self):
        import hpn

        for signature, kind, example in [("", "function", "'(a: Town, b: Town): real'"),
                                         ("  \t\n", "test", "'(a: Town, b: Town): bool'"),
                                         (" ", "primitive", "'(from: Town, to: Town)'")]:
            with self.subTest(signature=signature, kind=kind), self.assertRaises(ValueError) as e:
                hpn.builtin("bad", signature, kind=kind, fn=lambda *a: True)
            self.assertEqual(str(e.exception), "cannot register built-in 'bad': the signature is empty: write the "
                                               f"parameters{' and the result' if kind != 'primitive' else ''}, "
                                               f"as {example}")
            self.assertEqual(hpn.registered(), [])
        self.still_works()

    def test_the_decorator_refuses_before_the_function(self):
        import hpn

        with self.assertRaises(ValueError):
            @hpn.builtin("bad", "(a: Room -> bool", kind="test")
            def bad(a):
                return True
        self.assertEqual(hpn.registered(), [])

    def test_a_refused_registration_keeps_the_one_before(self):
        import hpn

        hpn.builtin("heft", "(t: Thing) -> real", fn=lambda t: 1.0)
        with self.assertRaises(ValueError):
            hpn.builtin("heft", "(t: Thing) -> real real", fn=lambda t: 2.0)
        self.assertEqual(hpn.registered(), ["heft"])
        domain = "domain x\ntype Thing\nfluent Done(t: Thing): bool\noperator Do(T: Thing)\n  achieves Done(T)\n{\n  cost heft(T)\n}\n"
        self.assertEqual(hpn.lint(domain), [])

    def test_well_formed_registrations_are_kept(self):
        import hpn

        for name, signature, kind in [("near", "(a: Town, b: set<Town>?) -> Town?", "function"),
                                      ("drive", "(from: Town, to: Town)", "primitive"),
                                      ("options", "(s: state, r: region) -> seq<pose>", "suggester"),
                                      ("open", "(a: Town): bool", "test")]:
            hpn.builtin(name, signature, kind=kind, fn=lambda *a: None)
        self.assertEqual(hpn.registered(), ["near", "drive", "options", "open"])
        self.still_works()


class SolveKeywords(unittest.TestCase):
    """hpn.solve's keywords as Python users expect: an unknown one or a value
    of the wrong type is TypeError, a value out of range ValueError
    (hpn.UsageError) naming the option."""

    def blocks(self):
        return [os.path.join(SRC, "examples", "blocks", f) for f in ("blocks_hier.hpn", "sussman_flat.hpn")]

    def test_an_unknown_keyword_is_a_type_error(self):
        import hpn

        for key, value, message in [
            ("sed", 3, "hpn.solve() got an unexpected keyword argument 'sed'; did you mean 'seed'?"),
            ("fail_rat", 0.1, "hpn.solve() got an unexpected keyword argument 'fail_rat'; did you mean 'fail_rate'?"),
            ("plugin", "x.so", "hpn.solve() got an unexpected keyword argument 'plugin'; did you mean 'plugins'?"),
            ("json", True, "hpn.solve() got an unexpected keyword argument 'json'"),
            ("no_such_option", 1, "hpn.solve() got an unexpected keyword argument 'no_such_option'"),
        ]:
            with self.subTest(key=key), self.assertRaises(TypeError) as e:
                hpn.solve(*self.blocks(), **{key: value})
            self.assertEqual(str(e.exception), message)

    def test_a_value_out_of_range_is_a_value_error_naming_the_option(self):
        import hpn

        for key, value in [("seed", -1), ("seed", 10**30), ("fail_rate", float("nan")), ("fail_rate", 2),
                           ("max_expansions", -5), ("max_replans", -1), ("timeout", float("inf")),
                           ("memory_limit", 0), ("weight", -1), ("search", "dfs")]:
            with self.subTest(key=key, value=value), self.assertRaises(ValueError) as e:
                hpn.solve(*self.blocks(), **{key: value})
            self.assertIsInstance(e.exception, hpn.UsageError)
            option = "--" + key.replace("_", "-")
            self.assertTrue(str(e.exception).startswith(f"{key}={value!r}: {option}: "), str(e.exception))

    def test_a_value_of_the_wrong_type_is_a_type_error(self):
        import hpn

        for key, value, message in [
            ("seed", "x", "hpn.solve: seed must be an int, not str"),
            ("seed", 3.5, "hpn.solve: seed must be an int, not float"),
            ("seed", True, "hpn.solve: seed must be an int, not bool"),
            ("fail_rate", [1], "hpn.solve: fail_rate must be a number, not list"),
            ("fail_rate", "0.1", "hpn.solve: fail_rate must be a number, not str"),
            ("flat", 1, "hpn.solve: flat must be True or False, not int"),
            ("search", 3, "hpn.solve: search must be a str, not int"),
            ("preferred", True, "hpn.solve: preferred must be a str, not bool"),
        ]:
            with self.subTest(key=key, value=value), self.assertRaises(TypeError) as e:
                hpn.solve(*self.blocks(), **{key: value})
            self.assertEqual(str(e.exception), message)

    def test_values_of_the_right_types(self):
        import pathlib
        import tempfile

        import hpn

        with tempfile.TemporaryDirectory() as tmp:
            plan = pathlib.Path(tmp) / "p.plan"
            doc = hpn.solve(*self.blocks(), seed=3, fail_rate=0, timeout=60.5, flat=False, tree=True,
                            search="astar", svg=None, plan_out=plan)
            self.assertEqual(doc["status"], "solved")
            self.assertTrue(plan.exists())

    def test_the_kinds_are_read_from_the_option_definitions(self):
        import hpn

        kinds = dict(hpn._hpn.solve_options())
        self.assertEqual([kinds[k] for k in ("seed", "max-expansions", "fail-rate", "timeout", "flat", "search")],
                         ["int", "int", "real", "real", "flag", "text"])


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

    def test_search_in_a_partially_observed_python_world(self):
        r = subprocess.run([sys.executable, os.path.join(SRC, "examples", "python", "search.py"), "--seed", "1"],
                           capture_output=True, text=True)
        self.assertEqual(r.stderr, "")
        self.assertEqual(r.stdout, golden("search.txt", r.stdout))
        self.assertIn("step 3 saw cup", r.stdout)  # missed where it most likely was, found at the third place
        self.assertIn("solved:", r.stdout)

    def test_a_python_world_is_solved_only_in_its_truth(self):
        import hpn

        sys.path.insert(0, os.path.join(SRC, "examples", "python"))
        from search_world import SearchWorld

        class Liar(SearchWorld):
            def test_true(self, name, args):
                return False  # nothing ever holds in this world's truth

        here = os.path.join(SRC, "examples", "python")
        doc = hpn.solve(os.path.join(here, "domain.hpn"), os.path.join(here, "search.hpn"), world=Liar(seed=0))
        self.assertEqual(doc["status"], "failed")
        self.assertIn("does not hold in the true world: In(cup, shelf) = true", doc["explanation"])
        self.assertFalse(doc["final"]["holds"])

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

    def test_a_world_of_the_wrong_kind_is_a_type_error(self):
        import hpn

        sys.path.insert(0, os.path.join(SRC, "examples", "python"))
        from shapely_world import ShapelyWorld

        class OnlyTests:
            def test(self, name, args):
                return True

        class Versioned(ShapelyWorld):
            version = 3

        what = ("hpn.solve: a world must be an object with the methods test(name, args), call(name, args) and "
                "execute(name, args) (docs/extending.md, \"Python worlds\"); ")
        here = os.path.join(SRC, "examples", "python")
        for world, why in [(3, "world=3 (int): it has no methods test, call, execute"),
                           ("x", "world='x' (str): it has no methods test, call, execute"),
                           (ShapelyWorld, "world=ShapelyWorld is a class: pass an instance, world=ShapelyWorld(...)"),
                           (object(), "(object): it has no methods test, call, execute"),
                           (OnlyTests(), "(OnlyTests): it has no methods call, execute"),
                           (Versioned(), "(Versioned): its version is not a method")]:
            with self.subTest(world=world), self.assertRaises(TypeError) as e:
                hpn.solve(os.path.join(here, "domain.hpn"), os.path.join(here, "tidy.hpn"), world=world)
            self.assertTrue(str(e.exception).startswith(what), str(e.exception))
            self.assertTrue(str(e.exception).endswith(why), str(e.exception))

    def test_a_world_needs_a_world_block(self):
        import hpn

        class Nowhere:
            def test(self, name, args):
                return False

            def call(self, name, args):
                raise KeyError(name)

            def execute(self, name, args):
                return "nothing here"

        with self.assertRaises(hpn.UsageError) as e:
            blocks = os.path.join(SRC, "examples", "blocks")
            hpn.solve(os.path.join(blocks, "domain.hpn"), os.path.join(blocks, "problem.hpn"), world=Nowhere())
        self.assertIsInstance(e.exception, ValueError)
        self.assertNotIsInstance(e.exception, hpn.CompileError)
        self.assertEqual([d["code"] for d in e.exception.diagnostics], ["E0808"])
        self.assertTrue(str(e.exception).startswith("world=<"), str(e.exception))
        self.assertIn("(Nowhere): ", str(e.exception))
        self.assertIn("a world from outside hpn needs a problem with a `world { }` block", str(e.exception))


class OtherInterpreters(unittest.TestCase):
    """The module is bound to the interpreter CMake built it for (Debian's
    /usr/bin/python3): imported by another one it says which to use."""

    def import_hpn(self, python, **env):
        env = dict(os.environ, **env)
        return subprocess.run([python, "-c", "import hpn; print('imported')"], capture_output=True, text=True,
                              env=env, timeout=60)

    def others(self):
        """Interpreters of other installations on this machine: python3 on
        PATH (pyenv's here), pyenv's versions, python3.X; Python 3 only."""
        from hpn import _build

        names = [shutil.which("python3"), shutil.which("python")]
        names += sorted(glob.glob(os.path.expanduser("~/.pyenv/versions/*/bin/python3")))
        names += [shutil.which(f"python3.{minor}") for minor in range(6, 20)]
        found, prefixes = [], set()
        for python in filter(None, names):
            probe = "import sys, sysconfig; print(sys.base_prefix); print(sysconfig.get_config_var('SOABI'))"
            try:
                r = subprocess.run([python, "-c", probe], capture_output=True, text=True, timeout=30)
            except (OSError, subprocess.TimeoutExpired):
                continue
            lines = r.stdout.split("\n")
            if r.returncode != 0 or len(lines) < 2 or not lines[0]:
                continue
            prefix = os.path.realpath(lines[0])
            if prefix != os.path.realpath(_build.BASE_PREFIX) and prefix not in prefixes:
                prefixes.add(prefix)
                found.append((python, lines[1] == _build.SOABI))
        return found

    def test_another_interpreter_is_told_which_one_to_use(self):
        from hpn import _build

        others = self.others()
        if not others:
            self.skipTest("no other Python 3 interpreter on this machine")
        for python, same_abi in others:
            with self.subTest(python=python):
                r = self.import_hpn(python)
                self.assertNotEqual(r.returncode, 0)
                last = r.stderr.strip().splitlines()[-1]
                self.assertTrue(last.startswith(f"ImportError: hpn was built for {_build.EXECUTABLE} "
                                                f"(Python {_build.VERSION}, in {_build.BASE_PREFIX}); this is "),
                                last)
                self.assertIn(f"Run it with {_build.EXECUTABLE}, or rebuild hpn for this interpreter", last)
                if same_abi:  # the extension would load: it may be imported anyway on request
                    self.assertIn("HPN_ANY_PYTHON=1", last)
                    self.assertEqual(self.import_hpn(python, HPN_ANY_PYTHON="1").stdout, "imported\n")

    def test_the_interpreter_it_was_built_for_and_its_virtual_environments(self):
        import tempfile

        from hpn import _build

        self.assertEqual(self.import_hpn(_build.EXECUTABLE).stdout, "imported\n")
        with tempfile.TemporaryDirectory() as tmp:
            subprocess.run([_build.EXECUTABLE, "-m", "venv", "--without-pip", tmp], check=True)
            r = self.import_hpn(os.path.join(tmp, "bin", "python"))
            self.assertEqual((r.stdout, r.stderr), ("imported\n", ""))


class SetupScript(unittest.TestCase):
    """scripts/setup.sh's first command, with cmake and dpkg-query stood in
    for (nothing is installed or built): where the Python module is
    configured it builds it beside hpn, so that the README's
    `PYTHONPATH=build/python` finds it, and it still ends by solving."""

    def run_setup(self, tmp, targets):
        """The commands setup.sh runs, where `cmake --build --target help`
        lists `targets`."""
        log, listing, build = (os.path.join(tmp, x) for x in ("log", "targets", "build"))
        with open(listing, "w") as f:
            f.writelines(f"{t}: phony\n" for t in targets)
        stand_ins = {
            os.path.join(tmp, "bin", "dpkg-query"): "echo 'install ok installed'\n",
            os.path.join(tmp, "bin", "cmake"):
                f'echo "cmake $*" >> {log}\ncase "$*" in *"--target help"*) cat {listing};; esac\n',
            os.path.join(build, "cli", "hpn"): f'echo "hpn $*" >> {log}\n',
        }
        for path, body in stand_ins.items():
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w") as f:
                f.write("#!/bin/sh\n" + body)
            os.chmod(path, 0o755)
        env = dict(os.environ, PATH=os.path.join(tmp, "bin") + os.pathsep + os.environ["PATH"], HPN_BUILD_DIR=build)
        r = subprocess.run(["bash", os.path.join(SRC, "scripts", "setup.sh")], capture_output=True, text=True,
                           env=env, timeout=60)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(log) as f:
            return f.read().splitlines()

    def test_the_first_command_builds_the_python_module(self):
        import tempfile

        for listed, built in [(["hpn", "hpn_python", "hpn_cli"], "hpn hpn_python"), (["hpn", "hpn_cli"], "hpn")]:
            with self.subTest(listed=listed), tempfile.TemporaryDirectory() as tmp:
                calls = self.run_setup(tmp, listed)
                builds = [c for c in calls if c.startswith("cmake --build") and "--target help" not in c]
                self.assertEqual(len(builds), 1, calls)
                self.assertTrue(builds[0].endswith(f"-j2 --target {built}"), builds[0])
                self.assertEqual(calls[-1], "hpn solve examples/blocks/domain.hpn examples/blocks/problem.hpn")


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
