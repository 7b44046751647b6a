"""Both languages have every message, with the same placeholders; the CLI speaks the reader's language (--lang,
else LC_ALL/LANG), and the JSON results carry the same language."""

import json
import os
import re
import string

import pytest
from conftest import ROOT, biyon

from exercises.checker import texts as messages

FIELD = string.Formatter()


def placeholders(text):
    return sorted({name for _, name, _, _ in FIELD.parse(text) if name})


def test_every_key_in_both_languages_with_the_same_placeholders():
    for key, texts in messages.M.items():
        assert len(texts) == len(messages.LANGS), key
        en, ja = texts
        assert en.strip() and ja.strip(), key
        assert placeholders(en) == placeholders(ja), key


def test_japanese_is_japanese():
    # every Japanese text has kana or kanji, except the few that are formulas or names only
    formula_only = {"gravity.ok"}
    for key, (_, ja) in messages.M.items():
        if key not in formula_only:
            assert re.search(r"[\u3040-\u30ff\u4e00-\u9fff]", ja), key


def test_every_key_the_checker_uses_exists():
    used = set()
    for folder in ("exercises", "exercises/checker", "app"):
        for name in os.listdir(os.path.join(ROOT, folder)):
            if name.endswith(".py"):
                with open(os.path.join(ROOT, folder, name), encoding="utf-8") as fh:
                    used |= set(
                        re.findall(
                            r'"((?:item|spring|gravity|damper|mass|constants|update|method|fixed|'
                            r"trajectory|meet|star|turn|size|period|error|problem|cli|measure|"
                            r'loop|probe|stay|status)\.[a-z0-9_.\-]+)"',
                            fh.read(),
                        )
                    )
    missing = {k for k in used if k not in messages.M and not k.endswith(".")}
    assert not missing, missing


@pytest.mark.parametrize(
    "env,lang",
    [
        ({"LANG": "ja_JP.UTF-8"}, "ja"),
        ({"LC_ALL": "C", "LANG": "ja_JP"}, "en"),
        ({}, "en"),
        ({"LC_ALL": "ja_JP.UTF-8"}, "ja"),
    ],
)
def test_default_language_from_the_locale(env, lang):
    assert messages.default_lang(env) == lang


@pytest.mark.slow
def test_cli_speaks_japanese_in_terminal_and_json(tmp_path):
    sub = tmp_path / "s.py"
    with open(os.path.join(ROOT, "exercises", "solutions", "task6.py")) as fh:
        sub.write_text(fh.read().replace("- c * (v1 - v0)", "- c * v1"))
    out = tmp_path / "r.json"
    r = biyon("check", "6", str(sub), "--json", str(out), "--lang", "ja")
    assert r.returncode == 1
    assert "不合格" in r.stdout and "ダンパー" in r.stdout and "相対速度" in r.stdout
    data = json.loads(out.read_text())
    assert data["lang"] == "ja" and "ダンパー" in data["message"]
    env = dict(os.environ, LANG="ja_JP.UTF-8", LC_ALL="")
    r = biyon("check", "6", str(sub), env=env)
    assert "不合格" in r.stdout
    r = biyon("check", "6", str(sub), "--lang", "en")
    assert "FAIL" in r.stdout and "absolute velocity" in r.stdout
