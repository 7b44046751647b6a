"""`biyon check TASK FILE.py|DIR`: the exercise checker (exercises/checker/) on the command line.

A folder checks every .py file in it: one results file each and one summary table (summary.csv), moved into
place together when the class is done. An interrupt leaves the old results as they were, and puts the files
checked so far with their summary into DIR/results.partial (and says so). Other people's files are only run in
the sandbox: without bubblewrap a folder is refused unless --no-sandbox is given.
Exit codes: 0 pass, 1 fail, 2 error (also for bad arguments), 130 / 143 interrupted.
"""

import csv
import json
import math
import os
import re
import sys
import time

from sim.setup.settings import ConfigError

from .files.paths import check_file, check_folder, check_input
from .files.staging import Staged, atomic_path

TIMEOUT_MAX = 600.0


def add_parser(sub):
    p = sub.add_parser(
        "check",
        help="check a student's exercise file (or a folder of them)",
        description="Run a submission's update() in a sandbox from states the checker chooses, measure each "
        "physics term, and say what is right and what is wrong. Exit 0 pass, 1 fail, 2 error.",
    )
    p.add_argument("task", help="handout task 1..8")
    p.add_argument("file", metavar="FILE.py|DIR", help="the submission, or a folder of submissions")
    p.add_argument("--json", metavar="FILE.json", help="results in the exercism v3 shape (one file)")
    p.add_argument("--out", metavar="DIR", help="for a folder: where results go (default DIR/results)")
    p.add_argument("--timeout", default="30", help="wall-clock limit per submission, s (default 30, at most 600)")
    p.add_argument("--lang", choices=("ja", "en"), help="language of every message (default: from LC_ALL/LANG)")
    p.add_argument(
        "--html",
        nargs="?",
        const="",
        metavar="FILE.html",
        help="also write a self-contained HTML report (a folder: default DIR/results/report.html; one file: "
        "default FILE.report.html beside it)",
    )
    p.add_argument(
        "--weights",
        metavar="ITEM=W,...",
        help="grades.csv: an item's weight (default 1 each), e.g. item.gravity=2,item.damper=0.5",
    )
    p.add_argument(
        "--seed",
        metavar="N",
        help="draw the random states from N (default: from each file's content and the checker's version, so "
        "that the same file always gets the same verdict; the JSON records the seed)",
    )
    p.add_argument(
        "--no-sandbox",
        action="store_true",
        help="for a folder where bubblewrap cannot run: check the files anyway, as plain child processes",
    )
    p.set_defaults(run=run)


def _task(text):
    if not re.fullmatch(r"[1-8]", text.strip() if text.isascii() else "x"):
        raise ConfigError(f"task: {text[:80]!r} is not a handout task; allowed: 1..8")
    return int(text)


def _timeout(text):
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not (0 < value <= TIMEOUT_MAX):
        raise ConfigError(f"--timeout: {text[:80]!r} is not a number of seconds; allowed: more than 0, at most 600")
    return value


def _seed(text):
    from exercises.checker.results import SEED_MAX

    if text is None:
        return None
    if not re.fullmatch(r"[0-9]{1,19}", text.strip() if text.isascii() else "x") or int(text) > SEED_MAX:
        raise ConfigError(f"--seed: {text[:80]!r} is not a seed; allowed: a whole number from 0 to {SEED_MAX}")
    return int(text)


def _weights(text):
    """{item id: weight} from `item.a=2,item.b=0.5`; every id must be a checker item."""
    from exercises.checker.texts import M

    out = {}
    for part in filter(None, (p.strip() for p in (text or "").split(","))):
        name, eq, value = part.partition("=")
        try:
            w = float(value)
        except ValueError:
            w = math.nan
        if not eq or not (0 <= w <= 1e6):
            raise ConfigError(f"--weights: {part[:80]!r} is not ITEM=WEIGHT; allowed: an item id = a number 0..1e6")
        if name.strip() not in M or not name.strip().startswith("item."):
            raise ConfigError(f"--weights: {name.strip()[:80]!r} is not a checker item; allowed: ids like item.moves")
        out[name.strip()] = w
    return out


def run(args):
    from exercises.checker.sandbox import sandbox_kind
    from exercises.checker.texts import default_lang, say

    task, timeout = _task(args.task), _timeout(args.timeout)
    lang = args.lang or default_lang()
    args.weight_map = _weights(args.weights)
    args.seed = _seed(args.seed)
    if os.path.isdir(args.file):
        if args.json:
            raise ConfigError("--json: takes one file's results; allowed for a folder: --out DIR")
        return _folder(task, args, timeout, lang)
    check_input(args.file, "file", "a .py file or a folder of them")  # missing, a device, a link to nothing
    if not args.file.endswith(".py"):
        raise ConfigError(f"file: {args.file[:80]!r} is not a .py file; allowed: a .py file or a folder of them")
    if args.out:
        raise ConfigError("--out: is for a folder of submissions; allowed for one file: --json FILE.json")
    dest = check_file(args.json, "--json", (".json",)) if args.json else None
    page = None
    if args.html is not None:
        page = check_file(args.html or os.path.splitext(args.file)[0] + ".report.html", "--html", (".html",))
    if sandbox_kind() == "none":
        print(say("cli.unsandboxed", lang), file=sys.stderr)
    from exercises.checker import EXIT, check, summary_lines

    motion = {} if page else None
    result = check(task, args.file, timeout, lang, motion=motion, seed=args.seed)
    if dest:
        with atomic_path(dest) as tmp:
            _write_json(tmp, result)
    if page:
        from .report import page as report

        name = os.path.basename(args.file)
        entry = {"file": name, "time": _now(), "result": result, "motion": motion}
        text = report.render(
            task, [entry], {name: report.read_source(args.file)}, report.template_for(task), lang,
            args.weight_map, title=report.TEXT[lang]["one"].format(task=task, name=name),
        )  # fmt: skip
        with atomic_path(page) as tmp:
            report.write(tmp, text)
    print("\n".join(summary_lines(result, os.path.basename(args.file), lang)))
    return EXIT[result["status"]]


