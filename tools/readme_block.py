"""the generated blocks of a markdown page (docs/paper-comparison.md, docs/convergence.md): a
markdown text between its begin and end lines, written to a file of its own, into the page, or to
standard output; and the number format of their tables. shared by the tools/*_tables.py
scripts."""
import json
import math
import os
import sys


def load(path):
    with open(path) as f:
        return json.load(f)


def fmt(x, digits=3):
    """a table number: no value as a dash, 100 and above whole, else `digits` figures."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "–"
    if abs(x) >= 100:
        return f"{x:.0f}"
    return f"{x:.{digits}g}"


def write_block(text, begin, end, readme=None, out=None, program="tables"):
    """text holds its begin and end lines; each file goes through NAME.part and a rename."""
    if out:
        with open(out + ".part", "w") as f:
            f.write(text)
        os.replace(out + ".part", out)
    if readme:
        with open(readme) as f:
            whole = f.read()
        if begin not in whole or end not in whole:
            sys.exit(f"{program}: {readme} has no {begin} ... {end} lines")
        head, rest = whole.split(begin, 1)
        tail = rest.split(end, 1)[1]
        with open(readme + ".part", "w") as f:
            f.write(head + text.rstrip("\n") + tail)
        os.replace(readme + ".part", readme)
    if not out and not readme:
        sys.stdout.write(text)
