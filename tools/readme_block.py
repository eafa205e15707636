"""the generated blocks of the readme: a markdown text between its begin and end lines, written
to a file of its own, into the readme, or to standard output. shared by paper_tables.py,
ensemble_tables.py and campaign_tables.py."""
import os
import sys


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
