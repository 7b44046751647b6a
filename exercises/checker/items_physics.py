"""Tasks 3–8: the checks, in the handout's order. The forces are measured term by term (fit.py) on
the small-dt and changed variants; the update rule, the fixed points, a whole trajectory and l = 0 on the file
as written. Each item judges its own term, so one mistake fails the items it belongs to and no other."""

import dataclasses
import re

import numpy as np

from . import behaviour, judge_constants, judge_forces, residual, scaling
from .answer_key import H, key_for
from .behaviour import ACCEPTED
from .judge_update import identify_method
from .measure import measure
from .probes import MEET_MOVING, MEET_STILL
from .texts import fmt, fmt_dt, fmt_pair, say

# ---- the items -----------------------------------------------------------------------------------------------


def check_physics(ctx):
    key = key_for(ctx.task)
    what = "item.moves.net" if key.net else ("item.moves.p1" if ctx.task == 3 else "item.moves.chain")
    if ctx.probe_missing("random", what) or ctx.not_done("random", what):
        return
    ctx.add(what, "pass", "moves.ok")
    if ctx.task == 3:
        _others_stay(ctx)
    still = _velocity_still(ctx)
    m = None if still else (ctx.measured or measure(ctx))  # measured already when judged again (scaling.py)
    ctx.measured = m
    if still:  # no force reaches the velocity: nothing to measure, one cause
        ctx.add("item.forces", "fail", "forces.none")
    elif m is None:
        errors = [e for (var, _), e in ctx.run.errors.items() if var != "written"]
        unloaded = ctx.run.module.get("variants", {}).get("small-dt", {}).get("error")
        if unloaded:  # the file refuses another dt (an assert, a check of its own)
            ctx.add("item.measure", "fail", "constants.changed_failed", error=unloaded)
        elif errors:
            ctx.add("item.measure", "error", "measure.failed", error=errors[0])
        else:
            ctx.add("item.measure", "fail", "measure.nan")
    elif (why := _unexplained(ctx, m)) is not None:  # no term item may guess at a cause then
        ctx.add("item.forces", "fail", why[0], why[1])
    else:
        _forces(ctx, m)
        _update(ctx, m)
    _fixed(ctx, m)
    _meet(ctx, m)  # task 3 too: p1 can be dragged onto p0
    _behaviour(ctx, {3: "handout", 8: "net"}.get(ctx.task, "star"))  # last: it fails only where no item did


def _velocity_still(ctx):
    """True when no free knot's velocity changed in any frame of any state of the written variant (the positions
    may have moved by v·dt): the velocity update, or the acceleration it adds, is missing."""
    seen = False
    for name, p in ctx.probes.items():  # every state of the written variant: a velocity that changes in any
        traj = ctx.traj(name)
        free = p.fixed == 0
        if ctx.task == 3:
            free = free & (np.arange(len(free)) == 1)
        if traj is None or len(traj[1]) < 2 or not free.any():
            continue
        seen = True
        if not np.array_equal(traj[1][1:, free], np.broadcast_to(traj[1][0][free], traj[1][1:, free].shape)):
            return False
    return seen


def _unexplained(ctx, m):
    """What the fit leaves unexplained, unless a wrong order of the loops explains it: points moved inside the
    force loop shift the later points' forces a little even at the measuring dt."""
    why = residual.unexplained(ctx, m)
    small = m["fit0"].residual[m["fit0"].knots].max() < residual.LOOPED  # what a loop's order leaves, no more
    if why is not None and why[0] != "forces.memory" and small:  # memory is seen directly, not read from the fit
        method, _ = identify_method(ctx, m)
        if method is not None and ":" in method:
            return None
    return why


def _others_stay(ctx):
    x, _ = ctx.traj("random")
    p = ctx.probes["random"]
    still = [0, 2, 3, 4, 5]
    moved = np.abs(x[:, still] - p.x0[still]).max()
    ctx.add(
        "item.others_stay", "pass" if moved == 0 else "fail", "stay.ok" if moved == 0 else "stay.moved", d=fmt(moved)
    )


def _forces(ctx, m):
    key, f0, m_w = m["key"], m["fit0"], m["m_w"]
    defects = judge_forces.slot_defects(f0, key, m_w)
    missing = {q for q, d in defects.items() if d[0] == "missing"}
    if key.net:
        for cls in ("structural", "shear", "bending"):
            ctx.add(f"item.spring.{cls}", *judge_forces.judge_class(defects, f0, key, cls, "all"))
    else:
        ctx.add("item.spring.law", *judge_forces.judge_class(defects, f0, key, "segment", "law"))
        if ctx.task >= 4:
            ctx.add("item.spring.segments", *judge_forces.judge_class(defects, f0, key, "segment", "presence"))
        else:
            status, msg, params = judge_forces.judge_class(defects, f0, key, "segment", "presence")
            if status != "pass":
                ctx.add("item.spring.segments", status, msg, params)
    for item, verdict in (
        ("item.gravity", judge_forces.judge_gravity(f0, key)),
        ("item.damper", judge_forces.judge_damper(f0, key, m_w, missing)),
    ):
        if verdict is not None:
            ctx.add(item, *verdict)
    for group in m["powers"]:
        scaling.say_items(ctx, m, group)
    _mass_and_constants(ctx, m)


