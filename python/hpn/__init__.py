"""hpn from Python: solve and lint exactly as the command line does, built-ins
written in Python, and worlds written in Python. docs/extending.md is the guide.

    import hpn
    doc = hpn.solve("examples/wash/domain.hpn", "examples/wash/problem.hpn", seed=3)
    doc["status"]          # 'solved', the same document as `hpn solve --json`

    @hpn.builtin("road_km", "(a: Town, b: Town) -> real", kind="function")
    def road_km(a, b): ...
"""
import difflib
import json
import numbers
import operator
import os
import tempfile


def _check_interpreter():
    """ImportError, naming the interpreter hpn was built for, when another
    one imports it: the extension is that interpreter's, and so are the
    packages the examples use (Debian's python3-shapely). A virtual
    environment of that interpreter is that interpreter."""
    try:
        from . import _build
    except ImportError:  # not laid out by CMake: nothing to compare with
        return
    import platform
    import sys
    import sysconfig

    same_abi = (sysconfig.get_config_var("SOABI") or "") == _build.SOABI
    if same_abi and os.path.realpath(sys.base_prefix) == os.path.realpath(_build.BASE_PREFIX):
        return
    if same_abi and os.environ.get("HPN_ANY_PYTHON") == "1":
        return
    this = sys.executable or "this interpreter"
    anyway = (f"; or set HPN_ANY_PYTHON=1 to import it anyway, since both speak {_build.SOABI}"
              if same_abi else "")
    raise ImportError(
        f"hpn was built for {_build.EXECUTABLE} (Python {_build.VERSION}, in {_build.BASE_PREFIX}); this is "
        f"{this} (Python {platform.python_version()}, in {sys.base_prefix}). Run it with {_build.EXECUTABLE}, "
        f"or rebuild hpn for this interpreter (cmake -S . -B build -DPython_EXECUTABLE={this}, with "
        f"pybind11 and its headers){anyway}")


_check_interpreter()

# Installed (PREFIX/lib/pythonX.Y/dist-packages/hpn), the stdlib's preludes
# are PREFIX/share/hpn/stdlib; from a build tree hpn finds them in the source.
_installed_stdlib = os.path.normpath(os.path.join(os.path.dirname(__file__), *[".."] * 4, "share", "hpn", "stdlib"))
if "HPN_STDLIB" not in os.environ and os.path.isdir(_installed_stdlib):
    os.environ["HPN_STDLIB"] = _installed_stdlib

from . import _hpn  # noqa: E402
from ._hpn import Ref  # noqa: E402

__all__ = ["solve", "lint", "builtin", "unregister", "registered", "Ref", "Error", "CompileError", "UsageError"]


class Error(Exception):
    """hpn refused the input. `diagnostics` holds them as dicts (file, line,
    column, severity, code, message); str(e) is the text hpn prints."""

    def __init__(self, text, diagnostics=()):
        super().__init__(text.rstrip("\n"))
        self.diagnostics = list(diagnostics)


class CompileError(Error):
    """The domain or problem has errors (the command line's exit code 1)."""


class UsageError(Error, ValueError):
    """An option hpn does not know, or a value out of range (exit code 2)."""


def _is_text(source):
    return not isinstance(source, os.PathLike) and "\n" in source


def _check_source(caller, what, name, source):
    """TypeError unless `source` is a str (a path or source text) or a path
    object of a str path."""
    if isinstance(source, str) or (isinstance(source, os.PathLike) and isinstance(os.fspath(source), str)):
        return
    raise TypeError(f"{caller}: {what} must be str or os.PathLike, not {type(source).__name__} "
                    f"({name}={_short_repr(source)})")


def _plugin_paths(caller, plugins):
    """The paths of `plugins`, a list of paths; TypeError for one path given
    alone, which would otherwise be read character by character."""
    if isinstance(plugins, (str, bytes)):
        raise TypeError(f"{caller}: plugins must be a list of paths, not a string "
                        f"(plugins=[{plugins!r}] for one plugin)")
    if isinstance(plugins, os.PathLike):
        raise TypeError(f"{caller}: plugins must be a list of paths, not a single path "
                        f"(plugins=[{plugins!r}] for one plugin)")
    return [os.fspath(x) for x in plugins]


def _read(source):
    with open(os.fspath(source), encoding="utf-8", errors="surrogateescape") as f:
        return f.read()


