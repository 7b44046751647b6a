"""The class report: one self-contained HTML page of a class check (or of one file), for a teacher to read before
the next lecture. No network references: the CSS, the script and the data are inline, so the file can be mailed
or uploaded to an LMS as it is.

It holds the class at a glance (pass, fail and error counts, and each item's pass rate as bars), the common
mistakes grouped by item and cause, a sortable table of student × item (a cell's message on click), each
student's motion drawn beside the answer key's (2D, or the 3D net turned by dragging), and near-identical pairs
(app/report/similarity.py), said to be a hint for a person to judge. The scoring rule of grades.csv is stated on it.
"""

import html
import json
import os

from ..replay.script import REPLAYER
from . import counterexample
from .assets import CSS, SCRIPT
from .similarity import THRESHOLD, similar_pairs

TEXT = {
    "en": {
        "title": "Task {task}: class report",
        "one": "Task {task}: {name}",
        "made": "checked {when}, {n} file(s), sandbox: {sandbox}",
        "glance": "The class at a glance",
        "items": "Share of the class that passes each item",
        "mistakes": "Common mistakes",
        "no_mistakes": "No item failed.",
        "students": "{n} student(s)",
        "table": "Student × item",
        "table_hint": "Click a cell for its message, a heading to sort.",
        "repair": "a hint for the teacher: line {line}: with `{now}` in place of `{was}` the file matches the answer "
        "key in every situation tried",
        "file": "file",
        "time": "checked",
        "status": "status",
        "score": "score",
        "motion": "Motion beside the answer key",
        "motion_hint": "Grey: the answer key; colour: the file, over its first {s} s from the task's start. "
        "Drag a 3D view to turn it.",
        "pause": "pause",
        "play": "play",
        "similar": "Similar pairs",
        "similar_hint": "Near-identical code after comments, layout and names are taken out, and after the "
        "template's lines and what half the class shares. A hint for a person to judge, not a verdict.",
        "no_similar": "No pair shares {p} % or more.",
        "share": "{p} % shared",
        "scoring": "Scoring (grades.csv): each item of the task weighs {rule}; a file scores the weights of the "
        "items it passes; a file that errors scores 0.",
        "equal": "1 (equal weights)",
        "pass": "pass",
        "fail": "fail",
        "error": "error",
    },
    "ja": {
        "title": "課題 {task}：クラスのレポート",
        "one": "課題 {task}：{name}",
        "made": "チェック日時 {when}、ファイル {n} 個、サンドボックス：{sandbox}",
        "glance": "クラス全体",
        "items": "項目ごとの合格者の割合",
        "mistakes": "よくある間違い",
        "no_mistakes": "不合格の項目はありません。",
        "students": "{n} 人",
        "table": "学生 × 項目",
        "table_hint": "セルをクリックするとメッセージが出ます。見出しをクリックすると並べ替えます。",
        "repair": "教員向けのヒント：{line}行目の `{was}` を `{now}` にすると、試したすべての状況で正解と一致します",
        "file": "ファイル",
        "time": "チェック日時",
        "status": "結果",
        "score": "得点",
        "motion": "模範解答と並べた動き",
        "motion_hint": "灰色が模範解答、色つきが提出ファイルです（課題の初期状態から最初の {s} 秒）。"
        "3D の図はドラッグで回せます。",
        "pause": "一時停止",
        "play": "再生",
        "similar": "よく似た組",
        "similar_hint": "コメント・レイアウト・名前を取り除き、テンプレートの行とクラスの半数以上に共通する部分も"
        "除いたうえで、ほぼ同じコードの組です。人が判断するための手がかりであり、判定ではありません。",
        "no_similar": "{p} % 以上共通する組はありません。",
        "share": "{p} % 共通",
        "scoring": "採点（grades.csv）：課題の各項目の重みは {rule}。ファイルの得点は合格した項目の重みの合計、"
        "エラーのファイルは 0 点です。",
        "equal": "1（すべて同じ）",
        "pass": "合格",
        "fail": "不合格",
        "error": "エラー",
    },
}


def _t(lang, key, **kw):
    return TEXT[lang][key].format(**kw)


def item_columns(entries):
    """[(item id, item name)] in the order the checker lists them, over every file of the class."""
    seen = {}
    for e in entries:
        for t in e["result"]["tests"]:
            seen.setdefault(t["id"], t["name"])
    return list(seen.items())


