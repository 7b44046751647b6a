"""The probes: the states a submission's update() runs from, in each variant, and for how many frames. They are
the app's situations: the preset's start, random states, knots fixed (1) and held by the mouse (2) anywhere, two
knots on top of each other or very close, and the first fit probe's state run again (memory shows).
"""

import numpy as np

from sim.setup.settings import STAR

from .answer_key import CHAIN, DT0, LONGER, NET, RESIZED, key_for
from .fit import chain_stencil, net_stencil, rest_state
from .job import Probe, Variant

FIT_PROBES = {"chain": 12, "net": 32}
AGAIN = "again"  # a measuring variant's probe: its first fit probe's state run again (memory shows)
SHIFTED = "shifted"  # and that state with every knot moved by one vector (a force that is not of p1 − p0 shows)
MEET_STILL, MEET_MOVING = "meet_still", "meet_moving"  # tasks 6–7: p2 on p1, at rest and moving (the damper at l = 0)
CHECKS_OF_FIT = (AGAIN, SHIFTED, MEET_STILL, MEET_MOVING)  # the measuring variants' probes that the fit leaves out
CLOSE = 0.02  # the "close" probe: two knots this fraction of the spacing apart (a threshold on l shows)
HELD_FRAMES = 3  # frames of a "held" probe: more than one, so that what one frame leaves behind shows
TURN_DT = 1.0 / 47.0  # task 2's changed dt: the angle must follow it
ALONE = "alone."  # the variants that change one constant: run last, and only when all else passes


def variants(task, seed=0):
    """The variants the submission runs as, each with its probes (task 1 runs nothing), their random states
    drawn from `seed` (results.seed_of: the file's content and the checker's own source)."""
    star = np.array(STAR, float)
    zeros, none = np.zeros_like(star), np.zeros(6, int)
    if task == 1:  # the app calls update() every frame in task 1 too: it must run and move nothing
        return [Variant("written", {}, [Probe("still", star, zeros, none, 2)])]
    if task == 2:
        rng = np.random.default_rng(seed)
        dragged = star + rng.uniform(-30, 30, star.shape)  # points where the mouse left them, not the star
        pins = none.copy()
        pins[rng.choice(np.arange(1, 5), size=2, replace=False)] = (1, 2)  # a right click's 1, the mouse's 2
        written = [Probe("star", star, zeros, none, 60), Probe("dragged", dragged, zeros, none, 2),
                   Probe("pinned", dragged, zeros, pins, 2)]  # fmt: skip
        return [
            Variant("written", {}, written),
            Variant("turned", {"dt": TURN_DT}, [Probe("star", star, zeros, none, 1)]),
        ]
    return variants_for(task, np.random.default_rng(seed))


def _fit_probes(key, rest, rng):
    st = key.stencil()
    count = FIT_PROBES["net" if key.net else "chain"]
    speed = 3.0 if key.net else 100.0
    none = np.zeros(st.n, int)
    x = rest_state(st, rest, rng)
    u = rng.normal(0, 1, x.shape[1])
    u *= speed * 3 / np.linalg.norm(u)
    probes = [Probe("drift", x, np.broadcast_to(u, x.shape).copy(), none, 1)]
    for r in range(count):
        x = rest_state(st, rest, rng, stretch=0.3)
        probes.append(Probe(f"fit{r}", x, rng.normal(0, speed, x.shape), none, 1))
    # fit0's state once more, after every other: a file without memory gives the same frame again
    probes.append(Probe(AGAIN, probes[1].x0, probes[1].v0, none, 1))
    shift = rng.normal(0, 3 * rest, x.shape[1])
    probes.append(Probe(SHIFTED, probes[1].x0 + shift, probes[1].v0, none, 1))
    return probes


