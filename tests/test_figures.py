"""Every measured figure in docs/*.md and exercises/README.md names the command that reproduces it, and every
command they name runs: its program exists and its arguments parse with the program's own parser.

**A block** is what a figure must share with its command:
- a paragraph (lines up to a blank line);
- a list item (its marker's line up to the next item), together with the items it is nested in and the paragraph
  just before its list (the list's lead-in); a table or paragraph indented under an item belongs to the item;
- a table's row, together with the table's header and the paragraph or code block just before the table (its
  caption).
Headings and code blocks hold no figures; a ```bash block before a table is a caption of commands.

**A measured figure** is a number followed by a unit of time (s, ms, µs, ns, min), of rate (fps, anything /s),
a ratio (×, not between two numbers: 10×10 is a size), a percentage, a size (KB, KiB, MB, MiB, GB, GiB) or
"passed"; in a table, also a bare number in a row or column whose label names such a unit (or "ratio"). It is
**a setting, not a measurement**, when the word just before it (past "of", an opening parenthesis, a sign or
"N/") is one of SETTING_WORDS: "a timeout of 10 s", "dt = 1/60 s", "every 0.4 s", "at most 2 MB", "the goal of
600 s", "≤ 10 %", "stopped after 3 s". A quoted message ("did not return within 3 s") holds no figures.

**A command** is backticked text that, past `time `, `env [-u NAME] ` and `NAME=value ` prefixes, starts with
`biyon `, `python`, `.venv/bin/python`, `.venv/bin/biyon`, `bash `, `pytest` or `scripts/` (a script run by
the venv's Python). Text whose first or second word ends with ":" is a program's output, not a command.

**A command works** when its program exists (a script's file, biyon's subcommand, a pytest path and its test
function, the file of a `python -m app.X` entry point that the app itself runs) and its arguments parse:
tests/parse_only.py runs it with argparse stopped right after the parse, so nothing else runs; a script whose
source never uses argparse fails unrun. A command that holds a placeholder (a word in capitals: N, DIR, FILE,
F.json, NEW-FOLDER) or a synopsis's brackets or "|", or that names a subcommand or a bare `scripts/X.py` alone,
is asked for its --help instead.
"""

import json
import os
import re
import runpy
import shlex
import subprocess
import sys

from conftest import ROOT

DOCS = sorted(f"docs/{n}" for n in os.listdir(os.path.join(ROOT, "docs")) if n.endswith(".md")) + [
    "exercises/README.md"
]

SETTING_WORDS = (
    "most|least|limit|limits|timeout|every|goal|goals|target|targets|budget|=|≤|≥|<|>|up to|past|over|after"
).split("|")
NUM = r"\d+(?:[.,]\d+)*"
UNIT = r"(?:(?:[kMG] )?[A-Za-z-]*/s|min|ms|µs|ns|s|fps|×|%|KB|KiB|MB|MiB|GB|GiB|passed)"
FIGURE = re.compile(rf"(?<![\w.×])({NUM}(?:\s?[–-]\s?{NUM})?)\s?{UNIT}(?![\w/]|×?\d)")
BARE = re.compile(rf"^[−+-]?{NUM}(?:\s?[–/-]\s?[−+-]?{NUM})*(?:e-?\d+)?$")
MEASURE_LABEL = re.compile(rf"(?<!\w)(?:{UNIT}|ratio|time)(?!\w)|\((?:s|ms)\)")
PREFIX = re.compile(r"^(?:time\s+|env\s+(?:-u\s+\S+\s+)*|[A-Z_][A-Z0-9_]*=\S*\s+)+")
PROGRAM = re.compile(r"^(?:(?:\.venv/bin/)?(?:biyon|python3?|pytest)|bash)(?:\s|$)|^scripts/\S")
PLACEHOLDER = re.compile(r"(?<![\w-])[A-Z][A-Z0-9_-]*(?![\w-])|[\[\]|]")


