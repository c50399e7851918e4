"""Command line of rockphoto: ``rockphoto <command> ...`` (installed by
``make setup``; also ``python -m rockphoto_plugin.cli <command> ...``).

Each sub-command lives in ``rockphoto_plugin/commands/<name>.py`` and exposes
``add_parser(subparsers)`` (which registers the sub-parser and sets
``func=run`` and ``out_kind``, folder or file, of its ``--out``) and
``run(args) -> int``.  The commands hold no logic of their own: they parse
files and call the engine in ``rockphoto_plugin.core``.  Only the module of
the command run is imported (and what its ``run`` needs), all of them for
the list of commands (``--help``).

Every bad input is answered by one line on stderr and a non-zero exit: 2 for
bad input (a file, line and field named), 3 when the network cannot be
solved.  ``--out`` is checked before any computation.  Ctrl-C (or a
SIGTERM) ends the run with one line and status 130: every output is written
whole at the end or not at all, so nothing is written.
"""
import argparse
import importlib
import logging
import os
import signal
import sys
import threading
import warnings

from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.outputs import check_output, protecting

#: sub-command modules, in the order ``--help`` lists them
COMMAND_MODULES = [
    "adjust",
    "plan",
    "compare",
    "forecast",
    "tscheck",
    "camera",
    "detect",
    "sheet",
    "pipeline",
    "export",
    "report",
    "copy_site",
]


class _Parser(argparse.ArgumentParser):
    """Usage errors in one line (``--help`` gives the usage)."""

    def error(self, message):
        self.exit(2, "%s: error: %s (see --help)\n" % (self.prog, message))


def build_parser(commands=COMMAND_MODULES):
    """The parser with the sub-commands ``commands`` (default: all)."""
    parser = _Parser(
        prog="rockphoto",
        description="rockphoto: close-range photogrammetry for rock-slope monitoring",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for name in commands:
        importlib.import_module("rockphoto_plugin.commands." + name).add_parser(sub)
    return parser


class _LogToStderr(logging.Handler):
    """The engine's log notes (e.g. a file read as Shift_JIS) as ``note:``
    lines on the stderr of the moment."""

    def emit(self, record):
        print("note: %s" % record.getMessage(), file=sys.stderr)


def _log_notes():
    log = logging.getLogger("rockphoto")
    if not any(isinstance(h, _LogToStderr) for h in log.handlers):
        log.addHandler(_LogToStderr(logging.INFO))
        log.setLevel(logging.INFO)


def _command(argv):
    """The sub-command that ``argv`` runs, or None (``--help``, a missing or
    unknown command: every command is then listed)."""
    module = argv[0].replace("-", "_") if argv else None     # copy-site: commands/copy_site
    return module if module in COMMAND_MODULES else None


class _Terminated(BaseException):
    """A SIGTERM, raised like Ctrl-C's KeyboardInterrupt so that the
    temporary files are removed on the way out."""


def _terminate(signum, frame):
    raise _Terminated()


def main(argv=None):
    _log_notes()
    try:
        argv = sys.argv[1:] if argv is None else list(argv)
        command = _command(argv)
        parser = build_parser([command] if command else COMMAND_MODULES)
        args = parser.parse_args(argv)
        if threading.current_thread() is threading.main_thread():
            previous = signal.signal(signal.SIGTERM, _terminate)
        else:                                   # (signals go to the main thread only)
            previous = None
        try:
            # NumPy's overflow/invalid-value notices are not for the user: the engine
            # checks its results and reports in its own words
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)
                return _run(args)
        finally:
            if previous is not None:
                signal.signal(signal.SIGTERM, previous)
    except (KeyboardInterrupt, _Terminated):
        print("rockphoto: cancelled, nothing written", file=sys.stderr)
        return 130


def _inputs(args):
    """The existing files named by the arguments, outputs excepted."""
    return [v for k, v in vars(args).items() if k not in OUTPUT_OPTIONS
            and isinstance(v, str) and os.path.isfile(v)]


#: options naming what a command writes
OUTPUT_OPTIONS = ("out", "images_out", "write_default_rules", "report", "sima")


def _names_a_database(out):
    """True when ``--out`` names a site in PostgreSQL (not a file to check)."""
    from rockphoto_plugin.app.site_names import is_postgres_name
    return isinstance(out, str) and is_postgres_name(out)


def _run(args):
    try:
        if getattr(args, "out_kind", None) and not _names_a_database(args.out):
            check_output(args.out, args.out_kind)
        with protecting(_inputs(args)):
            return int(args.func(args) or 0)
    except InputError as exc:
        print("rockphoto: error: %s" % exc, file=sys.stderr)
        return 2
    except OSError as exc:               # a file system refusal the checks did not foresee
        where = exc.filename if exc.filename is not None else ""
        print("rockphoto: error: %s: %s" % (where, exc.strerror or exc), file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
