"""What one check of a submission carries: its run's numbers (trajectories and errors), its variants and probes,
and the items it has said (Check), each rendered in the reader's language."""

from dataclasses import dataclass, field

import numpy as np

from sim.methods import REGISTRY

from .texts import say


@dataclass
class Check:
    id: str
    name: str
    status: str  # pass | fail | error
    message: str
    task_id: int
    note: bool = False  # a pass that says something worth reading (an accepted alternative)
    cause: str = ""  # the message's key: what a class report groups the same mistake by
    params: dict = field(default_factory=dict)  # the message's values: the same check said in another language


NOTES = {f"method.{m.name}" for m in REGISTRY if m.note} | {"damper.axial_ok"}


@dataclass
class Ctx:
    task: int
    run: object
    variants: list
    lang: str = "en"
    out: list = field(default_factory=list)
    measured: dict | None = None  # tasks 3–8: the term fit and the update's numbers (measure.py)
    behaviour: tuple | None = None  # behaviour.judge's (method, mismatch), once judged
    mismatch: object = None  # where the file parts from the answer key (behaviour.Mismatch), to be shrunk
    counter: object = None  # the shrunk counterexample (shrink.Counter)
    repair: dict | None = None  # the teacher's hint (repair.find), asked for by a class check
    shrink_error: str = ""  # the shrink raised: the checker's own fault, recorded in the JSON
    source: str = ""  # the file's text: a hint about a line is given only where the file has that line

    @property
    def probes(self):
        return {p.name: p for p in self.variants[0].probes}

    def variant_probes(self, variant):
        return next(v.probes for v in self.variants if v.name == variant)

    def add(self, name, status, message, params=None, /, **more):
        params = {**(params or {}), **more}
        text = say(message, self.lang, **params)
        said = Check(name, say(name, self.lang, **params), status, text, self.task, note=message in NOTES)
        said.cause, said.params = message, params
        self.out.append(said)
        return status == "pass"

    def restate(self, check, message, params):
        """Say `check` again with another message (the same status and item)."""
        check.message, check.cause, check.params = say(message, self.lang, **params), message, params

    def traj(self, name, variant="written"):
        return self.run.results.get((variant, name))

    def error(self, name, variant="written"):
        return self.run.errors.get((variant, name))

    def constant(self, name, default):
        value = self.run.module.get("constants", {}).get(name, default)
        return value if value is not None else default

    def probe_missing(self, probe, name, **params):
        """An error check when the probe did not run or raised; True if so."""
        err = self.error(probe)
        if err:
            self.add(name, "error", "probe.raised", error=err, **params)
            return True
        if self.traj(probe) is None:
            self.add(name, "error", "probe.unusable", **params)
            return True
        return False

    def not_done(self, probe, name):
        """True (and a failing check) when one frame of update() leaves every knot where it was."""
        x, _ = self.traj(probe)
        if len(x) > 1 and np.array_equal(x[1], x[0]):
            free = [f"p{i}" for i in np.flatnonzero(self.probes[probe].fixed == 0)]
            if self.task == 3:
                free = [f for f in free if f == "p1"]
            untouched = "TODO" in self.source or not self.source  # the template says TODO where work is left
            if untouched or not free:
                self.add(name, "fail", "not_done")
            else:  # written, but it moved nothing where points were free: not "not done"
                self.add(name, "fail", "moved_nothing", free=", ".join(free))
            return True
        return False
