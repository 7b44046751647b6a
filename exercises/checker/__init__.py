"""`biyon check`: the checker, beside the templates that students open (exercises/task1.py … task8.py).

Running a submission:
- results.py    `biyon check` for one file: run it, judge it, its results (exercism v3); CHECKS, TASKS, EXIT
- job.py        the variants and probes the child runs, and what comes back (trajectories, errors, its end)
- sandbox.py    the child process that runs the file (bubblewrap where there is one), its timeout
- runner.py     inside that child: imports the file, runs update() from the given states, writes the numbers
- serve.py      the live window's child (app/live/child.py): loads the file once, runs one update() a frame on the
                window's state, reloaded in a new child on each save

What it is judged against:
- answer_key.py the handout's constants (from sim/setup/presets.py) and springs, the "changed" variant's constants
- probes.py     the variants and the states each probe starts from
- behaviour.py  the answer key run in each situation beside the file: the verdict by behaviour

Why it differs (each item judges its own term):
- fit.py        the term fit: each knot's acceleration as a sum of candidate terms; the stencils and states
- measure.py    the fits of the measuring variants, a literal dt, a velocity dropped, the update's numbers
- scaling.py    a term scaled by dt: the same states at a second dt (asked only when a term's item fails)
- residual.py   what the fit leaves unexplained: memory, whole numbers, a partner without a spring
- judge_forces.py  the springs of each class, gravity, the damper
- judge_constants.py  the mass and the constants: how the terms follow the constants changed
- judge_update.py  the update rule of one frame and the order of its loops
- items_star.py, items_physics.py  the items of tasks 1–2 and of tasks 3–8, in the handout's order
- context.py    what one check carries (its run, variants, items said)

Where it differs (the shrunk counterexample, run in the same child while it waits):
- situations.py the simplest states of a task, rest first: one knot moved, moving, pinned, a few frames
- shrink.py     the first of them where the file differs, in the variants from the handout's constants out
- differs.py    how a situation's response differs from the answer key's, and what that difference follows
- explain.py    that counterexample as one message in the handout's terms (texts_shrink.py holds its words)
- repair.py     for a class report: one edit of the student's code that makes it match (the teacher's hint)

What it says:
- texts.py      say(key, lang): every message in English and Japanese, merged from texts_*.py (texts_cli.py: the
                checker's own messages); number formats
- motion.py     the file's motion beside the answer key's, for the class report
"""

from .results import CHECKS, EXIT, TASKS, check, summary_lines

__all__ = ["CHECKS", "EXIT", "TASKS", "check", "summary_lines"]
