"""`biyon check`: run a submission in a sandbox, judge it in this process, report in the exercism v3 shape.

Exit codes: 0 every check passed; 1 a check failed; 2 an error (the file does not import, raises, hangs, exits).
"""

import hashlib
import os
import time

import numpy as np

from . import explain, job, scaling, shrink
from . import repair as repairs
from .answer_key import key_for
from .context import Ctx
from .items_physics import check_physics
from .items_star import check_task1, check_task2
from .measure import measure
from .probes import ALONE, variants
from .texts import say
from .texts_items import SHORT

TASKS = tuple(range(1, 9))
CHECKS = {1: check_task1, 2: check_task2, **{t: check_physics for t in TASKS[2:]}}  # each task's items
EXIT = {"pass": 0, "fail": 1, "error": 4}  # 4: a file that could not be run; 2 is bad input (app/args.py)
SEED_MAX = 2**63 - 1  # --seed takes 0 … SEED_MAX


def _checker_digest():
    """The checker's own source, hashed: a changed checker draws other states, the same one the same states."""
    here = os.path.dirname(os.path.abspath(__file__))
    h = hashlib.sha256()
    for name in sorted(os.listdir(here)):
        if name.endswith(".py"):
            with open(os.path.join(here, name), "rb") as fh:
                h.update(name.encode() + b"\0" + fh.read())
    return h.digest()


def _source(path):
    """The file's text, for the messages that name a line of it (never run here: the child runs it)."""
    try:
        with open(path, encoding="utf-8", errors="replace") as fh:
            return fh.read()
    except OSError:
        return ""


def seed_of(path):
    """The seed of a file's random states: its content and the checker's version, so that a re-run, a classmate's
    copy and the teacher's class check draw the same states and give the same verdict."""
    try:
        with open(path, "rb") as fh:
            content = fh.read()
    except OSError:
        content = b""
    digest = hashlib.sha256(_checker_digest() + content).digest()
    return int.from_bytes(digest[:8], "little") & SEED_MAX


def check(task, path, timeout=job.TIMEOUT_S, lang="en", motion=None, english=None, seed=None, repair=False, name=None):
    """The results dict (exercism v3) for one submission; never raises for the submission's faults. `motion`, a
    dict, is filled with the submission's motion beside the answer key's (motion.py) for a report; `english`, a
    list, with each item's id, status, name and message in English (the window's panel, whatever `lang` is).
    `seed` draws the random states (default: seed_of(path)); the result records it. `name`: what the messages call
    the file (default: the path as given); a class check gives the name inside the class folder."""
    seed = seed_of(path) if seed is None else int(seed)
    source = _source(path)
    plan = variants(task, seed)
    first = [v for v in plan if not v.name.startswith(ALONE)]

    judged = {}  # the first variants' verdict: the final one when no other variant runs

    def go_on(partial):  # the constants changed one at a time matter only to a file that passes everything else
        ctx = Ctx(task, partial, first, lang, source=source)
        try:
            CHECKS[task](ctx)
        except Exception:
            return False
        judged["ctx"] = ctx
        return all(c.status == "pass" for c in ctx.out)

    def serve(done, ask):  # the child waits: judge what it ran, and shrink a difference in that same child
        ctx = judged.get("ctx") if [v.name for v in done.variants] == [v.name for v in first] else None
        if ctx is None:
            ctx = Ctx(task, done, done.variants, lang, source=source)
            try:
                CHECKS[task](ctx)
            except Exception:
                return  # judged again below, where the error is reported

        def judge(run, variants, measured):  # the behaviour's verdict stands: the second dt is no situation
            again = Ctx(task, run, variants, lang, source=source, measured=measured, behaviour=ctx.behaviour)
            CHECKS[task](again)
            return again

        try:  # a term scaled by dt: measured at a second dt
            ctx = scaling.second_dt(ctx, ask, judge, lambda r, v: measure(Ctx(task, r, v, lang))) or ctx
        except Exception as exc:  # the first reading stands, and the JSON says so
            ctx.shrink_error = f"second dt: {type(exc).__name__}: {exc}"[:300]
        judged["final"] = ctx
        if ctx.mismatch is not None:
            _shrink(ctx, ask)
            if repair and ctx.source and ctx.counter is not None:  # the teacher's hint: one edit that fixes it
                _repair(ctx, ask)

    run = job.run(path, plan, timeout=timeout, pause_after=len(first), go_on=go_on, serve=serve)
    plan = run.variants or plan
    if motion is not None:
        from .motion import motion as motion_of

        try:
            motion.update(motion_of(task, run, plan))
        except Exception as exc:  # a file whose numbers cannot be drawn: the report says so
            motion.update(error=f"no motion to draw ({type(exc).__name__}: {exc})"[:200])
    problem = say(run.problem[0], lang, **run.problem[1]) if run.problem else None
    extra = {"lang": lang, "sandbox": run.sandbox, "seed": seed}

    def error(key, **params):
        if english is not None:
            message = say(key, "en", **params)
            english.append(
                dict(id="error", status="error", name="the file runs", short=SHORT["error"], message=message)
            )
        return _error(say(key, lang, **params), run, lang, extra)

    if run.module.get("error"):
        return error("error.load", path=name or path, error=run.module["error"])
    if problem and not run.results:
        return error(run.problem[0], **run.problem[1])
    if not run.module:
        return error(run.problem[0], **run.problem[1]) if run.problem else error("error.silent")
    if task > 1 and not run.module.get("has_update"):
        return error("error.no_update")
    ctx = judged.get("final")
    if ctx is None and [v.name for v in plan] == [v.name for v in first]:
        ctx = judged.get("ctx")
    if ctx is not None:  # judged while the child waited: the same numbers
        ctx.run = run
    else:
        ctx = Ctx(task, run, plan, lang, source=source)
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
            message = c.message if said else say(c.cause, "en", **_english(ctx, c))
            english.append(dict(id=c.id, status=c.status, name=name, short=SHORT.get(c.id, name), message=message))
            elsewhere = ("resized", "alone.position")  # a net or chain of another size: not the window's knots
            if c.cause in SHRUNK and ctx.counter is not None and ctx.counter.variant not in elsewhere:
                english[-1]["knot"] = int(ctx.counter.knot)  # the window rings it
    if tests and run.output:
        tests[0]["output"] = run.output
    statuses = {t["status"] for t in tests}
    status = "error" if "error" in statuses else "fail" if "fail" in statuses else "pass"
    result = {"version": 3, "status": status, "tests": tests, **extra}
    if ctx.shrink_error:
        result["shrink_error"] = ctx.shrink_error
    if ctx.repair is not None:
        result["repair"] = ctx.repair
    if ctx.counter is not None:
        line = next((t["message"] for t in tests if t["cause"] == "behaviour.shrunk"), "")
        result["counterexample"] = {**shrink.picture(ctx.counter), "message": line}
    if status != "pass":
        first = next(t for t in tests if t["status"] == status)
        result["message"] = f"{first['name']}: {first['message']}"
    return result


