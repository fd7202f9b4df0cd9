#!/usr/bin/env python3
"""How the code measures against docs/architecture.md's size rules: functions
over 80 lines, and classes of stdlib/ and planner/ with more than 25 methods
or 15 data members. A report for reviewers, read from the text with a brace
counter (not a compiler), so a count may be off by a line or a member; it
always exits 0.

  python3 scripts/code_shape.py [--lines 80] [--methods 25] [--members 15]
"""
import argparse
import os
import re
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CONTROL = re.compile(r"^\s*(if|for|while|switch|else|do|namespace|struct|class|enum|union|extern|try|catch)\b")
HEAD = re.compile(r"\)\s*(const)?\s*(noexcept)?\s*(override)?\s*(->\s*[\w:<>]+)?\s*(:\s*[^{]*)?\{")


def code_of(line):
    line = re.sub(r"//.*", "", line)
    return re.sub(r'"(\\.|[^"\\])*"', '""', re.sub(r"'(\\.|[^'\\])'", "''", line))


def long_functions(path, limit):
    """(lines, first line, head) of each function body longer than `limit`."""
    out, depth, start, at = [], 0, None, 0
    for i, line in enumerate(open(path, encoding="utf-8", errors="replace")):
        code = code_of(line)
        for ch in code:
            if ch == "{":
                if start is None and HEAD.search(code) and not CONTROL.match(code):
                    start, at, head = i, depth, code.strip()
                depth += 1
            elif ch == "}":
                depth -= 1
                if start is not None and depth == at:
                    if i - start + 1 > limit:
                        out.append((i - start + 1, start + 1, head[:70]))
                    start = None
    return out


def class_sizes(path):
    """(name, methods, data members) of each class or struct defined in a header."""
    text = "\n".join(code_of(l) for l in open(path, encoding="utf-8", errors="replace"))
    out = []
    for m in re.finditer(r"\b(class|struct)\s+(\w+)[^;{()]*\{", text):
        depth, i, body = 1, m.end(), []
        while i < len(text) and depth:
            c = text[i]
            depth += c == "{"
            depth -= c == "}"
            if depth == 1 and c not in "{}":
                body.append(c)
            elif depth == 1 and c == "}":
                body.append(";")  # an inline body ends a declaration
            i += 1
        methods = members = 0
        for decl in "".join(body).split(";"):
            decl = re.sub(r"\b(public|private|protected)\s*:", "", decl).strip()
            if not decl or decl.startswith(("using ", "friend ", "static_assert", "enum", "typedef", "template")):
                continue
            if "(" in decl and not re.search(r"=\s*[^=]*\(", decl.split("(")[0]):
                methods += 1
            elif not decl.startswith(("class ", "struct ")):
                members += 1
        out.append((m.group(2), methods, members))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lines", type=int, default=80)
    ap.add_argument("--methods", type=int, default=25)
    ap.add_argument("--members", type=int, default=15)
    a = ap.parse_args()
    files = subprocess.check_output(["git", "ls-files", "*.cc", "*.h"], cwd=ROOT, text=True).split()
    files = [f for f in files if "_test" not in f and not f.startswith("tests/")]
    rows = []
    for f in files:
        rows += [(n, f, line, head) for n, line, head in long_functions(os.path.join(ROOT, f), a.lines)]
    print(f"functions over {a.lines} lines: {len(rows)}")
    for n, f, line, head in sorted(rows, reverse=True):
        print(f"  {n:4d}  {f}:{line}  {head}")
    big = []
    for f in files:
        if f.endswith(".h") and f.split("/")[0] in ("stdlib", "planner"):
            big += [(f, c, me, da) for c, me, da in class_sizes(os.path.join(ROOT, f))
                    if me > a.methods or da > a.members]
    print(f"classes of stdlib/ and planner/ over {a.methods} methods or {a.members} data members: {len(big)}")
    for f, c, me, da in sorted(big, key=lambda r: -(r[2] + r[3])):
        print(f"  {c} ({f}): {me} methods, {da} data members")


if __name__ == "__main__":
    main()