# hpn.solve's keywords: `hpn solve`'s options with `_` for `-`, but for those
# hpn.solve sets itself (--json) or takes as its own argument (--plugin).
_OPTIONS = {name.replace("-", "_"): kind for name, kind in _hpn.solve_options()
            if name not in ("help", "json", "plugin")}
_WORLD_METHODS = ("test", "call", "execute")
_WORLD_OPTIONAL = ("setup", "home", "version", "fingerprint")


def _unexpected(key):
    close = difflib.get_close_matches(key, list(_OPTIONS) + ["world", "plugins"], n=1)
    hint = f"; did you mean '{close[0]}'?" if close else ""
    return TypeError(f"hpn.solve() got an unexpected keyword argument '{key}'{hint}")


def _word(key, value):
    """The command line's word for one keyword's value, None for the
    default; TypeError when the value has the wrong type (the option's own
    definition judges its range)."""
    kind = _OPTIONS.get(key)
    if kind is None:
        raise _unexpected(key)
    if value is None:
        return None
    if kind == "flag":
        if not isinstance(value, bool):
            raise TypeError(f"hpn.solve: {key} must be True or False, not {type(value).__name__}")
        return "" if value else None
    if kind in ("int", "real") and not isinstance(value, bool):
        try:
            return str(operator.index(value))  # an int, or a NumPy integer
        except TypeError:
            if kind == "real" and isinstance(value, numbers.Real):
                return repr(float(value))
    elif kind == "text" and isinstance(value, (str, os.PathLike)) and isinstance(os.fspath(value), str):
        return os.fspath(value)
    want = {"int": "an int", "real": "a number", "text": "a str"}[kind]
    raise TypeError(f"hpn.solve: {key} must be {want}, not {type(value).__name__}")


def _words(options):
    words = []
    for key, value in options.items():
        word = _word(key, value)
        if word is not None:
            words += ["--" + key.replace("_", "-")] + ([word] if word else [])
    return words


def _world(world):
    """`world` itself, once it looks like a world (docs/extending.md)."""
    what = "a world must be an object with the methods test(name, args), call(name, args) and " \
        "execute(name, args) (docs/extending.md, \"Python worlds\")"
    if isinstance(world, type):
        raise TypeError(f"hpn.solve: {what}; world={world.__name__} is a class: pass an instance, "
                        f"world={world.__name__}(...)")
    missing = [m for m in _WORLD_METHODS if not callable(getattr(world, m, None))]
    uncallable = [m for m in _WORLD_OPTIONAL if hasattr(world, m) and not callable(getattr(world, m))]
    if missing or uncallable:
        why = [f"it has no method{'s' if len(missing) > 1 else ''} {', '.join(missing)}"] if missing else []
        why += [f"its {m} is not a method" for m in uncallable]
        raise TypeError(f"hpn.solve: {what}; world={_short_repr(world)} ({type(world).__name__}): "
                        + ", and ".join(why))
    return world


def _short_repr(x):
    r = repr(x)
    return r if len(r) <= 60 else r[:57] + "..."


def solve(domain, problem, *, world=None, plugins=(), **options):
    """Plans and executes `problem` in `domain` and returns what
    `hpn solve --json` prints, as a dict. `domain` and `problem` are paths,
    or source text (a str with a newline in it). Options are the command
    line's with `_` for `-`: seed=3, fail_rate=0.1, slip=0.02, flat=True,
    max_expansions=1000, timeout=5, max_replans=10, search="astar", ...
    `world`: an object implementing the world interface (docs/extending.md),
    for a problem with a `world { }` block. `plugins`: a list of shared
    libraries of built-ins, as --plugin. A run that ends no-plan, failed or
    at a limit is a document like any other (its "status" says so); input
    errors raise CompileError. A domain, problem or plugins of the wrong
    type, an unknown keyword, a value of the wrong type or a world that is
    none raise TypeError; a value out of range UsageError (a ValueError)
    naming the option, and so does a world for a problem without a
    `world { }` block."""
    for name, source in (("domain", domain), ("problem", problem)):
        _check_source("hpn.solve", "domain and problem", name, source)
    plugin_paths = _plugin_paths("hpn.solve", plugins)
    words = _words(options)
    refused = _hpn.option_error(words)
    if refused:
        raise UsageError(_which_option(options, refused))
    if world is not None:
        world = _world(world)
    texts = _is_text(domain) or _is_text(problem)
    d = (domain if _is_text(domain) else _read(domain)) if texts else os.fspath(domain)
    p = (problem if _is_text(problem) else _read(problem)) if texts else os.fspath(problem)
    code, out, err, diagnostics = _hpn.solve(d, p, texts, words, plugin_paths, world)
    if code == 2:
        raise UsageError(err, diagnostics)
    if code == 1 and world is not None and _usage_only(diagnostics):
        raise UsageError(f"world={_short_repr(world)} ({type(world).__name__}): {err}", diagnostics)
    if code == 1:
        raise CompileError(err, diagnostics)
    return json.loads(out)


