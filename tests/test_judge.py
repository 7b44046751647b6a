"""The checker's judges on measured terms, with no child process: fits of known laws on the probes' kind of
random states, many draws each. A check draws new states every time, so a verdict must not rest on a ratio of
two roundings (a term that is absent as written): it must give the same items for every draw. And the residual's
"whole numbers" reading, on accelerations as a check measures them."""

import numpy as np
import pytest

from exercises.checker import judge_constants
from exercises.checker.answer_key import key_for
from exercises.checker.fit import fit, rest_state
from exercises.checker.probes import FIT_PROBES

DRAWS = 60


def _law(key, normalised=True, rest=None, skip_prev=False):
    """a(x) of a chain's springs, −k(l − l0)e per partner (−k(l − l0)d when not normalised) over m; `rest`
    in place of the key's l0 is a literal; `skip_prev` leaves out every knot's spring from i − 1."""
    l0 = key.rest if rest is None else rest

    def accel(x):
        a = np.zeros_like(x)
        for i in range(len(x)):
            for j in (i - 1, i + 1):
                if 0 <= j < len(x) and not (skip_prev and j == i - 1):
                    d = x[i] - x[j]
                    length = np.linalg.norm(d)
                    a[i] += -key.k * (length - l0) * (d / length if normalised else d) / key.m
        return a

    return accel


def _fit(key, accel, rng):
    stencil = key.stencil()
    states = []
    for _ in range(FIT_PROBES["chain"]):  # the fit probes' states, as probes.py draws them
        x = rest_state(stencil, key.rest, rng, stretch=0.3)
        v = rng.normal(0, 100.0, x.shape)
        states.append((x, v, accel(x)))
    return fit(stencil, states, key.fitted())


@pytest.mark.parametrize(
    "case, want",
    [("literal l0", [("l0", 30.0)]), ("no normalisation", []), ("no spring from i-1", []), ("correct", [])],
)
def test_a_literal_rest_is_named_for_every_draw_and_nothing_else_is(case, want):
    key = key_for(4)
    changed = key.as_changed()
    laws = {
        "literal l0": (dict(rest=key.rest), dict(rest=key.rest)),
        "no normalisation": (dict(normalised=False), dict(normalised=False)),
        "no spring from i-1": (dict(skip_prev=True), dict(skip_prev=True)),
        "correct": ({}, {}),
    }
    assert key.rest == 30.0
    written, other = laws[case]
    rng = np.random.default_rng(7)
    first = None
    for _ in range(DRAWS):
        fit0 = _fit(key, _law(key, **written), rng)
        fit1 = _fit(changed, _law(changed, **other), rng)
        ratios = judge_constants.follow_ratios(fit0, fit1, key, changed)
        assert judge_constants.literal_verdicts(ratios, key) == want, ratios
        first = first or ratios  # every ratio that the judges read is a property of the law, not of the draw
        assert ratios.keys() == first.keys() and all(abs(ratios[t] / first[t] - 1) < 1e-6 for t in first), ratios


def test_whole_numbers_are_told_by_the_accelerations_that_can_show_a_fraction():
    from exercises.checker.residual import _whole

    rng = np.random.default_rng(3)
    integers = np.round(rng.normal(0, 2000, (12, 6, 2)))
    assert _whole(integers + rng.normal(0, 1e-8, integers.shape))  # an i32 accumulator, measured
    floats = rng.normal(0, 2000, (12, 6, 2))
    assert not _whole(floats)
    floats[0, 0] = 3e11  # one division by a small number: huge beside the rest, whole at any fraction
    assert not _whole(floats)
    assert not _whole(np.zeros((12, 6, 2)))