def _write_json(path, result):
    with open(path, "w", encoding="utf-8") as fh:
        json.dump(result, fh, indent=1, ensure_ascii=False)


def _folder(task, args, timeout, lang):
    from exercises.checker import EXIT, check
    from exercises.checker.sandbox import sandbox_kind
    from exercises.checker.texts import say

    from .args import interrupt_of, signal_of

    files = sorted(f for f in os.listdir(args.file) if f.endswith(".py") and os.path.isfile(os.path.join(args.file, f)))
    if not files:
        raise ConfigError(f"file: folder {args.file[:80]!r} holds no .py submissions; allowed: a folder of .py files")
    out = check_folder(args.out or os.path.join(args.file, "results"), "--out")
    for name in [f"{os.path.splitext(f)[0]}.json" for f in files] + ["summary.csv", "grades.csv"]:
        if os.path.lexists(os.path.join(out, name)):
            check_file(os.path.join(out, name), "--out", (os.path.splitext(name)[1],))
    page = None  # inside the results (staged with them) unless named elsewhere
    if args.html is not None:
        page = check_file(args.html or os.path.join(out, "report.html"), "--html", (".html",))
    if sandbox_kind() == "none":
        if not args.no_sandbox:
            raise ConfigError(say("cli.folder_needs_sandbox", lang))
        print(say("cli.unsandboxed", lang), file=sys.stderr)
    rows, worst, entries = [], 0, []
    with Staged(out) as stage:
        try:
            for name in files:
                motion = {} if page else None
                # the class report's hint for the teacher: the smallest repair (exercises/checker/repair.py)
                result = check(
                    task,
                    os.path.join(args.file, name),
                    timeout,
                    lang,
                    motion=motion,
                    seed=args.seed,
                    repair=bool(page),
                    name=name,
                )  # fmt: skip: the name inside the class folder
                _write_json(stage.path(f"{os.path.splitext(name)[0]}.json"), result)
                entries.append({"file": name, "time": _now(), "result": result, "motion": motion})
                rows.append(_row(name, result))
                worst = max(worst, EXIT[result["status"]])
                mark = say(f"status.{result['status']}", lang)
                print(f"{name:<28} {mark:<6} {rows[-1][2]:>6}  {rows[-1][3][:90]}", flush=True)
        except BaseException as exc:  # an interrupt, also one that a native module wrapped (args.interrupt_of)
            stop = interrupt_of(exc)
            if stop is None:
                raise
            code = 128 + signal_of(stop)
            if rows:
                _summary(stage, rows)
                _grades(stage, entries, args.weight_map)
                partial = stage.commit_partial()
                print(say("cli.interrupted_summary", lang, n=len(rows), out=partial), file=sys.stderr)
            else:
                print(say("cli.interrupted_nothing", lang), file=sys.stderr)
            return code
        _summary(stage, rows)
        _grades(stage, entries, args.weight_map)
        inside = page and os.path.dirname(page) == out
        if page:
            text = _report(task, entries, args.file, lang, args.weight_map)
            if inside:
                report_write(stage.path(os.path.basename(page)), text)
        stage.commit()
    if page and not inside:
        with atomic_path(page) as tmp:
            report_write(tmp, text)
    print(say("cli.results", lang, out=out))
    if page:
        print(say("cli.report", lang, path=page))
    return worst


def _now():
    return time.strftime("%Y-%m-%d %H:%M:%S")


def report_write(path, text):
    from .report.page import write

    write(path, text)


def _report(task, entries, folder, lang, weights):
    from .report import page as report

    sources = {e["file"]: report.read_source(os.path.join(folder, e["file"])) for e in entries}
    return report.render(task, entries, sources, report.template_for(task), lang, weights)


def _grades(stage, entries, weights):
    """grades.csv for an LMS import: the student id (the file name without .py), score, max score, status."""
    from .report.page import scores

    got = scores(entries, weights)
    with open(stage.path("grades.csv"), "w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh)
        writer.writerow(["student_id", "score", "max_score", "status"])
        for e in entries:
            score, top = got[e["file"]]
            writer.writerow([os.path.splitext(e["file"])[0], f"{score:g}", f"{top:g}", e["result"]["status"]])


def _row(name, result):
    passed = sum(t["status"] == "pass" for t in result["tests"])
    first = next((t for t in result["tests"] if t["status"] != "pass"), None)
    why = result.get("message", "") if first is None else f"{first['name']}: {first['message']}"
    return name, result["status"], f"{passed}/{len(result['tests'])}", why.splitlines()[0] if why else ""


def _summary(stage, rows):
    with open(stage.path("summary.csv"), "w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh)
        writer.writerow(["file", "status", "checks passed", "first problem"])
        writer.writerows(rows)
