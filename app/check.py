"""`biyon check TASK FILE.py|DIR`: the exercise checker (exercises/checker.py) on the command line.

A folder checks every .py file in it: one results file each and one summary table (summary.csv).
Exit codes: 0 pass, 1 fail, 2 error (also for bad arguments).
"""

import csv
import json
import os
import sys

from .cli import UsageError
from .files import atomic_path


def add_parser(sub):
    p = sub.add_parser(
        "check",
        help="check a student's exercise file (or a folder of them)",
        description="Run a submission's update() in a sandbox from states the checker chooses and "
        "judge the trajectories. Exit 0 pass, 1 fail, 2 error.",
    )
    p.add_argument("task", help="handout task 1..8")
    p.add_argument("file", metavar="FILE.py|DIR", help="the submission, or a folder of submissions")
    p.add_argument("--json", metavar="FILE", help="results in the exercism v3 shape (one file)")
    p.add_argument("--out", metavar="DIR", help="for a folder: where results go (default DIR/results)")
    p.add_argument("--timeout", type=float, default=15.0, help="wall-clock limit per submission, s (default 15)")
    p.set_defaults(run=run)


def run(args):
    from exercises.checker import EXIT, TASKS, check, summary_lines

    if not args.task.isdigit() or int(args.task) not in TASKS:
        raise UsageError(f"task: {args.task!r} is not a handout task; allowed: 1..8")
    if not args.timeout > 0:
        raise UsageError(f"--timeout: {args.timeout} must be > 0")
    task = int(args.task)
    if os.path.isdir(args.file):
        return _folder(task, args, check, EXIT)
    if not os.path.isfile(args.file):
        raise UsageError(f"file: {args.file!r} does not exist")
    result = check(task, args.file, args.timeout)
    if args.json:
        _write_json(args.json, result)
    print("\n".join(summary_lines(result, os.path.basename(args.file))))
    return EXIT[result["status"]]


def _write_json(path, result):
    with atomic_path(path) as tmp, open(tmp, "w") as fh:
        json.dump(result, fh, indent=1, ensure_ascii=False)


def _folder(task, args, check, exit_codes):
    files = sorted(f for f in os.listdir(args.file) if f.endswith(".py"))
    if not files:
        raise UsageError(f"file: folder {args.file!r} holds no .py submissions")
    out = args.out or os.path.join(args.file, "results")
    os.makedirs(out, exist_ok=True)
    rows, worst = [], 0
    for name in files:
        result = check(task, os.path.join(args.file, name), args.timeout)
        stem = os.path.splitext(name)[0]
        _write_json(os.path.join(out, f"{stem}.json"), result)
        passed = sum(t["status"] == "pass" for t in result["tests"])
        first = next((t for t in result["tests"] if t["status"] != "pass"), None)
        why = result.get("message", "") if first is None else f"{first['name']}: {first['message']}"
        rows.append((name, result["status"], f"{passed}/{len(result['tests'])}", why.splitlines()[0] if why else ""))
        worst = max(worst, exit_codes[result["status"]])
        print(f"{name:<28} {result['status']:<6} {rows[-1][2]:>6}  {rows[-1][3][:90]}", file=sys.stdout)
    with atomic_path(os.path.join(out, "summary.csv")) as tmp, open(tmp, "w", newline="") as fh:
        writer = csv.writer(fh)
        writer.writerow(["file", "status", "checks passed", "first problem"])
        writer.writerows(rows)
    print(f"results: {out}/ (one .json per file, summary.csv)")
    return worst
