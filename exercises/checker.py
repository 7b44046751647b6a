"""`biyon check`: run a submission in a sandbox, judge it in this process, report in the exercism v3 shape.

Exit codes: 0 every check passed; 1 a check failed; 2 an error (the file does not import, raises, hangs, exits).
"""

from . import sandbox
from .tasks import CHECKS, Ctx, probes_for

TASKS = tuple(range(1, 9))
EXIT = {"pass": 0, "fail": 1, "error": 2}


def check(task, path, timeout=15.0):
    """The results dict (exercism v3) for one submission; never raises for the submission's faults."""
    probes = probes_for(task)
    run = sandbox.run(path, probes, timeout=timeout)
    if run.module.get("error"):
        return _error(f"{path} does not load: {run.module['error']}", run)
    if run.problem and not run.results:
        return _error(run.problem, run)
    if not run.module:
        return _error(run.problem or "the check process ended without a word (it crashed?)", run)
    if task > 1 and not run.module.get("has_update"):
        return _error("the file has no update(position, velocity, fixed) kernel", run)
    ctx = Ctx(task, run, {p.name: p for p in probes})
    try:
        CHECKS[task](ctx)
    except Exception as exc:  # a check that cannot read the numbers is an error, not a crash
        ctx.add("reading the results", "error", f"the results could not be judged: {type(exc).__name__}: {exc}")
    if run.problem:
        ctx.add("the whole run", "error", run.problem)
    tests = [dict(name=c.name, status=c.status, message=c.message, output=c.output, task_id=c.task_id) for c in ctx.out]
    if tests and run.output:
        tests[0]["output"] = run.output
    statuses = {t["status"] for t in tests}
    status = "error" if "error" in statuses else "fail" if "fail" in statuses else "pass"
    result = {"version": 3, "status": status, "tests": tests}
    if status != "pass":
        first = next(t for t in tests if t["status"] == status)
        result["message"] = f"{first['name']}: {first['message']}"
    return result


def _error(message, run):
    result = {"version": 3, "status": "error", "message": message, "tests": []}
    if run.output:
        result["message"] += f"\noutput: {run.output}"
    return result


def summary_lines(result, name):
    """The terminal summary: one line per check, then the verdict."""
    marks = {"pass": "PASS", "fail": "FAIL", "error": "ERROR"}
    lines = [f"{name}: {marks[result['status']]}"]
    for t in result["tests"]:
        lines.append(f"  [{marks[t['status']]:>5}] {t['name']}")
        if t["status"] != "pass" or "Accepted" in t["message"]:
            lines.append(f"          {t['message']}")
    if not result["tests"]:
        lines.append(f"  {result['message']}")
    return lines
