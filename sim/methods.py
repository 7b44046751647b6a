"""The integrator registry: one record per time-stepping method, and everything else derives from it.

The settings' choices and --help, the window's Tab order (the order here), the Taichi stage updates
(integrators.py), the NumPy twins (reference.py), the stability theory (its R(z) comes from the method's own
step), the charts' markers and colours, the checker's notes and the tests' expected orders all read these
records. Adding an explicit Runge–Kutta method is one `Method(kind="rk", a=..., b=...)` record below.
"""

from __future__ import annotations

import dataclasses
import math

ONE_STAGE, RK, VERLET, IMPLICIT = range(4)  # kinds (ints: Taichi reads them with ti.static)


@dataclasses.dataclass(frozen=True)
class Method:
    name: str
    kind: str  # ONE_STAGE (v += a·h, x += h·v + beta·h²·a), RK (Butcher tableau a, b), VERLET, IMPLICIT
    order: int  # of accuracy, the formula's (the tests fit it)
    symplectic: bool  # when undamped: its energy error stays bounded instead of drifting
    description: str  # one line for --help and the window
    marker: str  # matplotlib marker of the charts
    colour: str  # and its colour
    beta: float = 0.0  # ONE_STAGE: x += h·v + beta·h²·a (0 forward Euler, 1 semi-implicit, ½ the handout's Heun)
    a: tuple = ()  # RK: the strictly lower Butcher matrix, rows 1 .. stages-1 (row i: coefficients of k_0..k_i-1)
    b: tuple = ()  # RK: the weights
    task7: bool = True  # the checker accepts it for task 7 (the handout's Heun task: not the plain Eulers)
    note: tuple = ()  # the checker's (English, Japanese) note when a student's file uses it; () for none

    @property
    def stages(self) -> int:
        """Force evaluations per step (the implicit solver: one plus its CG iterations, counted apart)."""
        return len(self.b) if self.kind == RK else 1

    @property
    def passes(self) -> tuple:
        """The passes of one step over the knots (sim/step/passes.py), each reading what its neighbours wrote in the one
        before: one for a one-stage method, drift and kick for verlet, one a stage for RK; none for the solver."""
        if self.kind == RK:
            return tuple(f"stage {t}" for t in range(len(self.b)))
        return {ONE_STAGE: ("step",), VERLET: ("drift", "kick")}.get(self.kind, ())

    @property
    def explicit(self) -> bool:
        return self.kind != IMPLICIT

    def polynomial(self):
        """Coefficients of the stability function R(z) = 1 + Σ_p bᵀA^(p-1)1 z^p of an explicit RK method (or a
        one-stage method that is one, forward Euler); None for the others, whose R comes from their step."""
        if self.kind == ONE_STAGE and self.beta == 0.0:
            return (1.0, 1.0)
        if self.kind != RK:
            return None
        s = len(self.b)
        rows = [[0.0] * s] + [list(r) + [0.0] * (s - len(r)) for r in self.a]
        vec = [1.0] * s  # A^(p-1)·1
        coefs = [1.0]
        for _ in range(s):
            coefs.append(sum(bi * vi for bi, vi in zip(self.b, vec, strict=True)))
            vec = [sum(rows[i][j] * vec[j] for j in range(s)) for i in range(s)]
        return tuple(coefs)


_R2 = math.sqrt(2.0)

