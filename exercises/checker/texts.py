"""Every name and message the checker shows, in English and Japanese (the handout's language and terms).

`say(key, lang, **params)` renders one. Keys ending in a ratio word (".half", ".twice", ".other") are chosen by the
judgement. tests/test_messages.py checks that both languages have every key and the same placeholders.
"""

import os

import numpy as np

from sim.methods import REGISTRY

from .texts_cli import CLI
from .texts_forces import FORCES
from .texts_items import ITEMS
from .texts_shrink import SHRINK
from .texts_update import UPDATE

LANGS = ("en", "ja")
STRICT = "BIYON_STRICT_TEXTS"  # set by the tests (tests/conftest.py): there a message missing a value raises

M = {**ITEMS, **CLI, **FORCES, **UPDATE, **SHRINK}
M.update({f"method.{m.name}": m.note for m in REGISTRY if m.note})  # the integrator registry's notes


def say(key, lang="en", **params):
    """The message `key` in `lang`, with its placeholders filled (a missing one left empty, or under STRICT a
    KeyError)."""
    text = M[key][LANGS.index(lang)]
    if "{as_}" in text:
        params.setdefault("as_", f" (= {params['as']})" if params.get("as") else "")
    return text.format_map(_Blank(params, key))


class _Blank(dict):
    """A message's values: a placeholder without one reads as "" for a user, and raises under the tests."""

    def __init__(self, params, key):
        super().__init__(params)
        self.key = key

    def __missing__(self, name):
        if os.environ.get(STRICT):
            raise KeyError(f"message {self.key!r} has no value for {{{name}}}")
        return ""


def default_lang(environ=None):
    """ja when LC_ALL, LC_MESSAGES or LANG (the first set) starts with ja, else en."""
    environ = os.environ if environ is None else environ
    for var in ("LC_ALL", "LC_MESSAGES", "LANG"):
        value = environ.get(var)
        if value:
            return "ja" if value.lower().startswith("ja") else "en"
    return "en"


def fmt(p, digits=4):
    if np.ndim(p) == 0:
        return f"{float(p):.{digits}g}"
    p = np.asarray(p, float)
    top = np.abs(p).max() if p.size else 0.0
    p = np.where(np.abs(p) < 1e-6 * top, 0.0, p)  # measurement noise on a zero component reads as 0
    return "(" + ", ".join(f"{float(c):.{digits}g}" for c in p) + ")"


def fmt_pair(want, got):
    """Both values to the fewest digits (4 at least, 15 at most) at which they read differently."""
    for digits in range(4, 16):
        a, b = fmt(want, digits), fmt(got, digits)
        if a != b:
            return a, b
    return a, b


def fmt_dt(dt):
    """A dt with its 1/N reading when it has one: '0.03333 (1/30)'."""
    if dt > 0 and abs(1 / dt - round(1 / dt)) < 1e-6 * (1 / dt) and round(1 / dt) > 1:
        return f"{dt:.4g} (1/{round(1 / dt)})"
    return f"{dt:.4g}"
