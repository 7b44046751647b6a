"""The live window's checker list (app/window/panel.py verdict_lines): every item is there, pass or fail, in lines that
fit the panel's width, in the characters GGUI's font has."""

import random

import pytest

from app.window.panel import ascii_short, verdict_lines
from exercises.checker.texts_items import SHORT

WORDS = ["the", "shear", "springs'", "rest", "length", "is", "h,", "not", "√2·h:", "f", "−", "c·(v1", "v0)", "½", "≈"]


class Verdict:
    def __init__(self, status, summary, items):
        self.status, self.summary, self.items = status, summary, items


def random_verdict(rng):
    ids = rng.sample(sorted(SHORT), rng.randint(1, 15))
    items = []
    for i in ids:
        status = rng.choice(["pass", "pass", "fail", "error"])
        name = " ".join(rng.choice(WORDS) for _ in range(rng.randint(1, 12)))
        message = "" if status == "pass" else " ".join(rng.choice(WORDS) for _ in range(rng.randint(1, 40)))
        items.append(dict(id=i, status=status, name=name, short=SHORT[i], message=message))
    passed = sum(i["status"] == "pass" for i in items)
    status = rng.choice(["pass", "fail", "error", "running", "not run"])
    return Verdict(status, f"{passed}/{len(items)} pass", items)


@pytest.mark.parametrize("seed", range(40))
def test_every_item_is_listed_pass_or_fail_within_the_width(seed):
    rng = random.Random(seed)
    v, chars = random_verdict(rng), rng.randint(20, 60)
    lines = [text for text, _ in verdict_lines(v, chars)]
    assert all(len(t) <= chars and t.isascii() for t in lines), (chars, lines)
    head = {"running": "checking", "not run": "not checked", "error": "error"}.get(v.status, v.summary)
    assert lines[0].startswith(head), lines
    failed = [i for i in v.items if i["status"] != "pass"]
    fail_lines = [t for t in lines if t.startswith("FAIL ")]
    assert len(fail_lines) == len(failed), (failed, lines)
    start = next((n for n, t in enumerate(lines) if t.startswith("ok:")), len(lines))
    ok_text = " ".join(lines[start:])
    passed = [i["short"] for i in v.items if i["status"] == "pass"]
    if passed:  # each passing item by its short name, unless five lines run out ("...")
        shown = [p for p in passed if p in ok_text]
        assert shown == passed or ok_text.endswith("..."), (passed, lines)
    else:
        assert not ok_text, lines
    if failed:  # the first failure's message, shortened, after the failing items
        assert lines[1 + len(failed)].startswith(ascii_short(failed[0]["message"], 10**6).split()[0]), lines
    assert len(lines) <= 1 + len(failed) + 3 + 5


def test_every_item_has_a_short_ascii_name():
    from exercises.checker.texts import M

    items = {k for k in M if k.startswith("item.")}
    assert items <= set(SHORT), items - set(SHORT)
    assert set(SHORT) - items <= {"error"}, set(SHORT) - items
    for key, short in SHORT.items():
        assert short.isascii() and 0 < len(short) <= 16, (key, short)
