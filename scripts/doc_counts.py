"""The mutation corpus's counts in docs/checker.md and exercises/README.md, generated from tests/mutants.py: how
many mutants and how many correct alternatives it holds, and how many mutants the suite's draw runs
(mutants.drawn). Prints the lines; `--write` puts them into both docs.

    .venv/bin/python scripts/doc_counts.py [--write]
"""

import argparse
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOCS = ("docs/checker.md", "exercises/README.md")
PATTERN = re.compile(r"\*\*\d+ mutants of the reference solutions and \d+ correct alternatives\*\*")
DRAW = re.compile(r"\*\*\d+ of them in the suite's draw\*\*")


def line():
    sys.path.insert(0, os.path.join(ROOT, "tests"))
    import mutants

    return f"**{len(mutants.corpus())} mutants of the reference solutions and {len(mutants.alternatives())} correct alternatives**"  # noqa: E501


def draw_line():
    import mutants

    return f"**{len(mutants.drawn(mutants.corpus(), every=False))} of them in the suite's draw**"


def written(path, pattern=PATTERN):
    """The count lines a doc holds now."""
    with open(os.path.join(ROOT, path), encoding="utf-8") as fh:
        return pattern.findall(fh.read())


def write(path, new, draw):
    full = os.path.join(ROOT, path)
    with open(full, encoding="utf-8") as fh:
        text = fh.read()
    with open(full, "w", encoding="utf-8") as fh:
        fh.write(DRAW.sub(draw, PATTERN.sub(new, text)))


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--write", action="store_true", help="rewrite the line in " + " and ".join(DOCS))
    args = parser.parse_args()
    new, draw = line(), draw_line()
    print(new)
    print(draw)
    if args.write:
        for path in DOCS:
            write(path, new, draw)
