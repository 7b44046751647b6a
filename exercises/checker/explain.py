"""How a shrunk counterexample (shrink.Counter) becomes one message: the situation in the handout's terms, the
answer key's value and the file's there, and what the difference follows (texts_shrink.py holds the words)."""

from .texts import fmt, fmt_dt, fmt_pair, say

AXES = "xyz"


def _axis(axis, sign):
    return ("+" if sign > 0 else "−") + AXES[axis]


def params_of(c, lang):
    """The parameters of behaviour.shrunk for Counter c, each rendered in `lang`."""
    st, s, k = c.stencil, c.sit, c.key
    name = st.knot_name
    j = name(s.mover) if s.mover >= 0 else ""
    axis = _axis(s.axis, s.sign) if s.axis >= 0 else ""
    spring = ""
    if c.spring is not None:
        partner, rest, length = c.spring
        state = "stretched" if length > rest else "compressed"
        spring = say(
            f"shrunk.spring.{state}", lang, a=name(c.knot), b=name(partner), rest=fmt(rest), length=fmt(length)
        )
    where = say(f"shrunk.where.{s.level}", lang, j=j, axis=axis, d=fmt(s.amount), u=fmt(s.amount), pin=s.pin,
                spring=spring)  # fmt: skip
    if c.variant == "alone.position":
        variant = say("shrunk.variant.longer", lang, n=st.n)
    elif c.variant.startswith("alone."):
        const = c.variant.removeprefix("alone.")
        value = getattr(k, "rest" if const in ("l0", "h") else const)
        variant = say("shrunk.variant.alone", lang, name=const, value=fmt_dt(value) if const == "dt" else fmt(value))
    elif c.variant == "resized":
        variant = say("shrunk.variant.resized", lang, ni=st.shape[0], nj=st.shape[1])
    elif c.variant == "changed":
        values = ", ".join(f"{n} = {fmt(getattr(k, 'rest' if n in ('l0', 'h') else n))}" for n in k.names)
        variant = say("shrunk.variant.changed", lang, values=values)
    else:
        variant = say(f"shrunk.variant.{c.variant}", lang, dt=fmt_dt(k.dt) if k.dt > 1e-3 else f"{k.dt:g}")
    frames = say("shrunk.frames.one", lang) if s.probe.frames == 1 else say(
        "shrunk.frames.many", lang, f=c.frame, n=s.probe.frames)  # fmt: skip
    quantity = say(f"shrunk.quantity.{c.quantity}", lang)
    want, got = fmt_pair(c.want, c.got)
    key, more = c.why
    when = ""
    if s.level in ("moved", "moving"):
        when = say(f"shrunk.when.{s.level}", lang, j=j, axis=axis)
    why = say(key, lang, a=name(c.knot), quantity=quantity, when=when, **more)
    but = more.get("but")
    if but == "spring":
        why += say(f"shrunk.but.{more['state']}", lang)
    elif but == "sign":
        why += say("shrunk.but.sign", lang, j=j)
    elif but == "axis":
        why += say("shrunk.but.axis", lang, j=j, axis=_axis(more["other_axis"], 1))
    return {"where": where, "variant": variant, "frames": frames, "a": name(c.knot), "quantity": quantity,
            "want": want, "got": got, "why": why}  # fmt: skip