def _meeting(key, rng):
    """Tasks 6–7 at the measuring dt: p2 dragged onto p1 (l = 0), at rest and then moving; the difference of the
    two frames is the dampers' part alone, whatever a file's spring does where its direction is undefined."""
    if key.task not in (6, 7):
        return []
    st = key.stencil()
    x = rest_state(st, key.rest, rng, stretch=0.3)
    x[2] = x[1]
    none, still = np.zeros(st.n, int), np.zeros_like(x)
    moving = still.copy()
    moving[2] = 30.0 * _unit(rng, 2)
    return [Probe(MEET_STILL, x, still, none, 1), Probe(MEET_MOVING, x.copy(), moving, none, 1)]


def variants_for(task, rng):
    key = key_for(task)
    written = _written_probes(key, rng) + held_probes(key, key.stencil(), rng)
    small = Variant("small-dt", {"dt": DT0}, _fit_probes(key, key.rest, rng) + _meeting(key, rng))
    changed = key.changed()
    moved = Variant("changed", changed, _fit_probes(key, changed.get("h", changed.get("l0")), rng))
    out = [Variant("written", {}, written), small, moved]
    if key.net:
        sized = {"NI": RESIZED[0], "NJ": RESIZED[1]}
        out.append(Variant("resized", sized, held_probes(key, key.stencil(RESIZED), rng)))
    for name in key.names:  # one constant at a time: a held state, HELD_FRAMES frames
        overrides, alone = key.alone(name)
        out.append(Variant(f"{ALONE}{name}", overrides, held_probes(alone, key.stencil(), rng, count=1)))
    if not key.net and key.task >= 4:  # a chain of another length: its knots held and moving, as the others
        overrides, _ = key.alone("position")
        out.append(Variant(f"{ALONE}position", overrides, held_probes(key, key.stencil(LONGER), rng, count=1)))
    return out


