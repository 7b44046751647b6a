"""`biyon` (and `python -m app`): one tool, one subcommand per job.

Exit codes: 0 done; 2 bad input (one line saying which value and what is allowed); 3 the simulation
diverged; 130 interrupted. Nothing partial is ever left under an output's name.
"""

import argparse
import contextlib
import os
import signal
import sys
import warnings

from sim.integrators import DESCRIPTION
from sim.settings import INTEGRATORS, ConfigError, help_table

EXIT_BAD_INPUT = 2
EXIT_DIVERGED = 3
EXIT_INTERRUPTED = 130  # Ctrl-C; a kill (SIGTERM) exits 143


class Terminated(KeyboardInterrupt):
    """SIGTERM, turned into an exception so that temporary files are cleaned up on the way out."""


def _on_sigterm(signum, frame):
    raise Terminated()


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
    + "\n".join(f"  {name:<20}{text}" for name, text in DESCRIPTION.items())
)


def add_scene_args(p, task_required=True):
    p.add_argument("--task", help="handout task 1..8 (the preset whose constants every setting overrides)")
    p.add_argument("--integrator", choices=INTEGRATORS, help="time-stepping method")
    p.add_argument("--dt", help="time per frame, s (default 1/60)")
    p.add_argument("--substeps", help="steps per frame: a whole number or auto")
    p.add_argument("--precision", choices=("f32", "f64"), help="field precision (default f32)")
    p.add_argument("--arch", choices=("auto", "cpu", "cuda", "vulkan"), help="Taichi backend (default auto)")
    p.add_argument("--config", metavar="FILE", help="TOML file of settings")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="any setting, repeatable")


def scene_config(args, default_task=None):
    """Preset, then --config file, then --set, then the dedicated flags."""
    from sim.presets import build, parse_sets, read_toml

    settings = parse_sets(args.set)
    for flag in ("integrator", "dt", "substeps", "precision", "arch"):
        if getattr(args, flag, None) is not None:
            settings[flag] = getattr(args, flag)
    task = args.task
    if task is None and args.config:
        task = read_toml(args.config).get("task")
    if task is None:
        task = default_task
    if task is None:
        raise UsageError("--task is required (1..8) unless the --config file names one")
    return build(str(task), file=args.config, settings=settings, task_wins=args.task is not None)


def build_parser():
    from . import bench, chart, check, demo, render, trace

    parser = Parser(prog="biyon", description="The mass-spring handout, live and checkable.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    for module in (demo, render, trace, check, chart, bench):
        module.add_parser(sub)
    return parser


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    signal.signal(signal.SIGTERM, _on_sigterm)
    if not args.command:
        parser.print_help()
        return EXIT_BAD_INPUT
    for name in ("config", "solution"):  # inputs, read again after a window moves the process to its own folder
        if getattr(args, name, None):
            setattr(args, name, os.path.abspath(getattr(args, name)))
    from . import files

    files.GUI_PRIVATE_CWD = True
    warnings.simplefilter("ignore", RuntimeWarning)  # overflow is judged (exit 3), not printed
    try:
        return _run(args)
    finally:
        files.GUI_PRIVATE_CWD = False


def _run(args):
    from sim.run import Diverged

    try:
        return args.run(args) or 0
    except ConfigError as exc:
        print(f"biyon {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except Diverged as exc:
        print(f"biyon {args.command}: {exc}; nothing written", file=sys.stderr)
        return EXIT_DIVERGED
    except BrokenPipeError:  # `biyon check DIR | head`: the reader left; say nothing more
        with contextlib.suppress(OSError):
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
    except OSError as exc:  # the disk filled, a folder vanished mid-run: still one line, and nothing partial
        where = f" {exc.filename!r}"[:82] if exc.filename else ""
        print(
            f"biyon {args.command}: error: cannot write{where}: {exc.strerror or exc}; nothing written", file=sys.stderr
        )
        return EXIT_BAD_INPUT
    except KeyboardInterrupt as exc:
        print(f"biyon {args.command}: interrupted; nothing partial written", file=sys.stderr)
        return 143 if isinstance(exc, Terminated) else EXIT_INTERRUPTED
