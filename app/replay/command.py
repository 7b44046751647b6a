"""`biyon replay FILE.npz`: the replay page of a trace file (`biyon trace`), beside it or at --out."""

import json
import os
import sys

from ..args import UsageError
from ..files.paths import check_file, check_input, show
from ..files.staging import atomic_path

NEEDS = ("x", "energy", "fixed", "scene")  # the arrays the page is drawn from (trace writes them all)


def add_parser(sub):
    p = sub.add_parser(
        "replay",
        help="the interactive HTML replay of a trace file",
        description="Write the self-contained replay page (play, a time slider, drag to turn, energy, stretch) of a "
        "trace file made by `biyon trace`: FILE.html beside it, or --out.",
    )
    p.add_argument("file", metavar="FILE.npz", help="a trace file (`biyon trace ... --out FILE.npz`)")
    p.add_argument("--out", metavar="FILE.html", help="the page (default: FILE.html beside the trace)")
    p.set_defaults(run=run)


def read_trace(path):
    """The trace's arrays and its scene facts, or a UsageError naming what the file lacks."""
    import zipfile

    import numpy as np

    allowed = "a .npz written by biyon trace"
    full = check_input(path, "FILE.npz", allowed)
    try:
        with np.load(full, allow_pickle=False) as npz:
            missing = [k for k in NEEDS if k not in npz.files]
            if missing:
                raise UsageError(f"FILE.npz: {show(path)} has no {', '.join(missing)}; allowed: {allowed}")
            data = {k: npz[k] for k in NEEDS}
        facts = json.loads(str(data.pop("scene")))
    except (OSError, ValueError, zipfile.BadZipFile, EOFError):
        raise UsageError(f"FILE.npz: {show(path)} is not a trace file; allowed: {allowed}") from None
    x = data["x"]
    if x.ndim != 3 or x.shape[0] < 1 or len(data["energy"]) != len(x) or len(data["fixed"]) != x.shape[1]:
        raise UsageError(f"FILE.npz: {show(path)} has arrays of unequal lengths; allowed: {allowed}")
    return facts, data


def run(args):
    from .page import render

    facts, data = read_trace(args.file)
    out = args.out or os.path.splitext(os.path.abspath(args.file))[0] + ".html"
    out = check_file(out, "--out", (".html",))
    page = render(facts, [(facts["integrator"], data)])
    with atomic_path(out) as tmp:
        with open(tmp, "w", encoding="utf-8") as fh:
            fh.write(page)
    print(f"biyon replay: wrote {out} ({os.path.getsize(out) / 1e3:.0f} kB)", file=sys.stderr)
    return 0
