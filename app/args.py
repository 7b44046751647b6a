"""What every subcommand shares: exit codes, the one-line parser, the scene flags and how they become a Config.
The subcommands import this, and app/cli.py imports them: no import circle."""

import argparse
import os
import signal
import sys

from sim.methods import REGISTRY
from sim.setup.config import help_table
from sim.setup.settings import INTEGRATORS, ConfigError

EXIT_BAD_INPUT = 2
EXIT_DIVERGED = 3
# 1 and 4 are `check`'s: a check failed, a file could not be run (exercises/checker/results.py EXIT)
# an interrupt exits 128 + its signal (signal_of): 130 Ctrl-C, 143 a kill (SIGTERM)


class Terminated(KeyboardInterrupt):
    """SIGTERM, turned into an exception so that temporary files are cleaned up on the way out."""


def signal_of(interrupt):
    """The signal behind an interrupt: SIGTERM for Terminated, SIGINT for any other KeyboardInterrupt. A command
    that it ends exits 128 + it (143, 130)."""
    return signal.SIGTERM if isinstance(interrupt, Terminated) else signal.SIGINT


def catch_interrupts():
    """Ctrl-C and SIGTERM become exceptions that the way out acts on (130, 143), and none of them is lost."""
    for sig in (signal.SIGINT, signal.SIGTERM):
        if signal.getsignal(sig) is not signal.SIG_IGN:  # `biyon ... &` from a script: Ctrl-C is not ours
            signal.signal(sig, on_interrupt)
    sys.unraisablehook = on_unraisable


def on_interrupt(signum, frame):
    """SIGTERM raises Terminated and SIGINT KeyboardInterrupt, so that the way out cleans up. Inside importlib's
    own code it does not: raised between its lock's acquire and its `with`, the import lock would stay held, and
    the next import of another thread (the live child's starter) would wait for ever. There the signal comes
    again a few ms later."""
    if frame is not None and frame.f_code is _alarm.__code__:
        frame = frame.f_back  # sent again by _again_soon's alarm: the line that the alarm came at
    if frame is not None and frame.f_code.co_filename.startswith("<frozen importlib"):
        _again_soon(signum)
        return
    raise Terminated() if signum == signal.SIGTERM else KeyboardInterrupt()


def on_unraisable(unraisable):
    """sys.unraisablehook: an interrupt raised where Python can only print it and run on (a finalizer, a weakref
    callback, both run at any line by the garbage collector) comes again a few ms later, not lost."""
    if isinstance(unraisable.exc_value, KeyboardInterrupt):
        _again_soon(signal_of(unraisable.exc_value))
        return
    sys.__unraisablehook__(unraisable)  # Python's own: it prints what it ignored


def _again_soon(signum):
    """The signal again in a few ms, by a one-shot SIGALRM whose handler sends it: sent from the handler itself, it
    would be handled at once, inside the handler, for ever; a thread started here could wait for ever on a lock
    of `threading` that the interrupted line holds."""
    _AGAIN[:] = [signum]
    signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, 0.002)


_AGAIN = [signal.SIGTERM]  # the signal that _again_soon keeps for its alarm


def _alarm(signum, frame):
    os.kill(os.getpid(), _AGAIN[0])


def interrupt_of(exc):
    """The Ctrl-C or SIGTERM behind `exc`: itself, or the one that a native module turned into another error on
    its way out (pybind11 makes an exception inside a module's init `ImportError('initialization failed')` from
    it; an import's fallback that fails while it is handled has it as context); None when there is none."""
    seen = set()
    while exc is not None and id(exc) not in seen:
        if isinstance(exc, KeyboardInterrupt):
            return exc
        seen.add(id(exc))
        exc = exc.__cause__ or exc.__context__
    return None


def die_with_parent(parent, sig=signal.SIGKILL):
    """Linux: this process gets `sig` when the process that started it ends, however it ends (a kill -9 too);
    a parent gone already (`parent`, its pid, is no longer ours) ends it now. Elsewhere: nothing."""
    if sys.platform.startswith("linux"):
        import ctypes

        pr_set_pdeathsig = 1
        try:
            ctypes.CDLL(None, use_errno=True).prctl(pr_set_pdeathsig, int(sig))
        except (OSError, AttributeError):
            pass
    if parent is not None and os.getppid() != parent:
        os._exit(1)


class UsageError(ConfigError):
    """Bad command-line input outside the scene settings."""


class Parser(argparse.ArgumentParser):
    def error(self, message):  # one line instead of argparse's usage block
        print(f"{self.prog}: error: {message} (see {self.prog} --help)", file=sys.stderr)
        sys.exit(EXIT_BAD_INPUT)


SETTINGS_EPILOG = (
    "settings (--set key=value; a TOML --config file takes the same keys; CLI beats file beats task preset):\n"
    + help_table()
    + "\n\nintegrators:\n"
    + "\n".join(f"  {m.name:<20}{m.description}" for m in REGISTRY)
)


def add_scene_args(p, task_required=True):
    p.add_argument("--task", help="handout task 1..8 (the preset whose constants every setting overrides)")
    p.add_argument("--integrator", choices=INTEGRATORS, help="time-stepping method")
    p.add_argument("--dt", help="time per frame, s (default 1/60)")
    p.add_argument("--substeps", help="steps per frame: a whole number or auto")
    p.add_argument("--precision", choices=("f32", "f64"), help="field precision (default f32)")
    p.add_argument("--arch", choices=("auto", "cpu", "cuda", "vulkan"), help="Taichi backend (default auto)")
    p.add_argument("--config", metavar="FILE", type=input_path, help="TOML file of settings")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="any setting, repeatable")


def input_path(text):
    """An input file's path made absolute when parsed: a window later moves the process to a folder of its own
    (imgui.ini), and inputs are read again after that."""
    return os.path.abspath(text) if text else text


FLAGS = ("dt", "substeps", "precision", "arch")  # the scene flags that are settings (--integrator: scene_config)


def compare_pair(text, distinct=True):
    """The two integrators of --compare A,B; distinct: the two must differ (a replay page's two runs)."""
    names = [s.strip() for s in text.split(",")]
    if len(names) != 2 or any(n not in INTEGRATORS for n in names) or (distinct and names[0] == names[1]):
        raise UsageError(f"--compare: {text[:80]!r} is not two methods A,B; allowed: two of {', '.join(INTEGRATORS)}")
    return names


def scene_settings(args):
    """The scene settings that `args` gives: the key=value sets, then the flags (None: not given). The one way the
    command line becomes settings; the window adds its task and its integrator (Tab changes it)."""
    from sim.setup.presets import parse_sets

    settings = parse_sets(args.set)
    settings.update({flag: getattr(args, flag) for flag in FLAGS if getattr(args, flag, None) is not None})
    return settings


def scene_config(args, default_task=None, task=None, integrator=None):
    """The scene flags of `args` (never changed) as a Config: the preset, then the config file, then
    scene_settings; task and integrator, when given, stand for theirs."""
    from sim.setup.presets import build, read_toml

    settings = scene_settings(args)
    integrator = integrator if integrator is not None else getattr(args, "integrator", None)
    if integrator is not None:
        settings["integrator"] = integrator
    given = task or args.task
    task = given
    if task is None and args.config:
        task = read_toml(args.config).get("task")
    if task is None:
        task = default_task
    if task is None:
        raise UsageError("--task is required (1..8) unless the --config file names one")
    return build(str(task), file=args.config, settings=settings, task_wins=given is not None)