REGISTRY = [
    Method(
        "explicit-euler", ONE_STAGE, 1, False,
        "forward Euler: p += v(t)·dt, v += a(t)·dt (order 1)", "o", "tab:blue", beta=0.0, task7=False,
        note=(
            "that is forward (explicit) Euler: p uses v(t), not the new v; the handout's code uses the new v "
            "(semi-implicit Euler), which is stable here while forward Euler is not. Accepted.",
            "それは前進（陽的）オイラー法です：p に新しい v ではなく v(t) を使っています。資料のコードは新しい v を使う"
            "半陰的オイラー法で、ここでは安定ですが前進オイラー法は安定ではありません。正解として受け付けます。",
        ),
    ),
    Method(
        "semi-implicit-euler", ONE_STAGE, 1, True,
        "the handout's tasks 3–6: v += a·dt, then p += v(t+dt)·dt (symplectic, order 1)", "^", "tab:orange",
        beta=1.0, task7=False,
    ),
    Method(
        "heun-seed", ONE_STAGE, 1, False,
        "the handout's task 7: v' = v + a(t)·dt, p += ½(v + v')·dt, a evaluated once (order 1)", "s", "tab:green",
        beta=0.5,
    ),
    Method(
        "heun", RK, 2, False,
        "two-stage Heun (trapezoid RK2, second force evaluation at the predicted state, order 2)", "D", "tab:red",
        a=((1.0,),), b=(0.5, 0.5),
        note=(
            "that is the true two-stage Heun (a second force evaluation at the predicted state): second order, more "
            "accurate than the handout's form. Accepted.",
            "それは本来の2段のホイン法です（予測した状態で力をもう一度評価）：2次精度で、資料の形より正確です。正解として受け付けます。",
        ),
    ),
    Method(
        "midpoint", RK, 2, False,
        "two-stage midpoint RK2 (force evaluated at t + dt/2, order 2)", "v", "tab:purple",
        a=((0.5,),), b=(0.0, 1.0),
        note=(
            "that is the true two-stage midpoint method: second order, more accurate than the handout's form. "
            "Accepted.",
            "それは本来の2段の中点法（改良オイラー法）です：2次精度で、資料の形より正確です。正解として受け付けます。",
        ),
    ),
    Method(
        "verlet", VERLET, 2, True,
        "velocity Verlet: p += v·dt + ½a·dt², v += ½(a + a')·dt, a' reused next step; with a damper a' is taken "
        "at the predicted velocity v + a·dt (symplectic when undamped, order 2)", "X", "tab:pink",
        note=(
            "that is velocity Verlet (the handout's Verlet method, \"famous for Mario's jump\"): second order and "
            "symplectic: the energy of an undamped system stays bounded. Accepted.",
            "それは速度ベレ法です（資料の「マリオのジャンプで有名なベレ法」）：2次精度のシンプレクティックな方法で、"
            "減衰のない網のエネルギーは増え続けません。正解として受け付けます。",
        ),
    ),
    Method(
        "rk4", RK, 4, False,
        "classical fourth-order Runge–Kutta (order 4)", "*", "tab:brown",
        a=((0.5,), (0.0, 0.5), (0.0, 0.0, 1.0)), b=(1 / 6, 1 / 3, 1 / 3, 1 / 6),
        note=(
            "that is fourth-order Runge–Kutta: far more accurate than asked. Accepted.",
            "それは4次のルンゲ＝クッタ法です：求められたよりずっと正確です。正解として受け付けます。",
        ),
    ),
    Method(
        "rk-gill", RK, 4, False,
        "Runge–Kutta–Gill: fourth order with Gill's √2 coefficients (order 4)", "h", "tab:olive",
        a=((0.5,), ((_R2 - 1) / 2, (2 - _R2) / 2), (0.0, -_R2 / 2, 1 + _R2 / 2)),
        b=(1 / 6, (2 - _R2) / 6, (2 + _R2) / 6, 1 / 6),
        note=(
            "that is Runge–Kutta–Gill (fourth order, Gill's √2 coefficients): far more accurate than asked. Accepted.",
            "それはルンゲクッタギル法です（4次精度、ギルの√2の係数）：求められたよりずっと正確です。正解として受け付けます。",
        ),
    ),
    Method(
        "backward-euler", IMPLICIT, 1, False,
        "linearised backward Euler (Baraff–Witkin), matrix-free CG: stable at any dt, damps (order 1)", "P",
        "tab:gray", task7=False,
    ),
]  # fmt: skip

METHODS = {m.name: m for m in REGISTRY}
NAMES = list(METHODS)  # the settings' choices and the window's Tab order (one list, shared, so register() reaches it)


def get(name) -> Method:
    return METHODS[name]


def register(method: Method):
    """Add a method at run time (before the app's modules are imported): tests/test_registry.py shows that a new
    explicit Runge–Kutta method then reaches the settings, the scenes, the NumPy twin and the stability theory."""
    if method.name in METHODS:
        raise ValueError(f"integrator {method.name!r} is already registered")
    rows_ok = len(method.a) == len(method.b) - 1 and all(len(r) == i + 1 for i, r in enumerate(method.a))
    if method.kind == RK and not rows_ok:
        raise ValueError(f"integrator {method.name!r}: a needs rows of 1 .. {len(method.b) - 1} coefficients")
    REGISTRY.append(method)
    METHODS[method.name] = method
    NAMES.append(method.name)
