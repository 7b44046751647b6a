"""Every name and message the checker shows, in English and Japanese (the handout's language and terms).

`say(key, lang, **params)` renders one. Keys ending in a ratio word (".half", ".twice", ".other") are chosen by the
judgement. tests/test_messages.py checks that both languages have every key and the same placeholders.
"""

import os

from sim.methods import REGISTRY

from .texts_forces import FORCES
from .texts_items import ITEMS
from .texts_update import UPDATE

LANGS = ("en", "ja")

M = {**ITEMS, **FORCES, **UPDATE}
M.update({f"method.{m.name}": m.note for m in REGISTRY if m.note})  # the integrator registry's notes


def say(key, lang="en", **params):
    """The message `key` in `lang`, with its placeholders filled (missing ones left empty)."""
    text = M[key][LANGS.index(lang)]
    if "{as_}" in text:
        params.setdefault("as_", f" (= {params['as']})" if params.get("as") else "")
    return text.format_map(_Blank(params))


class _Blank(dict):
    def __missing__(self, key):
        return ""


def default_lang(environ=None):
    """ja when LC_ALL, LC_MESSAGES or LANG (the first set) starts with ja, else en."""
    environ = os.environ if environ is None else environ
    for var in ("LC_ALL", "LC_MESSAGES", "LANG"):
        value = environ.get(var)
        if value:
            return "ja" if value.lower().startswith("ja") else "en"
    return "en"
