"""Parse a documented command's arguments with the program's own parser, and run nothing else.

`python tests/parse_only.py JSON` where JSON is a list of argv lists: `["biyon", "SUB", ...]` (app/cli.py's
parser) or `["scripts/X.py", ...]` (the script run as `__main__`). argparse's parse_args
(and an outermost parse_known_args) raises `Parsed` right after a successful parse, so the program stops before
its work. Prints one JSON list: for each argv, [exit code, the last line of stderr]; a program that ends without
parsing its arguments with argparse gets -1 (it ran: a script must parse before it works)."""

import argparse
import contextlib
import io
import json
import os
import runpy
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


class Parsed(SystemExit):
    """The arguments parsed; nothing else runs."""


def _patch():
    parse_args, parse_known_args = argparse.ArgumentParser.parse_args, argparse.ArgumentParser.parse_known_args
    depth = [0]

    def patched_parse_args(self, *a, **k):
        depth[0] += 1
        try:
            parse_args(self, *a, **k)
        finally:
            depth[0] -= 1
        raise Parsed(0)

    def patched_parse_known_args(self, *a, **k):  # subparsers call it inside the outer parse: only the outermost
        depth[0] += 1
        try:
            out = parse_known_args(self, *a, **k)
        finally:
            depth[0] -= 1
        if depth[0] == 0:
            raise Parsed(0)
        return out

    argparse.ArgumentParser.parse_args = patched_parse_args
    argparse.ArgumentParser.parse_known_args = patched_parse_known_args


def run(argv):
    sys.argv = list(argv)
    err = io.StringIO()
    code = -1
    try:
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
            if argv[0] == "biyon":
                from app import cli

                sys.argv[0] = "biyon"
                cli.main(argv[1:])
            else:
                sys.path.insert(0, os.path.dirname(os.path.join(ROOT, argv[0])))  # as `python SCRIPT` has it
                runpy.run_path(os.path.join(ROOT, argv[0]), run_name="__main__")
    except Parsed:
        code = 0
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else 2
    except Exception as exc:  # noqa: BLE001 - a program that fails before it parses
        code, err = 1, io.StringIO(f"{type(exc).__name__}: {exc}")
    lines = err.getvalue().strip().splitlines()
    return [code, lines[-1] if lines else ""]


if __name__ == "__main__":
    sys.path.insert(0, ROOT)
    os.chdir(ROOT)
    commands = json.loads(sys.argv[1])
    _patch()
    print(json.dumps([run(argv) for argv in commands]))