def scores(entries, weights):
    """{file: (score, max score)}: the weights of the items passed, against every item of the class."""
    columns = [i for i, _ in item_columns(entries)]
    top = sum(weights.get(i, 1.0) for i in columns)
    out = {}
    for e in entries:
        r = e["result"]
        got = (
            0.0
            if r["status"] == "error"
            else sum(weights.get(t["id"], 1.0) for t in r["tests"] if t["status"] == "pass")
        )
        out[e["file"]] = (round(got, 3), round(top, 3))
    return out


def mistakes(entries):
    """[(item name, example message, [files], cause)] of the failing items grouped by item and cause, largest
    first; the example is the first file's."""
    groups = {}
    for e in entries:
        for t in e["result"]["tests"]:
            if t["status"] != "pass":
                key = (t["id"], t.get("cause") or t["message"])
                groups.setdefault(key, (t["name"], t["message"], [], t.get("cause", "")))[2].append(e["file"])
    return sorted(groups.values(), key=lambda g: (-len(g[2]), g[0]))


def _data(task, entries, sources, template, lang, weights):
    columns = item_columns(entries)
    score = scores(entries, weights)
    students = []
    reference = None
    for e in entries:
        r, m = e["result"], dict(e.get("motion") or {})
        reference = reference or m.pop("reference", None)
        m.pop("reference", None)
        if r["status"] == "error":  # the error instead of a motion
            m = {"error": (r.get("message") or "error").splitlines()[0][:300]}
        cells = {t["id"]: [t["status"], t["message"]] for t in r["tests"]}
        students.append(
            {
                "file": e["file"],
                "time": e["time"],
                "status": r["status"],
                "message": r.get("message", ""),
                "score": score[e["file"]][0],
                "max": score[e["file"]][1],
                "cells": cells,
                "motion": m,
                "counter": counterexample.svg(r.get("counterexample"), lang),
                "repair": _repair_line(r.get("repair"), lang),
                "counter_item": "item.behaviour",
            }
        )
    pairs = similar_pairs(sources, template) if len(sources) > 1 else []
    return {
        "task": task,
        "lang": lang,
        "columns": columns,
        "students": students,
        "reference": reference,
        "pairs": [{"score": s, "a": a, "b": b} for s, a, b in pairs],
    }


def _repair_line(found, lang):
    """The smallest repair as the teacher reads it: "line 14: with `>=` in place of `>` it matches", or ""."""
    if not found or "line" not in found:
        return ""
    return _t(lang, "repair", line=found["line"], now=found["now"], was=found["was"])


