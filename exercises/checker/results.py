"""`biyon check`: run a submission in a sandbox, judge it in this process, report in the exercism v3 shape.

Exit codes: 0 every check passed; 1 a check failed; 2 an error (the file does not import, raises, hangs, exits).
"""

from . import job
from .context import Ctx
from .items_physics import check_physics
from .items_star import check_task1, check_task2
from .probes import ALONE, variants
from .texts import say
from .texts_items import SHORT

TASKS = tuple(range(1, 9))
CHECKS = {1: check_task1, 2: check_task2, **{t: check_physics for t in TASKS[2:]}}  # each task's items
EXIT = {"pass": 0, "fail": 1, "error": 2}


def check(task, path, timeout=job.TIMEOUT_S, lang="en", motion=None, english=None):
    """The results dict (exercism v3) for one submission; never raises for the submission's faults. `motion`, a
    dict, is filled with the submission's motion beside the answer key's (motion.py) for a report; `english`, a
    list, with each item's id, status, name and message in English (the window's panel, whatever `lang` is)."""
    plan = variants(task)
    first = [v for v in plan if not v.name.startswith(ALONE)]

    judged = {}  # the first variants' verdict: the final one when no other variant runs

    def go_on(partial):  # the constants changed one at a time matter only to a file that passes everything else
        ctx = Ctx(task, partial, first, lang)
        try:
            CHECKS[task](ctx)
        except Exception:
            return False
        judged["ctx"] = ctx
        return all(c.status == "pass" for c in ctx.out)

    run = job.run(path, plan, timeout=timeout, pause_after=len(first), go_on=go_on)
    plan = run.variants or plan
    if motion is not None:
        from .motion import motion as motion_of

        try:
            motion.update(motion_of(task, run, plan))
        except Exception as exc:  # a file whose numbers cannot be drawn: the report says so
            motion.update(error=f"no motion to draw ({type(exc).__name__}: {exc})"[:200])
    problem = say(run.problem[0], lang, **run.problem[1]) if run.problem else None
    extra = {"lang": lang, "sandbox": run.sandbox}

    def error(key, **params):
        if english is not None:
            message = say(key, "en", **params)
            english.append(
                dict(id="error", status="error", name="the file runs", short=SHORT["error"], message=message)
            )
        return _error(say(key, lang, **params), run, lang, extra)

    if run.module.get("error"):
        return error("error.load", path=path, error=run.module["error"])
    if problem and not run.results:
        return error(run.problem[0], **run.problem[1])
    if not run.module:
        return error(run.problem[0], **run.problem[1]) if run.problem else error("error.silent")
    if task > 1 and not run.module.get("has_update"):
        return error("error.no_update")
    ctx = judged.get("ctx") if [v.name for v in plan] == [v.name for v in first] else None
    if ctx is not None:  # the child stopped at its pause: the same numbers, judged once already
        ctx.run = run
    else:
        ctx = Ctx(task, run, plan, lang)
        try:
            CHECKS[task](ctx)
        except Exception as exc:  # a check that cannot read the numbers is an error, not a crash
            ctx.add("item.reading", "error", "error.judge", error=f"{type(exc).__name__}: {exc}")
    if problem:
        ctx.out.append(_plain("item.whole_run", say("item.whole_run", lang), "error", problem, task, *run.problem))
    tests = [
        dict(
            name=c.name,
            status=c.status,
            message=c.message,
            output="",  # the file's own printed output goes to the first item (below)
            task_id=c.task_id,
            id=c.id,
            note=c.note,
            cause=c.cause,
        )  # fmt: skip
        for c in ctx.out
    ]
    if english is not None:
        for c in ctx.out:
            said = lang == "en" or not c.cause
            name = c.name if said else say(c.id, "en", **c.params)
            english.append(
                dict(
                    id=c.id,
                    status=c.status,
                    name=name,
                    short=SHORT.get(c.id, name),
                    message=c.message if said else say(c.cause, "en", **c.params),
                )
            )
    if tests and run.output:
        tests[0]["output"] = run.output
    statuses = {t["status"] for t in tests}
    status = "error" if "error" in statuses else "fail" if "fail" in statuses else "pass"
    result = {"version": 3, "status": status, "tests": tests, **extra}
    if status != "pass":
        first = next(t for t in tests if t["status"] == status)
        result["message"] = f"{first['name']}: {first['message']}"
    return result


def _plain(id_, name, status, message, task, cause="", params=None):
    from .context import Check

    return Check(id_, name, status, message, task, cause=cause, params=params or {})


def _error(message, run, lang, extra):
    result = {"version": 3, "status": "error", "message": message, "tests": [], **extra}
    if run.output:
        result["message"] += "\n" + say("error.output", lang, output=run.output)
    return result


def summary_lines(result, name, lang="en"):
    """The terminal summary: one line per check, then the verdict."""
    marks = {s: say(f"status.{s}", lang) for s in EXIT}
    width = max(len(m) for m in marks.values())
    lines = [f"{name}: {marks[result['status']]}"]
    for t in result["tests"]:
        lines.append(f"  [{marks[t['status']]:>{width}}] {t['name']}")
        if t["status"] != "pass" or t.get("note"):
            lines.append(f"          {t['message']}")
    if not result["tests"]:
        lines.append(f"  {result['message']}")
    return lines