def held_probes(key, st, rng, count=2):
    """Random states in which some knots are fixed (1) and some held by the mouse (2), the ends or corners among
    them, each run HELD_FRAMES frames: every pin value the app writes, on knots the preset never pins."""
    n = st.n
    probes = []
    for r in range(count):
        x = rest_state(st, key.rest, rng, stretch=0.3)
        fixed = np.zeros(n, int)
        if key.task == 3:  # p0 fixed or held; p1 free or held (the other four points take no part)
            fixed[0] = rng.integers(1, 3)
            fixed[1] = 2 * (r % 2)
        else:
            ends = [0, n - 1] if not key.net else [0, st.shape[1] - 1, n - st.shape[1], n - 1]
            some = rng.choice(n, size=max(2, n // 5), replace=False)
            for i in [*ends[r % 2 :: 2], *some]:
                fixed[i] = rng.integers(1, 3)
            fixed[rng.choice(np.flatnonzero(fixed))] = 2  # at least one knot held
        speed = 3.0 if key.net else 100.0
        v = rng.normal(0, speed, x.shape)
        if key.task == 3:
            v[np.arange(n) != 1] = 0.0  # only p1 takes part: the others stay at rest
        v[fixed != 0] = 0.0  # the app zeroes a knot's velocity when it pins or grabs it
        probes.append(Probe(f"held{r}", x, v, fixed, HELD_FRAMES))
    return probes


def _written_probes(key, rng):
    """Two random states (the update rule, fixed points), a whole trajectory, two knots on top of each other, and
    two knots very close."""
    star = np.array(STAR, float)
    zeros = np.zeros_like(star)
    fixed0 = np.array([1, 0, 0, 0, 0, 0])
    if key.task == 3:
        two = star.copy()
        two[0], two[1] = (0.0, 0.0), (0.0, 50.0)
        probes = [Probe("handout", two, zeros, fixed0, 60)]
        for name in ("random", "random2"):
            rand = star.copy()
            rand[1] = rand[0] + 30.0 * rng.uniform(0.6, 1.4) * _unit(rng, 2)
            v = zeros.copy()
            v[1] = rng.normal(0, 50, 2)
            probes.append(Probe(name, rand, v, fixed0, 1))
        for name, p1 in (("edge", rng.choice([-1.0, 1.0], 2) * VIEW_2D), ("low", (rng.uniform(-10, 10), -60.0))):
            state, v = two.copy(), zeros.copy()
            state[1] = p1  # p1 dragged to the window's edge, or at the bottom of its swing below p0
            v[1] = rng.normal(0, 50, 2)
            probes.append(Probe(name, state, v, fixed0, 1))
        close = two.copy()
        close[1] = close[0] + CLOSE * 30.0 * _unit(rng, 2)
        probes.append(Probe("close", close, zeros, fixed0, 2))
        meet = two.copy()
        meet[1] = meet[0]  # p1 dragged onto p0
        probes.append(Probe("meet", meet, zeros, fixed0, 2))
        return probes
    if key.task < 8:
        st, rest, speed, fixed = chain_stencil(CHAIN), 30.0, 30.0, np.array([1, 0, 0, 1, 0, 0])
        start, long_name, long_fixed, meet_pair = star, "star", fixed0, (2, 1)
    else:
        from sim import build
        from sim.setup.topology import start_positions

        cfg = build("8")
        st, rest, speed = net_stencil(*NET), 1.0, 0.5
        start = start_positions(cfg)
        long_fixed = np.zeros(len(start), int)
        long_fixed[list(cfg.fixed_indices)] = 1
        fixed = long_fixed.copy()
        fixed[45] = 1
        long_name, meet_pair = "net", (12, 11)
    probes = []
    for name in ("random", "random2"):
        x = rest_state(st, rest, rng, stretch=0.3)
        v = rng.normal(0, speed, x.shape)
        v[fixed == 1] = 0.0
        probes.append(Probe(name, x, v, fixed, 1))
    probes += _across_the_view(key, st, rest, speed, fixed, rng)
    meet = start.copy()
    meet[meet_pair[0]] = meet[meet_pair[1]]
    probes.append(Probe(long_name, start, np.zeros_like(start), long_fixed, 30 if key.net else 60))
    probes.append(Probe("meet", meet, np.zeros_like(start), long_fixed, 2))
    close = start.copy()
    close[meet_pair[0]] = close[meet_pair[1]] + CLOSE * rest * _unit(rng, start.shape[1])
    probes.append(Probe("close", close, np.zeros_like(start), long_fixed, 2))
    return probes


def _across_the_view(key, st, rest, speed, fixed, rng):
    """States where the window takes the knots, not only near the start: the chain or net dragged to the view's
    edges, and hanging at the lowest point of its swing (every segment straight down, stretched), each at speed."""
    if key.net:  # the 3D view frames the net and SAG × its width below it
        width = rest * (max(st.shape) - 1)
        edge = rng.uniform([-width, -(1 + SAG) * width, -width], [width, 0.0, width])
    else:  # the 2D view: 640×480 pixels at 2.4 a unit is ±133 across and ±100 up and down
        edge = rng.choice([-1.0, 1.0], 2) * VIEW_2D
    x = rest_state(st, rest, rng, stretch=0.3)
    x += edge - x.mean(axis=0)
    low = np.zeros_like(x)
    down = np.eye(x.shape[1])[1]
    if key.net:  # every row hanging below the first, the net turned to the vertical
        i, j = np.divmod(np.arange(st.n), st.shape[1])
        low[:, 0] = (j - (st.shape[1] - 1) / 2) * rest
        low -= np.outer(i * rest * 1.3, down)
    else:
        low -= np.outer(np.arange(st.n) * rest * 1.3, down)
    low += np.eye(x.shape[1])[0] * rng.uniform(-rest, rest)
    out = []
    for name, state in (("edge", x), ("low", low)):
        v = rng.normal(0, speed, x.shape)
        v[fixed == 1] = 0.0
        out.append(Probe(name, state, v, fixed, 1))
    return out


VIEW_2D = np.array([130.0, 95.0])  # a knot near the 2D window's edge, in world units
SAG = 0.4  # a pinned net under gravity hangs about this fraction of its width below its start (app/draw/view.py)


def _unit(rng, dim):
    u = rng.normal(0, 1, dim)
    return u / np.linalg.norm(u)
