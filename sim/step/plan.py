"""How a scene runs: its Plan, chosen once from the config and the machine, before anything compiles.

- layout: "knots" (one loop iteration per knot) or "lanes" (a large net's explicit substeps, L knots an iteration
  as SIMD: lanes.py);
- schedule: "serial" (a frame's substeps in one launch on one thread), "parallel" (a launch per loop of each
  substep, shared by the threads) or "flow" (the lanes' frame in one launch shared by the threads: lanes.py);
- small: the per-frame copies (the lanes' pack and unpack, the drawing's buffers) run serially.

plan() is the one reader of the thresholds below, of the thread count and of the crossing that
`biyon bench --record` kept for this machine (machine.py). Tests and scripts that need another path pass a Plan
of their own (`forced`). The reason says in one line why, for trace, --stats and bench.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..theory import stability
from . import machine

KNOTS, LANES = "knots", "lanes"
SERIAL, PARALLEL, FLOW = "serial", "parallel", "flow"

# CPU: up to this many knots, serial loops in one launch beat a parallel loop's thread wake-up at every substep,
# and the per-frame copies run serially
SERIAL_MAX_KNOTS = 4096
# a scene takes the lanes when a frame has at least this many knot-substeps: below it a frame takes well under a
# millisecond either way, and the lanes' kernels take several times longer to compile cold
# (scripts/compile_cold.py), a wait the window's small scenes need not have
LANES_MIN_WORK = 8192


def small(knots):
    """Whether the per-frame copies of a scene of `knots` knots run serially."""
    return knots <= SERIAL_MAX_KNOTS


@dataclass(frozen=True)
class Machine:
    """What plan() reads of the machine: the arch, the threads of Taichi's pool and the lanes' crossing."""

    arch: str  # "cpu", "cuda", ...
    threads: int
    lanes_serial_max_knots: int  # up to this many knots the lanes run serially (machine.py)
    measured: bool = False  # the crossing is the bench's (else the default)

    @classmethod
    def here(cls):
        """This process's, after runtime.init()."""
        from .. import runtime

        kept = machine.measured()
        return cls(runtime.current()["arch"], runtime.threads(), kept or machine.DEFAULT_SERIAL_MAX_KNOTS, bool(kept))


@dataclass(frozen=True)
class Plan:
    layout: str
    schedule: str
    small: bool
    reason: str  # why, in a few words (line() prints it)

    @property
    def lanes(self):
        return self.layout == LANES

    @property
    def serial(self):
        return self.schedule == SERIAL

    def line(self):
        """One line: the path and why."""
        return f"plan: {self.layout}, {self.schedule} ({self.reason})"


def forced(cfg, layout, schedule):
    """A Plan that a test or a script chooses (small as plan() would have it)."""
    if layout == LANES and (cfg.scene != "net" or not cfg.method.explicit):
        raise ValueError(f"the lanes are for a net of an explicit method, not {cfg.scene} with {cfg.integrator}")
    if schedule == FLOW and layout != LANES:
        raise ValueError("the flow is the lanes' schedule")
    return Plan(layout, schedule, small(cfg.knots), "forced")


def plan(cfg, here: Machine | None = None) -> Plan:
    """The path a scene of `cfg` takes on `here` (None: this process, its runtime started for cfg)."""
    if here is None:
        from .. import runtime

        runtime.init(cfg.arch, cfg.precision)
        here = Machine.here()
    n = cfg.knots
    copies = small(n)
    if here.arch != "cpu":
        return Plan(KNOTS, PARALLEL, copies, f"{n} knots on {here.arch}")
    what = f"{n} knots"
    one = here.threads == 1
    if cfg.motion != "physics" or not cfg.method.explicit or cfg.scene != "net":
        return Plan(KNOTS, SERIAL if copies or one else PARALLEL, copies, f"{what}; {_threads(copies, one)}")
    from .lanes import fits

    work = n * stability.planned_substeps(cfg)
    if not fits(*cfg.size):
        lanes, why = False, f"rows of {cfg.size[1]} are too short for the lanes"
    elif work < LANES_MIN_WORK:
        lanes, why = False, f"{work} knot-substeps a frame, under {LANES_MIN_WORK} for the lanes"
    else:
        lanes, why = True, f"{work} knot-substeps a frame"
    if not lanes:
        return Plan(KNOTS, SERIAL if copies or one else PARALLEL, copies, f"{what}, {why}; {_threads(copies, one)}")
    cross = here.lanes_serial_max_knots
    if one:
        return Plan(LANES, SERIAL, copies, f"{what}, {why}; one thread")
    side = "at most" if n <= cross else "over"
    source = "measured by biyon bench --record" if here.measured else "the default"
    return Plan(
        LANES, SERIAL if n <= cross else FLOW, copies, f"{what}, {why}; {side} the crossing, {cross} ({source})"
    )


def _threads(copies, one):
    if one:
        return "one thread"
    return f"at most {SERIAL_MAX_KNOTS}: serial" if copies else f"over {SERIAL_MAX_KNOTS}: parallel"
