"""Writing one marked section of docs/results.md, as the bench scripts do:
the text between `<!-- NAME: begin -->` and `<!-- NAME: end -->` (which the
text itself carries) is replaced, or, the first time, inserted after the
section named `after` (or at the end)."""
import os

RESULTS = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "docs", "results.md")


def write_section(name, text, after=None):
    old = open(RESULTS).read()
    begin, end = f"<!-- {name}: begin -->", f"<!-- {name}: end -->"
    text = text.rstrip("\n")
    if begin in old and end in old:
        new = old[:old.index(begin)] + text + old[old.index(end) + len(end):]
    else:
        marker = f"<!-- {after}: end -->" if after else None
        i = old.index(marker) + len(marker) if marker and marker in old else len(old)
        new = old[:i] + "\n\n" + text + "\n" + old[i:]
    with open(RESULTS, "w") as f:
        f.write(new)


def table_section(name, title, intro, columns, rows, after=None):
    """A section of one titled table (`columns`: the header cells, `rows`:
    the markdown row lines): printed, and written with write_section."""
    out = [f"<!-- {name}: begin -->", f"{title}\n", intro + "\n",
           "| " + " | ".join(columns) + " |", "|" + " --- |" * len(columns)] + rows + [f"<!-- {name}: end -->"]
    text = "\n".join(out) + "\n"
    print(text)
    write_section(name, text, after=after)