def _setting(text, start):
    """Whether the figure at text[start:] is a setting: the word before it is one of SETTING_WORDS."""
    before = re.sub(r"(?:[\s(−+-]|(?<!\w)of|\d+/)*$", "", text[:start])
    return any(re.search(rf"(?<!\w){re.escape(w)}$", before) for w in SETTING_WORDS)


def figures(text):
    """The measured figures of a text, as written; a quoted message ("...") holds none."""
    text = re.sub(r'"[^"]*"', '""', text)
    return [m.group(0) for m in FIGURE.finditer(text) if not _setting(text, m.start())]


def commands(text):
    """The commands of a text: its backticked spans (joined across lines) and the lines of its ```bash blocks,
    prefixes stripped."""
    spans = []
    for fence in re.findall(r"```bash\n(.*?)```", text, flags=re.S):
        spans += [line.split("  #")[0] for line in fence.splitlines()]
    prose = re.sub(r"```.*?```", "", text, flags=re.S)
    spans += re.findall(r"`([^`]+)`", " ".join(prose.split()))
    out = []
    for span in spans:
        command = PREFIX.sub("", span.strip())
        words = command.split()
        if PROGRAM.match(command) and not any(w.endswith(":") for w in words[:2]):
            out.append(command)
    return out


ITEM = re.compile(r"^(\s*)(?:[-*]|\d+\.) ")


def _units(lines):
    """Markdown's top-level units, (kind, lines): chunks between blank lines (a fence whole), a list's chunks
    joined (an indented chunk or a new item after a blank line continues it), then each told apart as fence,
    list, table, heading or paragraph."""
    chunks, current, fence = [], [], False
    for line in lines + [""]:
        if fence or (not current and line.strip().startswith("```")):
            current.append(line)
            fence = len(current) == 1 or not line.strip().startswith("```")
            if not fence:
                chunks.append(current)
                current = []
        elif line.strip():
            current.append(line)
        elif current:
            chunks.append(current)
            current = []
    units = []
    for chunk in chunks:
        first = chunk[0]
        if units and units[-1][0] == "list" and (first.startswith(" ") or ITEM.match(first)):
            units[-1][1].extend(chunk)
        elif first.strip().startswith("```"):
            units.append(("fence", chunk))
        elif ITEM.match(first):
            units.append(("list", list(chunk)))
        elif all(line.lstrip().startswith("|") for line in chunk):
            units.append(("table", chunk))
        elif first.startswith("#"):
            units.append(("heading", chunk))
        else:
            units.append(("paragraph", chunk))
    return units


def blocks(path):
    """(figure block, where) of a doc: see the module's docstring."""
    with open(os.path.join(ROOT, path), encoding="utf-8") as fh:
        lines = fh.read().splitlines()
    out = []
    units = _units(lines)
    for i, (kind, body) in enumerate(units):
        before = "\n".join(units[i - 1][1]) if i and units[i - 1][0] in ("paragraph", "fence") else ""
        if kind == "paragraph":
            out.append(("\n".join(body), "\n".join(body)))
        elif kind == "table":
            header = body[0]
            for row in body[2:]:
                out.append((_table_row(header, row), "\n".join([before, header, row])))
        elif kind == "list":
            items, stack = [], []  # stack: (indent, text) of the items that hold this one
            for line in body:
                m = ITEM.match(line)
                if m:
                    indent = len(m.group(1))
                    stack = [s for s in stack if s[0] < indent]
                    items.append([indent, [line], [s[1] for s in stack]])
                    stack.append((indent, items[-1][1]))
                elif items:
                    items[-1][1].append(line)
            for _, text, parents in items:
                item = "\n".join(text)
                out.append((item, "\n".join([before] + ["\n".join(p) for p in parents] + [item])))
    return out


def _cells(row):
    return [c.strip() for c in row.strip().strip("|").split("|")]


