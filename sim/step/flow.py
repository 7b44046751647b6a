"""The flow: a frame of a large net's passes in one launch, shared by every thread of Taichi's pool (lanes.py).

The net's rows are cut into bands; every thread claims (pass, band) pairs in order and runs a pass of a band once
its two neighbour bands have done the pass before. A parallel launch a substep would pay a thread start each
time; the flow pays it once a frame (docs/performance.md). Which scenes take it: their Plan (plan.py).

The waits spin: a waiting thread polls its neighbours' counts. On a machine whose CPUs are all busy elsewhere, a
thread may spin on a neighbour that is not running, and a frame then takes several times as long as on one thread
(docs/testing.md): the suite's workers run one thread each.
"""

import taichi as ti

from .. import runtime
from ..frontend import data_oriented

FLOW_BANDS = 2  # bands of rows a thread (the best of 1-4 measured: docs/performance.md)
# parallel tasks of a flow launch a thread: Taichi's CPU loops hand out 512 iterations at a time (ti.loop_config's
# block_dim does not change it), so fewer tasks would all go to one thread
FLOW_TASKS = 512
FLOW_SPIN = 1 << 30  # a wait gives up (and flags stuck) after this many polls


@data_oriented
class Flow:
    """The bands of `rows` rows (each at least `least` rows: the stencil's reach), how many passes each has done,
    and the next (pass, band) to claim."""

    def __init__(self, rows, least, fs):
        self.rows = rows
        self.band_rows = max(least, -(-rows // (FLOW_BANDS * runtime.threads())))
        self.bands = -(-rows // self.band_rows)
        self.done = fs.scalar(ti.i32, self.bands + 2)  # band c at done[c + 1]; the two ends stay at "all done"
        self.claim = fs.scalar(ti.i32)
        self.stuck = fs.scalar(ti.i32)

    def run(self, net, total, h):
        """total passes of every band: pass g of band c is net.band_pass(g, r, h) for each of its rows r."""
        self._start(total)
        self._flow(net, total, h)
        if self.stuck[None]:
            raise RuntimeError("the flow: a band waited 2^30 polls for its neighbours (a bug in flow.py)")

    @ti.kernel
    def _start(self, total: ti.i32):
        ti.loop_config(serialize=True)
        for c in range(self.bands + 2):
            self.done[c] = total if c == 0 or c == self.bands + 1 else 0  # the ends: bands that are never waited on
        self.claim[None] = 0
        self.stuck[None] = 0

    @ti.kernel
    def _flow(self, net: ti.template(), total: ti.i32, h: float):
        """Passes claimed in order (pass g of band c is claim g·bands + c) by whichever thread is free. Pass g of
        band c waits until bands c - 1, c and c + 1 have done pass g - 1: they hold every row it reads (a band has
        at least the stencil's reach of rows), and then none of them still reads what it overwrites (each pass
        reads what the pass before wrote, and writes what the pass before read). A thread waits only for claims
        before its own, which running threads hold, so the flow cannot deadlock, with one thread or many; its
        results are the serial sweep's, bit for bit."""
        for _ in range(FLOW_TASKS * ti.static(runtime.threads())):
            while True:
                q = ti.atomic_add(self.claim[None], 1)
                if q >= total * self.bands:
                    break
                g, c = q // self.bands, q % self.bands
                for d in ti.static(range(3)):  # bands c - 1, c, c + 1: done[c], done[c + 1], done[c + 2]
                    polls = 0  # an atomic read: a plain load could be hoisted out of the loop
                    while ti.atomic_add(self.done[c + d], 0) < g and polls < FLOW_SPIN:
                        polls += 1
                    if polls >= FLOW_SPIN:
                        self.stuck[None] = 1
                for r in range(c * self.band_rows, ti.min((c + 1) * self.band_rows, self.rows)):
                    net.band_pass(g, r, h)
                ti.atomic_add(self.done[c + 1], 1)
