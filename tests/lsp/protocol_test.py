"""Protocol tests of `hpn lsp`, driven over pipes as an editor drives it, with
exact ranges, messages, labels, edits and hover texts.
    python3 tests/lsp/protocol_test.py BUILD/cli/hpn SOURCE_DIR"""
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
from lsp_client import Client  # noqa: E402

hpn, src = os.path.abspath(sys.argv[1]), pathlib.Path(sys.argv[2]).resolve()
failures = []


def check(ok, what, got=None):
    if not ok:
        failures.append(what)
        print("FAIL", what, "" if got is None else "\n  got: " + json.dumps(got)[:800])


def rng(l0, c0, l1, c1):
    return {"start": {"line": l0, "character": c0}, "end": {"line": l1, "character": c1}}


def pos(line, ch):
    return {"line": line, "character": ch}


def where(text, needle, nth=0, delta=0):
    """The LSP position of the nth occurrence of needle (plus delta characters)."""
    at = -1
    for _ in range(nth + 1):
        at = text.index(needle, at + 1)
    at += delta
    line = text.count("\n", 0, at)
    return pos(line, at - (text.rfind("\n", 0, at) + 1))


tmp = pathlib.Path(tempfile.mkdtemp())
try:
    DOMAIN = """# Washing, for the protocol tests.
domain wash

import "manipulation.hpn"

# Whether o has been washed.
# Nothing makes it false again.
fluent Clean(o: Object): bool

operator Wash(O: Object)
  achieves Clean(O)
{
  pre 0: In(O, washer)
  prim wash(O)
}
"""
    PROBLEM = """problem one for wash

object a, b: Object

world {
  workspace rect(0, 0, 10, 6)
  robot box(0.5, 0.5) at (1, 3)
  region washer = rect(8, 0.5, 9.5, 2)
  body a box(0.4, 0.4) at (5, 3)
  body b box(0.4, 0.4) at (3, 3)
}

init Holding() = nothing
goal Clean(a) and In(a, washer)
"""
    (tmp / "wash.hpn").write_text(DOMAIN)
    (tmp / "one.hpn").write_text(PROBLEM)
    duri, puri = (tmp / "wash.hpn").as_uri(), (tmp / "one.hpn").as_uri()

    c = Client(hpn)
    # Before initialize: ServerNotInitialized.
    r = c.request("textDocument/hover", {"textDocument": {"uri": duri}, "position": pos(0, 0)})
    check(r.get("error", {}).get("code") == -32002, "a request before initialize is refused with -32002", r)
    init = c.initialize(tmp.as_uri())
    caps = init["result"]["capabilities"]
    for cap in ["hoverProvider", "definitionProvider", "referencesProvider", "documentSymbolProvider",
                "workspaceSymbolProvider", "completionProvider", "signatureHelpProvider", "renameProvider",
                "documentFormattingProvider", "semanticTokensProvider", "codeActionProvider", "foldingRangeProvider"]:
        check(cap in caps, "capability " + cap, caps)

    # ---- diagnostics ----
    c.open(duri, DOMAIN)
    check(c.diagnostics(duri) == [], "the domain has no diagnostics")
    bad = DOMAIN.replace("In(O, washer)", "Inn(O, washer)")
    c.change(duri, bad, 2)
    d = c.diagnostics(duri)
    check(d == [{"range": rng(12, 9, 12, 12), "severity": 1, "code": "E0302", "source": "hpn",
                 "message": "unknown fluent 'Inn'; did you mean 'In'?"}], "unknown fluent diagnostic, exact", d)
    # The same as `hpn lint`.
    (tmp / "bad.hpn").write_text(bad)
    lint = subprocess.run([hpn, "lint", "--json", str(tmp / "bad.hpn")], capture_output=True, text=True)
    lj = json.loads(lint.stdout)
    check(len(lj) == 1 and lj[0]["code"] == d[0]["code"] and lj[0]["message"] == d[0]["message"] and
          lj[0]["line"] == d[0]["range"]["start"]["line"] + 1 and
          lj[0]["column"] == d[0]["range"]["start"]["character"] + 1, "the same diagnostic as hpn lint", lj)
    # Quick fix from "did you mean".
    r = c.request("textDocument/codeAction", {"textDocument": {"uri": duri}, "range": d[0]["range"],
                                               "context": {"diagnostics": d}})
    acts = r["result"]
    check(len(acts) == 1 and acts[0]["title"] == "Change to 'In'" and
          acts[0]["edit"]["changes"][duri] == [{"range": rng(12, 9, 12, 12), "newText": "In"}], "quick fix", acts)
    c.change(duri, DOMAIN, 3)
    check(c.diagnostics(duri) == [], "fixed: no diagnostics")
    # A duplicate, with the first declaration as related information.
    dup = DOMAIN + "\nfluent Clean(o: Object): bool\n"
    c.change(duri, dup, 4)
    d = c.diagnostics(duri)
    check(len(d) == 1 and d[0]["code"] == "E0307" and d[0]["range"] == rng(16, 7, 16, 12) and
          d[0].get("relatedInformation") == [{"location": {"uri": duri, "range": rng(7, 7, 7, 12)},
                                              "message": "first declared here"}], "duplicate with related info", d)
    c.change(duri, DOMAIN, 5)
    c.diagnostics(duri)

    # ---- a problem, checked against its domain ----
    c.open(puri, PROBLEM)
    d = c.diagnostics(puri)
    check(d == [{"range": rng(0, 8, 0, 11), "severity": 2, "code": "W0605", "source": "hpn",
                 "message": "bool fluent 'Clean' is never set in init, so it is false everywhere at the start"}],
          "the problem's one warning, as hpn lint gives it", d)
    c.change(puri, PROBLEM.replace("Clean(a)", "Clean(c)"), 2)
    d = c.diagnostics(puri)
    check(d == [{"range": rng(13, 11, 13, 12), "severity": 1, "code": "E0408", "source": "hpn",
                 "message": "init and goal must be made of constants; 'c' is not an object, region or value"}],
          "a problem's unknown object, located", d)
    c.change(puri, PROBLEM, 3)
    c.diagnostics(puri)
    # A problem whose domain cannot be found.
    nouri = (tmp / "lost.hpn").as_uri()
    c.open(nouri, "problem lost for nowhere\n\nobject a: Object\ngoal Clean(a)\n")
    d = c.diagnostics(nouri)
    check(len(d) == 1 and d[0]["code"] == "E0206" and "put nowhere.hpn or domain.hpn beside it" in d[0]["message"],
          "a problem without its domain", d)

    # ---- hover ----
    def hover(uri, p):
        return c.request("textDocument/hover", {"textDocument": {"uri": uri}, "position": p})["result"]
    h = hover(puri, where(PROBLEM, "Clean(a)"))
    check(h == {"contents": {"kind": "markdown", "value": "```hpn\nfluent Clean(o: Object): bool\n```\n\n"
                             "Whether o has been washed.\nNothing makes it false again."},
                "range": rng(13, 5, 13, 10)}, "hover of a fluent with its doc comment, from the problem", h)
    h = hover(duri, where(DOMAIN, "O)", 1))
    check(h and h["contents"]["value"] == "```hpn\n(variable) parameter O: Object\n```", "hover of a parameter", h)
    h = hover(duri, where(DOMAIN, "wash(O)"))
    check(h and h["contents"]["value"].startswith("```hpn\n(primitive) wash(o: entity)\n```\n\n"),
          "hover of a built-in primitive", h)
    h = hover(puri, where(PROBLEM, "washer", 1))
    check(h and h["contents"]["value"] == "```hpn\nregion washer = rect(8, 0.5, 9.5, 2)\n```", "hover of a region", h)

    # ---- definition and references ----
    def definition(uri, p):
        return c.request("textDocument/definition", {"textDocument": {"uri": uri}, "position": p})["result"]
    check(definition(puri, where(PROBLEM, "Clean(a)")) == {"uri": duri, "range": rng(7, 7, 7, 12)},
          "definition of a domain fluent from the problem")
    dd = definition(duri, where(DOMAIN, "In(O"))
    check(dd and dd["uri"] == (src / "stdlib/prelude/manipulation.hpn").as_uri(), "definition in an import", dd)
    check(definition(duri, where(DOMAIN, "washer")) is None, "a domain alone has no problem's region")
    check(definition(puri, where(PROBLEM, "a)")) == {"uri": puri, "range": rng(2, 7, 2, 8)},
          "definition of an object")
    refs = c.request("textDocument/references", {"textDocument": {"uri": duri}, "position": where(DOMAIN, "Clean"),
                                                 "context": {"includeDeclaration": True}})["result"]
    check(sorted((r["uri"], r["range"]["start"]["line"]) for r in refs) ==
          sorted([(duri, 7), (duri, 10), (puri, 13)]), "references across domain and problem", refs)
    refs = c.request("textDocument/references", {"textDocument": {"uri": duri}, "position": where(DOMAIN, "Clean"),
                                                 "context": {"includeDeclaration": False}})["result"]
    check(len(refs) == 2, "references without the declaration", refs)

    # ---- symbols ----
    syms = c.request("textDocument/documentSymbol", {"textDocument": {"uri": duri}})["result"]
    check([(s["name"], s["kind"]) for s in syms] == [("wash", 2), ("Clean", 7), ("Wash", 12)], "document symbols", syms)
    check([k["name"] for k in syms[2]["children"]] == ["O"], "an operator's variables as children", syms[2])
    ws = c.request("workspace/symbol", {"query": "clean"})["result"]
    check([w["name"] for w in ws] == ["Clean"] and ws[0]["location"]["uri"] == duri, "workspace symbols", ws)

    # ---- completion and signature help ----
    def complete(uri, text, p):
        r = c.request("textDocument/completion", {"textDocument": {"uri": uri}, "position": p})["result"]
        return [i["label"] for i in r["items"]]
    labels = complete(duri, DOMAIN, where(DOMAIN, "In(O", 0))
    check("Clean" in labels and "In" in labels and "Holding" in labels and "O" not in labels and "wash" not in labels,
          "after 'pre 0:' fluents", labels)
    labels = complete(duri, DOMAIN, where(DOMAIN, "wash(O)"))
    check("pick" in labels and "place" in labels and "wash" in labels and "none" in labels and "Clean" not in labels,
          "after 'prim' primitives", labels)
    labels = complete(duri, DOMAIN, where(DOMAIN, "O, washer"))
    check("O" in labels and "location" in labels and "start" in labels and "Clean" not in labels,
          "inside arguments: variables, functions, value keywords", labels)
    labels = complete(duri, DOMAIN, where(DOMAIN, "Object)", 1))
    check("Object" in labels and "region" in labels and "Clean" not in labels, "after ':' types", labels)
    labels = complete(duri, DOMAIN, where(DOMAIN, "  prim", 0, 2))
    check("define" in labels and "exists" in labels and "pre" in labels and "cost" in labels,
          "clause keywords at a line start in an operator", labels)
    labels = complete(duri, DOMAIN, where(DOMAIN, "\n\noperator", 0, 1))
    check("operator" in labels and "fluent" in labels and "type" in labels, "declarations at the top", labels)
    sh = c.request("textDocument/signatureHelp", {"textDocument": {"uri": duri},
                                                  "position": where(DOMAIN, "washer)")})["result"]
    check(sh and sh["signatures"][0]["label"] == "In(o: Object, r: region): bool = test in_region" and
          sh["activeParameter"] == 1 and sh["signatures"][0]["parameters"] == [{"label": [3, 12]}, {"label": [14, 23]}],
          "signature help of a fluent, second parameter", sh)

    # ---- rename ----
    def rename(uri, p, name):
        return c.request("textDocument/rename", {"textDocument": {"uri": uri}, "position": p, "newName": name})
    r = rename(puri, where(PROBLEM, "Clean"), "Washed")["result"]["changes"]
    check(sorted(r) == sorted([duri, puri]) and
          sorted(e["range"]["start"]["line"] for e in r[duri]) == [7, 10] and
          r[puri] == [{"range": rng(13, 5, 13, 10), "newText": "Washed"}], "rename a fluent across files", r)
    r = rename(duri, where(DOMAIN, "O: Object"), "Obj")["result"]["changes"]
    check(len(r[duri]) == 4 and all(e["newText"] == "Obj" for e in r[duri]), "rename a variable in its operator", r)
    for p, name, why in [(where(DOMAIN, "O: Object"), "obj", "starts with a capital"),
                         (where(DOMAIN, "wash(O)"), "scrub", "built-in"),
                         (where(DOMAIN, "In(O"), "Inside", "standard library"),
                         (where(DOMAIN, "Clean"), "operator", "not a name"),
                         (where(DOMAIN, "Clean"), "Holding", "already declared")]:
        e = rename(duri, p, name).get("error")
        check(e is not None and why in e["message"], "rename refused: " + why, e)
    pr = c.request("textDocument/prepareRename", {"textDocument": {"uri": duri}, "position": where(DOMAIN, "Clean")})
    check(pr["result"] == {"range": rng(7, 7, 7, 12), "placeholder": "Clean"}, "prepareRename", pr)

    # ---- formatting, semantic tokens, folding ----
    messy = DOMAIN.replace("  pre 0: In(O, washer)", "pre    0:   In( O,washer )")
    c.change(duri, messy, 6)
    c.diagnostics(duri)
    fm = c.request("textDocument/formatting", {"textDocument": {"uri": duri}, "options": {"tabSize": 2}})["result"]
    (tmp / "messy.hpn").write_text(messy)
    subprocess.run([hpn, "fmt", str(tmp / "messy.hpn")], check=True)
    check(len(fm) == 1 and fm[0]["newText"] == (tmp / "messy.hpn").read_text(), "formatting as hpn fmt", fm)
    c.change(duri, DOMAIN, 7)
    c.diagnostics(duri)
    st = c.request("textDocument/semanticTokens/full", {"textDocument": {"uri": duri}})["result"]["data"]
    check(len(st) % 5 == 0 and len(st) > 50, "semantic tokens", st)
    legend = caps["semanticTokensProvider"]["legend"]["tokenTypes"]
    toks, line, ch = [], 0, 0
    for i in range(0, len(st), 5):
        line += st[i]
        ch = st[i + 1] if st[i] else ch + st[i + 1]
        toks.append((line, ch, st[i + 2], legend[st[i + 3]]))
    check((7, 7, 5, "property") in toks and (9, 9, 4, "function") in toks and (0, 0, 34, "comment") in toks and
          (12, 12, 1, "parameter") in toks and (13, 7, 4, "macro") in toks and (7, 0, 6, "keyword") in toks,
          "semantic token types", toks)
    fr = c.request("textDocument/foldingRange", {"textDocument": {"uri": duri}})["result"]
    check({"startLine": 9, "endLine": 14} in fr and {"startLine": 5, "endLine": 6, "kind": "comment"} in fr,
          "folding ranges", fr)

    # ---- errors and robustness ----
    r = c.request("textDocument/frobnicate", {})
    check(r.get("error", {}).get("code") == -32601, "unknown method: -32601", r)
    c.send_raw(b"Content-Length: 9\r\n\r\n{garbage}")
    r = c.request("textDocument/documentSymbol", {"textDocument": {"uri": duri}})
    check("result" in r, "still answering after a message that is not JSON", r)
    check(any(n.get("error", {}).get("code") == -32700 for n in c.notes), "garbage answered with -32700", c.notes)
    c.drain()
    # ---- declared built-ins (docs/extending.md): hover, definition, completion ----
    ROADS = """domain roads

type Town

# Towns with an open road to b, nearest first.
builtin suggester neighbours(b: Town): seq<Town>
builtin primitive drive(from: Town, to: Town)

fluent At(t: Town): bool

operator Drive(B: Town)
  achieves At(B)
{
  exists A in neighbours(B)
  pre 0: At(A)
  prim drive(A, B)
}
"""
    (tmp / "roads.hpn").write_text(ROADS)
    ruri = (tmp / "roads.hpn").as_uri()
    c.open(ruri, ROADS)
    h = hover(ruri, where(ROADS, "neighbours(B)"))
    check(h and h["contents"]["value"] == "```hpn\n(suggester) neighbours(b: Town): seq<Town>\n```\n\nTowns with an open road to b, nearest first.",
          "hover of a declared suggester with its doc comment", h)
    check(definition(ruri, where(ROADS, "drive(A")) == {"uri": ruri, "range": rng(6, 18, 6, 23)},
          "definition of a declared primitive: its declaration")
    r = c.request("textDocument/hover", {"textDocument": {"uri": "file:///nonexistent/x.hpn"}, "position": pos(9, 9)})
    check(r.get("result", "x") is None, "hover in a document not open: null", r)
    r = c.request("textDocument/hover", {"textDocument": 7})
    check(r.get("result", "x") is None, "bad params: null, no crash", r)
    # Every malformed file the linter is tested on, opened and then typed
    # character by character (a few), never kills the server.
    fuzz_uri = (tmp / "typing.hpn").as_uri()
    cases = sorted((src / "tests/golden/lint").glob("*.hpn"))
    for n, f in enumerate(cases):
        text = f.read_text(errors="replace")
        c.open(fuzz_uri, text, 1)
        if n % 15 == 0:
            for k in range(0, len(text), max(1, len(text) // 40)):
                c.change(fuzz_uri, text[:k], k + 2)
    c.open(fuzz_uri, "\x00\xff" * 1000 + "operator (((((" * 300, 1)
    r = c.request("textDocument/semanticTokens/full", {"textDocument": {"uri": fuzz_uri}}, timeout=30)
    check("result" in r, "alive after %d malformed files and typing" % len(cases), r)
    code = c.close()
    check(code == 0, "exit code 0 after shutdown", code)
finally:
    shutil.rmtree(tmp, ignore_errors=True)

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all protocol checks passed")