def _usage_only(diagnostics):
    """Whether the errors are all usage errors (E0808), as a world given for
    a problem without a `world { }` block: the pipeline reports it with the
    input's errors, but it is the call that is wrong, not the input."""
    errors = [d["code"] for d in diagnostics if d["severity"] == "error"]
    return bool(errors) and all(code == "E0808" for code in errors)


def _which_option(options, err):
    """The option layer's message for a refused value, led by the keyword
    that holds it: "seed=-1: --seed: -1 is not an integer in [0, ...]"."""
    for key, value in options.items():
        one = _hpn.option_error(_words({key: value}))
        if one:
            return f"{key}={value!r}: {one}"
    return err


def lint(*sources, plugins=()):
    """The diagnostics `hpn lint --json` prints for these files (a domain,
    problems), as a list of dicts; source text (a str with a newline) is
    linted as domain.hpn or problem.hpn, the names its diagnostics give, as
    hpn.solve's (a second text of the same kind is problem2.hpn, and so on).
    Registered Python built-ins count as declared."""
    for s in sources:
        _check_source("hpn.lint", "sources", "source", s)
    plugin_paths = _plugin_paths("hpn.lint", plugins)
    with tempfile.TemporaryDirectory() as tmp:
        files = []  # a plugin that cannot be loaded raises ValueError
        texts = {"domain": 0, "problem": 0}
        for s in sources:
            if _is_text(s):
                kind = "problem" if s.lstrip().startswith("problem") else "domain"
                texts[kind] += 1
                path = os.path.join(tmp, f"{kind}{texts[kind] if texts[kind] > 1 else ''}.hpn")
                with open(path, "w", encoding="utf-8") as f:
                    f.write(s)
                files.append(path)
            else:
                files.append(os.fspath(s))
        diagnostics, _text = _hpn.lint(files, plugin_paths)
        return [_untemp(d, tmp) for d in diagnostics]


def _untemp(diagnostic, tmp):
    """`diagnostic` with the temporary folder that source text was written to
    taken out of its file and message: /tmp/tmpab12/domain.hpn is domain.hpn."""
    for folder in {tmp, os.path.realpath(tmp)}:
        for key in ("file", "message"):
            diagnostic[key] = diagnostic[key].replace(folder + os.sep, "")
    return diagnostic


def builtin(name, signature, kind="function", fn=None):
    """Registers a Python built-in: `signature` in .hpn syntax, "(a: Town,
    b: Town) -> real" or "(a: Town, b: Town): real"; kind is "test",
    "function", "suggester" or "primitive". Without `fn` it is a decorator.
    A domain may declare the same name with `builtin KIND NAME(...)`; its
    declaration then wins and must agree in kind.

    The registration is checked here, before it is kept: a malformed or
    empty signature, an unknown kind, a reserved word or a stdlib built-in's
    name raise ValueError, arguments of the wrong type (a non-callable `fn`)
    TypeError, and nothing is registered."""
    for arg, value in (("name", name), ("signature", signature), ("kind", kind)):
        if not isinstance(value, str):
            raise TypeError(f"hpn.builtin: {arg} must be a str, not {type(value).__name__}")
    sig = signature.strip()
    if "->" in sig:
        params, result = sig.rsplit("->", 1)
        sig = params.rstrip() + ": " + result.strip()
    _hpn.check(name, kind, sig)

    def register(f):
        _hpn.register(name, kind, sig, f)
        return f

    return register if fn is None else register(fn)


def unregister(name):
    """Forgets a registered built-in; False when there was none."""
    return _hpn.unregister(name)


def registered():
    """The names of the registered Python built-ins."""
    return _hpn.registered()