def render(task, entries, sources, template="", lang="en", weights=None, title=None):
    """The report's HTML. entries: [{file, time, result (the checker's dict), motion}]; sources: {file: text}."""
    weights = weights or {}
    data = _data(task, entries, sources, template, lang, weights)
    counts = {s: sum(e["result"]["status"] == s for e in entries) for s in ("pass", "fail", "error")}
    rule = _t(lang, "equal") if not weights else ", ".join(f"{k} = {v:g}" for k, v in sorted(weights.items()))
    rule += "" if not weights else " (" + _t(lang, "equal") + ")"
    esc = html.escape
    when = max((e["time"] for e in entries), default="")
    sandboxes = sorted({e["result"].get("sandbox", "?") for e in entries})
    heading = title or _t(lang, "title", task=task)
    parts = [
        f"<h1>{esc(heading)}</h1>",
        f"<p class=meta>{esc(_t(lang, 'made', when=when, n=len(entries), sandbox=', '.join(sandboxes)))}</p>",
        f"<section id=glance><h2>{esc(_t(lang, 'glance'))}</h2><p class=counts>",
    ]
    for s in ("pass", "fail", "error"):
        parts.append(
            f"<span class='count {s}' id=count-{s} data-count={counts[s]}>{esc(_t(lang, s))}: {counts[s]}</span>"
        )
    parts.append(f"</p><h3>{esc(_t(lang, 'items'))}</h3><div id=bars>")
    ran = entries  # the whole class: a file that errors passes no item
    for item, name in data["columns"]:
        passed = sum(any(t["id"] == item and t["status"] == "pass" for t in e["result"]["tests"]) for e in ran)
        share = round(100 * passed / len(ran)) if ran else 0
        parts.append(
            f"<div class=bar data-item='{esc(item)}' data-share={share}><span class=label>{esc(name)}</span>"
            f"<span class=track><span class=fill style='width:{share}%'></span></span><span class=pct>{share} %"
            f" ({passed}/{len(ran)})</span></div>"
        )
    parts.append(f"</div></section><section id=mistakes><h2>{esc(_t(lang, 'mistakes'))}</h2>")
    groups = mistakes(entries)
    if not groups:
        parts.append(f"<p>{esc(_t(lang, 'no_mistakes'))}</p>")
    pictures = {s["file"]: s["counter"] for s in data["students"] if s["counter"]}
    repairs = {s["file"]: s["repair"] for s in data["students"] if s["repair"]}
    for name, message, files, cause in groups:
        first = message.splitlines()[0] if message else ""
        picture = pictures.get(files[0], "") if cause == "behaviour.shrunk" else ""  # the example's own drawing
        parts.append(
            f"<div class=group data-n={len(files)}>{picture}<b>{esc(name)}</b>: {esc(first)}"
            f" <span class=n>{esc(_t(lang, 'students', n=len(files)))}</span>"
            f"<div class=who>{esc(', '.join(files))}</div>"
            + "".join(f"<div class=repair>{esc(f)}: {esc(repairs[f])}</div>" for f in files if f in repairs)
            + "</div>"
        )
    parts.append(
        f"</section><section id=table><h2>{esc(_t(lang, 'table'))}</h2><p class=hint>{esc(_t(lang, 'table_hint'))}"
        f"</p><div class=scroll><table id=grid><thead><tr><th data-key=file>{esc(_t(lang, 'file'))}</th>"
        f"<th data-key=time>{esc(_t(lang, 'time'))}</th><th data-key=status>{esc(_t(lang, 'status'))}</th>"
        f"<th data-key=score>{esc(_t(lang, 'score'))}</th>"
    )
    for i, (_, name) in enumerate(data["columns"]):
        parts.append(f"<th data-key=c{i} title='{esc(name)}'>{i + 1}</th>")
    parts.append("</tr></thead><tbody></tbody></table></div><pre id=detail></pre><div id=counter></div></section>")
    seconds = next((s["motion"].get("seconds") for s in data["students"] if s["motion"].get("seconds")), 1)
    parts.append(
        f"<section id=motion><h2>{esc(_t(lang, 'motion'))}</h2><p class=hint>{esc(_t(lang, 'motion_hint', s=seconds))}"
        f" <button id=playpause data-pause='{esc(_t(lang, 'pause'))}' data-play='{esc(_t(lang, 'play'))}'>"
        f"{esc(_t(lang, 'pause'))}</button></p><div id=views></div></section>"
    )
    parts.append(
        f"<section id=similar><h2>{esc(_t(lang, 'similar'))}</h2><p class=hint>{esc(_t(lang, 'similar_hint'))}</p>"
    )
    if not data["pairs"]:
        parts.append(f"<p>{esc(_t(lang, 'no_similar', p=round(100 * THRESHOLD)))}</p>")
    for p in data["pairs"]:
        parts.append(
            f"<div class=pair data-score={p['score']}><h3>{esc(p['a'])} — {esc(p['b'])}: "
            f"{esc(_t(lang, 'share', p=round(100 * p['score'])))}</h3><div class=side>"
            f"<pre>{esc(sources[p['a']])}</pre><pre>{esc(sources[p['b']])}</pre></div></div>"
        )
    parts.append(f"</section><p class=meta>{esc(_t(lang, 'scoring', rule=rule))}</p>")
    labels = {s: _t(lang, s) for s in ("pass", "fail", "error")}
    payload = json.dumps({**data, "labels": labels}, ensure_ascii=False, separators=(",", ":"))
    payload = payload.replace("</", "<\\/")  # no file content can close the script
    return (
        f"<!doctype html><html lang={lang} class=biyon-report><head><meta charset=utf-8><title>{esc(heading)}</title>"
        f"<meta name=viewport content='width=device-width'><style>{CSS}</style></head><body>"
        + "".join(parts)
        + f"<script>const DATA={payload};</script><script>{REPLAYER}</script><script>{SCRIPT}</script></body></html>"
    )


def write(path, page):
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(page)


def read_source(path):
    try:
        with open(path, encoding="utf-8", errors="replace") as fh:
            return fh.read()
    except OSError:
        return ""


def template_for(task):
    import exercises

    return read_source(os.path.join(os.path.dirname(os.path.abspath(exercises.__file__)), f"task{task}.py"))