def _table_row(header, row):
    """A row's text, each bare number given its label's unit where the row's first cell or the column's header
    names one (so that `| fps | 131 |` reads as 131 fps)."""
    heads, cells = _cells(header), _cells(row)
    out = []
    for j, cell in enumerate(cells):
        label = " ".join([cells[0], heads[j] if j < len(heads) else ""])
        if j and BARE.match(cell.replace(",", "")) and MEASURE_LABEL.search(label):
            cell += " s"  # a measured number: any unit will do
        out.append(cell)
    return " | ".join(out)


def unsourced():
    """(doc, figure, the block's first line) of each measured figure whose block names no command."""
    out = []
    for path in DOCS:
        for text, block in blocks(path):
            found = figures(text)
            if found and not commands(block):
                out.append((path, found[0], text.strip().splitlines()[0][:100]))
    return out


def test_every_measured_figure_sits_beside_its_command():
    missing = unsourced()
    assert not missing, "\n".join(f"{p}: {f!r} in: {line}" for p, f, line in missing)


def test_the_rules_tell_figures_from_settings():
    assert figures("it took 7 min 35 s, 37–51 fps, 1.9–2× the serial sweep and 89 % (904 passed)") == [
        "7 min",
        "35 s",
        "37–51 fps",
        "1.9–2×",
        "89 %",
        "904 passed",
    ]
    assert figures("70.4 M knot-substeps/s, 28 Gflop/s, 3.12 MB, −70 %") == [
        "70.4 M knot-substeps/s",
        "28 Gflop/s",
        "3.12 MB",
        "70 %",
    ]
    settings = "a timeout of 10 s, dt = 1/60 s, every 0.4 s, at most 2 MB, the goal of 600 s, (≤ 10 % of it)"
    settings += ', stopped after 3 s: "did not return within 3 s"'
    assert figures(settings + ", a 10×10 net at 960×540, 5 steps, 3 substeps") == []
    assert _table_row("| task | 1 | 2 |", "| fps | 131 | 119 |") == "fps | 131 s | 119 s"
    assert commands("(`time DISPLAY=:77 TI_X=NEW biyon demo --task drape\n--frames 3`, `biyon trace: wrote t.npz`)")
    assert commands("`biyon trace: wrote t.npz; plan: lanes`, `BIYON_TIMELINE=FILE`, `app/draw/drawing.py`") == []


def test_a_block_is_a_paragraph_an_item_with_its_lead_in_or_a_row_with_its_caption(tmp_path, monkeypatch):
    doc = (
        "Lead-in, 1 s:\n\n- an item, 3 s (`biyon bench`)\n  - nested, 4 s\n- another, 5 s\n\n"
        "Lead-in (`biyon doctor`):\n\n- its item, 2 s\n\n  indented under it, 9 s\n\nA paragraph, 6 s.\n\n"
        "Caption (`biyon demo --task 1`):\n\n| a | b |\n|---|---|\n| x | 7 s |\n\nAlone, 8 s, `biyon x`.\n"
    )
    (tmp_path / "docs").mkdir()
    (tmp_path / "docs" / "x.md").write_text(doc)
    monkeypatch.setattr(sys.modules[__name__], "ROOT", str(tmp_path))
    got = {text.strip().splitlines()[0]: bool(commands(block)) for text, block in blocks("docs/x.md")}
    assert got == {
        "Lead-in, 1 s:": False,
        "- an item, 3 s (`biyon bench`)": True,
        "- nested, 4 s": True,  # inside the item above
        "- another, 5 s": False,
        "Lead-in (`biyon doctor`):": True,
        "- its item, 2 s": True,
        "A paragraph, 6 s.": False,
        "Caption (`biyon demo --task 1`):": True,
        "x | 7 s": True,
        "Alone, 8 s, `biyon x`.": True,
    }
    assert [t.split()[-2] for t, _ in blocks("docs/x.md") if t.startswith("- its")] == ["9"]


def every_command():
    found = set()
    for path in DOCS:
        with open(os.path.join(ROOT, path), encoding="utf-8") as fh:
            found.update(commands(fh.read()))
    return sorted(found)


OURS = ("app", "sim", "studies", "exercises", "tests")


