"""hpn from Python: solve and lint exactly as the command line does, built-ins
written in Python, and worlds written in Python. docs/extending.md is the guide.

    import hpn
    doc = hpn.solve("examples/wash/domain.hpn", "examples/wash/problem.hpn", seed=3)
    doc["status"]          # 'solved', the same document as `hpn solve --json`

    @hpn.builtin("road_km", "(a: Town, b: Town) -> real", kind="function")
    def road_km(a, b): ...
"""
import json
import os
import tempfile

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


def _read(source):
    with open(os.fspath(source), encoding="utf-8", errors="surrogateescape") as f:
        return f.read()


def _words(options):
    words = []
    for key, value in options.items():
        flag = "--" + key.replace("_", "-")
        if value is True:
            words.append(flag)
        elif value is False or value is None:
            continue
        else:
            words += [flag, str(value)]
    return words


def solve(domain, problem, *, world=None, plugins=(), **options):
    """Plans and executes `problem` in `domain` and returns what
    `hpn solve --json` prints, as a dict. `domain` and `problem` are paths,
    or source text (a str with a newline in it). Options are the command
    line's with `_` for `-`: seed=3, fail_rate=0.1, slip=0.02, flat=True,
    max_expansions=1000, timeout=5, max_replans=10, search="astar", ...
    `world`: an object implementing the world interface (docs/extending.md),
    or a class whose instance does, for a problem with a `world { }` block. `plugins`: shared libraries of
    built-ins, as --plugin. A run that ends no-plan, failed or at a limit is
    a document like any other (its "status" says so); input errors raise
    CompileError, bad options UsageError."""
    for key in ("json", "plugin"):
        if key in options:
            raise UsageError(f"'{key}' is not an option of hpn.solve")
    texts = _is_text(domain) or _is_text(problem)
    d = (domain if _is_text(domain) else _read(domain)) if texts else os.fspath(domain)
    p = (problem if _is_text(problem) else _read(problem)) if texts else os.fspath(problem)
    if isinstance(world, type):
        world = world()  # a class: its instance
    code, out, err, diagnostics = _hpn.solve(d, p, texts, _words(options), [os.fspath(x) for x in plugins], world)
    if code == 2:
        raise UsageError(err, diagnostics)
    if code == 1:
        raise CompileError(err, diagnostics)
    return json.loads(out)


def lint(*sources, plugins=()):
    """The diagnostics `hpn lint --json` prints for these files (a domain,
    problems), as a list of dicts; source text (a str with a newline) is
    linted as domain.hpn or problem.hpn. Registered Python built-ins count as
    declared."""
    with tempfile.TemporaryDirectory() as tmp:
        files = []  # a plugin that cannot be loaded raises ValueError
        for s in sources:
            if _is_text(s):
                kind = "problem" if s.lstrip().startswith("problem") else "domain"
                path = os.path.join(tmp, f"{kind}.hpn")
                with open(path, "w", encoding="utf-8") as f:
                    f.write(s)
                files.append(path)
            else:
                files.append(os.fspath(s))
        diagnostics, _text = _hpn.lint(files, [os.fspath(x) for x in plugins])
    return diagnostics


def builtin(name, signature, kind="function", fn=None):
    """Registers a Python built-in: `signature` in .hpn syntax, "(a: Town,
    b: Town) -> real" or "(a: Town, b: Town): real"; kind is "test",
    "function", "suggester" or "primitive". Without `fn` it is a decorator.
    A domain may declare the same name with `builtin KIND NAME(...)`; its
    declaration then wins and must agree in kind."""
    sig = signature.strip()
    if "->" in sig:
        params, result = sig.rsplit("->", 1)
        sig = params.rstrip() + ": " + result.strip()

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