def _mass_and_constants(ctx, m):
    key = m["key"]
    changed = ctx.run.module.get("variants", {}).get("changed", {})
    if m["fit1"] is None:  # the file would not run with other constants: nothing to measure the mass with
        failed = changed.get("error") or next((e for (v, _), e in ctx.run.errors.items() if v == "changed"), "")
        ctx.add("item.constants", "fail", "constants.changed_failed", error=failed or "no usable numbers")
        return
    ratios = judge_constants.follow_ratios(m["fit0"], m["fit1"], key, key.as_changed())
    ctx.add("item.mass", *judge_constants.mass_verdict(ratios))
    problems = []
    applied = set(changed.get("applied", []))
    wants = {"dt": H, "k": key.k, "m": key.m, "l0": key.rest, "h": key.rest, "g": key.g, "c": key.c}
    for name in key.names:
        value = ctx.run.module.get("constants", {}).get(name)
        if name not in applied or value is None:
            problems.append(("constants.missing", {"name": name}))
        elif not np.allclose(np.asarray(value, float), np.asarray(wants[name], float), rtol=1e-9, atol=1e-12):
            problems.append(("constants.value", {"name": name, "value": fmt(value), "want": fmt(wants[name])}))
    for name, value in judge_constants.literal_verdicts(ratios, key):
        if name in applied:
            problems.append(("constants.literal", {"name": name, "value": fmt(value)}))
    name = "h" if key.net else "l0"
    for cls, towards, got, want in judge_constants.rest_verdicts(m["fit0"], m["fit1"], key) if name in applied else ():
        towards = f"(di, dj) = {towards}" if key.net else {"prev": "i − 1", "next": "i + 1"}[towards]
        params = {"name": name, "value": fmt(key.as_changed().rest), "rest": fmt(got), "want": fmt(want)}
        problems.append((f"constants.rest_follows.{cls}", {**params, "towards": towards}))
    if m["dt_literal"]:
        problems.append(("constants.literal", {"name": "dt", "value": fmt_dt(m["literal"])}))
    if problems:
        ctx.add("item.constants", "fail", problems[0][0], **problems[0][1])
    else:
        ctx.add("item.constants", "pass", "constants.ok", names=", ".join(key.names))


def _update(ctx, m):
    """The update item (and the forces-first item); returns the accepted method or None."""
    name = "item.update.heun" if ctx.task == 7 else ("item.update.net" if ctx.task == 8 else "item.update")
    if m["forgotten"]:  # no stage can be read from a frame that drops the velocity
        ctx.add(name, "fail", "update.v_forgotten")
        return None
    method, problem = identify_method(ctx, m)
    order = method.partition(":")[0] if method is not None and ":" in method else None
    if ctx.task >= 4:
        cause = {None: "loop.ok", "loop": "loop.moved", "vloop": "loop.velocity", "first": "loop.first"}[order]
        ctx.add("item.forces_first", "fail" if order else "pass", cause)
    if problem:
        ctx.add(name, "fail", problem[0], **problem[1])
        return None
    if order:  # the forces-first item says what is wrong; the rule of the update itself is right
        ctx.add(name, "pass", "update.looped")
        return None
    accepted = ACCEPTED.get(ctx.task, ACCEPTED["default"])
    dt_w = m["dt_w"]
    if abs(dt_w - H) > 1e-9 * H:
        ctx.add(name, "fail", "update.dt_value", dt=fmt_dt(dt_w), want=fmt_dt(H))
        return None
    if method not in accepted:
        ctx.add(name, "fail", f"update.not.{ctx.task if ctx.task == 7 else 'default'}.{method}")
        return None
    ctx.add(name, "pass", f"method.{method}")
    return method


def _fixed(ctx, m):
    moved = speed = held = 0.0
    for name in ("random", "held0", "held1"):
        p, traj = ctx.probes.get(name), ctx.traj(name)
        if p is None or traj is None:
            continue
        x, v = traj
        pinned = p.fixed.astype(bool)
        if not pinned.any():
            continue
        step = np.abs(x[:, pinned] - p.x0[pinned]).max(axis=(0, 2))
        moved = max(moved, step.max())
        held = max(held, step[p.fixed[pinned] == 2].max(initial=0.0))
        speed = max(speed, np.abs(v[:, pinned]).max())
    if held > 0 and held >= moved:
        one_minus = re.search(r"1(\.0*)?\s*-\s*fixed\s*\[", ctx.source) is not None  # the hint's own line
        ctx.add("item.fixed", "fail", "fixed.held_moved.one_minus" if one_minus else "fixed.held_moved", d=fmt(held))
    elif moved > 0:
        ctx.add("item.fixed", "fail", "fixed.moved", d=fmt(moved))
    elif speed > 0:
        ctx.add("item.fixed", "fail", "fixed.velocity", s=fmt(speed))
    elif m is not None and m["stuck"]:
        ctx.add("item.fixed", "fail", "fixed.stuck", a=m["key"].stencil().knot_name(m["stuck"][0]))
    else:
        ctx.add("item.fixed", "pass", "fixed.ok")