def argv_of(command):
    """(argv for tests/parse_only.py or None, the files and tests the command needs). A program named with no
    arguments, or with a placeholder or a synopsis's brackets, is asked for its --help only."""
    words = shlex.split(command)
    if words[0] == "bash" or words[0].endswith(".sh"):
        return None, [words[-1] if words[0].endswith(".sh") else words[1]]
    if words[0] == "pytest" or words[1:3] == ["-m", "pytest"]:
        return None, [w for w in words[1:] if w.startswith("tests/")]
    bare = words[0].startswith("scripts/")
    if bare:
        words = ["python"] + words
    needs = []
    if words[0].endswith("biyon") or words[1:3] == ["-m", "app"]:
        argv = ["biyon"] + words[(1 if words[0].endswith("biyon") else 3) :]
        head = 2
    elif words[1] in ("-c", "-X"):
        return None, []  # Python's own flags and a one-liner: no script to look for
    elif words[1] == "-m":
        if words[2].split(".")[0] not in OURS:
            return None, []  # the standard library's
        return None, [words[2].replace(".", "/") + ".py"]  # an entry point the app itself runs: it exists
    else:
        argv, head, needs = words[1:], 1, [words[1]]
    unquoted = re.sub(r"\"[^\"]*\"|'[^']*'", "", command)
    if (head == 2 and len(argv) == 2) or (bare and len(argv) == 1) or PLACEHOLDER.search(unquoted.split(None, 1)[-1]):
        argv = argv[:head] + ["--help"]
    return (None if argv == ["biyon"] else argv), needs


def _exists(path):
    """A file, or a pytest node `tests/x.py::test_name[param]` whose function is defined there."""
    file, _, node = path.partition("::")
    if not os.path.exists(os.path.join(ROOT, file)):
        return False
    if not node:
        return True
    with open(os.path.join(ROOT, file), encoding="utf-8") as fh:
        return f"def {node.split('[')[0]}(" in fh.read()


def test_every_documented_command_exists_and_its_arguments_parse():
    bad, to_parse = [], []
    for command in every_command():
        argv, needs = argv_of(command)
        missing = [p for p in needs if not _exists(p)]
        bad += [f"{command}: no {p}" for p in missing]
        if needs and not missing and argv:
            with open(os.path.join(ROOT, needs[0]), encoding="utf-8") as fh:
                if not re.search(r"ArgumentParser|script_args", fh.read()):  # it would run, not parse
                    bad.append(f"{command}: {needs[0]} does not parse its arguments with argparse")
                    continue
        if argv and not missing:
            to_parse.append((command, argv))
    for (command, _), (code, line) in zip(to_parse, _parse([a for _, a in to_parse]), strict=True):
        if code != 0:
            bad.append(f"{command}: exit {code} ({line})" if code != -1 else f"{command}: ran without parsing")
    assert not bad, "\n".join(bad)


def _parse(argvs):
    env = dict(os.environ, ENABLE_TAICHI_HEADER_PRINT="0")
    r = subprocess.run(
        [sys.executable, os.path.join(ROOT, "tests", "parse_only.py"), json.dumps(argvs)],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0, r.stderr[-3000:]
    return json.loads(r.stdout.strip().splitlines()[-1])


def test_the_corpus_counts_in_the_docs_are_what_tests_mutants_holds():
    """docs/checker.md's and exercises/README.md's counts of mutants and correct alternatives, and of the suite's
    draw of them, are tests/mutants.py's today: scripts/doc_counts.py generates the lines, and --write puts them
    into both."""
    counts = runpy.run_path(os.path.join(ROOT, "scripts", "doc_counts.py"))
    line = counts["line"]()
    assert re.fullmatch(r"\*\*1\d\d mutants of the reference solutions and \d correct alternatives\*\*", line)
    draw = counts["draw_line"]()
    assert re.fullmatch(r"\*\*\d+ of them in the suite's draw\*\*", draw)
    for path in counts["DOCS"]:
        assert counts["written"](path) == [line], path
        assert counts["written"](path, counts["DRAW"]) == [draw], path
