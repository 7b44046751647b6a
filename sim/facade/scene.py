"""A scene: the facade that app/ and exercises/ drive. It builds the Model (model.py), two States that the steps
ping-pong between, and the integrator its config names (integrators.py, implicit.py), and runs the path that its
Plan (plan.py) chose: per knot or the SIMD lanes (lanes.py), serial, parallel or the lanes' flow. Its state in and
out of NumPy is Exchange's (exchange.py), its sums Sums' (sums.py).

The config's switches are read with ti.static, so a scene compiles only what it models; the constants k, c, m, g
live in 0-D fields so that sliders need no recompile. States[0] is the state of record after every frame.
"""

import math

import numpy as np
import taichi as ti

from .. import methods, runtime
from ..frontend import data_oriented
from ..physics.model import Model, State
from ..setup import topology
from ..setup.topology import FIXED
from ..step import plan as plans
from ..step.integrators import Explicit
from ..step.lanes import Lanes
from ..theory import period, stability
from ..theory.meter import Meter
from .exchange import Exchange
from .sums import Sums

RECORD = 512  # energies(): frames whose energy one read-back brings home


@data_oriented
class Scene(Exchange, Sums):
    def __init__(self, cfg, plan=None):
        runtime.init(cfg.arch, cfg.precision)
        self.cfg = cfg
        self.method = cfg.integrator
        self.n, self.active = cfg.knots, cfg.active
        fs = self.fields = runtime.FieldSet()  # one SNode tree for the whole scene (see FieldSet)
        self.model = model = Model(cfg, fs)
        self.states = (State(fs, cfg.dim, self.n), State(fs, cfg.dim, self.n))  # the state and its ping-pong twin
        self._saved = State(fs, cfg.dim, self.n)  # a copy (the window restores it after a divergence)
        self.x, self.v, self.pin = self.states[0].x, self.states[0].v, model.pin  # the state of record
        self.k, self.c, self.m = model.k, model.c, model.m
        self.net, self.gravity, self.damped = model.net, model.gravity, model.damped
        # kinetic, spring, gravity energy; max stretch; damper power; the free knots' velocity along `axis`, and
        # how many they are (the period's signal, sim/theory/period.py)
        self.sums = fs.scalar(runtime.real(), 7)
        self.axis = fs.vector(cfg.dim, runtime.real(), 1)  # the period's axis at [0]: period.axis(cfg)
        self.bad = fs.scalar(ti.i32)  # a non-finite coordinate was seen
        self.record = fs.scalar(runtime.real(), RECORD)  # energies(): a frame's energy each, read back once a block
        self.peak = fs.scalar(runtime.real())  # energies(): the largest stretch of any frame
        self.a = fs.vector(cfg.dim, runtime.real(), self.n)  # accel()'s answer
        self._no_pins = np.zeros(self.n, np.int32)  # set_state() without pins: an argument _put() ignores
        record = cfg.method
        self.verlet = record.kind == methods.VERLET
        self.implicit = record.kind == methods.IMPLICIT
        self.on_cpu = runtime.current()["arch"] == "cpu"
        self.plan = plan or plans.plan(cfg)  # layout and schedule (plan.py)
        self.serial = self.plan.serial  # a frame's substeps in one launch on one thread
        self.lanes = Lanes(self.method, model, self.states[0], fs, small=self.plan.small) if self.plan.lanes else None
        if self.implicit:
            from ..step.implicit import Solver

            self.solver = self.stepper = Solver(model, fs)
        else:
            self.stepper = None if self.lanes else Explicit(self.method, model, self.states, fs)  # its passes
        self.meter = Meter(model, self.states[0], fs)  # the stability estimate at the state
        fs.finalize()
        self.primed = False  # verlet: the integrator's `a` holds the acceleration its next step reuses
        self.time = 0.0
        self.frame = 0
        self._substeps = 1
        self.last_estimate = None  # the meter's last Estimate (a diverged state has none of its own)
        self.retune(cfg, replan=False)
        self.reset()

    # ---- host-side API -------------------------------------------------------------------------------
    def retune(self, cfg, replan=True):
        """New constants (k, c, m, g, l0, dt, substeps) for the same compiled structure; no recompile."""
        self.cfg = cfg
        self._dt = cfg.dt  # time per frame
        self.set_params()
        if cfg.substeps != "auto":
            self._substeps = cfg.substeps
        elif replan:
            self.replan()

    def estimate(self):
        """The stability meter's Estimate (omega_max, stable_dt, source) at the state as it is now."""
        if self.cfg.motion != "physics":
            est = stability.Estimate(0.0, math.inf, "lanczos")
        else:
            try:
                est = self.meter.estimate(self.cfg)
            except (ArithmeticError, np.linalg.LinAlgError):
                est = stability.estimate_bound(self.cfg)
        self.last_estimate = est
        return est

    def replan(self):
        """substeps=auto: the fewest substeps whose step stays under AUTO_SAFETY × the meter's stable step here
        (the cheap bound's plan if the meter has no answer); returns the estimate."""
        est = self.estimate()
        if self.cfg.substeps == "auto":
            self._substeps = stability.substeps_for(self.cfg, est.stable_dt)
        return est

    def set_params(self, k=None, c=None, m=None, g=None, l0=None):
        self.model.set_params(self.cfg, k, c, m, g, l0)
        self.axis[0] = period.axis(self.cfg)
        self.primed = False

    def reset(self):
        pin = np.zeros(self.n, np.int32)
        pin[list(self.cfg.fixed_indices)] = FIXED
        self.set_state(topology.start_positions(self.cfg), np.zeros((self.n, self.cfg.dim)), pin)
        self.time, self.frame = 0.0, 0
        if self.cfg.substeps == "auto":
            self.replan()

    def destroy(self):
        """Free the scene's fields (its kernels must not run again)."""
        self.fields.destroy()

    @property
    def dt(self):
        """Time per frame: read-only, set by retune() (its config's dt)."""
        return self._dt

    @property
    def substeps(self):
        """Steps a frame: read-only, set by retune() (as set) or replan() (auto)."""
        return self._substeps

    @property
    def h(self):
        return self.dt / self.substeps

    def advance(self, frames=1):
        """Advance whole frames of dt (each `substeps` steps of h)."""
        motion = self.cfg.motion
        prime = self.verlet and not self.primed and motion == "physics"
        if prime and not self.lanes:
            self._prime()  # the a that verlet's first step reuses, at the state as it now is
        self.primed = self.primed or prime
        for _ in range(frames):
            if motion == "physics" and self.implicit:
                self.solver.frame(self.states[0], self.substeps, self.h, self.serial)
            elif motion == "physics" and self.lanes:
                self.lanes.substeps(self.substeps, self.h, serial=self.serial, prime=prime)  # the lanes keep their a
                prime = False
            elif motion == "physics" and self.serial:
                self._frames_serial(1, self.substeps, self.h, 0)
            elif motion == "physics":
                in_place = self.stepper.in_place  # then every substep goes from states[0] into states[0]
                for q in range(self.substeps):
                    self._step(0 if in_place else q % 2, self.h)
                if self.substeps % 2 and not in_place:
                    self._copy(self.states[1], self.states[0])
            elif motion == "rotate":
                angle = 2.0 * math.pi * self.cfg.turns * self.h
                self._rotate(self.substeps, math.cos(angle), math.sin(angle))
            self.frame += 1
            self.time += self.dt

    def accel(self):
        """Acceleration of every active knot at the current state (pinned knots: 0)."""
        self._accel_all()
        self.primed = False
        return self.a.to_numpy()

    def energies(self, frames):
        """Advance `frames` frames; (all coordinates stayed finite, the energy after each frame, the largest
        stretch of any frame), cut short after the block in which a coordinate stopped being finite (its energy is
        not finite either). Each frame's sums go into a field that comes back once per RECORD frames: a kernel's
        return value costs a read-back of its own at every frame, several times the measuring launch itself."""
        out = np.empty(frames)
        self._health(out, 0, 0, 1)  # bad and peak start afresh
        peak = 0.0
        one_launch = self.serial and not self.lanes and not self.implicit and self.cfg.motion == "physics"
        for start in range(0, frames, RECORD):
            n = min(RECORD, frames - start)
            if one_launch:  # the block's frames and their sums in one launch
                self.advance(0)  # verlet's priming, as advance() does it
                self._frames_serial(n, self.substeps, self.h, 1)
                self.frame += n
                self.time += n * self.dt
            else:
                for q in range(n):
                    self.advance(1)
                    self._measure_into(q)
            bad, peak = self._health(out, start, n, 0)  # the block's energies into out, in the same launch
            if bad:
                return False, out[: start + n], float(peak)
        return True, out, float(peak)

    # ---- kernels -------------------------------------------------------------------------------------

    @ti.kernel
    def _prime(self):
        ti.loop_config(serialize=self.serial)  # small scenes: a parallel loop's thread wake-up costs more
        self.stepper.prime()

    @ti.kernel
    def _accel_all(self):
        ti.loop_config(serialize=self.serial)
        for i in range(self.active):
            self.a[i] = self.model.accel(self.x, self.v, i)

    @ti.kernel
    def _frames_serial(self, frames: ti.i32, nsub: ti.i32, h: float, measure: ti.i32):
        """Frames of substeps in one serial launch: each substep from states[0] into states[1] and back, or into
        states[0] itself (RK of several stages: passes.py); one copy of the step's code either way (compile time,
        which a window's Tab switch waits for, grows with every copy). With `measure`, each frame's sums go into
        record[frame] (energies())."""
        ti.loop_config(serialize=True)
        for q in range(frames):
            for _ in range(nsub):
                self.stepper.step(0, h)
                if ti.static(not self.stepper.in_place):  # RK of several stages settles into states[0]
                    for i in range(self.n):
                        self.x[i] = self.states[1].x[i]
                        self.v[i] = self.states[1].v[i]
            if measure:
                self._record(q)

    @ti.kernel
    def _step(self, s: ti.template(), h: float):
        """One substep from states[s] into the other, each of the method's passes a parallel loop."""
        self.stepper.step(s, h)

    @ti.kernel
    def _rotate(self, nsub: ti.i32, cs: float, sn: float):
        # The handout's precomputed matrix, applied to the previous state each step (clockwise, y up).
        ti.loop_config(serialize=True)
        for _ in range(nsub):
            for i in range(self.n):
                if self.pin[i] == 0:
                    p = self.x[i]
                    self.x[i] = [cs * p[0] + sn * p[1], -sn * p[0] + cs * p[1]]
