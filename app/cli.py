"""`biyon` (and `python -m app`): one tool, one subcommand per job.

Exit codes: 0 done; 2 bad input (one line saying which value and what is allowed); 3 the simulation
diverged; 130 interrupted. Nothing partial is ever left under an output's name.
"""

import contextlib
import os
import signal
import sys
import warnings

from sim.setup.settings import ConfigError

from .args import EXIT_BAD_INPUT, EXIT_DIVERGED, Parser, catch_interrupts, interrupt_of, signal_of


def build_parser():
    from . import chart, check, demo, doctor, render, trace
    from .bench import command as bench
    from .replay import command as replay

    parser = Parser(prog="biyon", description="The mass-spring handout, live and checkable.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    for module in (demo, render, trace, replay, check, chart, bench, doctor):
        module.add_parser(sub)
    return parser


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    catch_interrupts()
    if not args.command:
        parser.print_help()
        return EXIT_BAD_INPUT
    from .files import temp

    temp.GUI_PRIVATE_CWD = True
    warnings.simplefilter("ignore", RuntimeWarning)  # overflow is judged (exit 3), not printed
    try:
        temp.private_temp()  # TMPDIR/biyon.PID.*: everything of ours in TMPDIR, removed on the way out
        return _run(args)
    finally:
        temp.GUI_PRIVATE_CWD = False
        temp.restore_temp()
        if not temp.in_temp(os.getcwd()):  # a window's process works inside it until _settle (imgui.ini)
            temp.end_temp()


def entry():
    """The console script and `python -m app`: main(), then a shutdown that a late Ctrl-C cannot spoil."""
    try:
        code = main()
        signal.signal(signal.SIGINT, _late)
        signal.signal(signal.SIGTERM, _late)
    except KeyboardInterrupt as exc:  # main acts on interrupts during the work; this one came after it
        _late(signal_of(exc), None)
    _settle(code)


def _late(signum, frame):
    os.write(2, b"biyon: interrupted while shutting down; what was written stays\n")
    from .files import temp

    temp.end_temp()
    os._exit(128 + signum)


def _settle(code):
    """The outcome is decided and written. A Ctrl-C or SIGTERM from here on exits 130 / 143 with one line and no
    traceback, and what was written stays. Taichi's runtime is freed (which writes its compile cache) and the
    exit handlers run here, in Python, under that handler; then the process ends at once, since after Python's
    own finalisation a signal would kill it outright (the handlers are reset) during native teardown."""
    import atexit

    if "taichi" in sys.modules:
        from sim import runtime

        runtime.shutdown()
    atexit._run_exitfuncs()  # temp.end_temp among them
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)


def _run(args):
    try:
        return args.run(args) or 0
    except BaseException as exc:  # an interrupt first, also where a native module wrapped it in another error
        stop = interrupt_of(exc)
        if stop is None:
            return _failed(args.command, exc)
        print(f"biyon {args.command}: interrupted; nothing partial written", file=sys.stderr)
        return 128 + signal_of(stop)


def _failed(command, exc):
    """The exit code and one line for an error a user can act on; any other is raised again (a bug's traceback)."""
    run = sys.modules.get("sim.facade.run")  # where a divergence comes from, once imported (it imports Taichi)
    if isinstance(exc, ConfigError):
        print(f"biyon {command}: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    if run is not None and isinstance(exc, run.Diverged):
        print(f"biyon {command}: {exc}; nothing written", file=sys.stderr)
        return EXIT_DIVERGED
    if isinstance(exc, BrokenPipeError):  # `biyon check DIR | head`: the reader left; say nothing more
        with contextlib.suppress(OSError):
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
    if isinstance(exc, OSError):  # the disk filled, a folder vanished mid-run: still one line, and nothing partial
        print(f"biyon {command}: error: {_cannot_write(exc)}; nothing written", file=sys.stderr)
        return EXIT_BAD_INPUT
    raise exc


def _cannot_write(exc):
    """`cannot write 'PATH': why`; a full disk (or quota) names the disk's mount point."""
    import errno

    from .files.paths import mount_of, show

    where = f" {show(exc.filename)}" if exc.filename else ""
    why = exc.strerror or (str(exc.args[0]) if exc.args else "") or type(exc).__name__
    if exc.errno in (errno.ENOSPC, errno.EDQUOT) and exc.filename:
        why += f" (the disk mounted at {show(mount_of(exc.filename))} is full)"
    return f"cannot write{where}: {why}"
