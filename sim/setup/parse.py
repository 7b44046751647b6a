"""Parsers of raw setting values and the error every bad value raises: one line, which setting, which value, what
is allowed (sim/setup/settings.py pairs each setting with its parser)."""

from __future__ import annotations

import math

SPRING_KINDS = ("structural", "shear", "bending")


class ConfigError(ValueError):
    """A bad setting; str() is the one line shown to the user."""


class Bad(ConfigError):
    """A parser's reason ("is not a number"); with_settings makes it one whole line with what is allowed."""


def show(raw, limit=80):
    """A value as the user wrote it, cut to about `limit` characters."""
    text = repr(raw) if not isinstance(raw, str) else repr(raw)
    return text if len(text) <= limit else text[: limit - 4] + "…" + text[-3:]


def _float(name, raw):
    try:
        val = float(raw)
    except (TypeError, ValueError):
        raise Bad("is not a number") from None
    if isinstance(raw, bool) or not math.isfinite(val):
        raise Bad("is not a finite number")
    return val


def _int(name, raw):
    if isinstance(raw, bool):
        raise Bad("is not a whole number")
    try:
        val = float(raw)
    except (TypeError, ValueError):
        raise Bad("is not a whole number") from None
    if not math.isfinite(val) or val != int(val):
        raise Bad("is not a whole number")
    return int(val)


def _items(raw, sep=","):
    if isinstance(raw, str):
        return [s.strip() for s in raw.split(sep) if s.strip()]
    if isinstance(raw, (list, tuple)):
        return list(raw)
    return [raw]


def _vec(name, raw):
    return tuple(_float(name, s) for s in _items(raw))


def _points(name, raw):
    if not isinstance(raw, str | list | tuple):
        raise Bad("is not a list of points")
    rows = _items(raw, ";") if isinstance(raw, str) else list(raw)
    pts = []
    for row in rows:
        xy = _vec(name, row)
        if len(xy) != 2:
            raise Bad(f"has point {show(row, 30)}, which is not two numbers x,y")
        pts.append(xy)
    return tuple(pts)


def _indices(name, raw):
    if isinstance(raw, str) and raw.strip().lower() in ("none", ""):
        return ()
    if isinstance(raw, str) and raw.strip().lower() == "corners":
        return "corners"
    return tuple(_int(name, s) for s in _items(raw))


def _size(name, raw):
    if isinstance(raw, bool):
        raise Bad("is not N or ROWSxCOLS")
    parts = _items(raw.replace("x", ","), ",") if isinstance(raw, str) else _items(raw)
    dims = tuple(_int(name, s) for s in parts)
    if len(dims) == 1:
        dims = dims * 2
    if len(dims) != 2:
        raise Bad("is not N or ROWSxCOLS")
    return dims


def _sphere(name, raw):
    if isinstance(raw, str) and raw.strip().lower() in ("none", ""):
        return ()
    vals = _vec(name, raw)
    if len(vals) != 4 or vals[3] <= 0:
        raise Bad("is not cx,cy,cz,r with r > 0")
    return vals


def _substeps(name, raw):
    if isinstance(raw, str) and raw.strip().lower() == "auto":
        return "auto"
    return _int(name, raw)


def _str(name, raw):
    if not isinstance(raw, str):
        raise Bad("is not a word")
    return raw.strip().lower()


def _springs(name, raw):
    if isinstance(raw, str) and raw.strip().lower() == "none":
        return ()
    kinds = tuple(_str(name, s) for s in _items(raw))
    for kind in kinds:
        if kind not in SPRING_KINDS:
            raise Bad(f"holds {kind!r}, which is not a spring kind")
    return tuple(k for k in SPRING_KINDS if k in kinds)  # canonical order