SHRUNK = ("behaviour.shrunk",)
TERMS = ("spring", "gravity", "damper", "mass")  # item.<term>…: the items that a fit's reading names


def _shrink(ctx, ask):
    """Replace the behaviour item's first difference by the smallest situation that still differs; where the term
    fit's reading fails in the shrink's situations, the term items it named say so instead of a cause."""
    miss = ctx.mismatch
    fit = ctx.measured.get("raw0", ctx.measured["fit0"]) if ctx.measured else None  # what the file measured
    try:
        with np.errstate(all="ignore"):  # a state that overflows is a difference, said as one, not a warning
            counter = shrink.shrink(ctx, ask, miss.method, miss.damper, fit)
    except Exception as exc:  # a state the shrink cannot read: the first difference stands, and the JSON says so
        ctx.shrink_error = f"{type(exc).__name__}: {exc}"[:300]
        return
    if counter is None:
        return
    ctx.counter = counter
    said = next(c for c in ctx.out if c.id == "item.behaviour")
    ctx.restate(said, "behaviour.shrunk", explain.params_of(counter, ctx.lang))
    for c in ctx.out:
        if c.status == "fail" and c.id.removeprefix("item.").startswith(TERMS) and not counter.fit_holds:
            ctx.restate(c, "shrunk.unsupported", {})
        elif c.cause == "forces.unexplained":  # it gave up: the counterexample says where
            ctx.restate(c, "forces.unexplained.shrunk", c.params)


def _repair(ctx, ask):
    miss = ctx.mismatch
    methods = shrink._candidates(ctx, key_for(ctx.task), miss.method, miss.damper)
    started = time.perf_counter()
    try:
        with np.errstate(all="ignore"):
            found = repairs.find(ctx, ask, methods, ctx.counter)
    except Exception as exc:  # the hint is lost, the verdict is not
        ctx.shrink_error = f"repair: {type(exc).__name__}: {exc}"[:300]
        return
    ctx.repair = {**found, "seconds": round(time.perf_counter() - started, 2)} if found else {
        "seconds": round(time.perf_counter() - started, 2)}  # fmt: skip


def _english(ctx, c):
    """A check's parameters in English: the shrink's are rendered words, said again."""
    if c.cause == "behaviour.shrunk":
        return explain.params_of(ctx.counter, "en")
    return c.params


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