def _behaviour(ctx, probe):
    """The verdict by behaviour (behaviour.py): a pass names the method; a difference fails here only
    when no item has failed, since an item that names the cause has said it already."""
    failed = any(c.status != "pass" for c in ctx.out)
    key = key_for(ctx.task)
    ran = behaviour.situations(ctx, key)
    for variant, p, _, _ in ran:
        err = ctx.error(p.name, variant.name)
        if err and not failed:
            where = say(*behaviour.where_of(variant, p, key), ctx.lang)
            ctx.add("item.behaviour", "error", "behaviour.raised", where=where, error=err)
            return
    if ctx.behaviour is None:
        ctx.behaviour = behaviour.judge(ctx)
    method, miss = ctx.behaviour
    if method is not None:
        extra = {}
        if probe == "handout" and ctx.traj(probe) is not None:
            ys = ctx.traj(probe)[0][:, 1, 1]
            extra = {"lo": f"{ys.min():.3f}", "hi": f"{ys.max():.3f}"}
        resized = any(v.name == "resized" for v, *_ in ran)
        more = say("behaviour.resized", ctx.lang, ni=behaviour.RESIZED[0], nj=behaviour.RESIZED[1]) if resized else ""
        ctx.add(
            "item.behaviour",
            "pass",
            "behaviour.ok.handout" if extra else "behaviour.ok",
            method=method,
            tol=f"{behaviour.TOL:g}",
            count=len(ran),
            frames=ctx.probes[probe].frames,
            resized=more,
            **extra,
        )
    elif miss is not None:  # reported beside a named cause too: a second mistake shows here (results.py shrinks it)
        ctx.mismatch = miss
        want, got = fmt_pair(miss.want, miss.got)
        ctx.add(
            "item.behaviour",
            "fail",
            "behaviour.off",
            where=say(miss.situation, ctx.lang, **miss.params),
            f=miss.frame,
            a=miss.knot,
            quantity=say(f"behaviour.{miss.quantity}", ctx.lang),
            want=want,
            got=got,
        )


def _meet(ctx, m):
    if ctx.probe_missing("meet", "item.meet"):
        return
    x, v = ctx.traj("meet")
    ok = np.isfinite(x).all() and np.isfinite(v).all()
    damper = _damper_at_meeting(ctx, m) if ok else None
    if damper is not None:
        ctx.add("item.meet", "fail", "meet.damper", damper)
        return
    ctx.add("item.meet", "pass" if ok else "fail", "meet.ok" if ok else "meet.nan")


ONE_EVALUATION = ("method.semi-implicit-euler", "method.explicit-euler", "method.heun-seed")


def _damper_at_meeting(ctx, m):
    """Tasks 6–7, where every item so far passed and the update evaluates the forces once: the params of
    "meet.damper" when the file's dampers at l = 0 (p2 on p1 and moving, less the same state at rest) are not the
    answer key's, else None."""
    damper = next((c for c in ctx.out if c.id == "item.damper"), None)
    names = {p.name: p for p in ctx.variant_probes("small-dt")} if m is not None else {}
    failed = any(c.status != "pass" for c in ctx.out)  # a file that fails already: its items say more
    # one force evaluation a frame: a later stage's moved knots are apart again, and their spring has a direction
    single = any(c.cause in ONE_EVALUATION for c in ctx.out if c.id.startswith("item.update"))
    if damper is None or failed or not single or MEET_MOVING not in names:
        return None
    runs = [ctx.traj(n, "small-dt") for n in (MEET_STILL, MEET_MOVING)]
    if any(r is None or not np.isfinite(r[1]).all() for r in runs):
        return None
    (_, v_still), (_, v_moving) = runs
    p_still, p_moving = names[MEET_STILL], names[MEET_MOVING]
    got = ((v_moving[1] - p_moving.v0) - (v_still[1] - p_still.v0)) / m["tau0"]
    c_w = ctx.constant("c", m["key"].c)  # the file's own c and m: the small-dt variant changes dt alone
    if not isinstance(c_w, float):
        return None
    key = dataclasses.replace(m["key"], c=c_w, m=m["m_w"])
    model = behaviour.model_of(key, key.stencil(), "relative")
    want = model.accel(p_moving.x0, p_moving.v0) - model.accel(p_still.x0, p_still.v0)
    if np.abs(got - want).max() <= 1e-3 * np.abs(want).max():
        return None
    want_1, got_1 = fmt_pair(want[1], got[1])  # p1, still: only the meeting spring's damper reaches it
    return {"w": fmt(p_moving.v0[2]), "want": want_1, "got": got_1}
